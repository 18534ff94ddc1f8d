#include "galata/problems/trim_problem.hpp"
#include "galata/core/format.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "galata/core/units.hpp"

namespace galata {

const char* TrimVariableName(TrimVariable v) {
  static constexpr const char* kNames[kNumTrimVariables] = {
      "alpha_rad",    "beta_rad",      "phi_rad",       "theta_rad",   "turn_rate_rad_s",
      "pull_up_rate_rad_s", "elevator_rad", "aileron_rad", "rudder_rad", "thrust_n"};
  return kNames[static_cast<int>(v)];
}

const char* ToString(Manoeuvre m) {
  switch (m) {
    case Manoeuvre::kStraight: return "straight";
    case Manoeuvre::kTurnByBank: return "turn_by_bank";
    case Manoeuvre::kTurnByRate: return "turn_by_rate";
    case Manoeuvre::kPullUp: return "pull_up";
  }
  return "unknown";
}
const char* ToString(Coordination c) {
  switch (c) {
    case Coordination::kZeroSideslip: return "zero_sideslip";
    case Coordination::kZeroLateralAcceleration: return "zero_lateral_acceleration";
    case Coordination::kNone: return "none";
  }
  return "unknown";
}
const char* ToString(TrimObjective o) {
  switch (o) {
    case TrimObjective::kNone: return "none";
    case TrimObjective::kMinimumControlEffort: return "minimum_control_effort";
    case TrimObjective::kMaximumFlightPathAngle: return "maximum_flight_path_angle";
  }
  return "unknown";
}

int TrimProblem::NumFree() const {
  int n = 0;
  for (const auto& v : variables) n += v.free ? 1 : 0;
  return n;
}

int TrimProblem::NumEquations() const {
  return 6 + (enforce_flight_path ? 1 : 0) + (coordination != Coordination::kNone ? 1 : 0);
}

void TrimProblem::Validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("TrimProblem: " + what); };
  if (!(airspeed_m_s > 0.0) || !std::isfinite(airspeed_m_s)) fail("airspeed must be positive and finite");
  if (!(altitude_m >= ussa1976::kMinimumGeometricAltitude_m && altitude_m <= ussa1976::kMaximumGeometricAltitude_m))
    fail("altitude " + FormatNumber(altitude_m) + " m is outside the standard atmosphere [-5000, 86000] m");
  if (!(std::abs(flight_path_angle_rad) < std::numbers::pi / 2)) fail("flight-path angle must lie within (-90, 90) deg");
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) fail("tolerance must be positive");
  if (manoeuvre == Manoeuvre::kPullUp && !(load_factor > 0.0 && std::isfinite(load_factor)))
    fail("load factor must be positive");
  for (int i = 0; i < kNumTrimVariables; ++i) {
    const auto& v = variables[i];
    const std::string name = TrimVariableName(static_cast<TrimVariable>(i));
    if (!std::isfinite(v.value)) fail(name + ": value must be finite");
    if (std::isnan(v.lower) || std::isnan(v.upper) || !(v.lower <= v.upper)) fail(name + ": invalid bounds");
    if (v.free && (v.value < v.lower || v.value > v.upper)) fail(name + ": start point outside its bounds");
  }
  const int free = NumFree(), equations = NumEquations();
  if (free < equations)
    fail("over-determined: " + std::to_string(free) + " free variables for " + std::to_string(equations) +
         " equations; free a variable or drop a condition");
  if (free > equations && objective == TrimObjective::kNone)
    fail("under-determined: " + std::to_string(free) + " free variables for " + std::to_string(equations) +
         " equations; fix variables or choose an objective (e.g. minimum control effort)");
  if (objective == TrimObjective::kMaximumFlightPathAngle && enforce_flight_path)
    fail("maximising the flight-path angle requires enforce_flight_path = false");
}

TrimProblem TrimProblem::Make(const AircraftModel& model, Manoeuvre manoeuvre, double altitude_m,
                              double airspeed_m_s, double flight_path_angle_rad, double parameter) {
  using units::DegreesToRadians;
  TrimProblem p;
  p.altitude_m = altitude_m;
  p.airspeed_m_s = airspeed_m_s;
  p.flight_path_angle_rad = flight_path_angle_rad;
  p.manoeuvre = manoeuvre;
  const auto& l = model.limits;
  auto set = [&](TrimVariable v, bool free, double value, double lo, double hi) {
    p[v] = TrimVariableSpec{free, value, lo, hi};
  };
  const double alpha0 = model.aero.reference_alpha_rad;
  set(TrimVariable::kAlpha, true, alpha0, DegreesToRadians(-20), DegreesToRadians(30));
  set(TrimVariable::kBeta, true, 0.0, DegreesToRadians(-30), DegreesToRadians(30));
  set(TrimVariable::kRoll, true, 0.0, DegreesToRadians(-85), DegreesToRadians(85));
  set(TrimVariable::kPitch, true, alpha0 + flight_path_angle_rad, DegreesToRadians(-85), DegreesToRadians(85));
  set(TrimVariable::kTurnRate, false, 0.0, -2.0, 2.0);
  set(TrimVariable::kPullUpRate, false, 0.0, -2.0, 2.0);
  set(TrimVariable::kElevator, true, std::clamp(model.aero.reference_elevator_rad, l.elevator_min_rad, l.elevator_max_rad),
      l.elevator_min_rad, l.elevator_max_rad);
  set(TrimVariable::kAileron, true, std::clamp(0.0, l.aileron_min_rad, l.aileron_max_rad), l.aileron_min_rad, l.aileron_max_rad);
  set(TrimVariable::kRudder, true, std::clamp(0.0, l.rudder_min_rad, l.rudder_max_rad), l.rudder_min_rad, l.rudder_max_rad);
  set(TrimVariable::kThrust, true, 0.5 * (model.thrust.min_thrust_N + model.thrust.max_thrust_N),
      model.thrust.min_thrust_N, model.thrust.max_thrust_N);
  const double g = model.gravity_m_s2;
  switch (manoeuvre) {
    case Manoeuvre::kStraight:
      break;
    case Manoeuvre::kTurnByBank:
      p.bank_rad = parameter;
      p[TrimVariable::kRoll] = TrimVariableSpec{false, parameter, p[TrimVariable::kRoll].lower, p[TrimVariable::kRoll].upper};
      p[TrimVariable::kTurnRate].free = true;
      p[TrimVariable::kTurnRate].value = g * std::tan(parameter) / airspeed_m_s;
      break;
    case Manoeuvre::kTurnByRate:
      p.turn_rate_rad_s = parameter;
      p[TrimVariable::kTurnRate].value = parameter;
      p[TrimVariable::kRoll].value = std::atan(parameter * airspeed_m_s / g);
      break;
    case Manoeuvre::kPullUp:
      p.load_factor = parameter;
      p[TrimVariable::kPullUpRate].value = g * (parameter - 1.0) / airspeed_m_s;
      break;
  }
  // Keep the start inside the bounds whatever the manoeuvre asked for.
  for (auto& v : p.variables)
    if (v.free) v.value = std::clamp(v.value, v.lower, v.upper);
  return p;
}

