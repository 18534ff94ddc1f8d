#include "galata/reporting/json.hpp"

#include <cmath>
#include <cstdlib>

namespace galata::reporting {

using robustness::AnalysisStatus;

std::string Document(nlohmann::json object) {
  object["schema_version"] = kJsonSchemaVersion;
  return object.dump(2);
}

nlohmann::json JsonNumber(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

nlohmann::json MatrixJson(const Eigen::MatrixXd& m) {
  nlohmann::json j = nlohmann::json::array();
  for (int i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int k = 0; k < m.cols(); ++k) row.push_back(JsonNumber(m(i, k)));
    j.push_back(row);
  }
  return j;
}

nlohmann::json EigenvaluesJson(const Eigen::VectorXcd& v) {
  nlohmann::json j = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) j.push_back({{"re", v(i).real()}, {"im", v(i).imag()}});
  return j;
}

nlohmann::json RoutesJson(const std::vector<Route>& routes) {
  nlohmann::json j = nlohmann::json::array();
  for (const Route& r : routes)
    j.push_back({{"method", r.method}, {"outcome", ToString(r.outcome)}, {"message", r.message}});
  return j;
}

std::string StabilityField(AnalysisStatus status, robustness::StabilityVerdict v) {
  return status == AnalysisStatus::kIllPosed ? "not_well_posed" : ToString(v);
}

nlohmann::json ToJson(const robustness::HinfNormResult& r) {
  nlohmann::json j = {{"status", ToString(r.status)},
                      {"norm", JsonNumber(r.norm)},
                      {"frequency_rad_s", JsonNumber(r.frequency_rad_s)},
                      {"lower_bound", JsonNumber(r.lower_bound)},
                      {"upper_bound", JsonNumber(r.upper_bound)},
                      {"is_exact", r.is_exact},
                      {"method", r.method},
                      {"relative_tolerance", r.tolerance},
                      {"iterations", r.iterations},
                      {"evaluations", r.evaluations},
                      {"band_rad_s", {r.band_low_rad_s, JsonNumber(r.band_high_rad_s)}},
                      {"outcome", ToString(r.outcome())}};
  if (!r.message.empty()) j["note"] = r.message;
  return j;
}

nlohmann::json ToJson(const robustness::Peak& p) {
  return {{"status", ToString(p.status)},       {"value", JsonNumber(p.value)},
          {"frequency_rad_s", JsonNumber(p.frequency_rad_s)}, {"method", p.method},
          {"bound", ToString(p.bound)},         {"is_exact", p.is_exact()},
          {"band_rad_s", {p.band_low_rad_s, JsonNumber(p.band_high_rad_s)}},
          {"points", p.evaluations}, {"outcome", ToString(p.outcome())}};
}

nlohmann::json ToJson(const PeakSearchResult& r) {
  return {{"grid", ToJson(r.grid)}, {"refined", ToJson(r.refined)}, {"exact", ToJson(r.exact)}, {"reported", ToJson(r.peak)}};
}

nlohmann::json ToJson(const SparsePeakResult& r) {
  nlohmann::json reported = ToJson(r.peak);
  if (!r.peak.message.empty()) reported["note"] = r.peak.message;
  nlohmann::json hits = nlohmann::json::array();
  for (int k : r.pole_hits) hits.push_back(k);
  return {{"grid", ToJson(r.grid)},
          {"refined", ToJson(r.refined)},
          {"exact", ToJson(r.exact)},
          {"reported", reported},
          {"grid_points", r.grid_points},
          {"pole_hits", hits},
          {"stability", ToString(r.stability)}};
}

nlohmann::json ToJson(const RouteChoice& r) {
  return {{"route", ToString(r.route)}, {"automatic", r.automatic}, {"states", r.states},
          {"nonzeros", r.nonzeros},    {"density", r.density},     {"reason", r.reason}};
}

