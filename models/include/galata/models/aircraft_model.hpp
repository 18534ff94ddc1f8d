#pragma once
// A rigid aircraft described by non-dimensional stability and control derivatives expanded
// about a reference point, with thrust along the body x axis, flying in the U.S. Standard
// Atmosphere 1976 over a flat, non-rotating Earth. The physics is templated on the scalar type:
// the same code runs in double (Newton, finite differences) and on dual numbers (autodiff, core/dual.hpp).
#include <cmath>
#include <string>

#include <Eigen/Core>

#include "galata/core/atmosphere.hpp"
#include "galata/core/frames.hpp"
#include "galata/core/rigid_body.hpp"

namespace galata {

// The axes the lateral-directional derivatives are referred to. There is no default: a model
// file must say which, because rotating stability-axis rolling and yawing moments into body
// axes mixes them (C_l_beta is several times C_n_beta on a typical aircraft).
enum class DerivativeAxes { kStability, kBody };

struct AircraftGeometry {
  double wing_area_m2 = 0.0;
  double wing_span_m = 0.0;
  double mean_aerodynamic_chord_m = 0.0;
};

struct ThrustModel {
  double incidence_rad = 0.0;  // thrust line above body x, positive nose up
  double min_thrust_N = 0.0;
  double max_thrust_N = 0.0;
};

// Non-dimensional derivatives (per radian), lift/drag in stability axes. Rates are
// non-dimensionalised as p b / (2V), q c / (2V), r b / (2V) and alpha_dot c / (2V).
struct AerodynamicDerivatives {
  // Reference point the expansion is about, and the coefficients there.
  double reference_alpha_rad = 0.0;
  double reference_elevator_rad = 0.0;
  double CL_ref = 0.0, CD_ref = 0.0, Cm_ref = 0.0;
  // Longitudinal.
  double CL_alpha = 0.0, CD_alpha = 0.0, Cm_alpha = 0.0;
  double CL_q = 0.0, Cm_q = 0.0;
  double CL_alpha_dot = 0.0, Cm_alpha_dot = 0.0;
  double CL_elevator = 0.0, CD_elevator = 0.0, Cm_elevator = 0.0;
  // Lateral-directional, in `lateral_axes`.
  DerivativeAxes lateral_axes = DerivativeAxes::kStability;
  double CY_beta = 0.0, Cl_beta = 0.0, Cn_beta = 0.0;
  double CY_p = 0.0, Cl_p = 0.0, Cn_p = 0.0;
  double CY_r = 0.0, Cl_r = 0.0, Cn_r = 0.0;
  double CY_aileron = 0.0, Cl_aileron = 0.0, Cn_aileron = 0.0;
  double CY_rudder = 0.0, Cl_rudder = 0.0, Cn_rudder = 0.0;
};

struct ControlLimits {
  double elevator_min_rad = 0.0, elevator_max_rad = 0.0;
  double aileron_min_rad = 0.0, aileron_max_rad = 0.0;
  double rudder_min_rad = 0.0, rudder_max_rad = 0.0;
};

// The model's own flight condition: what galata-trim trims at unless told otherwise.
struct FlightCondition {
  double altitude_m = 0.0;
  double airspeed_m_s = 0.0;
  double flight_path_angle_rad = 0.0;
};

template <typename T>
struct Controls {
  T elevator_rad{}, aileron_rad{}, rudder_rad{}, thrust_N{};
};

// Air data and the aerodynamic force and moment at one state, for reporting and tests.
template <typename T>
struct AeroState {
  T airspeed_m_s, alpha_rad, beta_rad, dynamic_pressure_Pa, mach, density_kg_m3;
  T CL, CD, CY, Cl_body, Cm, Cn_body;
  Vector3<T> force_body_N, moment_body_N_m;  // aerodynamic + thrust, no gravity
};

// Airspeed, angle of attack atan2(w, u) and sideslip asin(v / V) of the body velocity relative
// to the air (u, v, w): the one definition the aerodynamics and the loop plants' air-data
// outputs share.
template <typename T>
struct AirDataAngles {
  T airspeed_m_s, alpha_rad, beta_rad;
};
template <typename T>
AirDataAngles<T> AirAngles(const Vector3<T>& v_body) {
  using std::asin;
  using std::atan2;
  using std::sqrt;
  AirDataAngles<T> a;
  a.airspeed_m_s = sqrt(v_body.squaredNorm());
  a.alpha_rad = atan2(v_body(2), v_body(0));
  a.beta_rad = asin(v_body(1) / a.airspeed_m_s);
  return a;
}

struct AircraftModel {
  std::string name;
  std::string source;
  AircraftGeometry geometry;
  MassProperties mass;
  ThrustModel thrust;
  AerodynamicDerivatives aero;
  ControlLimits limits;
  FlightCondition flight_condition;
  double gravity_m_s2 = ussa1976::kStandardGravity_m_s2;
  // How far the centre of mass lies aft of the point the derivatives are referred to, along
  // body x (m); 0: at it. The aerodynamics is evaluated with the air velocity at the reference
  // point, and its force and the thrust are moved to the centre of mass (ADR 0016).
  double center_of_mass_aft_m = 0.0;

