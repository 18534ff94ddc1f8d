#include "galata/riccati/dare.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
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

// A sampled plant with an unstable mode, a complex pair and a cross term.
struct Plant {
  MatrixXd A = (MatrixXd(4, 4) << 0.9, 0.3, 0.0, 0.0, -0.3, 0.9, 0.1, 0.0, 0.0, 0.0, 1.2, 0.5,
                0.05, 0.0, 0.0, 0.4).finished();
  MatrixXd B = (MatrixXd(4, 2) << 0.0, 0.1, 1.0, 0.0, 0.0, 0.5, 0.3, 1.0).finished();
  MatrixXd Q = (MatrixXd(4, 4) << 2.0, 0.1, 0.0, 0.0, 0.1, 1.0, 0.0, 0.2, 0.0, 0.0, 3.0, 0.0,
                0.0, 0.2, 0.0, 1.0).finished();
  MatrixXd R = (MatrixXd(2, 2) << 1.0, 0.2, 0.2, 2.0).finished();
  MatrixXd S = (MatrixXd(4, 2) << 0.1, 0.0, 0.0, 0.2, 0.3, 0.0, 0.0, 0.1).finished();
};

class DareRoutes : public ::testing::TestWithParam<RiccatiMethod> {};

TEST_P(DareRoutes, ScalarEquationMatchesTheClosedForm) {
  // a^2 x - x - a^2 b^2 x^2 / (r + b^2 x) + q = 0, i.e. b^2 x^2 - T x - q r = 0 with
  // T = r (a^2 - 1) + q b^2, stabilising root x = (T + sqrt(T^2 + 4 b^2 q r)) / (2 b^2).
  for (const auto& [a, b, q, r] : {std::tuple{0.5, 1.0, 1.0, 1.0}, std::tuple{2.0, 0.5, 3.0, 0.1},
                                   std::tuple{-1.5, 2.0, 0.5, 4.0}, std::tuple{1.0, 1.0, 1.0, 1.0}}) {
    const RiccatiResult res = SolveDare(M1(a), M1(b), M1(q), M1(r), With(GetParam()));
    ASSERT_TRUE(res.ok()) << res.message;
    const double t = r * (a * a - 1.0) + q * b * b;
    const double x = (t + std::sqrt(t * t + 4.0 * b * b * q * r)) / (2.0 * b * b);
    EXPECT_NEAR((*res.solution)(0, 0), x, 10.0 * res.condition_estimate * 2.2e-16 * x) << "a=" << a;
    EXPECT_NEAR(res.closed_loop_eigenvalues(0).real(), a - b * (a * b * x / (r + b * b * x)), 1e-15);
  }
}

TEST_P(DareRoutes, SolutionIsSymmetricStabilisingAndHasARoundingLevelResidual) {
  const Plant p;
  const RiccatiResult r = SolveDare(p.A, p.B, p.Q, p.R, p.S, With(GetParam()));
  ASSERT_TRUE(r.ok()) << r.message;
  const MatrixXd& X = *r.solution;
  EXPECT_TRUE(MatrixNear(X, X.transpose(), 0.0, 0.0));
  EXPECT_LT(r.residual, 1e-15);
  const MatrixXd K = (p.R + p.B.transpose() * X * p.B)
                         .llt()
                         .solve(p.B.transpose() * X * p.A + p.S.transpose());
  EXPECT_TRUE(MatrixNear(*r.gain, K, 0.0, 1e-14));
  EXPECT_LT(testing::SpectralRadius(p.A - p.B * K), 1.0);
  EXPECT_NEAR(1.0 - r.stability_margin, testing::SpectralRadius(p.A - p.B * K), 1e-13);
}

TEST_P(DareRoutes, CrossTermEqualsTheEquivalentProblemWithoutIt) {
  Plant p;
  p.Q += 2.0 * MatrixXd::Identity(4, 4);
  const MatrixXd Ahat = p.A - p.B * p.R.llt().solve(p.S.transpose());
  const MatrixXd Qhat = p.Q - p.S * p.R.llt().solve(p.S.transpose());
  const RiccatiResult with_s = SolveDare(p.A, p.B, p.Q, p.R, p.S, With(GetParam()));
  const RiccatiResult without = SolveDare(Ahat, p.B, Qhat, p.R, With(GetParam()));
  ASSERT_TRUE(with_s.ok() && without.ok());
  EXPECT_TRUE(MatrixNear(*with_s.solution, *without.solution, 0.0, 1e-13));
}