nlohmann::json ToJson(const robustness::MarginReport& r) {
  nlohmann::json j;
  j["status"] = ToString(r.status);
  j["outcome"] = ToString(r.outcome());
  j["gain_margins"] = nlohmann::json::array();
  for (const auto& g : r.gain_margins)
    j["gain_margins"].push_back({{"value", JsonNumber(g.value)}, {"value_db", JsonNumber(g.value_db)},
                                 {"frequency_rad_s", JsonNumber(g.frequency_rad_s)}, {"kind", ToString(g.kind)}});
  j["phase_margins"] = nlohmann::json::array();
  for (const auto& p : r.phase_margins)
    j["phase_margins"].push_back({{"value_deg", p.value_deg}, {"frequency_rad_s", JsonNumber(p.frequency_rad_s)},
                                  {"at_infinite_frequency", std::isinf(p.frequency_rad_s)},
                                  {"delay_margin_s", JsonNumber(p.delay_margin_s)}});
  j["gain_margin"] = JsonNumber(r.gain_margin);
  j["gain_margin_db"] = JsonNumber(r.gain_margin_db);
  j["gain_margin_frequency_rad_s"] = JsonNumber(r.gain_margin_frequency_rad_s);
  j["lower_gain_margin"] = JsonNumber(r.lower_gain_margin);
  j["upper_gain_margin"] = JsonNumber(r.upper_gain_margin);
  j["phase_margin_deg"] = JsonNumber(r.phase_margin_deg);
  j["phase_margin_frequency_rad_s"] = JsonNumber(r.phase_margin_frequency_rad_s);
  j["delay_margin_s"] = JsonNumber(r.delay_margin_s);
  j["closed_loop_stable"] = r.closed_loop_stable;
  j["closed_loop_stability"] = StabilityField(r.status, r.closed_loop_stability);
  j["delay_margin_frequency_rad_s"] = JsonNumber(r.delay_margin_frequency_rad_s);
  j["unit_gain_everywhere"] = r.unit_gain_everywhere;
  j["method"] = r.method;
  j["notes"] = r.notes;
  j["infinite_values_are_null"] = true;
  return j;
}

nlohmann::json ToJson(const robustness::DiskMarginResult& d) {
  return {{"status", ToString(d.status)},
          {"skew", d.skew},
          {"alpha", JsonNumber(d.alpha)},
          {"gain_range", {JsonNumber(d.gain_min), JsonNumber(d.gain_max)}},
          {"phase_margin_deg", JsonNumber(d.phase_margin_deg)},
          {"frequency_rad_s", JsonNumber(d.frequency_rad_s)},
          {"perturbation", {{"re", JsonNumber(d.f0.real())}, {"im", JsonNumber(d.f0.imag())}}},
          {"perturbation_is_infinite", std::isinf(d.f0.real())},
          {"delta0", {{"re", JsonNumber(d.delta0.real())}, {"im", JsonNumber(d.delta0.imag())}}},
          {"peak", JsonNumber(d.peak)},
          {"closed_loop_stable", d.closed_loop_stable},
          {"closed_loop_stability", StabilityField(d.status, d.closed_loop_stability)},
          {"evidence", ToJson(d.norm)},
          {"note", d.message},
          {"outcome", ToString(d.outcome())}};
}

nlohmann::json ToJson(const robustness::SensitivityReport& r) {
  nlohmann::json j;
  j["status"] = ToString(r.status);
  j["outcome"] = ToString(r.outcome());
  j["ms"] = JsonNumber(r.ms);
  j["ms_frequency_rad_s"] = JsonNumber(r.ms_frequency_rad_s);
  j["mt"] = JsonNumber(r.mt);
  j["mt_frequency_rad_s"] = JsonNumber(r.mt_frequency_rad_s);
  j["closed_loop_stable"] = r.closed_loop_stable;
  j["closed_loop_stability"] = StabilityField(r.status, r.closed_loop_stability);
  j["ms_evidence"] = ToJson(r.ms_evidence);
  j["mt_evidence"] = ToJson(r.mt_evidence);
  const auto& g = r.guaranteed;
  if (g.available) {
    j["guaranteed_margins"] = {{"gain_margin_from_ms", JsonNumber(g.gain_margin_from_ms)},
                               {"phase_margin_deg_from_ms", JsonNumber(g.phase_margin_deg_from_ms)},
                               {"gain_margin_from_mt", JsonNumber(g.gain_margin_from_mt)},
                               {"phase_margin_deg_from_mt", JsonNumber(g.phase_margin_deg_from_mt)}};
  } else {
    j["guaranteed_margins"] = nullptr;
    j["guaranteed_margins_refused"] = g.reason;
  }
  if (!r.message.empty()) j["note"] = r.message;
  return j;
}

