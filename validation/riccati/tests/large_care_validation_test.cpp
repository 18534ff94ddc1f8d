// Issue 17, item 10: large, badly conditioned CAREs (MakeWeaklyControllableCare: ||X|| about
// 1e13, stabilisable and detectable by construction). The 150-state problem has a stabilising
// solution and must be solved; where no double-precision X meets the tolerance, the refusal
// says what is known, with the figures, after one subspace step (no second factorization).
#include <cmath>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "galata/riccati/care.hpp"
#include "galata/riccati/residual.hpp"
#include "galata/riccati_collections/weakly_controllable.hpp"

namespace galata::riccati {
namespace {

using Eigen::MatrixXd;

WeaklyControllableCare Problem(int states, double weak_gain = WeaklyControllableOptions{}.weak_gain) {
  WeaklyControllableOptions o;
  o.states = states;
  o.weak_gain = weak_gain;
  return MakeWeaklyControllableCare(o);
}

// -max Re of the eigenvalues of A - B R^-1 B'X, by Eigen (not the solver's LAPACK path).
double IndependentMargin(const WeaklyControllableCare& g, const MatrixXd& X) {
  const MatrixXd K = g.R.llt().solve(g.B.transpose() * X);
  return -Eigen::EigenSolver<MatrixXd>(g.A - g.B * K, false).eigenvalues().real().maxCoeff();
}

void ExpectNoUncertifiedRefusal(const RiccatiResult& r) {
  EXPECT_NE(r.status, RiccatiStatus::kNoStabilisingSolution) << r.message;
  EXPECT_NE(r.status, RiccatiStatus::kNotStabilisable) << r.message;
  EXPECT_NE(r.status, RiccatiStatus::kNotDetectable) << r.message;
  EXPECT_NE(r.status, RiccatiStatus::kEigenvaluesOnBoundary) << r.message;
}

TEST(LargeCare, SolvesTheBadlyConditioned150StateProblem) {
  // Refused before as "no stabilising solution" (the basis U1 had rcond 5e-15, below 1e-14).
  const WeaklyControllableCare g = Problem(150);
  const RiccatiResult r = SolveCare(g.A, g.B, g.Q, g.R);
  ASSERT_TRUE(r.ok()) << ToString(r.status) << ": " << r.message << " [" << r.method << "]";
  const MatrixXd& X = *r.solution;
  EXPECT_GT(X.norm(), 1e12);  // the hard problem it is meant to be
  EXPECT_LT(X.norm(), 1e14);
  EXPECT_LE(r.residual, r.tolerance);
  EXPECT_EQ(X, X.transpose());
  EXPECT_GT(r.stability_margin, 0.0);
  EXPECT_GT(IndependentMargin(g, X), 0.0);
  // The residual is the library's definition evaluated independently.
  EXPECT_NEAR(CareResidual(g.A, g.B, g.Q, g.R, {}, {}, X, ResidualPrecision::kExtended).normalized,
              r.residual, 1e-3 * r.residual);
  EXPECT_TRUE(std::isfinite(r.condition_estimate));
  EXPECT_GT(r.condition_estimate, 1.0);
}

TEST(LargeCare, ConditionEstimateOfThe150StateProblemDoesNotUnderstateItsSensitivity) {
  // First order, ||dX|| / ||X|| <= condition * (relative change of the data). A relative
  // change of 1e-8 in every entry of A moves X by about 1.5e-3 (measured): an estimate below
  // 1.5e4 would understate it (the chord factor of the ill-conditioned basis gave such
  // numbers). The estimate, 3e14, is the unstructured bound; it is not tight here.
  const WeaklyControllableCare g = Problem(150);
  const RiccatiResult x = SolveCare(g.A, g.B, g.Q, g.R);
  ASSERT_TRUE(x.ok()) << x.message;
  const double delta = 1e-8;
  const RiccatiResult y = SolveCare(g.A * (1.0 + delta), g.B, g.Q, g.R);
  // The perturbed problem sits at the same floor: its stabilising candidate is what counts.
  ASSERT_GT(y.stability_margin, 0.0) << y.message;
  const double change = (y.unverified_candidate - *x.solution).norm() / x.solution->norm();
  EXPECT_GT(change, 0.0);
  EXPECT_LE(change, 10.0 * x.condition_estimate * delta);
}

TEST(LargeCare, RefusesThe300StateProblemAtTheDoublePrecisionFloorWithTheFigures) {
  // Refused before as "not stabilisable" (a PBH tolerance of 1e-8 ||[A E B]||_F, far above
  // rounding) after a second factorization (the pencil QZ). The refinement reaches the floor
  // of a double-precision X, which lies above the tolerance: the stabilising candidate is
  // reported with its residual, the tolerance, the floor and the condition estimate.
  const WeaklyControllableCare g = Problem(300);
  const RiccatiResult r = SolveCare(g.A, g.B, g.Q, g.R);
  ASSERT_FALSE(r.ok()) << r.message;
  EXPECT_FALSE(r.solution.has_value());
  ExpectNoUncertifiedRefusal(r);
  EXPECT_EQ(r.status, RiccatiStatus::kResidualTooLarge) << r.message;
  EXPECT_NE(r.message.find("not found to the required accuracy"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("tolerance 1e-10"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("condition estimate"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("floor of a double-precision X"), std::string::npos) << r.message;
  EXPECT_GT(r.residual, r.tolerance);
  EXPECT_LE(r.residual, 10.0 * r.residual_floor_estimate);
  EXPECT_TRUE(std::isfinite(r.condition_estimate));
  EXPECT_GT(r.stability_margin, 0.0);
  // One subspace step: the Hamiltonian Schur form, no pencil QZ after it.
  EXPECT_EQ(r.method_used, RiccatiMethod::kHamiltonianSchur) << r.method;
  EXPECT_FALSE(r.fell_back()) << r.method;
}

TEST(LargeCare, CandidateThatDoesNotStabiliseIsRefusedWithoutRefinementOrRetry) {
  // epsilon = 3e-7: ||X|| about 1e15 and rcond(U1) about 4e-17. The subspace's candidate does
  // not stabilise, from which Kleinman's iteration is not promised to converge: refused on
  // its figures, and the weak mode is named but not called uncontrollable (it is 1e-9 of
  // ||[A E]|| from it, far above rounding). Before: "not stabilisable" after the pencil QZ.
  const WeaklyControllableCare g = Problem(150, 3e-7);
  const RiccatiResult r = SolveCare(g.A, g.B, g.Q, g.R);
  EXPECT_EQ(r.status, RiccatiStatus::kNotFoundToAccuracy) << r.message;
  EXPECT_STREQ(ToString(r.status), "not found to the required accuracy");
  ExpectNoUncertifiedRefusal(r);
  EXPECT_FALSE(r.solution.has_value());
  EXPECT_NE(r.message.find("does not stabilise"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("tolerance 1e-10"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("not shown unstabilisable"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("inf"), std::string::npos) << r.message;
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.method_used, RiccatiMethod::kHamiltonianSchur) << r.method;
  EXPECT_EQ(r.method.find("pencil QZ"), std::string::npos) << r.method;
}

}  // namespace
}  // namespace galata::riccati
