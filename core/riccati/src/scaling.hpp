#pragma once
// Exact (power-of-two) scaling of a CARE/DARE: states x = D x~, inputs u = T u~, solution
// X = sigma D^-1 X~ D^-1 and, for the CARE only, time t = alpha t~ (the equation divided by
// alpha). The scaled coefficients are
//   A~ = D^-1 A D / alpha, E~ = D^-1 E D, B~ = D^-1 B T, Q~ = D Q D / (sigma alpha),
//   R~ = alpha T R T / sigma, S~ = D S T / sigma,
// and the scaled residual is D Res D / (sigma alpha) exactly (powers of two commute with
// rounding). D balances the rows and columns of the Hamiltonian [A G; Q -A'] while keeping
// its structure (Benner, "Symplectic balancing of Hamiltonian matrices", SIAM J. Sci. Comput.
// 22, 2001), T makes diag(R~) about one, sigma makes ||G~||_F = ||Q~||_F, and alpha brings
// the largest entry of the scaled Hamiltonian near one when it lies outside [2^-200, 2^200]
// (A = 1e155, R = 1e-300: ADR 0003). The DARE has no time scaling (alpha = 1).
#include <Eigen/Core>

#include "riccati_engine.hpp"

namespace galata::riccati::detail {

struct Scaling {
  Eigen::VectorXd d, t;  // all ones when not scaling
  double sigma = 1.0;
  double alpha = 1.0;
  Eigen::VectorXi d_exponent;  // d = 2^d_exponent
  int sigma_exponent = 0, alpha_exponent = 0;

  Coefficients Apply(const Coefficients& c) const;
  Eigen::MatrixXd SolutionToOriginal(const Eigen::MatrixXd& X_scaled) const;
  // D Res D / (sigma alpha) for Res = 2^exponent residual, entry by entry in exponents (no
  // intermediate overflow).
  Eigen::MatrixXd ResidualToScaled(const Eigen::MatrixXd& residual, int exponent = 0) const;
  Eigen::MatrixXd ToScaledCongruence(const Eigen::MatrixXd& M) const;    // D M D
  Eigen::MatrixXd FromScaledCongruence(const Eigen::MatrixXd& M) const;  // D^-1 M D^-1
};

Scaling IdentityScaling(Eigen::Index n, Eigen::Index m);
Scaling ComputeScaling(Equation equation, const Coefficients& c);

}  // namespace galata::riccati::detail
