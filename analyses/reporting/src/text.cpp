#include "galata/reporting/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "galata/reporting/json.hpp"

namespace galata::reporting {

using robustness::AnalysisStatus;
using robustness::StabilityVerdict;

std::string Num(double v, int significant) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

std::string Freq(double w, int significant) {
  return std::isinf(w) ? std::string("inf (w -> inf)") : Num(w, significant);
}

std::string Db(double v) { return std::isfinite(v) ? Num(20.0 * std::log10(v), 5) + " dB" : "inf"; }

std::string ComplexText(std::complex<double> z, int significant) {
  if (std::isnan(z.real()) || std::isnan(z.imag())) return "n/a";
  if (std::isinf(z.real()) || std::isinf(z.imag())) return "inf";
  return Num(z.real(), significant) + (z.imag() < 0 ? " - " : " + ") + Num(std::abs(z.imag()), significant) + "j";
}

std::string ClosedLoop(StabilityVerdict v, AnalysisStatus status) {
  if (status == AnalysisStatus::kIllPosed) return "not well posed (1 + D singular)";
  switch (v) {
    case StabilityVerdict::kStable:
      return "stable";
    case StabilityVerdict::kUnstable:
      return "UNSTABLE";
    case StabilityVerdict::kOnBoundary:
      return "NOT asymptotically stable (a pole on the boundary)";
    case StabilityVerdict::kNotCertified:
      break;
  }
  return "stability NOT CERTIFIED";
}

void PrintKeyValues(std::ostream& os, const KeyValues& rows) {
  std::size_t width = 0;
  for (const auto& r : rows) width = std::max(width, r.first.size());
  for (const auto& [k, v] : rows) os << k << std::string(width + 2 - k.size(), ' ') << v << "\n";
}

std::string CsvRow(const std::vector<std::string>& fields) {
  std::string row;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string& f = fields[i];
    if (i) row += ',';
    if (f.find_first_of(",\"\r\n") == std::string::npos) {
      row += f;
      continue;
    }
    row += '"';
    for (char ch : f) row += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    row += '"';
  }
  return row + "\n";
}

std::string CsvNum(double v) { return std::isnan(v) ? std::string() : Num(v, 17); }
std::string CsvBool(bool b) { return b ? "true" : "false"; }

std::string JoinNotes(const std::vector<std::string>& notes) {
  std::string out;
  for (const auto& n : notes) out += (out.empty() ? "" : " | ") + n;
  return out;
}

void WriteTable(std::ostream& out, const robustness::MarginReport& r) {
  out << "status " << ToString(r.status) << "; closed loop " << ClosedLoop(r.closed_loop_stability, r.status) << "\n";
  out << "gain margins (every phase crossover):\n";
  if (r.gain_margins.empty()) out << "  none: no phase crossover, the gain margin is infinite\n";
  for (const auto& g : r.gain_margins)
    out << "  " << ToString(g.kind) << "  " << Num(g.value, 8) << " (" << Num(g.value_db, 6) << " dB) at "
        << Freq(g.frequency_rad_s, 8) << " rad/s\n";
  out << "phase margins (every gain crossover):\n";
  if (r.phase_margins.empty()) out << "  none: no gain crossover, the phase margin is infinite\n";
  for (const auto& p : r.phase_margins)
    out << "  " << Num(p.value_deg, 8) << " deg at " << Freq(p.frequency_rad_s, 8) << " rad/s, delay margin "
        << Num(p.delay_margin_s, 8) << " s\n";
  out << "governing: gain margin " << Num(r.gain_margin, 8) << " (" << Db(r.gain_margin) << "), phase margin "
      << Num(r.phase_margin_deg, 8) << " deg, delay margin " << Num(r.delay_margin_s, 8) << " s\n";
  out << "method: " << (r.method.empty() ? "none (the loop was refused before any crossover was sought)" : r.method)
      << "\n";
  for (const auto& n : r.notes) out << "note: " << n << "\n";
}