nlohmann::json ToJson(const riccati::RiccatiResult& r, const JsonOptions& options) {
  nlohmann::json j;
  j["status"] = riccati::ToString(r.status);
  j["outcome"] = ToString(r.outcome());
  j["solved"] = r.ok();
  j["message"] = r.message;
  j["normalized_residual"] = JsonNumber(r.residual);
  j["residual_tolerance"] = r.tolerance;
  j["condition_estimate"] = JsonNumber(r.condition_estimate);
  j["closed_loop_eigenvalues"] = EigenvaluesJson(r.closed_loop_eigenvalues);
  j["method"] = r.method;
  j["iterations"] = r.iterations;
  j["routes"] = RoutesJson(r.routes);
  if (options.include_timing) j["wall_time_s"] = r.wall_time_s;
  return j;
}

nlohmann::json ToJson(const Mode& m, const std::vector<std::string>& states) {
  nlohmann::json p;
  for (std::size_t i = 0; i < states.size(); ++i) p[states[i]] = m.participation(static_cast<int>(i));
  return {{"label", m.label},
          {"eigenvalue", {{"re", m.eigenvalue.real()}, {"im", m.eigenvalue.imag()}}},
          {"oscillatory", m.oscillatory},
          {"stable", m.stable},
          {"damping_ratio", m.damping_ratio},
          {"natural_frequency_rad_s", m.natural_frequency_rad_s},
          {"period_s", JsonNumber(m.period_s)},
          {"time_constant_s", JsonNumber(m.time_constant_s)},
          {m.stable ? "time_to_half_s" : "time_to_double_s", JsonNumber(m.time_to_half_or_double_s)},
          {"label_score", m.label_score},
          {"participation", p}};
}

nlohmann::json ToJson(const TrimResult& t, const JsonOptions& options) {
  const SolveResult& s = t.solve;
  nlohmann::json j;
  j["solver"] = s.solver;
  j["status"] = ToString(s.status);
  j["outcome"] = ToString(t.outcome());
  j["converged"] = t.ok();
  j["native_status"] = s.native_status;
  j["message"] = s.message;
  j["method"] = s.method;
  j["iterations"] = s.iterations;
  j["evaluations"] = s.evaluations;
  j["residual_norm"] = JsonNumber(s.residual);
  j["tolerance"] = s.tolerance;
  if (options.include_timing) j["wall_time_s"] = s.wall_time_s;
  j["manoeuvre"] = ToString(t.problem.manoeuvre);
  j["altitude_m"] = t.problem.altitude_m;
  j["airspeed_m_s"] = t.problem.airspeed_m_s;
  nlohmann::json eq;
  for (std::size_t i = 0; i < t.equation_names.size(); ++i) eq[t.equation_names[i]] = JsonNumber(t.equation_values(i));
  j["equations"] = eq;
  if (t.point) {
    const TrimPoint& p = *t.point;
    j["alpha_rad"] = p.alpha_rad();
    j["beta_rad"] = p.beta_rad();
    j["theta_rad"] = p.pitch_rad();
    j["phi_rad"] = p.roll_rad();
    j["turn_rate_rad_s"] = p.z[static_cast<int>(TrimVariable::kTurnRate)];
    j["flight_path_angle_rad"] = p.flight_path_angle_rad;
    j["mach"] = p.mach;
    j["dynamic_pressure_pa"] = p.dynamic_pressure_Pa;
    j["controls"] = {{"elevator_rad", p.controls.elevator_rad}, {"aileron_rad", p.controls.aileron_rad},
                     {"rudder_rad", p.controls.rudder_rad}, {"thrust_n", p.controls.thrust_N}};
  } else {
    for (const char* k : {"alpha_rad", "beta_rad", "theta_rad", "phi_rad", "mach", "dynamic_pressure_pa"}) j[k] = nullptr;
    j["controls"] = nullptr;
    // The last iterate is diagnostics, not a trim, and is labelled as such.
    nlohmann::json last;
    for (int i = 0; i < s.last_iterate.size() && i < static_cast<int>(t.variable_names.size()); ++i)
      last[t.variable_names[i]] = JsonNumber(s.last_iterate(i));
    j["last_iterate_not_a_trim"] = last;
  }
  return j;
}

