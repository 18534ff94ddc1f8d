// NT-33A flight condition 1 against Heffley & Jewell, NASA CR-2144 (1972).
#include <cmath>
#include <functional>
#include <map>

#include "galata/core/units.hpp"
#include "galata/analyses/aircraft_modes.hpp"
#include "galata/models/model_file.hpp"
#include "galata/analyses/linearize.hpp"
#include "galata/validation/measurements.hpp"
#include "galata/validation/reference_data.hpp"

namespace galata::validation {

namespace {

using units::kMetresPerFoot;
constexpr double kGravity_ft_s2 = units::kStandardGravity_m_s2 / kMetresPerFoot;

double RelativeError(double computed, double published) {
  return std::abs(computed - published) / std::abs(published);
}

Comparison Compare(const std::string& symbol, double computed, double gate) {
  const Published p = Nt33aPublished(symbol);
  Comparison c;
  c.symbol = symbol;
  c.table = p.table;
  c.units = p.units;
  c.computed = computed;
  c.published = p.value;
  c.relative_error = RelativeError(computed, p.value);
  c.gate = gate;
  return c;
}

// Indices in the 12-state linearisation.
enum { kU = 0, kV = 1, kW = 2, kP = 3, kQ = 4, kR = 5, kPhi = 6, kTheta = 7 };
enum { kElevator = 0, kAileron = 1, kRudder = 2 };

}  // namespace

Published Nt33aPublished(const std::string& symbol) {
  static const ReferenceTable table("nt33a_fc1.csv");
  const auto& r = table.Row("symbol", symbol);
  Published p;
  p.symbol = symbol;
  p.printed = r.at("printed");
  p.units = r.at("units");
  p.table = r.at("table") + ", p. " + r.at("page");
  p.value = std::stod(p.printed);
  p.half_unit = HalfUnitInLastPlace(p.printed);
  return p;
}

const Nt33aChainResult& Nt33aChain() {
  static const Nt33aChainResult result = [] {
    Nt33aChainResult c;
    c.model = LoadAircraftModelText(std::string(ReferenceFile("nt33a-fc1.yaml")), "models/nt33a/nt33a-fc1.yaml");
    const auto& fc = c.model.flight_condition;
    TrimProblem problem = TrimProblem::Make(c.model, Manoeuvre::kStraight, fc.altitude_m, fc.airspeed_m_s,
                                            fc.flight_path_angle_rad);
    problem.tolerance = 1e-12;
    c.trim = Trim(c.model, problem, SolverId::kCeres);
    if (!c.trim.ok()) throw std::runtime_error("NT-33A: the reference trim did not converge: " + c.trim.solve.message);
    const TrimPoint& t = *c.trim.point;
    c.linearization = Linearize(c.model, FlightStateAt(t), FlightInputsAt(t), LinearizationMethod::kAutodiff);
    c.longitudinal = LongitudinalSubsystem(c.linearization);
    c.lateral = LateralSubsystem(c.linearization);
    c.longitudinal_modes = LongitudinalModes(c.longitudinal);
    c.lateral_modes = LateralModes(c.lateral);
    c.dynamic_pressure_psf = units::PascalsToPsf(t.dynamic_pressure_Pa);
    c.mach = t.mach;
    c.alpha_deg = units::RadiansToDegrees(t.alpha_rad());
    const AeroState<double> s = c.model.Aerodynamics<double>(t.velocity_body_m_s, t.rates_body_rad_s, t.altitude_m,
                                                             t.controls, 0.0);
    c.lift_coefficient = s.CL;
    const auto& a = c.model.aero;
    const double qs = t.dynamic_pressure_Pa * c.model.geometry.wing_area_m2;
    const double weight = c.model.mass.mass_kg * c.model.gravity_m_s2;
    c.weight_term_rad = (weight / qs - a.CL_ref) / a.CL_alpha;
    c.elevator_term_rad = -a.CL_elevator * (t.controls.elevator_rad - a.reference_elevator_rad) / a.CL_alpha;
    c.drag_inclination_rad = -s.CD * std::tan(t.alpha_rad()) / a.CL_alpha;
    c.alpha_shift_rad = t.alpha_rad() - a.reference_alpha_rad;
    const double lift = qs * s.CL, drag = qs * s.CD;
    c.force_balance_lift_error = std::abs(lift - (weight - drag * std::tan(t.alpha_rad()))) / weight;
    c.force_balance_thrust_error = std::abs(t.controls.thrust_N - drag / std::cos(t.alpha_rad())) / drag;
    return c;
  }();
  return result;
}

std::vector<Comparison> Nt33aTrimComparisons() {
  const auto& c = Nt33aChain();
  // Gates: Mach to its printed half-unit; dynamic pressure to 0.2%, because the printed
  // 61.7 psf is itself 0.13% below 1/2 rho V^2 at the report's own V and sea level.
  return {Compare("mach", c.mach, Nt33aPublished("mach").half_unit / 0.204),
          Compare("dynamic_pressure", c.dynamic_pressure_psf, 2e-3)};
}

std::vector<Comparison> Nt33aLateralDerivatives() {
  const auto& c = Nt33aChain();
  const Eigen::MatrixXd& a = c.linearization.A;
  const Eigen::MatrixXd& b = c.linearization.B;
  const double v = c.trim.point->airspeed_m_s;
  constexpr double kGate = 5e-3;  // the source prints three figures
  // Body-axis primed derivatives are the rows of the linearised p_dot and r_dot equations
  // (the inertia coupling is already inverted); beta = v / V at the symmetric trim.
  return {
      Compare("Y_v", a(kV, kV), kGate),
      Compare("Y_beta", a(kV, kV) * v / kMetresPerFoot, kGate),
      Compare("L_beta_prime", a(kP, kV) * v, kGate),
      Compare("N_beta_prime", a(kR, kV) * v, kGate),
      Compare("L_p_prime", a(kP, kP), kGate),
      Compare("N_p_prime", a(kR, kP), kGate),
      Compare("L_r_prime", a(kP, kR), kGate),
      Compare("N_r_prime", a(kR, kR), kGate),
      Compare("L_delta_a_prime", b(kP, kAileron), kGate),
      Compare("N_delta_a_prime", b(kR, kAileron), kGate),
      Compare("Y_delta_r_star", b(kV, kRudder) / v, kGate),
      Compare("L_delta_r_prime", b(kP, kRudder), kGate),
      Compare("N_delta_r_prime", b(kR, kRudder), kGate),
  };
}

std::vector<Comparison> Nt33aLongitudinalDerivatives() {
  // Table II-3 tabulates derivatives at the report's own flight condition (alpha = 2.2 deg,
  // V = 228 ft/s), with the alpha-dot effect kept apart as M_w_dot. Several of them carry a
  // sin(alpha) factor (X_delta_e = (qS/m) C_L_de sin(alpha)), so they are compared at that
  // state rather than at galata's trim, whose alpha is 0.05 deg lower (the drag-inclination
  // term): X_delta_e alone would move by 2.3%.
  const auto& c = Nt33aChain();
  AircraftModel pure = c.model;
  pure.aero.CL_alpha_dot = 0.0;
  pure.aero.Cm_alpha_dot = 0.0;
  const double alpha = units::DegreesToRadians(Nt33aPublished("trim_alpha").value);
  const double speed = units::FeetToMetres(Nt33aPublished("true_airspeed").value);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kNumFlightStates);
  x(kU) = speed * std::cos(alpha);
  x(kW) = speed * std::sin(alpha);
  x(kTheta) = alpha;
  // At the report's point the elevator sits at the model's reference (where C_m = 0, our
  // stated assumption for the trim the report does not print).
  Eigen::VectorXd u = FlightInputsAt(*c.trim.point);
  u(kElevator) = c.model.aero.reference_elevator_rad;
  const Linearization lin = Linearize(pure, x, u, LinearizationMethod::kAutodiff);
  // M_w_dot: pitching moment per unit w_dot, from the alpha-dot term of the full model:
  // d(alpha_dot)/d(w_dot) = cos(alpha) / V.
  const Eigen::Vector3d v_body = x.head<3>();
  const auto moment = [&](double alpha_dot) {
    const Controls<double> controls{u(0), u(1), u(2), u(3)};
    return c.model.Aerodynamics<double>(v_body, Eigen::Vector3d::Zero(), 0.0, controls, alpha_dot)
        .moment_body_N_m(1);
  };
  const double m_alpha_dot = (moment(1.0) - moment(0.0)) / c.model.mass.inertia_kg_m2(1, 1);
  const double m_w_dot = m_alpha_dot * std::cos(alpha) / speed;
  const Eigen::MatrixXd& a = lin.A;
  const Eigen::MatrixXd& b = lin.B;
  constexpr double kGate = 5e-3;
  return {
      Compare("X_u_star", a(kU, kU), kGate),
      Compare("Z_u_star", a(kW, kU), kGate),
      Compare("M_u_star", a(kQ, kU) * kMetresPerFoot, kGate),
      Compare("X_w", a(kU, kW), kGate),
      Compare("Z_w", a(kW, kW), kGate),
      Compare("M_w", a(kQ, kW) * kMetresPerFoot, kGate),
      Compare("M_w_dot", m_w_dot * kMetresPerFoot, kGate),
      Compare("M_q", a(kQ, kQ), kGate),
      Compare("X_delta_e", b(kU, kElevator) / kMetresPerFoot, kGate),
      Compare("Z_delta_e", b(kW, kElevator) / kMetresPerFoot, kGate),
      Compare("M_delta_e", b(kQ, kElevator), kGate),
  };
}

