// Trim, linearise and modes of an aircraft model.
#include <cmath>
#include <iostream>
#include <optional>

#include "capabilities.hpp"
#include "galata/core/atmosphere.hpp"
#include "galata/core/units.hpp"
#include "galata/analyses/aircraft_modes.hpp"
#include "galata/models/model_file.hpp"
#include "galata/analyses/linearize.hpp"
#include "galata/analyses/loops.hpp"
#include "galata/analyses/trim.hpp"

namespace galata::cli {

namespace {

using units::DegreesToRadians;
using units::RadiansToDegrees;

struct FlightOptions {
  std::string model;
  std::string solver = "ceres";
  std::optional<double> altitude_m, airspeed_m_s, mach, flight_path_angle_deg, bank_deg, turn_rate_deg_s, load_factor;
  double tolerance = 1e-9;
};

void AddFlightOptions(CLI::App* app, FlightOptions& o) {
  app->add_option("--model", o.model, "Aircraft model file (YAML)")->required();
  app->add_option("--solver", o.solver, "Trim solver")->check(CLI::IsMember(SolverNames()))->capture_default_str();
  app->add_option("--altitude-m", o.altitude_m, "Geometric altitude, m (default: the model's flight condition)");
  auto* v = app->add_option("--airspeed-m-s", o.airspeed_m_s, "True airspeed, m/s");
  auto* m = app->add_option("--mach", o.mach, "Mach number (instead of --airspeed-m-s)");
  v->excludes(m);
  app->add_option("--flight-path-angle-deg", o.flight_path_angle_deg, "Flight-path angle, deg (climb positive)");
  auto* bank = app->add_option("--bank-deg", o.bank_deg, "Steady coordinated turn at this bank angle, deg");
  auto* rate = app->add_option("--turn-rate-deg-s", o.turn_rate_deg_s, "Steady coordinated turn at this turn rate, deg/s");
  auto* load = app->add_option("--load-factor", o.load_factor, "Symmetric pull-up at this load factor, g");
  bank->excludes(rate)->excludes(load);
  rate->excludes(load);
  app->add_option("--tolerance", o.tolerance, "Trim tolerance on max |equation| (SI)")->capture_default_str();
}

TrimProblem MakeProblem(const AircraftModel& model, const FlightOptions& o) {
  const auto& fc = model.flight_condition;
  const double h = o.altitude_m ? RequireFinite("--altitude-m", *o.altitude_m) : fc.altitude_m;
  if (!(h >= ussa1976::kMinimumGeometricAltitude_m && h <= ussa1976::kMaximumGeometricAltitude_m))
    throw UsageError(std::string(o.altitude_m ? "--altitude-m" : o.model + ": flight_condition altitude") + ": " + Num(h, 6) +
                     " m is outside the standard atmosphere [" + Num(ussa1976::kMinimumGeometricAltitude_m, 6) + ", " +
                     Num(ussa1976::kMaximumGeometricAltitude_m, 6) + "] m");
  double v = fc.airspeed_m_s;
  if (o.airspeed_m_s) {
    v = RequireFinite("--airspeed-m-s", *o.airspeed_m_s);
    if (!(v > 0.0)) throw UsageError("--airspeed-m-s: must be positive, got " + Num(v, 6));
  }
  if (o.mach) {
    const double mach = RequireFinite("--mach", *o.mach);
    if (!(mach > 0.0)) throw UsageError("--mach: must be positive, got " + Num(mach, 6));
    v = mach * ussa1976::At(h).speed_of_sound_m_s;
  }
  const double gamma = o.flight_path_angle_deg ? DegreesToRadians(RequireFinite("--flight-path-angle-deg", *o.flight_path_angle_deg))
                                               : fc.flight_path_angle_rad;
  if (o.flight_path_angle_deg && !(std::abs(*o.flight_path_angle_deg) < 90.0))
    throw UsageError("--flight-path-angle-deg: must lie within (-90, 90) deg, got " + Num(*o.flight_path_angle_deg, 6));
  Manoeuvre man = Manoeuvre::kStraight;
  double parameter = 0.0;
  if (o.bank_deg) {
    man = Manoeuvre::kTurnByBank;
    parameter = DegreesToRadians(RequireFinite("--bank-deg", *o.bank_deg));
    if (std::abs(parameter) >= DegreesToRadians(85.0)) throw UsageError("--bank-deg: must lie within (-85, 85) deg");
  } else if (o.turn_rate_deg_s) {
    man = Manoeuvre::kTurnByRate;
    parameter = DegreesToRadians(RequireFinite("--turn-rate-deg-s", *o.turn_rate_deg_s));
  } else if (o.load_factor) {
    man = Manoeuvre::kPullUp;
    parameter = RequireFinite("--load-factor", *o.load_factor);
    if (!(parameter > 0.0)) throw UsageError("--load-factor: must be positive");
  }
  TrimProblem p = TrimProblem::Make(model, man, h, v, gamma, parameter);
  p.tolerance = RequireFinite("--tolerance", o.tolerance);
  if (!(p.tolerance > 0.0)) throw UsageError("--tolerance: must be positive, got " + Num(p.tolerance, 6));
  p.Validate();
  return p;
}

nlohmann::json TrimJson(const TrimResult& t) {
  const SolveResult& s = t.solve;
  nlohmann::json j;
  j["solver"] = s.solver;
  j["status"] = ToString(s.status);
  j["converged"] = t.trimmed();
  j["native_status"] = s.native_status;
  j["message"] = s.message;
  j["method"] = s.method;
  j["iterations"] = s.iterations;
  j["evaluations"] = s.evaluations;
  j["residual_norm"] = JsonNumber(s.residual_norm);
  j["tolerance"] = s.tolerance;
  if (!Globals().omit_timing) j["wall_time_s"] = s.wall_time_s;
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

void PrintTrimTable(std::ostream& out, const TrimResult& t) {
  const SolveResult& s = t.solve;
  std::vector<std::pair<std::string, std::string>> rows = {
      {"solver", s.solver},
      {"status", std::string(ToString(s.status)) + " (" + s.native_status + ")"},
      {"trimmed", t.trimmed() ? "yes" : "NO"},
      {"method", s.method},
      {"iterations", std::to_string(s.iterations)},
      {"residual max |r|", Num(s.residual_norm, 3) + " (tolerance " + Num(s.tolerance, 3) + ")"},
  };
  if (!Globals().omit_timing) rows.push_back({"wall time", Num(s.wall_time_s * 1e3, 3) + " ms"});
  rows.push_back({"manoeuvre", ToString(t.problem.manoeuvre)});
  rows.push_back({"altitude", Num(t.problem.altitude_m, 6) + " m"});
  rows.push_back({"airspeed", Num(t.problem.airspeed_m_s, 6) + " m/s"});
  if (t.point) {
    const TrimPoint& p = *t.point;
    rows.push_back({"Mach", Num(p.mach, 5)});
    rows.push_back({"dynamic pressure", Num(p.dynamic_pressure_Pa, 6) + " Pa"});
    rows.push_back({"alpha", Num(RadiansToDegrees(p.alpha_rad()), 6) + " deg"});
    rows.push_back({"beta", Num(RadiansToDegrees(p.beta_rad()), 6) + " deg"});
    rows.push_back({"theta", Num(RadiansToDegrees(p.pitch_rad()), 6) + " deg"});
    rows.push_back({"phi", Num(RadiansToDegrees(p.roll_rad()), 6) + " deg"});
    rows.push_back({"flight-path angle", Num(RadiansToDegrees(p.flight_path_angle_rad), 6) + " deg"});
    rows.push_back({"turn rate", Num(RadiansToDegrees(p.z[static_cast<int>(TrimVariable::kTurnRate)]), 6) + " deg/s"});
    rows.push_back({"elevator", Num(RadiansToDegrees(p.controls.elevator_rad), 6) + " deg"});
    rows.push_back({"aileron", Num(RadiansToDegrees(p.controls.aileron_rad), 6) + " deg"});
    rows.push_back({"rudder", Num(RadiansToDegrees(p.controls.rudder_rad), 6) + " deg"});
    rows.push_back({"thrust", Num(p.controls.thrust_N, 6) + " N"});
  } else {
    rows.push_back({"reason", s.message});
  }
  PrintKeyValues(out, rows);
}

TrimResult RunTrim(const FlightOptions& o, AircraftModel& model) {
  model = LoadAircraftModel(o.model);
  return Trim(model, MakeProblem(model, o), o.solver);
}

// For commands that need a trimmed point: a failed trim is a computation failure.
TrimPoint RequireTrim(const FlightOptions& o, AircraftModel& model) {
  const TrimResult t = RunTrim(o, model);
  if (!t.trimmed())
    throw std::runtime_error("the model did not trim with " + o.solver + ": " + ToString(t.solve.status) + ": " + t.solve.message);
  return *t.point;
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

void PrintMatrix(std::ostream& out, const std::string& title, const Eigen::MatrixXd& m,
                 const std::vector<std::string>& rows, const std::vector<std::string>& cols) {
  out << title << "\n" << std::string(14, ' ');
  for (const auto& c : cols) out << std::string(std::max<std::size_t>(1, 14 - std::min<std::size_t>(13, c.size())), ' ') << c.substr(0, 13);
  out << "\n";
  for (int i = 0; i < m.rows(); ++i) {
    const std::string& r = rows[i];
    out << r.substr(0, 13) << std::string(14 - std::min<std::size_t>(13, r.size()), ' ');
    for (int k = 0; k < m.cols(); ++k) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%14.6g", m(i, k));
      out << buf;
    }
    out << "\n";
  }
}

Command AttachLinearize(CLI::App& parent) {
  auto* app = parent.add_subcommand("linearize", "Trim the model, then linearise it by finite differences, autodiff or both");
  auto o = std::make_shared<FlightOptions>();
  auto method = std::make_shared<std::string>("both");
  auto format = std::make_shared<std::string>();
  AddFlightOptions(app, *o);
  app->add_option("--method", *method, "Linearisation method")->check(CLI::IsMember({"fd", "autodiff", "both"}))->capture_default_str();
  AddFormatOption(app, *format, {"table", "json"}, "table");
  return {app, [o, method, format](std::ostream& out) {
            AircraftModel model;
            const TrimPoint t = RequireTrim(*o, model);
            const Eigen::VectorXd x = FlightStateAt(t), u = FlightInputsAt(t);
            std::optional<Linearization> fd, ad;
            if (*method != "autodiff") fd = Linearize(model, x, u, LinearizationMethod::kCentralDifference);
            if (*method != "fd") ad = Linearize(model, x, u, LinearizationMethod::kAutodiff);
            const Linearization& primary = ad ? *ad : *fd;
            if (ParseFormat(*format) == Format::kJson) {
              nlohmann::json j;
              j["method"] = *method;
              j["states"] = FlightStateNames();
              j["inputs"] = FlightInputNames();
              j["x0"] = std::vector<double>(x.data(), x.data() + x.size());
              j["u0"] = std::vector<double>(u.data(), u.data() + u.size());
              j["A"] = MatrixJson(primary.A);
              j["B"] = MatrixJson(primary.B);
              if (fd) {
                j["fd"] = {{"A", MatrixJson(fd->A)}, {"B", MatrixJson(fd->B)},
                           {"A_error_estimate", MatrixJson(fd->A_error_estimate)},
                           {"B_error_estimate", MatrixJson(fd->B_error_estimate)},
                           {"function_evaluations", fd->function_evaluations}};
              }
              if (fd && ad) {
                const LinearizationComparison c = CompareLinearizations(*fd, *ad);
                j["comparison"] = {{"max_abs_difference", c.max_abs_difference},
                                   {"max_rel_difference", c.max_rel_difference},
                                   {"max_ratio_to_fd_estimate", JsonNumber(c.max_ratio_to_estimate)},
                                   {"within_fd_estimate", c.within_estimate},
                                   {"worst_entry", c.worst_entry}};
              }
              out << j.dump(2) << "\n";
            } else {
              out << "linearisation about the trim (" << primary.method << ")\n";
              PrintMatrix(out, "A", primary.A, FlightStateNames(), FlightStateNames());
              PrintMatrix(out, "B", primary.B, FlightStateNames(), FlightInputNames());
              if (fd && ad) {
                const LinearizationComparison c = CompareLinearizations(*fd, *ad);
                out << "\nautodiff vs central differences: max |difference| " << Num(c.max_abs_difference, 3)
                    << ", max relative to its row's largest entry " << Num(c.max_rel_difference, 3) << ", worst "
                    << Num(c.max_ratio_to_estimate, 3) << " x the FD error estimate at " << c.worst_entry << " -> "
                    << (c.within_estimate ? "agree within the estimate" : "DISAGREE beyond the estimate") << "\n";
              }
            }
            return kExitSuccess;
          }};
}

nlohmann::json ModeJson(const Mode& m, const std::vector<std::string>& states) {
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

// The loop a --write-system writes, with the CLI's names for the channel lists in errors.
StateSpace SelectChannels(const StateSpace& s, const std::vector<std::string>& inputs,
                          const std::vector<std::string>& outputs, double gain) {
  try {
    return BuildLoop(s, {"", inputs, outputs, gain, FeedbackSign::kNegative});
  } catch (const UnknownChannel& e) {
    throw UsageError(std::string(e.is_input() ? "--inputs" : "--outputs") + " '" + e.name() + "' is not one of: " + e.choices());
  }
}

Command AttachModes(CLI::App& parent) {
  auto* app = parent.add_subcommand("modes", "Trim, linearise and list the classical modes, labelled by participation");
  auto o = std::make_shared<FlightOptions>();
  auto format = std::make_shared<std::string>();
  auto write = std::make_shared<std::string>();
  auto axis = std::make_shared<std::string>("lateral");
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto outputs = std::make_shared<std::vector<std::string>>();
  auto gain = std::make_shared<double>(1.0);
  AddFlightOptions(app, *o);
  AddFormatOption(app, *format, {"table", "json"}, "table");
  auto* write_option = app->add_option("--write-system", *write, "Write the longitudinal or lateral model as a system file");
  // The options that shape the written system mean nothing without it: refused, not ignored.
  app->add_option("--axis", *axis, "Which subsystem --write-system writes")
      ->check(CLI::IsMember({"longitudinal", "lateral"}))
      ->capture_default_str()
      ->needs(write_option);
  app->add_option("--inputs", *inputs, "Inputs to keep in the written system (default: all)")->delimiter(',')->needs(write_option);
  app->add_option("--outputs", *outputs, "States to keep as outputs in the written system (default: all)")
      ->delimiter(',')
      ->needs(write_option);
  app->add_option("--gain", *gain, "Multiply the written system's inputs by this gain (a loop gain)")
      ->capture_default_str()
      ->needs(write_option);
  return {app, [=](std::ostream& out) {
            if (!write->empty()) RequireWritableOutput("--write-system", *write, {o->model});
            AircraftModel model;
            const TrimPoint t = RequireTrim(*o, model);
            const Linearization lin = Linearize(model, FlightStateAt(t), FlightInputsAt(t), LinearizationMethod::kAutodiff);
            const StateSpace lon = LongitudinalSubsystem(lin), lat = LateralSubsystem(lin);
            const auto lon_modes = LongitudinalModes(lon), lat_modes = LateralModes(lat);
            if (!write->empty()) {
              const StateSpace s = SelectChannels(*axis == "longitudinal" ? lon : lat, *inputs, *outputs,
                                                  RequireFinite("--gain", *gain));
              WriteSystemFile(s, *write,
                              "galata modes --write-system: " + *axis + " model of " + model.name +
                                  "\nlinearised by autodiff about the " + o->solver + " trim; loop gain " + Num(*gain, 6));
            }
            if (ParseFormat(*format) == Format::kJson) {
              nlohmann::json j;
              j["longitudinal"] = nlohmann::json::array();
              for (const auto& m : lon_modes) j["longitudinal"].push_back(ModeJson(m, lon.states));
              j["lateral"] = nlohmann::json::array();
              for (const auto& m : lat_modes) j["lateral"].push_back(ModeJson(m, lat.states));
              if (!write->empty()) j["system_file"] = *write;
              out << j.dump(2) << "\n";
            } else {
              out << "modes of " << model.name << " (trim by " << o->solver << ", linearised by autodiff)\n";
              out << "  label            eigenvalue                 zeta      wn_rad_s   period_s  t_half/double_s  score\n";
              for (const auto* group : {&lon_modes, &lat_modes}) {
                for (const auto& m : *group) {
                  char line[256];
                  std::snprintf(line, sizeof line, "  %-16s %+10.6f %+10.6fj  %9.5f  %9.5f  %9.4g  %9.4g%s  %5.3f\n",
                                m.label.c_str(), m.eigenvalue.real(), m.eigenvalue.imag(), m.damping_ratio,
                                m.natural_frequency_rad_s, m.period_s, m.time_to_half_or_double_s,
                                m.stable ? "(half)" : "(dbl) ", m.label_score);
                  out << line;
                }
              }
              if (!write->empty()) out << "wrote " << *axis << " system to " << *write << "\n";
            }
            return kExitSuccess;
          }};
}

}  // namespace

Command AttachTrim(CLI::App& parent, bool as_subcommand) {
  CLI::App* app = as_subcommand ? parent.add_subcommand("trim", "Trim an aircraft model (as galata-trim)") : &parent;
  auto o = std::make_shared<FlightOptions>();
  auto format = std::make_shared<std::string>();
  AddFlightOptions(app, *o);
  AddFormatOption(app, *format, {"table", "json"}, "table");
  return {app, [o, format](std::ostream& out) {
            AircraftModel model;
            const TrimResult t = RunTrim(*o, model);
            if (ParseFormat(*format) == Format::kJson) out << TrimJson(t).dump(2) << "\n";
            else PrintTrimTable(out, t);
            if (!t.trimmed())
              return ComputationFailed("did not trim: " + std::string(ToString(t.solve.status)) + " (" + t.solve.native_status +
                                       "): " + t.solve.message);
            return kExitSuccess;
          }};
}

std::vector<Capability> FlightCapabilities() {
  return {
      {"trim", "trim by Newton, Ceres or Ipopt: level, climb, turns, pull-ups", CapabilityState::kValidated,
       {"nt33a.trim", "trim.solvers"}, [](CLI::App& app) { return AttachTrim(app, true); }},
      {"linearize", "linearisation by central differences (Richardson) and by autodiff, cross-checked",
       CapabilityState::kValidated, {"nt33a.lateral_derivatives", "nt33a.longitudinal_derivatives", "linearize.cross_check"},
       AttachLinearize},
      {"modes", "modal analysis labelled by participation; writes system files", CapabilityState::kValidated,
       {"nt33a.chain_modes", "nt33a.hand_assembled_modes", "modes.classification"}, AttachModes},
  };
}

}  // namespace galata::cli
