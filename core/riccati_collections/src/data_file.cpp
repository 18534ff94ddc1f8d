#include "galata/riccati_collections/data_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>
#include <stdexcept>

#include "galata/core/errors.hpp"

namespace galata::riccati {

namespace detail {
const std::map<std::string, std::string_view>& EmbeddedDataTable();  // generated
}

namespace {

struct Line {
  int number;
  std::vector<std::string> words;
};

std::vector<Line> ContentLines(std::string_view text) {
  std::vector<Line> lines;
  int number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    ++number;
    std::string raw(text.substr(pos, end - pos));
    pos = end + 1;
    std::istringstream is(raw);
    Line line{number, {}};
    std::string word;
    while (is >> word) line.words.push_back(word);
    if (!line.words.empty() && line.words[0][0] != '#') lines.push_back(std::move(line));
    if (end == text.size()) break;
  }
  return lines;
}

double Number(const std::string& file, const Line& line, const std::string& key,
              const std::string& word) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (end == word.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw InputError(file, line.number, key, "'" + word + "' is not a finite number");
  return v;
}

int Count(const std::string& file, const Line& line, const std::string& key,
          const std::string& word) {
  char* end = nullptr;
  const long v = std::strtol(word.c_str(), &end, 10);
  if (end == word.c_str() || *end != '\0' || v < 0 || v > 100000)
    throw InputError(file, line.number, key, "'" + word + "' is not a count in [0, 100000]");
  return static_cast<int>(v);
}

}  // namespace

const Eigen::MatrixXd& DataFile::Get(const std::string& name) const {
  auto it = matrices.find(name);
  if (it == matrices.end()) throw std::out_of_range("DataFile::Get: no block named '" + name + "'");
  return it->second;
}

DataFile ParseDataFile(std::string_view text, const std::string& file) {
  const std::vector<Line> lines = ContentLines(text);
  if (lines.empty()) throw InputError(file, 0, "format", "the file has no content");
  const Line& first = lines[0];
  if (first.words != std::vector<std::string>{"format", "galata-riccati-data", "1"})
    throw InputError(file, first.number, "format",
                     "the first line must be 'format galata-riccati-data 1'");
  DataFile out;
  std::size_t i = 1;
  auto next_line = [&](const std::string& key) -> const Line& {
    if (i >= lines.size())
      throw InputError(file, lines.back().number, key, "the file ends inside the block");
    return lines[i++];
  };
  while (i < lines.size()) {
    const Line& head = lines[i++];
    const std::string& keyword = head.words[0];
    if (keyword != "matrix" && keyword != "sparse" && keyword != "vector")
      throw InputError(file, head.number, keyword,
                       "unknown keyword (expected matrix, sparse or vector)");
    const std::size_t expected_words = keyword == "matrix" ? 4 : keyword == "sparse" ? 5 : 3;
    if (head.words.size() != expected_words)
      throw InputError(file, head.number, keyword,
                       "expected " + std::to_string(expected_words - 1) + " fields after '" +
                           keyword + "'");
    const std::string& name = head.words[1];
    if (out.matrices.count(name) != 0)
      throw InputError(file, head.number, name, "a block of this name was already given");
    const std::string key = keyword + " " + name;
    if (keyword == "vector") {
      const int length = Count(file, head, key, head.words[2]);
      Eigen::MatrixXd v(length, 1);
      for (int k = 0; k < length; ++k) {
        const Line& line = next_line(key);
        if (line.words.size() != 1)
          throw InputError(file, line.number, key, "a vector line holds exactly one number");
        v(k, 0) = Number(file, line, key, line.words[0]);
      }
      out.matrices[name] = v;
      continue;
    }
    const int rows = Count(file, head, key, head.words[2]);
    const int cols = Count(file, head, key, head.words[3]);
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(rows, cols);
    if (keyword == "matrix") {
      for (int r = 0; r < rows; ++r) {
        const Line& line = next_line(key);
        if (static_cast<int>(line.words.size()) != cols)
          throw InputError(file, line.number, key,
                           "row " + std::to_string(r + 1) + " has " +
                               std::to_string(line.words.size()) + " numbers, expected " +
                               std::to_string(cols));
        for (int c = 0; c < cols; ++c) M(r, c) = Number(file, line, key, line.words[c]);
      }
    } else {
      const int count = Count(file, head, key, head.words[4]);
      std::set<std::pair<int, int>> seen;
      for (int k = 0; k < count; ++k) {
        const Line& line = next_line(key);
        if (line.words.size() != 3)
          throw InputError(file, line.number, key, "a sparse entry is 'row column value'");
        const int r = Count(file, line, key, line.words[0]);
        const int c = Count(file, line, key, line.words[1]);
        if (r < 1 || r > rows || c < 1 || c > cols)
          throw InputError(file, line.number, key,
                           "entry (" + line.words[0] + ", " + line.words[1] +
                               ") outside the " + std::to_string(rows) + "x" +
                               std::to_string(cols) + " matrix");
        if (!seen.insert({r, c}).second)
          throw InputError(file, line.number, key, "entry given twice");
        M(r - 1, c - 1) = Number(file, line, key, line.words[2]);
      }
    }
    out.matrices[name] = M;
  }
  return out;
}

std::string_view EmbeddedDataFile(const std::string& file_name) {
  const auto& table = detail::EmbeddedDataTable();
  auto it = table.find(file_name);
  if (it == table.end())
    throw std::out_of_range("EmbeddedDataFile: no data file named '" + file_name + "'");
  return it->second;
}

std::vector<std::string> EmbeddedDataFileNames() {
  std::vector<std::string> names;
  for (const auto& [name, text] : detail::EmbeddedDataTable()) names.push_back(name);
  return names;
}

}  // namespace galata::riccati
