#include "cli_test_support.hpp"

#include <iterator>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "galata/testing/matrix_compare.hpp"

namespace galata::cli::testing {

std::filesystem::path WorkDir() {
  const auto dir = std::filesystem::temp_directory_path() / ("galata-cli-tests-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

Output RunCommand(const std::string& command) {
  const std::string err_path = (WorkDir() / "stderr.txt").string();
  Output o;
  FILE* pipe = popen((command + " 2>" + err_path).c_str(), "r");
  if (!pipe) return o;
  std::array<char, 4096> buf{};
  std::size_t got = 0;  // fread, not fgets: output with a NUL byte is kept whole
  while ((got = fread(buf.data(), 1, buf.size(), pipe)) > 0) o.out.append(buf.data(), got);
  const int status = pclose(pipe);
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err_path, std::ios::binary);
  o.err.assign(std::istreambuf_iterator<char>(e), std::istreambuf_iterator<char>());
  return o;
}

std::string Galata() { return GALATA_EXE; }
std::string GalataTrim() { return GALATA_TRIM_EXE; }
std::string Model() { return galata::testing::SourcePath("models/nt33a/nt33a-fc1.yaml"); }


void ExpectUsageError(const std::string& command, const std::string& message) {
  const Output o = RunCommand(command);
  EXPECT_EQ(o.code, 2) << command << "\n" << o.err;
  EXPECT_TRUE(o.out.empty()) << "partial output: " << o.out;
  EXPECT_NE(o.err.find(message), std::string::npos) << command << "\nstderr: " << o.err;
}

std::string WriteInput(const std::string& name, const std::string& text) {
  const std::string path = (WorkDir() / name).string();
  std::ofstream(path) << text;
  return path;
}

nlohmann::json RunJson(const std::string& command) {
  const Output o = RunCommand(command);
  EXPECT_EQ(o.code, 0) << command << "\n" << o.err;
  EXPECT_FALSE(o.out.empty()) << command;
  return o.out.empty() ? nlohmann::json() : nlohmann::json::parse(o.out);
}

std::vector<std::vector<std::string>> ParseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        fields.emplace_back();
      } else {
        fields.back() += c;
      }
    }
    rows.push_back(fields);
  }
  return rows;
}

std::size_t Column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}


OutputComparison CompareFigures(const std::string& a, const std::string& b, double rounding_level) {
  // A figure: an optional sign, digits with an optional point, an optional exponent; it must not
  // continue a word (the 1 of "u1" is text).
  static const std::regex number(R"((^|[^A-Za-z_0-9.])([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?))");
  auto split = [](const std::string& s, std::vector<std::string>& text, std::vector<double>& figures) {
    std::size_t last = 0;
    for (auto it = std::sregex_iterator(s.begin(), s.end(), number); it != std::sregex_iterator(); ++it) {
      const std::size_t at = static_cast<std::size_t>(it->position(2));
      text.push_back(s.substr(last, at - last));
      figures.push_back(std::strtod(it->str(2).c_str(), nullptr));
      last = at + static_cast<std::size_t>(it->length(2));
    }
    text.push_back(s.substr(last));
  };
  std::vector<std::string> ta, tb;
  std::vector<double> fa, fb;
  split(a, ta, fa);
  split(b, tb, fb);
  OutputComparison out;
  if (ta != tb || fa.size() != fb.size()) {
    out.same_text = false;
    for (std::size_t i = 0; i < std::min(ta.size(), tb.size()); ++i)
      if (ta[i] != tb[i]) {
        out.first_text_difference = "'" + ta[i] + "' vs '" + tb[i] + "'";
        break;
      }
    return out;
  }
  out.figures = static_cast<int>(fa.size());
  for (std::size_t i = 0; i < fa.size(); ++i) {
    if (fa[i] == fb[i]) continue;
    ++out.differing;
    const double scale = std::max(std::abs(fa[i]), std::abs(fb[i]));
    if (scale < rounding_level) {
      out.max_absolute_small = std::max(out.max_absolute_small, std::abs(fa[i] - fb[i]));
      continue;
    }
    const double rel = std::abs(fa[i] - fb[i]) / scale;
    if (rel > out.max_relative) {
      out.max_relative = rel;
      std::ostringstream where;
      where.precision(17);
      where << fa[i] << " vs " << fb[i] << " after '" << ta[i].substr(ta[i].size() > 60 ? ta[i].size() - 60 : 0) << "'";
      out.max_relative_where = where.str();
    }
  }
  return out;
}

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace galata::cli::testing
