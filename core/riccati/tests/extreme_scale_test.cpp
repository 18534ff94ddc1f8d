// Issue 17, item 4: extreme but finite scales. Every answer is checked against the scalar
// closed forms (test_support.hpp, in long double); every figure of the evidence, and every
// number a message prints, must be finite.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "galata/riccati/care.hpp"
#include "galata/riccati/dare.hpp"
#include "galata/riccati/residual.hpp"
#include "test_support.hpp"

namespace galata::riccati {
namespace {

using Eigen::MatrixXd;

constexpr double kEps = std::numeric_limits<double>::epsilon();

MatrixXd M1(double v) { return MatrixXd::Constant(1, 1, v); }

void ExpectFiniteEvidence(const RiccatiResult& r) {
  EXPECT_TRUE(std::isfinite(r.residual)) << r.residual;
  EXPECT_TRUE(std::isfinite(r.residual_floor_estimate)) << r.residual_floor_estimate;
  EXPECT_TRUE(std::isfinite(r.condition_estimate)) << r.condition_estimate;
  EXPECT_EQ(r.message.find("inf"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("nan"), std::string::npos) << r.message;
}

// The solution within its first-order forward error of the closed form (condition x
// residual, with a safety factor of 10 and a floor of a few rounding errors).
void ExpectClosedForm(const RiccatiResult& r, const testing::ScalarClosedForm& exact) {
  ASSERT_TRUE(r.ok()) << ToString(r.status) << ": " << r.message;
  const double x = static_cast<double>(exact.x), pole = static_cast<double>(exact.pole);
  const double bound =
      10.0 * r.condition_estimate * std::max(r.residual, kEps) + 4.0 * kEps;
  EXPECT_LE(std::abs((*r.solution)(0, 0) - x), bound * std::abs(x))
      << "X = " << (*r.solution)(0, 0) << ", closed form " << x;
  EXPECT_NEAR(r.closed_loop_eigenvalues(0).real(), pole, 1e-13 * std::abs(pole));
  ExpectFiniteEvidence(r);
}

TEST(ExtremeScale, CareWithAHugeUnstableModeIsSolvedToTheClosedForm) {
  // Issue 17: A = 1e155 was "not stabilisable ... tolerance = inf"; X = 2e155, and A'X is
  // 2e310, beyond double.
  const RiccatiResult r = SolveCare(M1(1e155), M1(1.0), M1(1.0), M1(1.0));
  ExpectClosedForm(r, testing::ScalarCare(1e155L, 1.0L, 1.0L, 1.0L));
}

TEST(ExtremeScale, CareWithATinyControlWeightIsSolvedToTheClosedForm) {
  // Issue 17: R = 1e-300 was "eigenvalues on the stability boundary (distance 1e+150, radius
  // inf)"; X = 1e-150, closed-loop pole -1e150.
  const RiccatiResult r = SolveCare(M1(1.0), M1(1.0), M1(1.0), M1(1e-300));
  ExpectClosedForm(r, testing::ScalarCare(1.0L, 1.0L, 1.0L, 1e-300L));
}

TEST(ExtremeScale, DareWithAHugeUnstableModeIsSolvedToTheClosedForm) {
  // The DARE analogue: X is about a^2 = 1e200, and A'XA about 1e400, beyond double. (At
  // a = 1e155, X = 1e310 itself is not representable.)
  const RiccatiResult r = SolveDare(M1(1e100), M1(1.0), M1(1.0), M1(1.0));
  ExpectClosedForm(r, testing::ScalarDare(1e100L, 1.0L, 1.0L, 1.0L));
}

TEST(ExtremeScale, DareWithATinyControlWeightIsSolvedToTheClosedForm) {
  // Deadbeat in the limit: the closed-loop pole a r / (r + b^2 x) = 2e-300.
  const RiccatiResult r = SolveDare(M1(2.0), M1(1.0), M1(1.0), M1(1e-300));
  ASSERT_TRUE(r.ok()) << r.message;
  const testing::ScalarClosedForm exact = testing::ScalarDare(2.0L, 1.0L, 1.0L, 1e-300L);
  EXPECT_NEAR((*r.solution)(0, 0), static_cast<double>(exact.x), 1e-14);
  // The pole is a - b K with b K = a (1 - 1e-300): its computed value is rounding of a.
  EXPECT_LE(std::abs(r.closed_loop_eigenvalues(0)), 4.0 * kEps * 2.0);
  ExpectFiniteEvidence(r);
}

TEST(ExtremeScale, UncontrollableModeAtAHugeScaleIsCertifiedWithAFiniteTolerance) {
  // The mode 1e155 is not reached by B at all: not stabilisable, and the PBH tolerance shown
  // is finite (it was 1e-8 ||[A E B]||_F = inf).
  const MatrixXd A = (MatrixXd(2, 2) << 1e155, 0.0, 0.0, -1e155).finished();
  const MatrixXd B = (MatrixXd(2, 1) << 0.0, 1.0).finished();
  const RiccatiResult r = SolveCare(A, B, MatrixXd::Identity(2, 2), M1(1.0));
  EXPECT_EQ(r.status, RiccatiStatus::kNotStabilisable) << r.message;
  EXPECT_FALSE(r.solution.has_value());
  EXPECT_EQ(r.message.find("inf"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("uncontrollable to within rounding"), std::string::npos) << r.message;
}

TEST(ExtremeScale, WeaklyControllableModeIsNotCalledUncontrollable) {
  // B reaches the unstable mode with 1e-8, far above rounding: (A, B) is stabilisable. The old
  // PBH tolerance, 1e-8 ||[A E B]||_F = 2.2e-8, called it uncontrollable. The solution is
  // X = diag(x1, x2) with x1 = (1 + sqrt(1 + 1e-16)) 1e16; whatever the outcome, it must not
  // be a certified refusal.
  const MatrixXd A = (MatrixXd(2, 2) << 1.0, 0.0, 0.0, -1.0).finished();
  const MatrixXd B = (MatrixXd(2, 2) << 1e-8, 0.0, 0.0, 1.0).finished();
  const RiccatiResult r = SolveCare(A, B, MatrixXd::Identity(2, 2), MatrixXd::Identity(2, 2));
  EXPECT_NE(r.status, RiccatiStatus::kNotStabilisable) << r.message;
  EXPECT_NE(r.status, RiccatiStatus::kNoStabilisingSolution) << r.message;
  EXPECT_NE(r.status, RiccatiStatus::kEigenvaluesOnBoundary) << r.message;
  if (r.ok()) {
    const testing::ScalarClosedForm x1 = testing::ScalarCare(1.0L, 1e-8L, 1.0L, 1.0L);
    EXPECT_NEAR((*r.solution)(0, 0), static_cast<double>(x1.x),
                10.0 * r.condition_estimate * r.residual * static_cast<double>(x1.x) +
                    1e-15 * static_cast<double>(x1.x));
  }
}

TEST(ExtremeScale, ResidualIsFiniteWhereTheTermsOverflow) {
  // A = 1e155 at X = 2e155: A'X = 2e310. The normalized residual is computed on an exactly
  // rescaled equation; in the caller's units the terms' norm is not representable.
  const double x = static_cast<double>(testing::ScalarCare(1e155L, 1.0L, 1.0L, 1.0L).x);
  const RiccatiResidual r = CareResidual(M1(1e155), M1(1.0), M1(1.0), M1(1.0), MatrixXd(),
                                         MatrixXd(), M1(x));
  EXPECT_TRUE(std::isfinite(r.normalized));
  EXPECT_LE(r.normalized, 4.0 * kEps);
  EXPECT_TRUE(std::isinf(r.terms_norm));
  // Off the solution by one part in 1e6, the residual says so.
  const RiccatiResidual off = CareResidual(M1(1e155), M1(1.0), M1(1.0), M1(1.0), MatrixXd(),
                                           MatrixXd(), M1(x * (1.0 + 1e-6)));
  // Res = -4e-6 a^2 to first order, against terms 2 (2 a^2) + 4 a^2.
  EXPECT_NEAR(off.normalized, 1e-6 / 2.0, 1e-9);
}

TEST(ExtremeScale, NormalizedResidualIsInvariantUnderPowerOfTwoScalings) {
  // The same equation in other units: x -> 2^k x, u -> 2^j u, and the equation times 2^i.
  // Powers of two commute with rounding, so the normalized residual is the same to the bit,
  // whether or not the evaluation rescales internally.
  const MatrixXd A = (MatrixXd(2, 2) << 1.0, 2.0, -1.0, 0.5).finished();
  const MatrixXd B = (MatrixXd(2, 1) << 1.0, 3.0).finished();
  const MatrixXd Q = (MatrixXd(2, 2) << 2.0, 0.5, 0.5, 1.0).finished();
  const MatrixXd R = M1(4.0);
  const MatrixXd X = (MatrixXd(2, 2) << 3.0, 1.0, 1.0, 2.0).finished();
  const double reference = CareResidual(A, B, Q, R, {}, {}, X).normalized;
  const double dreference = DareResidual(A, B, Q, R, {}, {}, X).normalized;
  for (const int k : {-600, -300, 0, 300, 600}) {
    SCOPED_TRACE("2^" + std::to_string(k));
    // X, Q and R times 2^k multiply every term of either equation by 2^k.
    const double s = std::ldexp(1.0, k);
    EXPECT_EQ(CareResidual(A, B, Q * s, R * s, {}, {}, X * s).normalized, reference);
    EXPECT_EQ(DareResidual(A, B, Q * s, R * s, {}, {}, X * s).normalized, dreference);
  }
}

}  // namespace
}  // namespace galata::riccati
