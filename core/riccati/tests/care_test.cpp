#include "galata/riccati/care.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "galata/riccati/residual.hpp"
#include "galata/testing/matrix_compare.hpp"
#include "test_support.hpp"

namespace galata::riccati {
namespace {

using Eigen::MatrixXd;
using galata::testing::MatrixNear;

MatrixXd M1(double v) { return MatrixXd::Constant(1, 1, v); }

RiccatiOptions With(RiccatiMethod method) {
  RiccatiOptions o;
  o.method = method;
  return o;
}

// A 4-state, 2-input problem with a complex open-loop pair, an unstable mode and a cross term.
struct Plant {
  MatrixXd A = (MatrixXd(4, 4) << 0.0, 1.0, 0.0, 0.0, -2.0, -0.3, 0.5, 0.0, 0.0, 0.0, 0.4, 1.0,
                0.1, 0.0, -1.0, -0.8).finished();
  MatrixXd B = (MatrixXd(4, 2) << 0.0, 0.0, 1.0, 0.0, 0.0, 0.5, 0.2, 1.0).finished();
  MatrixXd Q = (MatrixXd(4, 4) << 2.0, 0.1, 0.0, 0.0, 0.1, 1.0, 0.0, 0.2, 0.0, 0.0, 3.0, 0.0,
                0.0, 0.2, 0.0, 1.0).finished();
  MatrixXd R = (MatrixXd(2, 2) << 1.0, 0.2, 0.2, 2.0).finished();
  MatrixXd S = (MatrixXd(4, 2) << 0.1, 0.0, 0.0, 0.2, 0.3, 0.0, 0.0, 0.1).finished();
};

class CareRoutes : public ::testing::TestWithParam<RiccatiMethod> {};

TEST_P(CareRoutes, ScalarEquationMatchesTheClosedForm) {
  // 2 a x - b^2 x^2 / r + q = 0, stabilising root x = (a + sqrt(a^2 + b^2 q / r)) r / b^2.
  for (const auto& [a, b, q, r] : {std::tuple{1.0, 2.0, 3.0, 0.5}, std::tuple{-4.0, 1.0, 1.0, 1.0},
                                   std::tuple{0.0, 1e-3, 1.0, 1.0}, std::tuple{10.0, 5.0, 0.0, 2.0}}) {
    const RiccatiResult res = SolveCare(M1(a), M1(b), M1(q), M1(r), With(GetParam()));
    if (GetParam() == RiccatiMethod::kDoubling && q == 0.0) {
      // The doubling starts from H0 = 0 when Q = 0 and stays at X = 0, which does not
      // stabilise the unobservable unstable mode: it refuses (kAuto falls back).
      EXPECT_EQ(res.status, RiccatiStatus::kNumericalFailure) << res.message;
      EXPECT_NE(res.message.find("does not stabilise"), std::string::npos) << res.message;
      continue;
    }
    ASSERT_TRUE(res.ok()) << res.message;
    const double x = (a + std::sqrt(a * a + b * b * q / r)) * r / (b * b);
    // Forward error within the first-order bound condition * eps (times a safety of 10).
    EXPECT_NEAR((*res.solution)(0, 0), x, 10.0 * res.condition_estimate * 2.2e-16 * x)
        << "a=" << a << " b=" << b;
    EXPECT_NEAR(res.closed_loop_eigenvalues(0).real(), -std::sqrt(a * a + b * b * q / r),
                1e-14 * std::sqrt(a * a + b * b * q / r));
  }
}

TEST_P(CareRoutes, SolutionIsSymmetricStabilisingAndHasARoundingLevelResidual) {
  const Plant p;
  const RiccatiResult r = SolveCare(p.A, p.B, p.Q, p.R, p.S, With(GetParam()));
  ASSERT_TRUE(r.ok()) << r.message;
  const MatrixXd& X = *r.solution;
  EXPECT_TRUE(MatrixNear(X, X.transpose(), 0.0, 0.0));
  EXPECT_LT(r.residual, 1e-15);
  const MatrixXd K = p.R.llt().solve(p.B.transpose() * X + p.S.transpose());
  EXPECT_TRUE(MatrixNear(*r.gain, K, 0.0, 1e-14));
  EXPECT_LT(testing::MaxRealPart(p.A - p.B * K), 0.0);
  EXPECT_NEAR(-r.stability_margin, testing::MaxRealPart(p.A - p.B * K), 1e-13);
  // The reported residual is the library's definition evaluated independently.
  EXPECT_NEAR(CareResidual(p.A, p.B, p.Q, p.R, p.S, MatrixXd(), X).normalized,
              r.normalized_residual_double, 1e-18);
}

TEST_P(CareRoutes, CrossTermEqualsTheEquivalentProblemWithoutIt) {
  // With A^ = A - B R^-1 S' and Q^ = Q - S R^-1 S' the cross term disappears (same X).
  Plant p;
  p.Q += 2.0 * MatrixXd::Identity(4, 4);  // keep Q^ positive definite
  const MatrixXd Ahat = p.A - p.B * p.R.llt().solve(p.S.transpose());
  const MatrixXd Qhat = p.Q - p.S * p.R.llt().solve(p.S.transpose());
  const RiccatiResult with_s = SolveCare(p.A, p.B, p.Q, p.R, p.S, With(GetParam()));
  const RiccatiResult without = SolveCare(Ahat, p.B, Qhat, p.R, With(GetParam()));
  ASSERT_TRUE(with_s.ok() && without.ok());
  EXPECT_TRUE(MatrixNear(*with_s.solution, *without.solution, 0.0, 1e-13));
}

INSTANTIATE_TEST_SUITE_P(Routes, CareRoutes,
                         ::testing::Values(RiccatiMethod::kAuto, RiccatiMethod::kHamiltonianSchur,
                                           RiccatiMethod::kExtendedPencil,
                                           RiccatiMethod::kDoubling),
                         [](const auto& info) {
                           switch (info.param) {
                             case RiccatiMethod::kHamiltonianSchur: return std::string("Hamiltonian");
                             case RiccatiMethod::kExtendedPencil: return std::string("Pencil");
                             case RiccatiMethod::kDoubling: return std::string("Doubling");
                             default: return std::string("Auto");
                           }
                         });

TEST(Care, ConditionEstimateBoundsTheExactOperatorNormFromBelowWithinAFactorOfThree) {
  const Plant p;
  for (auto method :
       {RiccatiMethod::kHamiltonianSchur, RiccatiMethod::kExtendedPencil, RiccatiMethod::kDoubling}) {
    const RiccatiResult r = SolveCare(p.A, p.B, p.Q, p.R, p.S, With(method));
    ASSERT_TRUE(r.ok()) << r.message;
    SCOPED_TRACE(ToString(method));
    testing::ExpectInverseNormEstimateWithinAFactorOfThree(
        r, CareResidual(p.A, p.B, p.Q, p.R, p.S, {}, *r.solution).terms_norm,
        p.A - p.B * *r.gain, false);
  }
}

TEST(Care, DescriptorEqualsTheEquivalentStandardProblem) {
  // With E nonsingular, Y = E'XE solves the CARE of (E^-1 A, E^-1 B): X = E^-T Y E^-1.
  const Plant p;
  const MatrixXd E = (MatrixXd(4, 4) << 2.0, 0.3, 0.0, 0.0, 0.0, 1.0, 0.1, 0.0, 0.2, 0.0, 1.5,
                      0.4, 0.0, 0.0, 0.0, 0.7).finished();
  const MatrixXd Ei = E.inverse();
  const RiccatiResult descriptor = SolveCare(p.A, p.B, p.Q, p.R, p.S, E);
  const RiccatiResult standard = SolveCare(Ei * p.A, Ei * p.B, p.Q, p.R, p.S);
  ASSERT_TRUE(descriptor.ok()) << descriptor.message;
  ASSERT_TRUE(standard.ok()) << standard.message;
  EXPECT_EQ(descriptor.method_used, RiccatiMethod::kExtendedPencil);
  EXPECT_TRUE(MatrixNear(*descriptor.solution, Ei.transpose() * *standard.solution * Ei, 0.0, 1e-13));
  EXPECT_LT(descriptor.residual, 1e-15);
}

TEST(Care, UncontrollableUnstableModeIsReportedAsNotStabilisable) {
  const MatrixXd A = (MatrixXd(2, 2) << 1.0, 0.0, 0.0, -1.0).finished();  // mode +1 ...
  const MatrixXd B = (MatrixXd(2, 1) << 0.0, 1.0).finished();             // ... not actuated
  for (auto method : {RiccatiMethod::kHamiltonianSchur, RiccatiMethod::kExtendedPencil}) {
    const RiccatiResult r = SolveCare(A, B, MatrixXd::Identity(2, 2), M1(1.0), With(method));
    EXPECT_EQ(r.status, RiccatiStatus::kNotStabilisable) << r.message;
    EXPECT_FALSE(r.solution.has_value());
    EXPECT_NE(r.message.find("uncontrollable"), std::string::npos) << r.message;
  }
}

TEST(Care, UnobservableModeOnTheAxisIsReportedAsNotDetectable) {
  // An integrator with no state weight: the Hamiltonian [0 -1; 0 0] has a double eigenvalue 0.
  for (auto method : {RiccatiMethod::kHamiltonianSchur, RiccatiMethod::kExtendedPencil}) {
    const RiccatiResult r = SolveCare(M1(0.0), M1(1.0), M1(0.0), M1(1.0), With(method));
    EXPECT_EQ(r.status, RiccatiStatus::kNotDetectable) << r.message;
    EXPECT_FALSE(r.solution.has_value());
  }
}

TEST(Care, HamiltonianEigenvaluesOnTheImaginaryAxisAreReported) {
  // Laub's H-infinity example (CAREX 2.5 at epsilon = 0): Hamiltonian eigenvalues +-i, double.
  const MatrixXd A = (MatrixXd(2, 2) << 3.0, 1.0, 4.0, 2.0).finished();
  const MatrixXd B = (MatrixXd(2, 1) << 1.0, 1.0).finished();
  const MatrixXd Q = (MatrixXd(2, 2) << -11.0, -5.0, -5.0, -2.0).finished();
  for (auto method : {RiccatiMethod::kHamiltonianSchur, RiccatiMethod::kExtendedPencil}) {
    const RiccatiResult r = SolveCare(A, B, Q, M1(1.0), With(method));
    EXPECT_EQ(r.status, RiccatiStatus::kEigenvaluesOnBoundary) << r.message;
    EXPECT_FALSE(r.solution.has_value());
  }
}

TEST(Care, SingularAndIndefiniteRAreReported) {
  const Plant p;
  const MatrixXd singular = (MatrixXd(2, 2) << 1.0, 1.0, 1.0, 1.0).finished();
  const MatrixXd indefinite = (MatrixXd(2, 2) << 1.0, 0.0, 0.0, -1.0).finished();
  EXPECT_EQ(SolveCare(p.A, p.B, p.Q, singular).status, RiccatiStatus::kSingularR);
  EXPECT_EQ(SolveCare(p.A, p.B, p.Q, MatrixXd::Zero(2, 2)).status, RiccatiStatus::kSingularR);
  EXPECT_EQ(SolveCare(p.A, p.B, p.Q, indefinite).status, RiccatiStatus::kIndefiniteR);
}

TEST(Care, SingularDescriptorIsReported) {
  const Plant p;
  MatrixXd E = MatrixXd::Identity(4, 4);
  E(3, 3) = 0.0;
  const RiccatiResult r = SolveCare(p.A, p.B, p.Q, p.R, MatrixXd(), E);
  EXPECT_EQ(r.status, RiccatiStatus::kSingularE);
  EXPECT_FALSE(r.solution.has_value());
}

TEST(Care, UnverifiedCandidateIsKeptButNotReturnedAsAnAnswer) {
  const Plant p;
  RiccatiOptions o;
  o.residual_tolerance = 1e-300;  // no double-precision X can pass this gate
  const RiccatiResult r = SolveCare(p.A, p.B, p.Q, p.R, o);
  EXPECT_EQ(r.status, RiccatiStatus::kResidualTooLarge);
  EXPECT_FALSE(r.solution.has_value());
  EXPECT_FALSE(r.gain.has_value());
  EXPECT_EQ(r.unverified_candidate.rows(), 4);
  EXPECT_GT(r.residual, 0.0);
}

TEST(Care, NewtonRefinementImprovesAnIllConditionedSolution) {
  // The chain of 21 integrators (CAREX 4.1, condition number near 4e10).
  const int n = 21;
  MatrixXd A = MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1.0;
  MatrixXd B = MatrixXd::Zero(n, 1), Q = MatrixXd::Zero(n, n);
  B(n - 1, 0) = 1.0;
  Q(0, 0) = 1.0;
  RiccatiOptions raw;
  raw.refine = false;
  const RiccatiResult unrefined = SolveCare(A, B, Q, M1(1.0), raw);
  const RiccatiResult refined = SolveCare(A, B, Q, M1(1.0));
  ASSERT_TRUE(refined.ok()) << refined.message;
  EXPECT_GT(refined.iterations, 0);
  EXPECT_LT(refined.residual, 1e-15);
  EXPECT_LT(refined.residual, 1e-3 * unrefined.residual);
  for (std::size_t k = 1; k < refined.residual_history.size(); ++k)
    EXPECT_LT(refined.residual_history[k], refined.residual_history[k - 1]);
  // kAuto tries the doubling first at this size (ADR 0003); here its X stays above the
  // residual a doubling's answer must meet, and the Hamiltonian Schur form replaces it.
  EXPECT_TRUE(refined.fell_back()) << refined.method;
  EXPECT_EQ(refined.routes.front().method, std::string(ToString(RiccatiMethod::kDoubling)));
  EXPECT_EQ(refined.method_used, RiccatiMethod::kHamiltonianSchur);
  // The fallback chain as evidence: the doubling left with its reason, the Schur form answered.
  ASSERT_EQ(refined.routes.size(), 2u);
  EXPECT_EQ(refined.routes.front().outcome, Outcome::kResidualTooLarge);
  EXPECT_FALSE(refined.routes.front().message.empty());
  EXPECT_EQ(refined.routes.back().method, std::string(ToString(RiccatiMethod::kHamiltonianSchur)));
  EXPECT_EQ(refined.routes.back().outcome, Outcome::kOk);
  EXPECT_TRUE(refined.ok());
}

// A dense CARE with uniform entries from std::mt19937 (whose sequence the standard fixes) on
// either side of the doubling's lower threshold (docs/adr/0003-riccati-routes.md): the
// automatic route is the one ADR 0003 records, verified to the same accuracy.
TEST(Care, AutomaticRouteFollowsTheMeasuredCrossover) {
  for (const int n : {10, 19, 20, 40}) {
    const int m = std::max(2, n / 10);
    std::mt19937 gen(20261216);
    auto uniform = [&] { return static_cast<double>(gen()) / 4294967296.0 - 0.5; };
    MatrixXd A(n, n), B(n, m);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) A(i, j) = uniform();
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < n; ++i) B(i, j) = uniform();
    const RiccatiResult r = SolveCare(A, B, MatrixXd::Identity(n, n), MatrixXd::Identity(m, m));
    SCOPED_TRACE("n = " + std::to_string(n));
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_FALSE(r.fell_back()) << r.method;
    EXPECT_EQ(r.method_used, n < 20 ? RiccatiMethod::kHamiltonianSchur : RiccatiMethod::kDoubling)
        << r.method;
    EXPECT_EQ(r.doubling_steps > 0, n >= 20);
    EXPECT_LT(r.residual, 1e-14);
  }
}