  // Throws std::invalid_argument when a value cannot be physical (non-positive geometry,
  // invalid mass properties, inverted limits).
  void Validate() const;

  // Air data, force and moment at body velocity v_body (m/s, relative to still air), body rates
  // w_body (rad/s), altitude, controls and rate of change of angle of attack (rad/s).
  template <typename T>
  AeroState<T> Aerodynamics(const Vector3<T>& v_body, const Vector3<T>& w_body,
                            const T& altitude_m, const Controls<T>& u, const T& alpha_dot) const;

  // Translational and rotational body accelerations [u_dot v_dot w_dot p_dot q_dot r_dot] at
  // the given velocity, rates, attitude and controls. The alpha-dot terms make the equations
  // implicit; because the derivative model is linear in alpha_dot the implicit equation is
  // solved exactly (two evaluations, one scalar division), not iterated.
  template <typename T>
  Eigen::Matrix<T, 6, 1> BodyAccelerations(const Vector3<T>& v_body, const Vector3<T>& w_body,
                                           const Quaternion4<T>& q_body_to_ned,
                                           const T& altitude_m, const Controls<T>& u) const;

  // The full 13-state derivative [p_ned v_body q w_body]; altitude is -p_ned.z.
  template <typename T>
  RigidBodyState<T> StateDerivative(const RigidBodyState<T>& x, const Controls<T>& u) const;
};

// ---------------------------------------------------------------------------------------
template <typename T>
AeroState<T> AircraftModel::Aerodynamics(const Vector3<T>& v_body, const Vector3<T>& w_body,
                                         const T& altitude_m, const Controls<T>& u,
                                         const T& alpha_dot) const {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const auto& d = aero;
  AeroState<T> s;
  // The reference point lies r = (d, 0, 0) ahead of the centre of mass: its velocity is
  // v + w x r = (u, v + r d, w - q d).
  const double d_cm = center_of_mass_aft_m;
  Vector3<T> v_ref = v_body;
  if (d_cm != 0.0) {
    v_ref(1) = v_body(1) + w_body(2) * T(d_cm);
    v_ref(2) = v_body(2) - w_body(1) * T(d_cm);
  }
  const AirDataAngles<T> angles = AirAngles(v_ref);
  s.airspeed_m_s = angles.airspeed_m_s;
  s.alpha_rad = angles.alpha_rad;
  s.beta_rad = angles.beta_rad;
  const ussa1976::Properties<T> air = ussa1976::At(altitude_m);
  s.density_kg_m3 = air.density_kg_m3;
  s.dynamic_pressure_Pa = T(0.5) * air.density_kg_m3 * s.airspeed_m_s * s.airspeed_m_s;
  s.mach = s.airspeed_m_s / air.speed_of_sound_m_s;

  const T ca = cos(s.alpha_rad), sa = sin(s.alpha_rad);
  const T two_v = T(2) * s.airspeed_m_s;
  const T b = T(geometry.wing_span_m), c = T(geometry.mean_aerodynamic_chord_m);
  const T dalpha = s.alpha_rad - T(d.reference_alpha_rad);
  const T delev = u.elevator_rad - T(d.reference_elevator_rad);
  const T q_hat = w_body(1) * c / two_v;
  const T alpha_dot_hat = alpha_dot * c / two_v;

  s.CL = T(d.CL_ref) + T(d.CL_alpha) * dalpha + T(d.CL_q) * q_hat +
         T(d.CL_alpha_dot) * alpha_dot_hat + T(d.CL_elevator) * delev;
  s.CD = T(d.CD_ref) + T(d.CD_alpha) * dalpha + T(d.CD_elevator) * delev;
  s.Cm = T(d.Cm_ref) + T(d.Cm_alpha) * dalpha + T(d.Cm_q) * q_hat +
         T(d.Cm_alpha_dot) * alpha_dot_hat + T(d.Cm_elevator) * delev;

  // Roll and yaw rates in the axes of the lateral derivatives. Stability axes are the
  // body-fixed axes aligned with the relative wind AT THE REFERENCE POINT, where the
  // derivatives were obtained; they do not turn with the instantaneous alpha.
  const double cs = std::cos(d.reference_alpha_rad), ss = std::sin(d.reference_alpha_rad);
  T p = w_body(0), r = w_body(2);
  if (d.lateral_axes == DerivativeAxes::kStability) {
    p = T(cs) * w_body(0) + T(ss) * w_body(2);
    r = T(-ss) * w_body(0) + T(cs) * w_body(2);
  }
  const T p_hat = p * b / two_v, r_hat = r * b / two_v;
  s.CY = T(d.CY_beta) * s.beta_rad + T(d.CY_p) * p_hat + T(d.CY_r) * r_hat +
         T(d.CY_aileron) * u.aileron_rad + T(d.CY_rudder) * u.rudder_rad;
  const T Cl = T(d.Cl_beta) * s.beta_rad + T(d.Cl_p) * p_hat + T(d.Cl_r) * r_hat +
               T(d.Cl_aileron) * u.aileron_rad + T(d.Cl_rudder) * u.rudder_rad;
  const T Cn = T(d.Cn_beta) * s.beta_rad + T(d.Cn_p) * p_hat + T(d.Cn_r) * r_hat +
               T(d.Cn_aileron) * u.aileron_rad + T(d.Cn_rudder) * u.rudder_rad;
  if (d.lateral_axes == DerivativeAxes::kStability) {
    s.Cl_body = T(cs) * Cl - T(ss) * Cn;
    s.Cn_body = T(ss) * Cl + T(cs) * Cn;
  } else {
    s.Cl_body = Cl;
    s.Cn_body = Cn;
  }

  // Lift and drag act in the stability x-z plane and are rotated into body axes through
  // alpha only; the side force is already a body-y force. Rotating the triple through the
  // full wind-axis transformation would add a -D sin(beta) side force that C_Y_beta, a
  // measured total side-force derivative, already contains.
  const T qs = s.dynamic_pressure_Pa * T(geometry.wing_area_m2);
  const T lift = qs * s.CL, drag = qs * s.CD;
  const T ct = T(std::cos(thrust.incidence_rad)), st = T(std::sin(thrust.incidence_rad));
  s.force_body_N = Vector3<T>(-drag * ca + lift * sa + u.thrust_N * ct, qs * s.CY,
                              -drag * sa - lift * ca - u.thrust_N * st);
  s.moment_body_N_m = Vector3<T>(qs * b * s.Cl_body, qs * c * s.Cm, qs * b * s.Cn_body);
  if (d_cm != 0.0) {  // moved to the centre of mass: M += r x F (thrust included); the
    // coefficients become the aerodynamic ones about the centre of mass
    s.moment_body_N_m(1) -= T(d_cm) * s.force_body_N(2);
    s.moment_body_N_m(2) += T(d_cm) * s.force_body_N(1);
    s.Cm = s.Cm + T(d_cm) / c * (s.CL * ca + s.CD * sa);
    s.Cn_body = s.Cn_body + T(d_cm) / b * s.CY;
  }
  return s;
}

template <typename T>
Eigen::Matrix<T, 6, 1> AircraftModel::BodyAccelerations(const Vector3<T>& v_body,
                                                        const Vector3<T>& w_body,
                                                        const Quaternion4<T>& q_body_to_ned,
                                                        const T& altitude_m,
                                                        const Controls<T>& u) const {
  const Eigen::Matrix3d inverse_inertia = mass.inertia_kg_m2.inverse();  // 3x3 cofactors
  const Vector3<T> gravity = GravityForceBody(q_body_to_ned, mass.mass_kg, gravity_m_s2);
  auto accelerations = [&](const T& alpha_dot) {
    const AeroState<T> s = Aerodynamics(v_body, w_body, altitude_m, u, alpha_dot);
    return NewtonEulerAccelerations(mass.mass_kg, mass.inertia_kg_m2, inverse_inertia, v_body,
                                    w_body, Vector3<T>(s.force_body_N + gravity),
                                    s.moment_body_N_m);
  };
  const Eigen::Matrix<T, 6, 1> a0 = accelerations(T(0));
  if (aero.CL_alpha_dot == 0.0 && aero.Cm_alpha_dot == 0.0) return a0;
  // a(alpha_dot) = a0 + a1 alpha_dot, and alpha_dot = (u w_dot - w u_dot) / (u^2 + w^2).
  const Eigen::Matrix<T, 6, 1> a1 = accelerations(T(1)) - a0;
  const T uw2 = v_body(0) * v_body(0) + v_body(2) * v_body(2);
  const T numerator = (v_body(0) * a0(2) - v_body(2) * a0(0)) / uw2;
  const T slope = (v_body(0) * a1(2) - v_body(2) * a1(0)) / uw2;
  const T alpha_dot = numerator / (T(1) - slope);
  return a0 + a1 * alpha_dot;
}

template <typename T>
RigidBodyState<T> AircraftModel::StateDerivative(const RigidBodyState<T>& x,
                                                 const Controls<T>& u) const {
  using namespace state_index;
  const Vector3<T> v = x.template segment<3>(kVelocity);
  const Quaternion4<T> q = x.template segment<4>(kQuaternion);
  const Vector3<T> w = x.template segment<3>(kAngularVelocity);
  const T altitude = -x(kPosition + 2);
  RigidBodyState<T> dx;
  dx.template segment<3>(kPosition) = DcmNedFromBody(q) * v;
  const Eigen::Matrix<T, 6, 1> a = BodyAccelerations(v, w, q, altitude, u);
  dx.template segment<3>(kVelocity) = a.template head<3>();
  dx.template segment<4>(kQuaternion) = QuaternionRate(q, w);
  dx.template segment<3>(kAngularVelocity) = a.template tail<3>();
  return dx;
}

}  // namespace galata
