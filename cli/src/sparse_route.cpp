#include "sparse_route.hpp"

#include <cmath>
#include <numbers>

#include "cli_common.hpp"
#include "galata/models/model_file.hpp"
#include "galata/models/sparse_system_file.hpp"
#include "galata/reporting/json.hpp"
#include "galata/robustness/frequency_response.hpp"

namespace galata::cli {

void AddRouteOption(CLI::App* app, std::string& route) {
  route = "auto";
  app->add_option("--route", route,
                  "auto (sparse from " + std::to_string(kSparseRouteMinStates) + " states and at most " +
                      std::to_string(static_cast<int>(100 * kSparseRouteMaxDensity)) +
                      "% fill), dense (Hessenberg and Hamiltonian) or sparse (KLU sparse LU per frequency)")
      ->check(CLI::IsMember({"auto", "dense", "sparse"}))
      ->capture_default_str();
}

RoutedSystem LoadRoutedSystem(const std::string& path, const std::string& route) {
  const SystemRoute requested = route == "dense" ? SystemRoute::kDense : route == "sparse" ? SystemRoute::kSparse : SystemRoute::kAuto;
  RoutedSystem s;
  if (IsSparseSystemFile(path)) {
    s.sparse = LoadSparseSystemFile(path);
  } else {
    s.dense = LoadSystemFile(path);
    if (s.dense.num_states() == 0) {  // a static gain: nothing to factor, the dense route is exact
      if (requested == SystemRoute::kSparse)
        throw UsageError(path + ": a static gain (no states) has no sparse route; use --route auto or dense");
      s.sparse.D = s.dense.D;
      s.sparse.B.resize(0, s.dense.D.cols());
      s.sparse.C.resize(s.dense.D.rows(), 0);
      s.sparse.inputs = s.dense.inputs;
      s.sparse.outputs = s.dense.outputs;
      s.sparse.sample_time_s = s.dense.sample_time_s;
      s.route.route = SystemRoute::kDense;
      s.route.automatic = requested == SystemRoute::kAuto;
      s.route.reason = "a static gain (no states)";
      return s;
    }
    s.sparse = ToSparse(s.dense);
  }
  s.route = ChooseRoute(s.sparse, requested);
  if (!s.is_sparse() && s.dense.A.size() == 0) {
    try {
      s.dense = ToDense(s.sparse);
    } catch (const std::invalid_argument& e) {
      throw UsageError(path + ": " + e.what() + " (use --route sparse)");
    }
  }
  return s;
}

std::vector<double> SparseBand(const SparseStateSpace& s, const std::optional<double>& from_rad_s,
                               const std::optional<double>& to_rad_s, double points) {
  std::pair<double, double> automatic{0.0, 0.0};
  if (!from_rad_s || !to_rad_s) {
    try {
      automatic = SparseAutomaticBand(s);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  const double lo = from_rad_s ? RequireFinite("--from-rad-s", *from_rad_s) : automatic.first;
  const double hi = to_rad_s ? RequireFinite("--to-rad-s", *to_rad_s) : automatic.second;
  if (!(lo > 0.0) || !(hi > lo))
    throw UsageError("the band needs 0 < --from-rad-s < --to-rad-s (got " + Num(lo, 6) + " and " + Num(hi, 6) + " rad/s)");
  if (s.is_discrete() && hi > std::numbers::pi / s.sample_time_s * (1 + 1e-12))
    throw UsageError("--to-rad-s exceeds the Nyquist frequency pi / Ts = " + Num(std::numbers::pi / s.sample_time_s, 6));
  if (!(points >= 2 && points <= 1e6) || points != std::floor(points))
    throw UsageError("--points: must be a whole number from 2 to 1000000, got " + Num(points, 10));
  return robustness::LogSpace(lo, hi, static_cast<int>(points));
}

void RefusePlotOnSparseRoute(const RoutedSystem& s, bool plot_requested) {
  if (s.is_sparse() && plot_requested)
    throw UsageError("--plot: plots are drawn on the dense route; this system (" + std::to_string(s.route.states) +
                     " states) takes the sparse route (" + s.route.reason + "): add --route dense to draw it");
}

SparsePeakOptions SparsePeakOptionsFor(double relative_tolerance, const std::optional<double>& from_rad_s,
                                       const std::optional<double>& to_rad_s) {
  SparsePeakOptions o;
  o.exact.relative_tolerance = relative_tolerance;
  if (from_rad_s || to_rad_s) {
    if (!from_rad_s || !to_rad_s) throw UsageError("--from-rad-s and --to-rad-s: give both, or neither for the automatic band");
    o.low_rad_s = RequireFinite("--from-rad-s", *from_rad_s);
    o.high_rad_s = RequireFinite("--to-rad-s", *to_rad_s);
    if (!(o.low_rad_s > 0.0 && o.high_rad_s > o.low_rad_s))
      throw UsageError("the band needs 0 < --from-rad-s < --to-rad-s");
  }
  return o;
}

int SparsePeakExitCode(const char* command, const SparsePeakResult& r, bool accept_lower_bound) {
  if (r.peak.is_exact() && r.peak.ok()) return kExitSuccess;
  if (accept_lower_bound && r.peak.status == robustness::AnalysisStatus::kConverged) return kExitSuccess;
  const std::string why = r.peak.status == robustness::AnalysisStatus::kConverged
                              ? "a lower bound only (" + std::to_string(r.grid_points) + " grid points and NLopt; the exact route " +
                                    "certifies up to " + std::to_string(kExactCertificateMaxStates) +
                                    " states): add --accept-lower-bound to accept it"
                              : std::string(robustness::ToString(r.peak.status)) +
                                    (r.exact.message.empty() ? r.peak.message.empty() ? "" : ": " + r.peak.message : ": " + r.exact.message);
  return ComputationFailed(std::string(command) + ": the peak gain was not certified: " + why);
}

int WriteSparsePeak(std::ostream& out, const char* command, const RoutedSystem& s, const SparsePeakResult& r,
                    const std::string& format, bool accept_lower_bound, double wall_time_s) {
  const Format f = ParseFormat(format);
  const robustness::Peak& p = r.peak;
  if (f == Format::kJson) {
    nlohmann::json j = reporting::ToJson(r);
    j["route"] = reporting::ToJson(s.route);
    if (wall_time_s >= 0.0) j["wall_time_s"] = wall_time_s;
    out << reporting::Document(j) << "\n";
  } else if (f == Format::kCsv) {
    std::vector<std::string> header = {"status", "value", "frequency_rad_s", "bound", "method", "band_low_rad_s",
                                       "band_high_rad_s", "grid_points", "stability", "route", "states", "nonzeros"};
    std::vector<std::string> row = {robustness::ToString(p.status), CsvNum(p.value), CsvNum(p.frequency_rad_s),
                                    robustness::ToString(p.bound), p.method, CsvNum(p.band_low_rad_s),
                                    CsvNum(p.band_high_rad_s), std::to_string(r.grid_points), ToString(r.stability),
                                    ToString(s.route.route), std::to_string(s.route.states), std::to_string(s.route.nonzeros)};
    if (wall_time_s >= 0.0) {
      header.push_back("wall_time_s");
      row.push_back(CsvNum(wall_time_s));
    }
    out << CsvRow(header) << CsvRow(row);
  } else {
    reporting::KeyValues rows = {
        {"status", robustness::ToString(p.status)},
        {"peak", Num(p.value, 12) + (p.is_exact() ? " (exact)" : " (lower bound)")},
        {"frequency_rad_s", Num(p.frequency_rad_s, 10)},
        {"method", p.method},
        {"band_rad_s", "[" + Num(p.band_low_rad_s, 6) + ", " + Num(p.band_high_rad_s, 6) + "]"},
        {"grid_points", std::to_string(r.grid_points)},
        {"grid_peak", Num(r.grid.value, 12)},
        {"refined_peak", Num(r.refined.value, 12)},
        {"exact_certificate", r.exact.status == robustness::AnalysisStatus::kNotRun
                                  ? "not run (more than " + std::to_string(kExactCertificateMaxStates) + " states)"
                                  : std::string(robustness::ToString(r.exact.status))},
        {"stability", ToString(r.stability)},
        {"route", std::string(ToString(s.route.route)) + " (" + s.route.reason + "; " + std::to_string(s.route.states) +
                      " states, " + std::to_string(s.route.nonzeros) + " entries)"}};
    if (!p.message.empty()) rows.push_back({"note", p.message});
    if (wall_time_s >= 0.0) rows.push_back({"wall_time_s", Num(wall_time_s, 3)});
    PrintKeyValues(out, rows);
  }
  return SparsePeakExitCode(command, r, accept_lower_bound);
}

// sigma on the sparse route: the singular values over the band, then the peak (sparse_route.hpp).
int SparseSigma(std::ostream& out, const RoutedSystem& routed, const std::optional<double>& from_rad_s,
                const std::optional<double>& to_rad_s, double points, const std::string& format, bool accept) {
  const SparseStateSpace& s = routed.sparse;
  const robustness::SigmaResponse r = SparseSingularValues(s, SparseBand(s, from_rad_s, to_rad_s, points));
  const SparsePeakResult peak = SparsePeak(s, SparsePeakOptionsFor(1e-12, from_rad_s, to_rad_s));
  const Format f = ParseFormat(format);
  const int code = SparsePeakExitCode("sigma", peak, accept);
  if (f == Format::kJson) {
    nlohmann::json j;
    j["status"] = robustness::ToString(peak.peak.status);
    j["route"] = reporting::ToJson(routed.route);
    j["frequency_rad_s"] = r.frequency_rad_s;
    j["singular_values"] = nlohmann::json::array();
    for (const auto& v : r.singular_values) {
      nlohmann::json row = nlohmann::json::array();
      for (Eigen::Index i = 0; i < v.size(); ++i) row.push_back(JsonNumber(v(i)));
      j["singular_values"].push_back(row);
    }
    j["condition_number"] = nlohmann::json::array();
    for (double c : r.condition_number) j["condition_number"].push_back(JsonNumber(c));
    j["peak"] = reporting::ToJson(peak);
    out << reporting::Document(j) << "\n";
    return code;
  }
  const bool csv = f == Format::kCsv;
  const char sep = csv ? ',' : ' ';
  auto number = [&](double v) { return csv ? CsvNum(v) : Num(v, 10); };
  const int k = r.singular_values.empty() ? 0 : static_cast<int>(r.singular_values[0].size());
  out << "frequency_rad_s";
  for (int i = 0; i < k; ++i) out << sep << "sigma_" << i + 1;
  out << sep << "condition_number";
  if (csv) out << ",status,peak_sigma_max,peak_frequency_rad_s,peak_method,peak_bound";
  out << "\n";
  for (std::size_t p = 0; p < r.frequency_rad_s.size(); ++p) {
    out << number(r.frequency_rad_s[p]);
    for (int i = 0; i < k; ++i) out << sep << number(r.singular_values[p](i));
    out << sep << number(r.condition_number[p]);
    if (csv)
      out << "," << robustness::ToString(peak.peak.status) << "," << CsvNum(peak.peak.value) << "," << CsvNum(peak.peak.frequency_rad_s) << ","
          << peak.peak.method << "," << robustness::ToString(peak.peak.bound);
    out << "\n";
  }
  if (f == Format::kTable)
    out << "peak sigma_max: " << Num(peak.peak.value, 12) << " at " << reporting::Freq(peak.peak.frequency_rad_s, 10) << " rad/s ("
        << peak.peak.method << ", " << robustness::ToString(peak.peak.bound) << "; " << peak.grid_points << " grid points; route "
        << ToString(routed.route.route) << ", " << routed.route.reason << ")\n";
  return code;
}

}  // namespace galata::cli