TEST_P(DareRoutes, ZeroStateMatrixGivesXEqualToQ) {
  // With A = 0 the equation reads X = Q: K = 0 and every closed-loop pole is at z = 0. The
  // reversed pencil QZ sees those stable eigenvalues as mu = 1/z = infinity (beta = 0).
  const MatrixXd A = MatrixXd::Zero(3, 3);
  const MatrixXd B = (MatrixXd(3, 2) << 1.0, 0.0, 0.5, 2.0, 0.0, 1.0).finished();
  const MatrixXd Q = (MatrixXd(3, 3) << 2.0, 0.3, 0.0, 0.3, 1.0, 0.1, 0.0, 0.1, 4.0).finished();
  const RiccatiResult r = SolveDare(A, B, Q, MatrixXd::Identity(2, 2), With(GetParam()));
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(MatrixNear(*r.solution, Q, 0.0, 1e-15));
  EXPECT_TRUE(MatrixNear(*r.gain, MatrixXd::Zero(2, 3), 1e-15, 0.0));
  EXPECT_LT(r.closed_loop_eigenvalues.cwiseAbs().maxCoeff(), 1e-15);
}

INSTANTIATE_TEST_SUITE_P(Routes, DareRoutes,
                         ::testing::Values(RiccatiMethod::kAuto, RiccatiMethod::kCayleySchur,
                                           RiccatiMethod::kExtendedPencil,
                                           RiccatiMethod::kDoubling),
                         [](const auto& info) {
                           switch (info.param) {
                             case RiccatiMethod::kCayleySchur: return std::string("Cayley");
                             case RiccatiMethod::kExtendedPencil: return std::string("Pencil");
                             case RiccatiMethod::kDoubling: return std::string("Doubling");
                             default: return std::string("Auto");
                           }
                         });

TEST(Dare, ConditionEstimateBoundsTheExactOperatorNormFromBelowWithinAFactorOfThree) {
  const Plant p;
  for (auto method :
       {RiccatiMethod::kCayleySchur, RiccatiMethod::kExtendedPencil, RiccatiMethod::kDoubling}) {
    const RiccatiResult r = SolveDare(p.A, p.B, p.Q, p.R, p.S, With(method));
    ASSERT_TRUE(r.ok()) << r.message;
    SCOPED_TRACE(ToString(method));
    testing::ExpectInverseNormEstimateWithinAFactorOfThree(
        r, DareResidual(p.A, p.B, p.Q, p.R, p.S, {}, *r.solution).terms_norm,
        p.A - p.B * *r.gain, true);
  }
}

// A dense DARE with uniform entries from std::mt19937 (whose sequence the standard fixes), A
// scaled to spectral radius 1.2; the last `uncontrollable` states form a block at z = 1 that B
// does not reach (B's rows zero there), with no stabilising solution then.
struct DenseDare {
  MatrixXd A, B, Q, R;
};
DenseDare MakeDenseDare(int n, int m, int uncontrollable = 0) {
  std::mt19937 gen(20261216);
  auto uniform = [&] { return static_cast<double>(gen()) / 4294967296.0 - 0.5; };
  const int k = n - uncontrollable;
  DenseDare d{MatrixXd::Zero(n, n), MatrixXd::Zero(n, m), MatrixXd::Identity(n, n),
              MatrixXd::Identity(m, m)};
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i) d.A(i, j) = uniform();
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < k; ++i) d.B(i, j) = uniform();
  d.A.topLeftCorner(k, k) *= 1.2 / testing::SpectralRadius(d.A.topLeftCorner(k, k));
  for (int i = k; i < n; ++i) d.A(i, i) = 1.0;
  return d;
}

// The automatic route on either side of each threshold of docs/adr/0003-riccati-routes.md,
// with R singular where the doubling must not apply. All verified to the same accuracy.
TEST(Dare, AutomaticRouteFollowsTheMeasuredCrossovers) {
  struct Case {
    int n;
    bool singular_r;
    RiccatiMethod expected;
  };
  for (const Case& k : {Case{10, false, RiccatiMethod::kExtendedPencil},
                        Case{19, false, RiccatiMethod::kExtendedPencil},
                        Case{20, false, RiccatiMethod::kDoubling},
                        Case{60, false, RiccatiMethod::kDoubling},
                        Case{201, false, RiccatiMethod::kCayleySchur},
                        Case{30, true, RiccatiMethod::kExtendedPencil},
                        Case{60, true, RiccatiMethod::kCayleySchur}}) {
    const int m = std::max(2, k.n / 10);
    DenseDare d = MakeDenseDare(k.n, m);
    if (k.singular_r) d.R(0, 0) = 0.0;  // R + B'XB stays positive definite
    const RiccatiResult r = SolveDare(d.A, d.B, d.Q, d.R);
    SCOPED_TRACE("n = " + std::to_string(k.n) + (k.singular_r ? ", R singular" : ""));
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_FALSE(r.fell_back()) << r.method;
    EXPECT_EQ(r.method_used, k.expected) << r.method;
    EXPECT_LT(r.residual, 1e-14);
  }
}