std::vector<Comparison> Nt33aChainModes() {
  const auto& c = Nt33aChain();
  constexpr double kGate = 1.5e-2;
  const Mode* ph = FindMode(c.longitudinal_modes, "phugoid");
  const Mode* sp = FindMode(c.longitudinal_modes, "short_period");
  const Mode* spiral = FindMode(c.lateral_modes, "spiral");
  const Mode* roll = FindMode(c.lateral_modes, "roll_subsidence");
  const Mode* dr = FindMode(c.lateral_modes, "dutch_roll");
  if (!ph || !sp || !spiral || !roll || !dr) throw std::runtime_error("NT-33A: a classical mode was not identified");
  return {
      Compare("phugoid_damping_ratio", ph->damping_ratio, kGate),
      Compare("phugoid_natural_frequency", ph->natural_frequency_rad_s, kGate),
      Compare("short_period_damping_ratio", sp->damping_ratio, kGate),
      Compare("short_period_natural_frequency", sp->natural_frequency_rad_s, kGate),
      Compare("spiral_root", -spiral->eigenvalue.real(), kGate),
      Compare("roll_subsidence_root", -roll->eigenvalue.real(), kGate),
      Compare("dutch_roll_damping_ratio", dr->damping_ratio, kGate),
      Compare("dutch_roll_natural_frequency", dr->natural_frequency_rad_s, kGate),
      Compare("dutch_roll_period", dr->period_s, kGate),
  };
}

