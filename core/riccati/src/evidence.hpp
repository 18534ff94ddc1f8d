#pragma once
// The evidence of a candidate X beside its residual: the condition estimate's operator norm
// (Hager-Higham), the floor of the residual in double precision, and the residual itself,
// evaluated on an exactly rescaled equation where its terms would overflow.
#include <algorithm>

#include <Eigen/Core>

#include "riccati_engine.hpp"
#include "scaled_residual.hpp"

namespace galata::riccati::detail {

// The residual of the equation at X (caller's coordinates), scaled where needed.
ScaledResidual Evaluate(Equation equation, const Coefficients& c, const Eigen::MatrixXd& X,
                        ResidualPrecision precision);

// Hager-Higham estimate of the 1-norm of the linear operator F (with adjoint Fa) on n x n
// matrices (Higham, ACM TOMS 14, 1988; LAPACK DLACN2), cut to three applications: F of the
// uniform matrix, Fa of its sign pattern, and F of the unit matrix that promises most. Both
// inputs of F are rank one, so F is given as F_outer(u, v) = F(u v').
template <typename Outer, typename Adj>
double EstimateOneNorm(Eigen::Index n, const Outer& F_outer, const Adj& Fa) {
  const double N = static_cast<double>(n * n);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
  const Eigen::MatrixXd y = F_outer(ones, ones / N);
  double estimate = y.cwiseAbs().sum();
  if (n == 1) return estimate;
  const Eigen::MatrixXd xi = y.unaryExpr([](double v) { return v >= 0.0 ? 1.0 : -1.0; });
  const Eigen::MatrixXd z = Fa(xi);
  Eigen::Index r = 0, col = 0;
  const double zmax = z.cwiseAbs().maxCoeff(&r, &col);
  if (zmax <= z.sum() / N) return estimate;  // no unit matrix can do better (DLACN2's test)
  return std::max(estimate, F_outer(Eigen::VectorXd::Unit(n, r), Eigen::VectorXd::Unit(n, col))
                               .cwiseAbs()
                               .sum());
}

// The floor of the residual in double precision: perturbing X by half a unit in the last
// place of each entry, in a fixed +-1 pattern, changes the residual by Omega(D) to first
// order (Omega the closed-loop Lyapunov or Stein operator at the gain K). No double-precision
// X can be expected to do better; refinement stops there. Relative to the terms of `residual`
// (evaluated at the same X), in its scaling.
double RepresentabilityFloor(Equation equation, const Coefficients& c, const Eigen::MatrixXd& X,
                             const Eigen::MatrixXd& K, const ScaledResidual& residual);

// terms_norm ||Omega^-1||_1 / ||X||_F for the residual evaluated at X: the first-order relative
// condition estimate, without overflow where the terms are not representable.
double ConditionEstimate(const ScaledResidual& residual, double inverse_norm,
                         const Eigen::MatrixXd& X);

// Reciprocal condition (1-norm estimate) of the matrix the quadratic term inverts.
double InvertedMatrixRcond(Equation equation, const Coefficients& c, const Eigen::MatrixXd& X);

}  // namespace galata::riccati::detail