TEST(Dare, DoublingAgreesWithThePencilQzWithACrossTerm) {
  const int n = 30, m = 4;
  DenseDare d = MakeDenseDare(n, m);
  MatrixXd S = MatrixXd::Zero(n, m);
  for (int j = 0; j < m; ++j) S(j, j) = 0.3;  // Q - S R^-1 S' = diag(0.91, ...) stays definite
  const RiccatiResult dbl = SolveDare(d.A, d.B, d.Q, d.R, S, With(RiccatiMethod::kDoubling));
  const RiccatiResult qz = SolveDare(d.A, d.B, d.Q, d.R, S, With(RiccatiMethod::kExtendedPencil));
  ASSERT_TRUE(dbl.ok()) << dbl.message;
  ASSERT_TRUE(qz.ok()) << qz.message;
  EXPECT_GT(dbl.doubling_steps, 0);
  EXPECT_LE(dbl.doubling_steps, 30);
  EXPECT_EQ(qz.doubling_steps, 0);
  EXPECT_EQ(dbl.subspace_rcond, 1.0);  // the basis [I; X]
  EXPECT_LT(dbl.residual, 1e-14);
  // Both within their first-order forward errors (condition x residual) of the true X.
  const double allowed = 10.0 * (dbl.condition_estimate * dbl.residual +
                                 qz.condition_estimate * qz.residual) + 1e-15;
  EXPECT_TRUE(MatrixNear(*dbl.solution, *qz.solution, 0.0, allowed));
  EXPECT_NEAR(dbl.stability_margin, qz.stability_margin, 1e-12);
}

TEST(Dare, DoublingThatCannotConvergeFallsBackAndTheModeIsDiagnosed) {
  // A mode at z = 1 that B does not reach: the pencil has a pair on the unit circle, the
  // doubling's H grows without bound there, and after 30 steps kAuto hands the problem to the
  // pencil QZ, whose diagnosis names the mode.
  const DenseDare d = MakeDenseDare(24, 3, 1);
  const RiccatiResult r = SolveDare(d.A, d.B, d.Q, d.R);
  EXPECT_EQ(r.status, RiccatiStatus::kNotStabilisable) << r.message;
  EXPECT_FALSE(r.solution.has_value());
  EXPECT_TRUE(r.fell_back());
  EXPECT_EQ(r.routes.front().method, std::string(ToString(RiccatiMethod::kDoubling)));
  EXPECT_NE(r.method.find("did not converge in 30 steps"), std::string::npos) << r.method;
  // Chosen explicitly, the doubling refuses by itself, without a diagnosis of its own (a
  // slow doubling is no proof of a mode on the boundary: CAREX 2.8 has a solution).
  const RiccatiResult alone = SolveDare(d.A, d.B, d.Q, d.R, With(RiccatiMethod::kDoubling));
  EXPECT_EQ(alone.status, RiccatiStatus::kNumericalFailure) << alone.message;
  EXPECT_NE(alone.message.find("did not converge in 30 steps"), std::string::npos) << alone.message;
  EXPECT_FALSE(alone.solution.has_value());
}

TEST(Dare, DoublingRefusesOutsideItsDomainAndNamesWhy) {
  const Plant p;
  struct Case {
    MatrixXd Q, R;
    const char* why;
  };
  MatrixXd singular_r = p.R;
  singular_r(1, 1) = singular_r(1, 0) * singular_r(0, 1);  // det = 0
  MatrixXd indefinite_q = p.Q;
  indefinite_q(2, 2) = -1.0;
  for (const Case& k : {Case{p.Q, singular_r, "R is not positive definite"},
                        Case{indefinite_q, p.R, "Q - S R^-1 S' is indefinite"}}) {
    const RiccatiResult r = SolveDare(p.A, p.B, k.Q, k.R, With(RiccatiMethod::kDoubling));
    EXPECT_EQ(r.status, RiccatiStatus::kNumericalFailure) << r.message;
    EXPECT_FALSE(r.solution.has_value());
    EXPECT_NE(r.message.find(k.why), std::string::npos) << r.message;
  }
  EXPECT_THROW(SolveDare(p.A, p.B, p.Q, p.R, p.S, MatrixXd::Identity(4, 4),
                         With(RiccatiMethod::kDoubling)),
               std::invalid_argument);
}

TEST(Dare, SingularRIsAcceptedWhenRPlusBXBIsNot) {
  // Van Dooren's example (DAREX 1.1): R = 0, X = I, R + B'XB = 1.
  const MatrixXd A = (MatrixXd(2, 2) << 2.0, -1.0, 1.0, 0.0).finished();
  const MatrixXd B = (MatrixXd(2, 1) << 1.0, 0.0).finished();
  const MatrixXd Q = (MatrixXd(2, 2) << 0.0, 0.0, 0.0, 1.0).finished();
  const RiccatiResult r = SolveDare(A, B, Q, M1(0.0));
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(MatrixNear(*r.solution, MatrixXd::Identity(2, 2), 1e-15, 0.0));
}

