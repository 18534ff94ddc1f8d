#pragma once
// The CARE/DARE residual evaluated on an exactly rescaled equation. Where the terms of the
// equation, or the intermediate products that form them, would leave the range of double
// (A = 1e155 gives A'X of about 1e310), X, the coefficients and the equation itself are
// multiplied by powers of two chosen from the exponents of their largest entries, so that the
// terms are of order one; every such product is exact, so the normalized residual is the
// caller's own. Where nothing is at risk nothing is scaled (the same bits as an unscaled
// evaluation).
#include "galata/riccati/residual.hpp"

namespace galata::riccati::detail {

struct ScaledResidual {
  // Of the rescaled equation: residual, residual_norm and terms_norm are those of
  // Res / 2^exponent; normalized is the caller's (scale-invariant).
  RiccatiResidual value;
  int exponent = 0;    // Res = 2^exponent value.residual
  int x_exponent = 0;  // evaluated at X / 2^x_exponent (an even exponent)
  int a_exponent = 0;  // ... with A / 2^a_exponent (and E / 2^a_exponent for the DARE)
};

// S is n x m (zero when absent), E is n x n (the identity when has_e is false). No checks.
ScaledResidual ScaledCareResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                  const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                  const Eigen::MatrixXd& S, const Eigen::MatrixXd& E, bool has_e,
                                  const Eigen::MatrixXd& X, ResidualPrecision precision);
ScaledResidual ScaledDareResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                  const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                  const Eigen::MatrixXd& S, const Eigen::MatrixXd& E, bool has_e,
                                  const Eigen::MatrixXd& X, ResidualPrecision precision);

// In the caller's units: residual and its norms times 2^exponent. They overflow to infinity
// where the terms are not representable in double; normalized never does.
RiccatiResidual ToCallerUnits(const ScaledResidual& r);

}  // namespace galata::riccati::detail
