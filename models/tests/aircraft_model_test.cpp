#include "galata/models/aircraft_model.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "galata/models/model_file.hpp"
#include "galata/testing/matrix_compare.hpp"

namespace galata {
namespace {

using galata::testing::MatrixNear;
using galata::testing::SourcePath;

AircraftModel Nt33a() { return LoadAircraftModel(SourcePath("models/nt33a/nt33a-fc1.yaml")); }

Controls<double> Reference(const AircraftModel& m) {
  return Controls<double>{m.aero.reference_elevator_rad, 0.0, 0.0, 5000.0};
}

TEST(AircraftModel, ReproducesTheReferenceCoefficientsAtTheReferencePoint) {
  const AircraftModel m = Nt33a();
  const double a = m.aero.reference_alpha_rad;
  const Eigen::Vector3d v = BodyVelocityFromWind(69.0, a, 0.0);
  const AeroState<double> s = m.Aerodynamics<double>(v, Eigen::Vector3d::Zero(), 0.0, Reference(m), 0.0);
  EXPECT_DOUBLE_EQ(s.CL, m.aero.CL_ref);
  EXPECT_DOUBLE_EQ(s.CD, m.aero.CD_ref);
  EXPECT_DOUBLE_EQ(s.Cm, m.aero.Cm_ref);
  EXPECT_NEAR(s.alpha_rad, a, 1e-15);
  EXPECT_EQ(s.CY, 0.0);
}

TEST(AircraftModel, SideForceIsTheSideForceDerivativeAloneWithNoDragComponent) {
  // A measured C_Y_beta is the TOTAL body-y force; rotating drag through beta would add
  // -D sin(beta) on top of it.
  const AircraftModel m = Nt33a();
  const double beta = 0.05;
  const Eigen::Vector3d v = BodyVelocityFromWind(69.0, 0.04, beta);
  const AeroState<double> s = m.Aerodynamics<double>(v, Eigen::Vector3d::Zero(), 0.0, Reference(m), 0.0);
  const double qs = s.dynamic_pressure_Pa * m.geometry.wing_area_m2;
  EXPECT_NEAR(s.force_body_N(1), qs * m.aero.CY_beta * beta, 1e-9 * qs);
}

TEST(AircraftModel, DeclaredAxesChangeTheBodyYawingMomentByAboutTenPercent) {
  AircraftModel stability = Nt33a();
  AircraftModel body = stability;
  body.aero.lateral_axes = DerivativeAxes::kBody;
  auto dcn_dbeta = [](const AircraftModel& m) {
    const double h = 1e-6, a = m.aero.reference_alpha_rad;
    const auto at = [&](double beta) {
      return m.Aerodynamics<double>(BodyVelocityFromWind(69.0, a, beta), Eigen::Vector3d::Zero(), 0.0,
                                    Controls<double>{}, 0.0).Cn_body;
    };
    return (at(h) - at(-h)) / (2 * h);
  };
  const double s = dcn_dbeta(stability), b = dcn_dbeta(body);
  // Closed form: C_n_beta,body = sin(a) C_l_beta + cos(a) C_n_beta.
  const double a = stability.aero.reference_alpha_rad;
  EXPECT_NEAR(s, std::sin(a) * stability.aero.Cl_beta + std::cos(a) * stability.aero.Cn_beta, 1e-9);
  EXPECT_NEAR(b, stability.aero.Cn_beta, 1e-9);
  EXPECT_GT(std::abs(s - b) / b, 0.08);
}

TEST(AircraftModel, AlphaDotTermsAreSolvedExactlyNotIterated) {
  // The returned accelerations must be consistent with the alpha_dot they imply.
  const AircraftModel m = Nt33a();
  const Eigen::Vector3d v = BodyVelocityFromWind(69.0, 0.09, 0.02);
  const Eigen::Vector3d w(0.05, 0.1, -0.02);
  const Quaternion4<double> q = QuaternionFromEuler321(0.1, 0.05, 0.0);
  const Controls<double> u{-0.05, 0.01, 0.02, 9000.0};
  const Eigen::Matrix<double, 6, 1> a = m.BodyAccelerations<double>(v, w, q, 100.0, u);
  const double alpha_dot = (v(0) * a(2) - v(2) * a(0)) / (v(0) * v(0) + v(2) * v(2));
  const AeroState<double> s = m.Aerodynamics<double>(v, w, 100.0, u, alpha_dot);
  const Eigen::Vector3d gravity = GravityForceBody(q, m.mass.mass_kg, m.gravity_m_s2);
  const Eigen::Matrix<double, 6, 1> direct = NewtonEulerAccelerations<double>(
      m.mass.mass_kg, m.mass.inertia_kg_m2, m.mass.inertia_kg_m2.inverse(), v, w,
      Eigen::Vector3d(s.force_body_N + gravity), s.moment_body_N_m);
  EXPECT_TRUE(MatrixNear(a, direct, 1e-12, 1e-12));
  EXPECT_NE(alpha_dot, 0.0);
}

TEST(AircraftModel, ThrustActsAlongTheInclinedThrustLine) {
  AircraftModel m = Nt33a();
  m.thrust.incidence_rad = 0.1;
  const Eigen::Vector3d v(69.0, 0.0, 0.0);
  Controls<double> u{};
  const AeroState<double> s0 = m.Aerodynamics<double>(v, Eigen::Vector3d::Zero(), 0.0, u, 0.0);
  u.thrust_N = 1000.0;
  const AeroState<double> s1 = m.Aerodynamics<double>(v, Eigen::Vector3d::Zero(), 0.0, u, 0.0);
  EXPECT_TRUE(MatrixNear(s1.force_body_N - s0.force_body_N,
                         Eigen::Vector3d(1000.0 * std::cos(0.1), 0.0, -1000.0 * std::sin(0.1)), 1e-9));
}

TEST(AircraftModel, RefusesAltitudesOutsideTheAtmosphere) {
  const AircraftModel m = Nt33a();
  EXPECT_THROW(m.Aerodynamics<double>(Eigen::Vector3d(69, 0, 0), Eigen::Vector3d::Zero(), 90000.0,
                                      Controls<double>{}, 0.0),
               OutOfEnvelopeError);
}

TEST(AircraftModel, ValidateRefusesNonPhysicalValues) {
  AircraftModel m = Nt33a();
  m.geometry.wing_span_m = 0.0;
  EXPECT_THROW(m.Validate(), std::invalid_argument);
  m = Nt33a();
  m.limits.rudder_min_rad = 1.0;
  EXPECT_THROW(m.Validate(), std::invalid_argument);
}


// Moving the centre of mass d aft of the derivatives' reference point: the reference point lies
// r = (d, 0, 0) ahead of it, so the moment about the centre of mass is M + r x F (Etkin & Reid,
// Dynamics of Flight, 3rd ed., sec. 2.4: Cm_cg = Cm_ref + (h - h_ref) CZ-normal force), and the
// air reaches the reference point at v + w x r.
TEST(AircraftModel, CentreOfMassShiftChangesTheMomentAndNotTheForce) {
  AircraftModel m = Nt33a();
  m.thrust.incidence_rad = 0.05;  // so that the thrust's normal component is moved too
  const Eigen::Vector3d v = BodyVelocityFromWind(90.0, 0.06, 0.03);
  Controls<double> u = Reference(m);
  u.aileron_rad = 0.01;
  const AeroState<double> s0 = m.Aerodynamics<double>(v, Eigen::Vector3d::Zero(), 1000.0, u, 0.0);
  const double d = 0.3 * m.geometry.mean_aerodynamic_chord_m;
  m.center_of_mass_aft_m = d;
  const AeroState<double> s1 = m.Aerodynamics<double>(v, Eigen::Vector3d::Zero(), 1000.0, u, 0.0);
  EXPECT_TRUE(MatrixNear(s1.force_body_N, s0.force_body_N, 0.0));
  const Eigen::Vector3d expected = s0.moment_body_N_m + Eigen::Vector3d(d, 0, 0).cross(s0.force_body_N);
  EXPECT_TRUE(MatrixNear(s1.moment_body_N_m, expected, 1e-12 * expected.norm()));
  // The aerodynamic coefficients about the centre of mass: Cm + (d/c)(CL cos a + CD sin a), Cn + (d/b) CY.
  const double c = m.geometry.mean_aerodynamic_chord_m, b = m.geometry.wing_span_m;
  EXPECT_NEAR(s1.Cm, s0.Cm + d / c * (s0.CL * std::cos(0.06) + s0.CD * std::sin(0.06)), 1e-14);
  EXPECT_NEAR(s1.Cn_body, s0.Cn_body + d / b * s0.CY, 1e-14);
  EXPECT_EQ(s1.Cl_body, s0.Cl_body);
}

TEST(AircraftModel, CentreOfMassShiftEvaluatesTheAirAtTheReferencePoint) {
  AircraftModel m = Nt33a();
  const double d = -0.2 * m.geometry.mean_aerodynamic_chord_m;  // forward of the reference point
  m.center_of_mass_aft_m = d;
  const Eigen::Vector3d v(88.0, 1.5, 6.0), w(0.1, 0.2, -0.15);
  const AeroState<double> s = m.Aerodynamics<double>(v, w, 500.0, Reference(m), 0.0);
  const Eigen::Vector3d at_reference = v + w.cross(Eigen::Vector3d(d, 0, 0));
  EXPECT_NEAR(s.alpha_rad, std::atan2(at_reference(2), at_reference(0)), 1e-15);
  EXPECT_NEAR(s.beta_rad, std::asin(at_reference(1) / at_reference.norm()), 1e-15);
  EXPECT_NEAR(s.airspeed_m_s, at_reference.norm(), 1e-12);
  AircraftModel far = Nt33a();
  far.center_of_mass_aft_m = 1.01 * far.geometry.mean_aerodynamic_chord_m;
  EXPECT_THROW(far.Validate(), std::invalid_argument);
}

// The pitch stiffness about the centre of mass, dCm/dalpha, is the closed-form derivative of the
// transfer: Cm_alpha + (d/c)(CL_alpha cos a - CL sin a + CD_alpha sin a + CD cos a); at the
// stick-fixed neutral point it vanishes.
TEST(AircraftModel, PitchStiffnessFollowsTheCentreOfMass) {
  AircraftModel m = Nt33a();
  const double a = m.aero.reference_alpha_rad, c = m.geometry.mean_aerodynamic_chord_m;
  const auto& k = m.aero;
  const double slope_per_d = (k.CL_alpha * std::cos(a) - k.CL_ref * std::sin(a) + k.CD_alpha * std::sin(a) + k.CD_ref * std::cos(a)) / c;
  auto stiffness = [&](double d) {
    m.center_of_mass_aft_m = d;
    const double h = 1e-6;
    auto cm = [&](double alpha) {
      return m.Aerodynamics<double>(BodyVelocityFromWind(80.0, alpha, 0.0), Eigen::Vector3d::Zero(), 0.0, Reference(m), 0.0).Cm;
    };
    return (cm(a + h) - cm(a - h)) / (2 * h);
  };
  for (double d : {-0.1 * c, 0.0, 0.15 * c}) EXPECT_NEAR(stiffness(d), k.Cm_alpha + d * slope_per_d, 1e-7) << d;
  const double neutral = -k.Cm_alpha / slope_per_d;
  EXPECT_GT(neutral, 0.0);  // a statically stable aircraft: the neutral point is aft
  EXPECT_NEAR(stiffness(neutral), 0.0, 1e-7);
}

}  // namespace
}  // namespace galata
