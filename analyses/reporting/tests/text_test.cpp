// The table and CSV writers: RFC 4180 quoting, the number formats, and the rows of a loop
// whose margins are known in closed form.
#include "galata/reporting/text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace galata::reporting {
namespace {

std::vector<std::vector<std::string>> ParseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {  // no field in these tests holds a line break
    std::vector<std::string> row(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        row.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        row.emplace_back();
      } else {
        row.back() += c;
      }
    }
    rows.push_back(row);
  }
  return rows;
}

TEST(ReportingText, CsvRowsQuoteWhatRfc4180Requires) {
  EXPECT_EQ(CsvRow({"a", "b"}), "a,b\n");
  EXPECT_EQ(CsvRow({"x,y", "say \"hi\"", "plain"}), "\"x,y\",\"say \"\"hi\"\"\",plain\n");
  const auto rows = ParseCsv(CsvRow({"x,y", "say \"hi\""}));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0][0], "x,y");
  EXPECT_EQ(rows[0][1], "say \"hi\"");
}

TEST(ReportingText, NumbersNotComputedAreNeverPrintedAsNumbers) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(Num(nan), "n/a");
  EXPECT_EQ(Num(inf), "inf");
  EXPECT_EQ(Num(-inf), "-inf");
  EXPECT_EQ(CsvNum(nan), "");
  EXPECT_EQ(Num(0.1, 17), "0.10000000000000001");  // 17 digits: the double round-trips
  EXPECT_EQ(Freq(inf, 8), "inf (w -> inf)");
  EXPECT_EQ(Db(10.0), "20 dB");
  EXPECT_EQ(ComplexText({1.5, -2.0}, 6), "1.5 - 2j");
  EXPECT_EQ(JoinNotes({"a", "b"}), "a | b");
}

// L(s) = 4 / (s + 1)^3: the phase crosses -180 deg at w = sqrt(3), where |L| = 4 / 8, so the
// gain margin is exactly 2 (6.02 dB); |L| = 1 at w = sqrt(4^(2/3) - 1).
StateSpace Cubic() {
  StateSpace s;
  s.A.resize(3, 3);
  s.A << 0, 1, 0, 0, 0, 1, -1, -3, -3;
  s.B = Eigen::MatrixXd::Zero(3, 1);
  s.B(2, 0) = 1.0;
  s.C = Eigen::MatrixXd::Zero(1, 3);
  s.C(0, 0) = 4.0;
  s.D = Eigen::MatrixXd::Zero(1, 1);
  return s;
}

TEST(ReportingText, MarginCsvHasOneRowPerMarginWithTheClosedFormValues) {
  const robustness::MarginReport r = robustness::StabilityMargins(Cubic());
  ASSERT_TRUE(r.ok()) << JoinNotes(r.notes);
  std::ostringstream csv;
  WriteCsv(csv, r);
  const auto rows = ParseCsv(csv.str());
  ASSERT_EQ(rows.size(), 3u) << csv.str();  // header, one gain margin, one phase margin
  EXPECT_EQ(rows[0][2], "kind");
  EXPECT_EQ(rows[1][2], "gain_upper");
  EXPECT_NEAR(std::stod(rows[1][3]), 2.0, 1e-12);
  EXPECT_NEAR(std::stod(rows[1][5]), std::sqrt(3.0), 1e-12);
  EXPECT_EQ(rows[2][2], "phase_deg");
  EXPECT_NEAR(std::stod(rows[2][5]), std::sqrt(std::pow(4.0, 2.0 / 3.0) - 1.0), 1e-12);
  for (const auto& row : rows) EXPECT_EQ(row.size(), rows[0].size());
  std::ostringstream table;
  WriteTable(table, r);
  EXPECT_NE(table.str().find("upper  2 (6.0206 dB)"), std::string::npos) << table.str();
}

TEST(ReportingText, HinfNormRowsCarryTheEvidence) {
  StateSpace g;  // 1 / (s + 1): ||G||_inf = 1 at w = 0
  g.A = -Eigen::MatrixXd::Ones(1, 1);
  g.B = g.C = Eigen::MatrixXd::Ones(1, 1);
  g.D = Eigen::MatrixXd::Zero(1, 1);
  const robustness::HinfNormResult r = robustness::HinfNorm(g);
  ASSERT_TRUE(r.ok());
  const std::vector<std::string> header = HinfNormCsvHeader(), fields = CsvFields(r);
  ASSERT_EQ(header.size(), fields.size());
  EXPECT_EQ(fields[0], "converged");
  EXPECT_NEAR(std::stod(fields[1]), 1.0, 1e-12);
  EXPECT_EQ(fields[5], "true");
  const double seconds = 0.0125;
  const KeyValues rows = TableRows(r, &seconds);
  bool timed = false;
  for (const auto& [k, v] : rows) timed = timed || (k == "wall time" && v == "12.5 ms");
  EXPECT_TRUE(timed);
  EXPECT_EQ(TableRows(r).size() + 1, rows.size());  // no wall time unless given
}

}  // namespace
}  // namespace galata::reporting