// ---- the hand-assembled route -------------------------------------------------------------
namespace {

using Inputs = std::map<std::string, double>;

const std::vector<std::string>& LongitudinalInputs() {
  static const std::vector<std::string> s = {"X_u_star", "Z_u_star", "M_u_star", "X_w", "Z_w", "M_w",
                                             "Z_w_dot", "Z_q", "M_w_dot", "M_q", "true_airspeed", "trim_alpha"};
  return s;
}
const std::vector<std::string>& LateralInputs() {
  static const std::vector<std::string> s = {"Y_v", "L_beta_prime", "N_beta_prime", "L_p_prime", "N_p_prime",
                                             "L_r_prime", "N_r_prime", "true_airspeed", "trim_alpha"};
  return s;
}

Inputs PrintedInputs(const std::vector<std::string>& names) {
  Inputs in;
  for (const auto& n : names) in[n] = Nt33aPublished(n).value;
  return in;
}

// Appendix C, longitudinal, body axes, feet: states (u, w, q, theta).
//   u_dot = X_u u + X_w w - W0 q - g cos(theta0) theta
//   (1 - Z_wdot) w_dot = Z_u u + Z_w w + (Z_q + U0) q - g sin(theta0) theta
//   q_dot = M_u u + M_w w + M_wdot w_dot + M_q q
Eigen::Matrix4d Longitudinal(const Inputs& in, bool drop_coupling) {
  const double alpha = units::DegreesToRadians(in.at("trim_alpha"));
  const double v = in.at("true_airspeed"), u0 = v * std::cos(alpha), w0 = v * std::sin(alpha);
  const double theta0 = alpha, g = kGravity_ft_s2;
  Eigen::Vector4d wdot;  // the closed w_dot row
  wdot << in.at("Z_u_star"), in.at("Z_w"), in.at("Z_q") + u0, -g * std::sin(theta0);
  wdot /= 1.0 - in.at("Z_w_dot");
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a.row(0) << in.at("X_u_star"), in.at("X_w"), -w0, -g * std::cos(theta0);
  a.row(1) = wdot.transpose();
  a.row(2) << in.at("M_u_star"), in.at("M_w"), in.at("M_q"), 0.0;
  a.row(2) += in.at("M_w_dot") * wdot.transpose();
  if (drop_coupling) a(2, 3) = 0.0;
  a(3, 2) = 1.0;
  return a;
}

// Appendix C, lateral, body axes: states (beta, p, r, phi).
Eigen::Matrix4d Lateral(const Inputs& in) {
  const double alpha = units::DegreesToRadians(in.at("trim_alpha"));
  const double v = in.at("true_airspeed");
  const double theta0 = alpha, g = kGravity_ft_s2;
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a.row(0) << in.at("Y_v"), std::sin(alpha), -std::cos(alpha), g * std::cos(theta0) / v;
  a.row(1) << in.at("L_beta_prime"), in.at("L_p_prime"), in.at("L_r_prime"), 0.0;
  a.row(2) << in.at("N_beta_prime"), in.at("N_p_prime"), in.at("N_r_prime"), 0.0;
  a.row(3) << 0.0, 1.0, std::tan(theta0), 0.0;
  return a;
}

StateSpace Named(const Eigen::Matrix4d& a, const std::vector<std::string>& states) {
  StateSpace s;
  s.A = a;
  s.B = Eigen::MatrixXd::Zero(4, 1);
  s.C = Eigen::MatrixXd::Identity(4, 4);
  s.D = Eigen::MatrixXd::Zero(4, 1);
  s.states = states;
  return s;
}

// Modal quantities of the hand-assembled matrices, by published symbol.
std::map<std::string, double> HandModes(const Inputs& lon_in, const Inputs& lat_in, bool drop) {
  const auto lon = LongitudinalModes(Named(Longitudinal(lon_in, drop), {"u_m_s", "w_m_s", "q_rad_s", "theta_rad"}));
  const auto lat = LateralModes(Named(Lateral(lat_in), {"v_m_s", "p_rad_s", "r_rad_s", "phi_rad"}));
  const Mode* ph = FindMode(lon, "phugoid");
  const Mode* sp = FindMode(lon, "short_period");
  const Mode* spiral = FindMode(lat, "spiral");
  const Mode* roll = FindMode(lat, "roll_subsidence");
  const Mode* dr = FindMode(lat, "dutch_roll");
  if (!ph || !sp || !spiral || !roll || !dr) throw std::runtime_error("NT-33A hand assembly: a mode was not identified");
  return {{"phugoid_damping_ratio", ph->damping_ratio},
          {"phugoid_natural_frequency", ph->natural_frequency_rad_s},
          {"short_period_damping_ratio", sp->damping_ratio},
          {"short_period_natural_frequency", sp->natural_frequency_rad_s},
          {"spiral_root", -spiral->eigenvalue.real()},
          {"roll_subsidence_root", -roll->eigenvalue.real()},
          {"dutch_roll_damping_ratio", dr->damping_ratio},
          {"dutch_roll_natural_frequency", dr->natural_frequency_rad_s},
          {"dutch_roll_period", dr->period_s}};
}

}  // namespace

