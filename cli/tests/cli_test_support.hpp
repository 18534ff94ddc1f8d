#pragma once
// Running the command-line tools from the integration tests: exit code, stdout and stderr of
// one command, inputs written to a per-process folder, CSV split into fields.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace galata::cli::testing {

struct Output {
  int code = -1;
  std::string out, err;
};

// Each test process (ctest runs them in parallel) works in its own directory.
std::filesystem::path WorkDir();
Output RunCommand(const std::string& command);
std::string Galata();
std::string GalataTrim();
std::string Model();  // the NT-33A model file of the source tree

// Exit 2, nothing on stdout, and `message` in stderr.
void ExpectUsageError(const std::string& command, const std::string& message);

std::string WriteInput(const std::string& name, const std::string& text);
std::string ReadText(const std::filesystem::path& path);  // the whole file, bytes as they are
nlohmann::json RunJson(const std::string& command);  // expects exit 0
// Splits CSV text (RFC 4180 quoting) into rows of fields.
std::vector<std::vector<std::string>> ParseCsv(const std::string& text);
// The column of `header` called `name`, or a test failure.
std::size_t Column(const std::vector<std::string>& header, const std::string& name);

// Two outputs of the same command compared figure by figure: the text between the numbers must
// be identical; each pair of numbers contributes its relative difference |a - b| / max(|a|, |b|).
// Figures below `rounding_level` in magnitude (residuals, errors: the size of the rounding
// itself) are counted apart, by their absolute difference.
struct OutputComparison {
  bool same_text = true;
  std::string first_text_difference;
  int figures = 0, differing = 0;
  double max_relative = 0.0;        // over figures of magnitude >= rounding_level
  std::string max_relative_where;   // the pair, for the message
  double max_absolute_small = 0.0;  // over figures below rounding_level
};
OutputComparison CompareFigures(const std::string& a, const std::string& b, double rounding_level = 1e-10);

}  // namespace galata::cli::testing
