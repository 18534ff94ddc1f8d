#pragma once
// The residual of a CARE or DARE at a given X, and the normalized residual used as the
// acceptance measure: ||Res||_F divided by the sum of the Frobenius norms of the terms.
//   CARE: A'XE + E'XA - (E'XB + S) R^-1 (B'XE + S') + Q
//   DARE: A'XA - E'XE - (A'XB + S) (R + B'XB)^-1 (B'XA + S') + Q
// S may be empty (zero) and E may be empty (identity). Where the terms would overflow or
// underflow (A = 1e155 makes A'X about 1e310), the equation is evaluated in exactly
// (power-of-two) rescaled units: `normalized` is still the caller's, while residual,
// residual_norm and terms_norm, in the caller's units, are infinite where not representable.
#include <limits>

#include <Eigen/Core>

namespace galata::riccati {

// kExtended evaluates in long double (64-bit significand on x86-64): it shows the residual of
// the double-precision X itself where double arithmetic cannot (e.g. a nearly singular R,
// whose inverse amplifies the rounding of the evaluation by cond(R)).
enum class ResidualPrecision { kDouble, kExtended };
const char* ToString(ResidualPrecision precision);

struct RiccatiResidual {
  Eigen::MatrixXd residual;  // empty when the inverted matrix is singular
  double residual_norm = std::numeric_limits<double>::infinity();  // ||Res||_F
  double terms_norm = 0.0;   // sum of the Frobenius norms of the four terms
  double normalized = std::numeric_limits<double>::infinity();     // residual_norm / terms_norm
  ResidualPrecision precision = ResidualPrecision::kDouble;
};

RiccatiResidual CareResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                             const Eigen::MatrixXd& S, const Eigen::MatrixXd& E,
                             const Eigen::MatrixXd& X,
                             ResidualPrecision precision = ResidualPrecision::kDouble);
RiccatiResidual DareResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                             const Eigen::MatrixXd& S, const Eigen::MatrixXd& E,
                             const Eigen::MatrixXd& X,
                             ResidualPrecision precision = ResidualPrecision::kDouble);

}  // namespace galata::riccati
