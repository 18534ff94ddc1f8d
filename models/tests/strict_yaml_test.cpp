// The strictness every loader shares (issue 17: items 2, 6 and 11): what a file must be before
// its keys are read, and how numbers that do not fit a double are refused.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "galata/core/errors.hpp"
#include "galata/models/model_file.hpp"
#include "galata/testing/matrix_compare.hpp"

namespace galata {
namespace {

std::filesystem::path Dir() {
  const auto dir = std::filesystem::temp_directory_path() / ("galata-strict-yaml-tests-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const auto path = Dir() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

constexpr const char* kSystem = R"(A:
  - [0, 1]
  - [-2, -3]
B:
  - [0]
  - [1]
C:
  - [1, 0]
D:
  - [0]
)";

constexpr const char* kCare = R"(type: continuous
A: [[0, 1], [0, 0]]
B: [[0], [1]]
Q: [[1, 0], [0, 1]]
R: [[1]]
)";

struct Loader {
  const char* name;
  std::function<void(const std::string&)> load;
  std::string valid_text;
};

std::vector<Loader> Loaders() {
  return {{"model", [](const std::string& p) { (void)LoadAircraftModel(p); },
           ReadFile(galata::testing::SourcePath("models/nt33a/nt33a-fc1.yaml"))},
          {"system", [](const std::string& p) { (void)LoadSystemFile(p); }, kSystem},
          {"riccati", [](const std::string& p) { (void)LoadRiccatiProblemFile(p); }, kCare}};
}

// The loader refuses `path` with an InputError for that file, at `line`, naming `key`, whose
// problem contains `problem`.
void ExpectRefused(const Loader& loader, const std::string& path, int line, const std::string& key,
                   const std::string& problem) {
  SCOPED_TRACE(std::string(loader.name) + " loader, " + path);
  try {
    loader.load(path);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
  }
}

void ExpectSystemRefused(const std::string& text, int line, const std::string& key, const std::string& problem) {
  ExpectRefused(Loaders()[1], WriteTemp("system.yaml", text), line, key, problem);
}

TEST(StrictYaml, EveryLoaderRefusesADirectoryNamingItsPath) {
  const std::string dir = (Dir() / "a-directory.yaml").string();
  std::filesystem::create_directories(dir);
  for (const auto& l : Loaders()) ExpectRefused(l, dir, 0, "", "is a directory");
}

TEST(StrictYaml, EveryLoaderRefusesAMissingFileWithTheSystemsReason) {
  for (const auto& l : Loaders()) ExpectRefused(l, (Dir() / "no-such-file.yaml").string(), 0, "", "No such file");
}

TEST(StrictYaml, EveryLoaderRefusesAnUnreadableFile) {
  if (geteuid() == 0) GTEST_SKIP() << "root reads every file";
  const std::string path = WriteTemp("unreadable.yaml", kSystem);
  std::filesystem::permissions(path, std::filesystem::perms::none);
  for (const auto& l : Loaders()) ExpectRefused(l, path, 0, "", "Permission denied");
}

// A read that fails after the open (EIO from /proc/self/mem at address 0), as root too.
TEST(StrictYaml, EveryLoaderReportsAReadErrorWithTheSystemsReason) {
  if (!std::filesystem::exists("/proc/self/mem")) GTEST_SKIP() << "no /proc/self/mem";
  for (const auto& l : Loaders()) ExpectRefused(l, "/proc/self/mem", 0, "", "cannot read the file: Input/output error");
}

// A device or a pipe that never ends is refused at the size limit instead of exhausting memory.
TEST(StrictYaml, EveryLoaderRefusesAnEndlessFileAtTheSizeLimit) {
  for (const auto& l : Loaders()) ExpectRefused(l, "/dev/zero", 0, "", "larger than 64 MiB");
}

TEST(StrictYaml, EveryLoaderRefusesAnEmptyFileAsEmpty) {
  for (const auto& l : Loaders()) {
    ExpectRefused(l, WriteTemp("empty.yaml", ""), 0, "", "the file is empty");
    ExpectRefused(l, WriteTemp("comments.yaml", "# a comment\n\n   \n"), 0, "", "the file is empty");
  }
}

TEST(StrictYaml, RefusesBinaryContentAtItsLine) {
  ExpectSystemRefused(std::string(kSystem) + "description: a\x01z\n", 11, "", "control byte 0x01");
  ExpectSystemRefused(std::string("A: [[0\0]]\n", 10), 1, "", "control byte 0x00");
}

TEST(StrictYaml, RefusesTextThatIsNotUtf8AtItsLine) {
  ExpectSystemRefused(std::string(kSystem) + "description: caf\xE9\n", 11, "", "not UTF-8 text: invalid byte 0xE9");
  ExpectSystemRefused(std::string(kSystem) + "description: \xC0\xAF\n", 11, "", "invalid byte 0xC0");  // overlong
  ExpectSystemRefused(std::string(kSystem) + "description: \xED\xA0\x80\n", 11, "", "invalid byte 0xED");  // surrogate
  ExpectSystemRefused("\xFF\xFE" "A\0:\0", 0, "", "UTF-16");
}

TEST(StrictYaml, RefusesACarriageReturnWithoutALineFeedAndAcceptsCrlf) {
  std::string crlf;
  for (char c : std::string(kSystem)) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(LoadSystemFile(WriteTemp("crlf.yaml", crlf)).A(1, 0), -2.0);
  ExpectSystemRefused(std::string(kSystem) + "description: a\rb\n", 11, "", "a carriage return without a line feed");
  ExpectSystemRefused("&\r", 1, "", "a carriage return without a line feed");  // galata_fuzz_system's first finding
}

// A key or value read from the file reaches the message with its control characters escaped
// (galata_fuzz_system found an anchor name holding a raw CR).
TEST(StrictYaml, MessagesEscapeControlCharactersReadFromTheFile) {
  ExpectSystemRefused(std::string(kSystem) + "\"a\\e[2J\\x9b\\tb\": 1\n", 11, "a\\x1B[2J\\u009B\\tb", "unknown key");
  ExpectSystemRefused(std::string(kSystem) + "sample_time_s: \"\\a\"\n", 11, "sample_time_s",
                      "expected a number, found the quoted string \"\\x07\"");
}

TEST(StrictYaml, AcceptsUtf8TextAndAByteOrderMark) {
  const std::string path = WriteTemp("bom.yaml", "\xEF\xBB\xBF" + std::string(kSystem) + "description: Zürich, 30 °C\n");
  EXPECT_EQ(LoadSystemFile(path).A(1, 1), -3.0);
}

TEST(StrictYaml, RefusesExplicitTypeTagsNamingTheKey) {
  // The issue's examples: a tag made these numbers although a quoted "0.813" is refused.
  ExpectSystemRefused(std::string(kSystem) + "sample_time_s: !!str 0.813\n", 11, "sample_time_s",
                      "type tags (!!str) are not allowed");
  std::string text = kSystem;
  text.replace(text.find("[-2, -3]"), 8, "[-2, !!int 1.5]");
  ExpectSystemRefused(text, 3, "A[2][2]", "type tags (!!int) are not allowed");
  ExpectSystemRefused("A: !matrix [[1]]\n", 1, "A", "type tags (!matrix) are not allowed");
  ExpectSystemRefused("A: ! [[1]]\n", 1, "A", "type tags (!) are not allowed");
  ExpectSystemRefused("!!str A: [[1]]\n", 1, "A", "type tags (!!str) are not allowed");
  ExpectSystemRefused("A: [[1]]\nX:\n  !!str y: 1\n", 3, "X.y", "type tags (!!str) are not allowed");
  ExpectSystemRefused(std::string(kSystem) + "description: !!str\n", 11, "description", "type tags (!!str)");
  ExpectSystemRefused("--- !!map\nA: [[1]]\n", 1, "", "type tags (!!map)");
}

TEST(StrictYaml, EveryLoaderRefusesASecondDocument) {
  for (const auto& l : Loaders()) {
    const std::string text = l.valid_text;
    const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
    ExpectRefused(l, WriteTemp("two.yaml", text + "---\nname: second\n"), lines + 1, "", "a second YAML document");
    ExpectRefused(l, WriteTemp("after-end.yaml", text + "...\nextra: 1\n"), lines + 2, "", "a second YAML document");
    ExpectRefused(l, WriteTemp("empty-second.yaml", "---\n" + text + "---\n"), lines + 2, "", "a second YAML document");
  }
}

TEST(StrictYaml, EveryLoaderRefusesAnchorsAndAliases) {
  for (const auto& l : Loaders()) {
    ExpectRefused(l, WriteTemp("anchor.yaml", "zero: &z 0\n" + l.valid_text), 1, "zero", "anchors (&z) are not allowed");
    ExpectRefused(l, WriteTemp("bomb.yaml", "r: &r [0, 0]\nA: [*r, *r]\n" + l.valid_text), 1, "r", "anchors (&r)");
  }
  ExpectSystemRefused("A:\n  - [0]\n  - *r\n", 3, "", "YAML syntax error");  // an alias of nothing
}

TEST(StrictYaml, RefusesNestingDeeperThanTheLimit) {
  // 31 lists in the root mapping are 32 levels: read, and refused as a matrix.
  ExpectSystemRefused("A: " + std::string(31, '[') + "0" + std::string(31, ']') + "\n", 1, "A[1][1]",
                      "expected a number, found a list");
  std::string path = "A";
  for (int i = 0; i < 31; ++i) path += "[1]";
  ExpectSystemRefused("A: " + std::string(32, '[') + "0" + std::string(32, ']') + "\n", 1, path,
                      "nested deeper than 32 levels");
}

TEST(StrictYaml, RefusesMoreValuesThanTheLimit) {
  // 1 + 10^6 values: the key A and a row of 10^6 zeros (2 MB, read in about a second).
  std::string text = "A: [[0";
  for (int i = 1; i < 1'000'000; ++i) text += ",0";
  text += "]]\n";
  ExpectSystemRefused(text, 1, "A[1][1000000]", "more than 1000000 values");
}

TEST(StrictYaml, RefusesANumberThatOverflowsDouble) {
  ExpectSystemRefused(std::string(kSystem) + "sample_time_s: 1e400\n", 11, "sample_time_s", "overflows double");
  ExpectSystemRefused(std::string(kSystem) + "sample_time_s: 17976931348623159e292\n", 11, "sample_time_s", "overflows double");
}

TEST(StrictYaml, RefusesANumberThatUnderflowsToZero) {
  ExpectSystemRefused(std::string(kSystem) + "sample_time_s: 1e-400\n", 11, "sample_time_s",
                      "underflows to zero in double (smallest normal 2.2e-308)");
  ExpectSystemRefused(std::string(kSystem) + "sample_time_s: 0.000000000000000000001e-310\n", 11, "sample_time_s",
                      "underflows to zero");
}

TEST(StrictYaml, RefusesASubnormalNumber) {
  std::string text = kSystem;
  text.replace(text.find("[-2, -3]"), 8, "[-2, 4.9e-324]");
  ExpectSystemRefused(text, 3, "A[2][2]", "subnormal in double (below the smallest normal 2.2e-308)");
}

TEST(StrictYaml, AcceptsZeroWithAnyExponentAndTheExtremeNormalNumbers) {
  std::string text = kSystem;
  text.replace(text.find("[0, 1]"), 6, "[0e-999, -0.0]");
  text.replace(text.find("[-2, -3]"), 8, "[2.2250738585072014e-308, -1.7976931348623157e308]");
  const StateSpace s = LoadSystemFile(WriteTemp("extremes.yaml", text));
  EXPECT_EQ(s.A(0, 0), 0.0);
  EXPECT_TRUE(std::signbit(s.A(0, 1)));
  EXPECT_EQ(s.A(1, 0), std::numeric_limits<double>::min());
  EXPECT_EQ(s.A(1, 1), -std::numeric_limits<double>::max());
}

TEST(StrictYaml, RefusesASignAfterAPlusSign) {
  std::string text = kSystem;
  text.replace(text.find("[-2, -3]"), 8, "[+-2, -3]");
  ExpectSystemRefused(text, 3, "A[2][1]", "expected a number, found \"+-2\"");
}

TEST(StrictYaml, ShortensALongValueInAMessage) {
  ExpectSystemRefused(std::string(kSystem) + "sample_time_s: " + std::string(5000, 'x') + "\n", 11, "sample_time_s",
                      "expected a number, found \"" + std::string(40, 'x') + "...\"");
}

TEST(SystemFile, RefusesASampleTimeWhoseNyquistFrequencyOverflows) {
  // pi / 1e-308 is not finite (issue 17, item 2); every subnormal sample time is refused.
  ExpectSystemRefused(std::string(kSystem) + "sample_time_s: 1e-308\n", 11, "sample_time_s", "subnormal");
  const std::string ok = WriteTemp("fast.yaml", std::string(kSystem) + "sample_time_s: 2.2250738585072014e-308\n");
  EXPECT_TRUE(std::isfinite(std::acos(-1.0) / LoadSystemFile(ok).sample_time_s));
}

}  // namespace
}  // namespace galata
