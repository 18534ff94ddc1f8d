#pragma once
// The table and CSV writers: number formats, key-value tables, RFC 4180 rows, and the table and
// CSV form of the result types the command-line tools print. JSON is in json.hpp.
#include <complex>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "galata/robustness/disk_margin.hpp"
#include "galata/robustness/hinf_norm.hpp"
#include "galata/robustness/margins.hpp"

namespace galata::reporting {

using KeyValues = std::vector<std::pair<std::string, std::string>>;

// A number for a table: its significant digits, "inf", or "n/a" for a value not computed.
std::string Num(double v, int significant = 10);
// A frequency for a table: "inf (w -> inf)" for a crossover or peak approached at infinity.
std::string Freq(double w, int significant);
std::string Db(double v);  // 20 log10 v with " dB", or "inf"
std::string ComplexText(std::complex<double> z, int significant);  // "a + bj", "n/a", "inf"
// The closed loop's stability as the tables print it.
std::string ClosedLoop(robustness::StabilityVerdict v,
                       robustness::AnalysisStatus status = robustness::AnalysisStatus::kConverged);

// Two columns, left-aligned names.
void PrintKeyValues(std::ostream& os, const KeyValues& rows);

// CSV (RFC 4180): one row, quoting a field that holds a comma, a quote or a line break;
// numbers at 17 digits, empty for a value not computed.
std::string CsvRow(const std::vector<std::string>& fields);
std::string CsvNum(double v);
std::string CsvBool(bool b);
std::string JoinNotes(const std::vector<std::string>& notes);  // one field, " | " between

// Margins: the table lists every crossover; the CSV has one row per margin, each with the
// status and the evidence, and one row "none" when there is no crossover at all.
void WriteTable(std::ostream& out, const robustness::MarginReport& r);
void WriteCsv(std::ostream& out, const robustness::MarginReport& r);

// Disk margins: one CSV row per loop (`loop` names it), and the table of one loop.
std::vector<std::string> DiskMarginCsvHeader();
std::vector<std::string> CsvFields(const robustness::DiskMarginResult& d, const std::string& loop);
KeyValues TableRows(const robustness::DiskMarginResult& d);

// The H-infinity norm: CSV header and row, and the table (a wall time in seconds, when
// given, before the note).
std::vector<std::string> HinfNormCsvHeader();
std::vector<std::string> CsvFields(const robustness::HinfNormResult& r);
KeyValues TableRows(const robustness::HinfNormResult& r, const double* wall_time_s = nullptr);

}  // namespace galata::reporting