nlohmann::json ToJson(const LinearizationComparison& c) {
  return {{"max_abs_difference", c.max_abs_difference},
          {"max_rel_difference", c.max_rel_difference},
          {"max_ratio_to_fd_estimate", JsonNumber(c.max_ratio_to_estimate)},
          {"within_fd_estimate", c.within_estimate},
          {"worst_entry", c.worst_entry}};
}

nlohmann::json ToJson(const LoopAnalysis& a) {
  const LoopSpec& l = a.declaration.loop;
  nlohmann::json j;
  j["name"] = l.name;
  j["axis"] = ToString(a.declaration.axis);
  j["inputs"] = a.loop.inputs;
  j["outputs"] = a.loop.outputs;
  j["gain"] = l.gain;
  if (!l.channel_gains.empty()) j["channel_gains"] = l.channel_gains;
  j["feedback"] = ToString(l.feedback);
  j["margins"] = a.margins ? ToJson(*a.margins) : nlohmann::json(nullptr);
  j["disk_margins"] = nlohmann::json::array();
  for (const auto& d : a.disk_margins) j["disk_margins"].push_back(ToJson(d));
  j["sensitivity"] = a.sensitivity ? ToJson(*a.sensitivity) : nlohmann::json(nullptr);
  j["hinf_norm"] = a.hinf_norm ? ToJson(*a.hinf_norm) : nlohmann::json(nullptr);
  if (a.multiloop_disk_margin) {  // written only when asked for (PointAnalysisOptions)
    j["multiloop_disk_margin"] = ToJson(*a.multiloop_disk_margin, a.loop.inputs);
    j["multiloop_disk_margin"]["at"] = "input";
  }
  j["notes"] = a.notes;
  return j;
}

nlohmann::json ToJson(const FlightConditionAnalysis& r, const JsonOptions& options) {
  nlohmann::json j;
  j["status"] = ToString(r.status);
  j["message"] = r.message;
  j["trim"] = ToJson(r.trim, options);
  if (r.linearization) {
    j["linearization"] = {{"method", r.linearization->method},
                          {"states", FlightStateNames()},
                          {"inputs", FlightInputNames()},
                          {"A", MatrixJson(r.linearization->A)},
                          {"B", MatrixJson(r.linearization->B)}};
  } else {
    j["linearization"] = nullptr;
  }
  j["cross_check"] = r.cross_check ? ToJson(*r.cross_check) : nlohmann::json(nullptr);
  j["modes"] = {{"longitudinal", nlohmann::json::array()}, {"lateral", nlohmann::json::array()}};
  for (const auto& m : r.longitudinal_modes) j["modes"]["longitudinal"].push_back(ToJson(m, r.longitudinal.states));
  for (const auto& m : r.lateral_modes) j["modes"]["lateral"].push_back(ToJson(m, r.lateral.states));
  j["loops"] = nlohmann::json::array();
  for (const auto& a : r.loops) j["loops"].push_back(ToJson(a));
  return j;
}

namespace {
nlohmann::json DataJson(const plot::Data& data) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : data) {
    // A number as DataNumber writes it (digits, sign, point, exponent), or "inf" / "-inf" / "nan";
    // any other text (a channel named "inf") stays text.
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    const bool special = v == "inf" || v == "-inf" || v == "nan";
    const bool numeric = !v.empty() && v.find_first_not_of("0123456789+-.e") == std::string::npos && end == v.c_str() + v.size();
    j[k] = special || numeric ? JsonNumber(x) : nlohmann::json(v);
  }
  return j;
}
}  // namespace

