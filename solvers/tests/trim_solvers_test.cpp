// One case catalogue, every solver: each case the solver supports must trim, with every state
// derivative at zero, and the solvers must agree to the residual tolerance.
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "galata/models/model_file.hpp"
#include "galata/testing/matrix_compare.hpp"
#include "galata/problems/flight_dynamics.hpp"
#include "galata/problems/trim_catalogue.hpp"
#include "galata/analyses/trim.hpp"

namespace galata {
namespace {

const AircraftModel& Nt33a() {
  static const AircraftModel m = LoadAircraftModel(galata::testing::SourcePath("models/nt33a/nt33a-fc1.yaml"));
  return m;
}

struct Param {
  SolverId solver;
  std::string case_name;
};
void PrintTo(const Param& p, std::ostream* os) { *os << p.solver << "/" << p.case_name; }

std::vector<Param> AllParams() {
  std::vector<Param> out;
  for (SolverId s : EquationSolvers())
    for (const auto& c : TrimCatalogue(Nt33a())) out.push_back({s, c.name});
  return out;
}

const TrimCase& CaseNamed(const std::string& name) {
  static const std::vector<TrimCase> cases = TrimCatalogue(Nt33a());
  for (const auto& c : cases)
    if (c.name == name) return c;
  throw std::invalid_argument(name);
}

class TrimCatalogueTest : public ::testing::TestWithParam<Param> {};

TEST_P(TrimCatalogueTest, TrimsOrSaysWhyNot) {
  const auto& [solver, case_name] = GetParam();
  const TrimCase& c = CaseNamed(case_name);
  if (!c.square && solver != SolverId::kIpopt) {
    // Newton and Ceres must refuse, with a reason, not attempt and fail silently.
    const TrimResult t = Trim(Nt33a(), c.problem, solver);
    EXPECT_EQ(t.solve.status, SolveStatus::kUnsupported);
    EXPECT_FALSE(t.solve.message.empty());
    EXPECT_FALSE(t.ok());
    return;
  }
  const TrimResult t = Trim(Nt33a(), c.problem, solver);
  if (!c.expect_trim) {
    EXPECT_FALSE(t.ok()) << "claimed a trim beyond the thrust limit";
    EXPECT_FALSE(t.solve.solution.has_value());
    EXPECT_FALSE(t.point.has_value());
    EXPECT_NE(t.solve.status, SolveStatus::kConverged);
    return;
  }
  ASSERT_TRUE(t.ok()) << solver << " " << case_name << ": " << ToString(t.solve.status) << " ("
                           << t.solve.native_status << ") " << t.solve.message;
  EXPECT_LE(t.solve.residual, c.problem.tolerance);
  EXPECT_EQ(t.solve.constraint_violation, 0.0);
  // Property of the answer: every acceleration of the 12-state model vanishes at the point.
  const FlightDynamics f(Nt33a());
  const Eigen::VectorXd x = FlightStateAt(*t.point), u = FlightInputsAt(*t.point);
  Eigen::VectorXd xdot(kNumFlightStates);
  f(x.data(), u.data(), xdot.data());
  EXPECT_LE(xdot.head<6>().cwiseAbs().maxCoeff(), c.problem.tolerance);
  if (c.problem.enforce_flight_path)
    EXPECT_NEAR(t.point->flight_path_angle_rad, c.problem.flight_path_angle_rad, 1e-8);
}

std::vector<Param> AgreementParams() {
  std::vector<Param> out;
  for (SolverId s : EquationSolvers())
    for (const auto& c : TrimCatalogue(Nt33a()))
      if (s != SolverId::kNewton && c.square && c.expect_trim) out.push_back({s, c.name});
  return out;
}

class TrimAgreementTest : public ::testing::TestWithParam<Param> {};

TEST_P(TrimAgreementTest, AgreesWithTheNewtonReference) {
  const auto& [solver, case_name] = GetParam();
  const TrimCase& c = CaseNamed(case_name);
  const TrimResult reference = Trim(Nt33a(), c.problem, SolverId::kNewton);
  const TrimResult t = Trim(Nt33a(), c.problem, solver);
  ASSERT_TRUE(reference.ok() && t.ok());
  // Both satisfy |r| <= tol; the Jacobian maps that to a difference in the variables that is
  // tolerance-sized relative to each variable's scale.
  for (int i = 0; i < kNumTrimVariables; ++i) {
    const double scale = i == static_cast<int>(TrimVariable::kThrust) ? 1e4 : 1.0;
    EXPECT_NEAR(t.point->z[i], reference.point->z[i], 1e-6 * scale) << TrimVariableName(static_cast<TrimVariable>(i));
  }
}

std::string ParamName(const ::testing::TestParamInfo<Param>& info) {
  return std::string(ToString(info.param.solver)) + "_" + info.param.case_name;
}
INSTANTIATE_TEST_SUITE_P(AllSolvers, TrimCatalogueTest, ::testing::ValuesIn(AllParams()), ParamName);
INSTANTIATE_TEST_SUITE_P(CeresAndIpopt, TrimAgreementTest, ::testing::ValuesIn(AgreementParams()), ParamName);

TEST(TrimSolvers, MinimumEffortTrimNeedsNoMoreEffortThanTheCoordinatedTrim) {
  const TrimCase& c = CaseNamed("minimum_effort_free_sideslip");
  const TrimResult t = Trim(Nt33a(), c.problem, SolverId::kIpopt);
  ASSERT_TRUE(t.ok()) << t.solve.message;
  // The coordinated (zero-sideslip) trim is feasible for the relaxed problem, so the optimum
  // can be no worse; for this symmetric aircraft both have zero lateral controls.
  const TrimResult coordinated = Trim(Nt33a(), CaseNamed("straight_level").problem, SolverId::kNewton);
  const auto effort = [](const TrimPoint& p) {
    return std::pow(p.controls.elevator_rad / 0.4363323129985824, 2) +
           std::pow(p.controls.aileron_rad / 0.3490658503988659, 2) +
           std::pow(p.controls.rudder_rad / 0.4363323129985824, 2);
  };
  EXPECT_LE(effort(*t.point), effort(*coordinated.point) + 1e-9);
}

TEST(TrimSolvers, MaximumClimbSitsOnTheThrustLimit) {
  const TrimCase& c = CaseNamed("maximum_climb_at_thrust_limit");
  const TrimResult t = Trim(Nt33a(), c.problem, SolverId::kIpopt);
  ASSERT_TRUE(t.ok()) << t.solve.message;
  EXPECT_NEAR(t.point->controls.thrust_N, Nt33a().thrust.max_thrust_N, 1e-6 * Nt33a().thrust.max_thrust_N);
  EXPECT_GT(t.point->flight_path_angle_rad, 0.05);
  // Any steeper climb must need more thrust than the engine has.
  TrimProblem steeper = TrimProblem::Make(Nt33a(), Manoeuvre::kStraight, 0.0, c.problem.airspeed_m_s,
                                          t.point->flight_path_angle_rad + 0.01);
  EXPECT_FALSE(Trim(Nt33a(), steeper, SolverId::kNewton).ok());
}

TEST(TrimSolvers, SteadyTurnSatisfiesTheCentripetalBalanceInNed) {
  // In a steady turn the specific force plus gravity is exactly the centripetal acceleration
  // omega x v (omega about NED down), whatever the coordination rule.
  for (const char* name : {"turn_bank_30deg", "turn_rate_3deg_s", "turn_ball_centred", "climbing_turn"}) {
    const TrimResult t = Trim(Nt33a(), CaseNamed(name).problem, SolverId::kNewton);
    ASSERT_TRUE(t.ok()) << name;
    const TrimPoint& p = *t.point;
    const double omega = p.z[static_cast<int>(TrimVariable::kTurnRate)];
    const AeroState<double> s = Nt33a().Aerodynamics<double>(p.velocity_body_m_s, p.rates_body_rad_s, p.altitude_m,
                                                             p.controls, 0.0);
    const Eigen::Matrix3d c = DcmNedFromBody<double>(p.quaternion_body_to_ned);
    const Eigen::Vector3d lhs = c * s.force_body_N / Nt33a().mass.mass_kg + Eigen::Vector3d(0, 0, Nt33a().gravity_m_s2);
    const Eigen::Vector3d rhs = Eigen::Vector3d(0, 0, omega).cross(Eigen::Vector3d(c * p.velocity_body_m_s));
    EXPECT_LT((lhs - rhs).norm(), 1e-8) << name;
    // And the point-mass rule of thumb omega = g tan(phi) / V holds to about a percent.
    EXPECT_NEAR(omega, 9.80665 * std::tan(p.roll_rad()) / p.airspeed_m_s, 0.01 * std::abs(omega)) << name;
  }
  const TrimResult t = Trim(Nt33a(), CaseNamed("turn_bank_30deg").problem, SolverId::kNewton);
  EXPECT_NEAR(t.point->beta_rad(), 0.0, 1e-12);
}

TEST(TrimSolvers, CeresConvergenceWithAResidualAboveToleranceIsNotATrim) {
  // Far beyond the thrust limit Ceres stops at a least-squares minimum and reports CONVERGENCE;
  // that point must not be returned as a trim.
  const TrimResult t = Trim(Nt33a(), CaseNamed("beyond_thrust_limit").problem, SolverId::kCeres);
  EXPECT_FALSE(t.ok());
  EXPECT_GT(t.solve.residual, t.problem.tolerance);
  if (t.solve.native_status == "CONVERGENCE") EXPECT_EQ(t.solve.status, SolveStatus::kResidualTooLarge);
}

TEST(TrimSolvers, UnknownSolverNameIsRefusedWithTheChoices) {
  try {
    ParseSolverId("fmincon");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("newton, ceres, ipopt, nlopt"), std::string::npos) << e.what();
  }
  for (SolverId id : AllSolvers()) EXPECT_EQ(ParseSolverId(ToString(id)), id);
}

TEST(TrimSolvers, IpoptWithTheProgramsExactJacobianTrimsToTheSamePoint) {
  for (const char* name : {"straight_level", "turn_bank_30deg"}) {
    SolverOptions exact;
    exact.ipopt_exact_jacobian = true;
    const TrimResult reference = Trim(Nt33a(), CaseNamed(name).problem, SolverId::kNewton);
    const TrimResult t = Trim(Nt33a(), CaseNamed(name).problem, SolverId::kIpopt, exact);
    ASSERT_TRUE(reference.ok() && t.ok()) << name << ": " << t.solve.message;
    EXPECT_NE(t.solve.method.find("exact Jacobian"), std::string::npos) << t.solve.method;
    for (int i = 0; i < kNumTrimVariables; ++i) {
      const double scale = i == static_cast<int>(TrimVariable::kThrust) ? 1e4 : 1.0;
      EXPECT_NEAR(t.point->z[i], reference.point->z[i], 1e-6 * scale) << name;
    }
  }
}

TEST(TrimSolvers, ResultDefaultsReadAsFailure) {
  const SolveResult r;
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.status, SolveStatus::kNotRun);
  EXPECT_FALSE(std::isfinite(r.residual));
}

TEST(TrimSolvers, ReportsEvidenceWithEveryResult) {
  for (SolverId s : EquationSolvers()) {
    const TrimResult t = Trim(Nt33a(), CaseNamed("straight_level").problem, s);
    EXPECT_EQ(t.solve.solver, ToString(s));
    EXPECT_GT(t.solve.iterations, 0) << s;
    EXPECT_GT(t.solve.evaluations, 0) << s;
    EXPECT_GT(t.solve.wall_time_s, 0.0) << s;
    EXPECT_FALSE(t.solve.native_status.empty()) << s;
    EXPECT_FALSE(t.solve.method.empty()) << s;
    EXPECT_EQ(t.solve.tolerance, t.problem.tolerance) << s;
  }
}

}  // namespace
}  // namespace galata