TEST(Dare, DescriptorEqualsTheEquivalentStandardProblem) {
  // With E nonsingular, Y = E'XE solves the DARE of (A E^-1 ... ): substituting x = E^-1 z,
  // A'XA - E'XE = 0 becomes the standard DARE of (A E^-1, B) in X with Q, S in z-coordinates.
  const Plant p;
  const MatrixXd E = (MatrixXd(4, 4) << 2.0, 0.3, 0.0, 0.0, 0.0, 1.0, 0.1, 0.0, 0.2, 0.0, 1.5,
                      0.4, 0.0, 0.0, 0.0, 0.7).finished();
  const MatrixXd Ei = E.inverse();
  const RiccatiResult descriptor = SolveDare(p.A, p.B, p.Q, p.R, p.S, E);
  const RiccatiResult standard =
      SolveDare(p.A * Ei, p.B, Ei.transpose() * p.Q * Ei, p.R, Ei.transpose() * p.S);
  ASSERT_TRUE(descriptor.ok()) << descriptor.message;
  ASSERT_TRUE(standard.ok()) << standard.message;
  EXPECT_TRUE(MatrixNear(*descriptor.solution, *standard.solution, 0.0, 1e-13));
  EXPECT_LT(descriptor.residual, 1e-15);
}

TEST(Dare, UncontrollableUnstableModeIsReportedAsNotStabilisable) {
  const MatrixXd A = (MatrixXd(2, 2) << 2.0, 0.0, 0.0, 0.5).finished();
  const MatrixXd B = (MatrixXd(2, 1) << 0.0, 1.0).finished();
  const RiccatiResult r = SolveDare(A, B, MatrixXd::Identity(2, 2), M1(1.0));
  EXPECT_EQ(r.status, RiccatiStatus::kNotStabilisable) << r.message;
  EXPECT_FALSE(r.solution.has_value());
}

TEST(Dare, UnobservableModesOnTheUnitCircleAreReportedAsNotDetectable) {
  // A rotation (eigenvalues +-i on the unit circle) with no state weight.
  const MatrixXd A = (MatrixXd(2, 2) << 0.0, 1.0, -1.0, 0.0).finished();
  const MatrixXd B = (MatrixXd(2, 1) << 0.0, 1.0).finished();
  const RiccatiResult r = SolveDare(A, B, MatrixXd::Zero(2, 2), M1(1.0));
  EXPECT_EQ(r.status, RiccatiStatus::kNotDetectable) << r.message;
  EXPECT_FALSE(r.solution.has_value());
}

TEST(Dare, SymplecticEigenvaluesOnTheUnitCircleAreReported) {
  // Scalar DARE b^2 x^2 - T x - q r = 0 with T = r (a^2 - 1) + q b^2: for a = 0.5, b = r = 1,
  // q = -1 the discriminant T^2 + 4 b^2 q r = 3.0625 - 4 < 0, so no real solution exists and
  // the symplectic pencil's eigenvalues lie on the unit circle.
  for (auto method : {RiccatiMethod::kAuto, RiccatiMethod::kCayleySchur, RiccatiMethod::kExtendedPencil}) {
    const RiccatiResult r = SolveDare(M1(0.5), M1(1.0), M1(-1.0), M1(1.0), With(method));
    EXPECT_EQ(r.status, RiccatiStatus::kEigenvaluesOnBoundary) << r.message;
    EXPECT_FALSE(r.solution.has_value());
    EXPECT_TRUE(r.message.find("unit circle") != std::string::npos ||
                r.message.find("imaginary axis") != std::string::npos)
        << r.message;
  }
}

TEST(Dare, SingularRPlusBXBAtTheSolutionIsNotAnAnswer) {
  // Q = 0, R = 0: X = 0 solves the equation but R + B'XB = 0 cannot be inverted.
  const RiccatiResult r = SolveDare(M1(0.5), M1(1.0), M1(0.0), M1(0.0));
  EXPECT_FALSE(r.ok()) << r.message;
  EXPECT_FALSE(r.solution.has_value());
}

TEST(Dare, BadInputThrowsNamingTheFunctionAndTheSizes) {
  const Plant p;
  try {
    SolveDare(p.A, p.B, p.Q, MatrixXd::Identity(3, 3));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("SolveDare"), std::string::npos) << what;
    EXPECT_NE(what.find("R must be 2x2, is 3x3"), std::string::npos) << what;
  }
  EXPECT_THROW(SolveDare(p.A, p.B, p.Q, p.R, With(RiccatiMethod::kHamiltonianSchur)),
               std::invalid_argument);
}

}  // namespace
}  // namespace galata::riccati
