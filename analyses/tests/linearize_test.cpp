// Autodiff (dual numbers through the templated functor) against Richardson central differences,
// at trim and at awkward points.
#include <gtest/gtest.h>

#include "galata/models/model_file.hpp"
#include "galata/testing/matrix_compare.hpp"
#include "galata/analyses/linearize.hpp"
#include "galata/analyses/trim.hpp"

namespace galata {
namespace {

const AircraftModel& Nt33a() {
  static const AircraftModel m = LoadAircraftModel(galata::testing::SourcePath("models/nt33a/nt33a-fc1.yaml"));
  return m;
}

TrimPoint LevelTrim() {
  const auto& m = Nt33a();
  const TrimResult t = Trim(m, TrimProblem::Make(m, Manoeuvre::kStraight, 0.0, m.flight_condition.airspeed_m_s, 0.0), SolverId::kNewton);
  EXPECT_TRUE(t.ok());
  return *t.point;
}

void ExpectAgreement(const Eigen::VectorXd& x, const Eigen::VectorXd& u, const std::string& where) {
  const Linearization fd = Linearize(Nt33a(), x, u, LinearizationMethod::kCentralDifference);
  const Linearization ad = Linearize(Nt33a(), x, u, LinearizationMethod::kAutodiff);
  const LinearizationComparison c = CompareLinearizations(fd, ad);
  EXPECT_TRUE(c.within_estimate) << where << ": worst " << c.worst_entry << " at " << c.max_ratio_to_estimate
                                 << " times the FD estimate";
  EXPECT_LT(c.max_abs_difference, 1e-6) << where;
  EXPECT_TRUE(fd.A.allFinite() && ad.A.allFinite());
}

TEST(Linearize, AutodiffAndFiniteDifferencesAgreeWithinTheEstimateAtTrim) {
  const TrimPoint t = LevelTrim();
  ExpectAgreement(FlightStateAt(t), FlightInputsAt(t), "trim");
}

TEST(Linearize, AgreeAtAwkwardPoints) {
  const TrimPoint t = LevelTrim();
  Eigen::VectorXd x = FlightStateAt(t), u = FlightInputsAt(t);
  // alpha near 0 (w ~ 0), beta exactly 0, tiny rates.
  Eigen::VectorXd a = x;
  a(2) = 1e-9;
  ExpectAgreement(a, u, "alpha ~ 0");
  Eigen::VectorXd b = x;
  b(3) = 1e-7;
  b(4) = -1e-7;
  b(5) = 1e-7;
  ExpectAgreement(b, u, "small rates");
  Eigen::VectorXd c = x;
  c(1) = 3.0;
  c(6) = 0.5;
  c(3) = 0.2;
  ExpectAgreement(c, u, "sideslip, bank and roll rate");
}

TEST(Linearize, AnEntryZeroUpToRoundingDoesNotDominateTheRelativeDifference) {
  // At the NT-33A's trim one entry is -4.4e-16 by FD against 1e-20 by autodiff: entry-wise
  // that was a relative difference of 4e4 although the two agree to 2e-13 of the matrix.
  const TrimPoint t = LevelTrim();
  const Linearization fd = Linearize(Nt33a(), FlightStateAt(t), FlightInputsAt(t), LinearizationMethod::kCentralDifference);
  const Linearization ad = Linearize(Nt33a(), FlightStateAt(t), FlightInputsAt(t), LinearizationMethod::kAutodiff);
  const LinearizationComparison c = CompareLinearizations(fd, ad);
  EXPECT_LT(c.max_rel_difference, 1e-6) << c.worst_entry;
  // Constructed: one tiny entry in a row of scale 1.
  Linearization a = ad, f = ad;
  a.A(0, 0) = 1e-20;
  f.A(0, 0) = -4.4e-16;
  a.A(0, 1) = f.A(0, 1) = 1.0;
  f.A_error_estimate = Eigen::MatrixXd::Constant(a.A.rows(), a.A.cols(), 1e-12);
  f.B_error_estimate = Eigen::MatrixXd::Constant(a.B.rows(), a.B.cols(), 1e-12);
  EXPECT_LE(CompareLinearizations(f, a).max_rel_difference, 4.5e-16);
}

TEST(Linearize, TheAxesDecoupleAtASymmetricTrim) {
  const TrimPoint t = LevelTrim();
  for (auto method : {LinearizationMethod::kAutodiff, LinearizationMethod::kCentralDifference}) {
    const Linearization lin = Linearize(Nt33a(), FlightStateAt(t), FlightInputsAt(t), method);
    const double scale = lin.A.cwiseAbs().maxCoeff();
    EXPECT_LE(LongitudinalLateralCoupling(lin), 1e-10 * scale) << ToString(method);
  }
}

TEST(Linearize, TheAxesCoupleInATurn) {
  const auto& m = Nt33a();
  const TrimResult t = Trim(m, TrimProblem::Make(m, Manoeuvre::kTurnByBank, 0.0, 70.0, 0.0, 0.5), SolverId::kNewton);
  ASSERT_TRUE(t.ok());
  const Linearization lin = Linearize(m, FlightStateAt(*t.point), FlightInputsAt(*t.point), LinearizationMethod::kAutodiff);
  EXPECT_GT(LongitudinalLateralCoupling(lin), 1e-3);
}

TEST(Linearize, RefusesWrongSizes) {
  EXPECT_THROW(Linearize(Nt33a(), Eigen::VectorXd::Zero(11), Eigen::VectorXd::Zero(4), LinearizationMethod::kAutodiff),
               std::invalid_argument);
  EXPECT_THROW(Linearize(Nt33a(), Eigen::VectorXd::Zero(12), Eigen::VectorXd::Zero(3), LinearizationMethod::kCentralDifference),
               std::invalid_argument);
}

}  // namespace
}  // namespace galata