Eigen::Matrix4d Nt33aHandAssembledLongitudinal(bool drop) {
  return Longitudinal(PrintedInputs(LongitudinalInputs()), drop);
}
Eigen::Matrix4d Nt33aHandAssembledLateral() { return Lateral(PrintedInputs(LateralInputs())); }

double BandComparison::deviation() const { return std::abs(computed - published); }

std::vector<BandComparison> Nt33aHandAssembledModes(bool drop) {
  const Inputs lon = PrintedInputs(LongitudinalInputs()), lat = PrintedInputs(LateralInputs());
  const auto nominal = HandModes(lon, lat, drop);
  std::map<std::string, double> band;
  // Each input moved by half a unit in its OWN last printed digit, in the units it is printed
  // in; an input printed as an exact zero (Z_w_dot, Z_q) is a modelling statement, not rounded.
  auto perturb = [&](const std::vector<std::string>& names, bool longitudinal) {
    for (const auto& name : names) {
      const Published p = Nt33aPublished(name);
      if (p.value == 0.0) continue;
      std::map<std::string, double> worst;
      for (double sign : {-1.0, 1.0}) {
        Inputs lo = lon, la = lat;
        (longitudinal ? lo : la)[name] += sign * p.half_unit;
        if (name == "true_airspeed" || name == "trim_alpha") la[name] = lat.at(name) + sign * p.half_unit;
        for (const auto& [q, v] : HandModes(lo, la, drop)) worst[q] = std::max(worst[q], std::abs(v - nominal.at(q)));
      }
      for (const auto& [q, w] : worst) band[q] += w;
    }
  };
  perturb(LongitudinalInputs(), true);
  perturb({"Y_v", "L_beta_prime", "N_beta_prime", "L_p_prime", "N_p_prime", "L_r_prime", "N_r_prime"}, false);
  std::vector<BandComparison> out;
  for (const char* q : {"phugoid_damping_ratio", "phugoid_natural_frequency", "short_period_damping_ratio",
                        "short_period_natural_frequency", "spiral_root", "roll_subsidence_root",
                        "dutch_roll_damping_ratio", "dutch_roll_natural_frequency", "dutch_roll_period"}) {
    const Published p = Nt33aPublished(q);
    BandComparison b;
    b.symbol = q;
    b.table = p.table;
    b.computed = nominal.at(q);
    b.published = p.value;
    b.input_band = band[q];
    b.published_rounding = p.half_unit;
    out.push_back(b);
  }
  return out;
}

}  // namespace galata::validation