void WriteCsv(std::ostream& out, const robustness::MarginReport& r) {
  out << CsvRow({"status", "closed_loop_stability", "kind", "value", "value_db", "frequency_rad_s",
                 "delay_margin_s", "method", "notes"});
  const std::string status = ToString(r.status), cl = StabilityField(r.status, r.closed_loop_stability),
                    notes = JoinNotes(r.notes);
  for (const auto& g : r.gain_margins)
    out << CsvRow({status, cl, std::string("gain_") + ToString(g.kind), CsvNum(g.value), CsvNum(g.value_db),
                   CsvNum(g.frequency_rad_s), "", r.method, notes});
  for (const auto& p : r.phase_margins)
    out << CsvRow({status, cl, "phase_deg", CsvNum(p.value_deg), "", CsvNum(p.frequency_rad_s),
                   CsvNum(p.delay_margin_s), r.method, notes});
  if (std::isfinite(r.delay_margin_s) && std::isinf(r.delay_margin_frequency_rad_s) && r.phase_margins.empty())
    out << CsvRow({status, cl, "delay_s", CsvNum(r.delay_margin_s), "", CsvNum(r.delay_margin_frequency_rad_s),
                   CsvNum(r.delay_margin_s), r.method, notes});
  if (r.gain_margins.empty() && r.phase_margins.empty() && !std::isfinite(r.delay_margin_s))
    out << CsvRow({status, cl, "none", "", "", "", "", r.method, notes});
}

std::vector<std::string> DiskMarginCsvHeader() {
  return {"loop", "status", "skew", "alpha", "gain_min", "gain_max", "phase_margin_deg", "frequency_rad_s",
          "perturbation_re", "perturbation_im", "closed_loop_stable", "closed_loop_stability", "method",
          "exact", "note"};
}

std::vector<std::string> CsvFields(const robustness::DiskMarginResult& d, const std::string& loop) {
  return {loop, ToString(d.status), CsvNum(d.skew), CsvNum(d.alpha),
          CsvNum(d.gain_min), CsvNum(d.gain_max), CsvNum(d.phase_margin_deg), CsvNum(d.frequency_rad_s),
          CsvNum(d.f0.real()), CsvNum(d.f0.imag()), CsvBool(d.closed_loop_stable),
          StabilityField(d.status, d.closed_loop_stability), d.norm.method, CsvBool(d.norm.is_exact), d.message};
}

KeyValues TableRows(const robustness::DiskMarginResult& d) {
  KeyValues rows = {
      {"status", ToString(d.status)},
      {"closed loop", ClosedLoop(d.closed_loop_stability, d.status)},
      {"skew", Num(d.skew, 6)},
      {"alpha (disk size)", Num(d.alpha, 8)},
      {"gain range", "[" + Num(d.gain_min, 8) + ", " + Num(d.gain_max, 8) + "]"},
      {"phase margin", "+/- " + Num(d.phase_margin_deg, 8) + " deg"},
      {"critical frequency", Freq(d.frequency_rad_s, 8) + " rad/s"},
      {"perturbation f0", ComplexText(d.f0, 8)},
      {"evidence", d.norm.method.empty() ? std::string("none")
                                         : d.norm.method + (d.norm.is_exact ? " (exact)" : " (bound)")}};
  if (!d.message.empty()) rows.push_back({"note", d.message});
  return rows;
}

std::vector<std::string> HinfNormCsvHeader() {
  return {"status", "norm", "frequency_rad_s", "lower_bound", "upper_bound", "is_exact",
          "method", "relative_tolerance", "iterations", "evaluations",
          "band_low_rad_s", "band_high_rad_s", "note"};
}

std::vector<std::string> CsvFields(const robustness::HinfNormResult& r) {
  return {ToString(r.status), CsvNum(r.norm), CsvNum(r.frequency_rad_s), CsvNum(r.lower_bound),
          CsvNum(r.upper_bound), CsvBool(r.is_exact), r.method, CsvNum(r.tolerance),
          std::to_string(r.iterations), std::to_string(r.evaluations),
          CsvNum(r.band_low_rad_s), CsvNum(r.band_high_rad_s), r.message};
}

KeyValues TableRows(const robustness::HinfNormResult& r, const double* wall_time_s) {
  KeyValues rows = {
      {"status", ToString(r.status)},
      {"norm", Num(r.norm, 15) + " (" + Db(r.norm) + ")"},
      {"at", Freq(r.frequency_rad_s, 10) + " rad/s"},
      {"bracket", "[" + Num(r.lower_bound, 15) + ", " + Num(r.upper_bound, 15) + "]"},
      {"exact", r.is_exact ? "yes: a certified bracket of relative width " + Num(r.tolerance, 3)
                           : std::string("no: bounds only")},
      {"method", r.method},
      {"iterations", std::to_string(r.iterations)}};
  if (wall_time_s) rows.push_back({"wall time", Num(*wall_time_s * 1e3, 3) + " ms"});
  if (!r.message.empty()) rows.push_back({"note", r.message});
  return rows;
}

}  // namespace galata::reporting