TrimPoint MakeTrimPoint(const AircraftModel& model, const TrimProblem& problem,
                        const std::array<double, kNumTrimVariables>& z) {
  TrimPoint t;
  t.z = z;
  t.altitude_m = problem.altitude_m;
  t.airspeed_m_s = problem.airspeed_m_s;
  Vector3<double> v, w;
  Quaternion4<double> q;
  TrimKinematics(z.data(), problem.airspeed_m_s, v, w, q);
  t.velocity_body_m_s = v;
  t.rates_body_rad_s = w;
  t.quaternion_body_to_ned = q;
  t.controls = Controls<double>{z[6], z[7], z[8], z[9]};
  const Eigen::Vector3d v_ned = DcmNedFromBody(q) * v;
  t.flight_path_angle_rad = std::asin(-v_ned(2) / v.norm());
  const AeroState<double> s = model.Aerodynamics<double>(v, w, problem.altitude_m, t.controls, 0.0);
  t.mach = s.mach;
  t.dynamic_pressure_Pa = s.dynamic_pressure_Pa;
  return t;
}

TrimEquations::TrimEquations(const AircraftModel& model, const TrimProblem& problem)
    : model_(model), problem_(problem) {
  problem_.Validate();
  model_.Validate();
  for (int i = 0; i < kNumTrimVariables; ++i)
    free_index_[i] = problem_.variables[i].free ? num_free_++ : -1;
  num_equations_ = problem_.NumEquations();
}

TrimObjectiveFunction::TrimObjectiveFunction(const AircraftModel& model, const TrimProblem& problem)
    : equations_(model, problem), objective_(problem.objective) {
  const auto& l = model.limits;
  control_scale_ = {std::max(std::abs(l.elevator_min_rad), std::abs(l.elevator_max_rad)),
                    std::max(std::abs(l.aileron_min_rad), std::abs(l.aileron_max_rad)),
                    std::max(std::abs(l.rudder_min_rad), std::abs(l.rudder_max_rad)), 1.0};
  for (double& s : control_scale_)
    if (!(s > 0.0)) s = 1.0;
}

Program LowerTrimProblem(const AircraftModel& model, const TrimProblem& problem) {
  Program p;
  p.name = std::string("trim (") + ToString(problem.manoeuvre) + ")";
  p.tolerance = problem.tolerance;
  p.equations = MakeProgramFunction(TrimEquations(model, problem));
  for (int i = 0; i < kNumTrimVariables; ++i) {
    const auto& v = problem.variables[i];
    if (!v.free) continue;
    // Thrust is scaled by its range so that every variable is of order one.
    double scale = 1.0;
    if (static_cast<TrimVariable>(i) == TrimVariable::kThrust) {
      const double range = std::max(std::abs(v.lower), std::abs(v.upper));
      if (std::isfinite(range) && range > 1.0) scale = range;
    }
    p.variables.push_back(VariableSpec{TrimVariableName(static_cast<TrimVariable>(i)), v.value, v.lower, v.upper, scale});
  }
  p.equation_names = {"u_dot_m_s2", "v_dot_m_s2", "w_dot_m_s2", "p_dot_rad_s2", "q_dot_rad_s2", "r_dot_rad_s2"};
  if (problem.enforce_flight_path) p.equation_names.push_back("sin_flight_path_error");
  if (problem.coordination == Coordination::kZeroSideslip) p.equation_names.push_back("sideslip_rad");
  if (problem.coordination == Coordination::kZeroLateralAcceleration) p.equation_names.push_back("lateral_specific_force_g");
  if (problem.objective != TrimObjective::kNone) {
    p.objective = MakeProgramFunction(TrimObjectiveFunction(model, problem));
    p.objective_name = ToString(problem.objective);
  }
  p.Validate();
  return p;
}

std::array<double, kNumTrimVariables> ExpandTrimSolution(const AircraftModel& model,
                                                         const TrimProblem& problem,
                                                         const Eigen::VectorXd& free) {
  const TrimEquations e(model, problem);
  if (free.size() != e.num_inputs())
    throw std::invalid_argument("ExpandTrimSolution: " + std::to_string(free.size()) +
                                " values for " + std::to_string(e.num_inputs()) + " free variables");
  std::array<double, kNumTrimVariables> z{};
  e.Expand(free.data(), z.data());
  return z;
}

}  // namespace galata