nlohmann::json ToJson(const plot::Figure& figure) {
  nlohmann::json j;
  j["plot_kind"] = figure.css_class;
  j["title"] = figure.title;
  j["data"] = DataJson(figure.data);
  j["markers"] = nlohmann::json::array();
  for (std::size_t p = 0; p < figure.panels.size(); ++p)
    for (const auto& m : figure.panels[p].markers) {
      if (!std::isfinite(m.x) || !std::isfinite(m.y)) continue;  // not drawn
      j["markers"].push_back({{"class", m.css_class}, {"panel", p}, {"x", JsonNumber(m.x)}, {"y", JsonNumber(m.y)},
                              {"label", m.label}, {"data", DataJson(m.data)}});
    }
  // The regions a plot draws as results: the disks (circles) and the exclusion regions (polygons).
  j["regions"] = nlohmann::json::array();
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    for (const auto& c : figure.panels[p].circles)
      j["regions"].push_back({{"class", c.css_class}, {"panel", p}, {"centre", {JsonNumber(c.cx), JsonNumber(c.cy)}},
                              {"radius", JsonNumber(c.r)}, {"data", DataJson(c.data)}});
    for (const auto& g : figure.panels[p].polygons) {
      nlohmann::json vertices = nlohmann::json::array();
      for (std::size_t k = 0; k < g.x.size(); ++k) vertices.push_back({JsonNumber(g.x[k]), JsonNumber(g.y[k])});
      j["regions"].push_back({{"class", g.css_class}, {"panel", p}, {"vertices", vertices}, {"data", DataJson(g.data)}});
    }
  }
  // What is drawn clipped: the excursions beyond a Nyquist plot's radius, with their turn.
  j["clipped"] = nlohmann::json::array();
  for (std::size_t p = 0; p < figure.panels.size(); ++p)
    for (const auto& c : figure.panels[p].curves)
      if (c.css_class.rfind("clipped", 0) == 0) j["clipped"].push_back({{"class", c.css_class}, {"panel", p}, {"data", DataJson(c.data)}});
  j["caption"] = figure.caption;
  return j;
}

nlohmann::json ToJson(const MultiloopDiskMarginResult& r, const std::vector<std::string>& channels) {
  nlohmann::json j;
  j["status"] = ToString(r.status);
  j["outcome"] = ToString(r.outcome());
  j["skew"] = r.skew;
  j["alpha_lower"] = JsonNumber(r.alpha_lower);
  j["alpha_upper"] = JsonNumber(r.alpha_upper);
  j["gain_range"] = {JsonNumber(r.gain_range.min), JsonNumber(r.gain_range.max)};
  j["phase_margin_deg"] = JsonNumber(r.phase_margin_deg);
  j["critical_frequency_rad_s"] = JsonNumber(r.critical_frequency_rad_s);
  j["mu_upper"] = JsonNumber(r.mu_upper);
  j["mu_lower"] = JsonNumber(r.mu_lower);
  j["mu_upper_frequency_rad_s"] = JsonNumber(r.upper_bound_frequency_rad_s);
  j["relative_gap"] = JsonNumber(r.relative_gap);
  j["perturbation"] = nlohmann::json::array();
  for (Eigen::Index i = 0; i < r.gains.size(); ++i)
    j["perturbation"].push_back({{"channel", i < static_cast<Eigen::Index>(channels.size()) ? channels[static_cast<std::size_t>(i)]
                                                                                           : "u" + std::to_string(i + 1)},
                                 {"gain", {{"re", JsonNumber(r.gains(i).real())}, {"im", JsonNumber(r.gains(i).imag())}}},
                                 {"delta", {{"re", JsonNumber(r.delta(i).real())}, {"im", JsonNumber(r.delta(i).imag())}}}});
  j["closed_loop_stable"] = r.closed_loop_stable;
  j["closed_loop_stability"] = StabilityField(r.status, r.closed_loop_stability);
  j["evidence"] = {{"method", r.method},
                   {"message", r.message},
                   {"iterations", r.iterations},
                   {"evaluations", r.evaluations},
                   {"residual", JsonNumber(r.residual)},
                   {"residual_measure", r.residual_measure},
                   {"tolerance", JsonNumber(r.tolerance)},
                   {"band_rad_s", {JsonNumber(r.band_low_rad_s), JsonNumber(r.band_high_rad_s)}},
                   {"grid_points", r.grid_points}};
  return j;
}

}  // namespace galata::reporting