TEST(Care, ExplicitHamiltonianRouteWithADescriptorThrows) {
  const Plant p;
  EXPECT_THROW(SolveCare(p.A, p.B, p.Q, p.R, MatrixXd(), MatrixXd::Identity(4, 4),
                         With(RiccatiMethod::kHamiltonianSchur)),
               std::invalid_argument);
  EXPECT_THROW(SolveCare(p.A, p.B, p.Q, p.R, With(RiccatiMethod::kCayleySchur)),
               std::invalid_argument);
  EXPECT_THROW(SolveCare(p.A, p.B, p.Q, p.R, MatrixXd(), MatrixXd::Identity(4, 4),
                         With(RiccatiMethod::kDoubling)),
               std::invalid_argument);
}

TEST(Care, BadInputThrowsNamingTheFunctionAndTheSizes) {
  const Plant p;
  try {
    SolveCare(p.A, MatrixXd::Zero(3, 2), p.Q, p.R);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("SolveCare"), std::string::npos) << what;
    EXPECT_NE(what.find("B must be 4x2, is 3x2"), std::string::npos) << what;
  }
  MatrixXd Q = p.Q;
  Q(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(SolveCare(p.A, p.B, Q, p.R), std::invalid_argument);
  MatrixXd R = p.R;
  R(0, 1) = 0.5;  // asymmetric
  EXPECT_THROW(SolveCare(p.A, p.B, p.Q, R), std::invalid_argument);
  EXPECT_THROW(SolveCare(p.A, p.B, p.Q, p.R, MatrixXd::Zero(4, 3)), std::invalid_argument);
  EXPECT_THROW(SolveCare(MatrixXd(0, 0), MatrixXd(0, 1), MatrixXd(0, 0), M1(1.0)),
               std::invalid_argument);
  RiccatiOptions bad;
  bad.residual_tolerance = -1.0;
  EXPECT_THROW(SolveCare(p.A, p.B, p.Q, p.R, bad), std::invalid_argument);
}

}  // namespace
}  // namespace galata::riccati
