#include "evidence.hpp"

#include <cmath>
#include <limits>

#include "galata/lapack/lapack.hpp"
#include "power_of_two.hpp"

namespace galata::riccati::detail {

namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();
}  // namespace

ScaledResidual Evaluate(Equation equation, const Coefficients& c, const Eigen::MatrixXd& X,
                        ResidualPrecision precision) {
  return equation == Equation::kCare
             ? ScaledCareResidual(c.A, c.B, c.Q, c.R, c.S, c.E, c.has_e, X, precision)
             : ScaledDareResidual(c.A, c.B, c.Q, c.R, c.S, c.E, c.has_e, X, precision);
}

double RepresentabilityFloor(Equation equation, const Coefficients& c, const Eigen::MatrixXd& X,
                             const Eigen::MatrixXd& K, const ScaledResidual& residual) {
  const double terms_norm = residual.value.terms_norm;
  if (!(terms_norm > 0.0)) return 0.0;
  // In the residual's scaling: D / xi and A_c / alpha (E / alpha for the DARE), so that
  // Omega(D) comes out divided by 2^exponent like the terms.
  const int xe = residual.x_exponent, ae = residual.a_exponent;
  const bool scaled = residual.exponent != 0 || xe != 0 || ae != 0;
  const Eigen::Index n = X.rows();
  Eigen::MatrixXd D(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j; i < n; ++i) {
      const unsigned long h = static_cast<unsigned long>((i + 1) * (j + 1)) * 2654435761UL;
      const double sign = ((h >> 7) & 1UL) ? 1.0 : -1.0;
      const double x = scaled ? std::ldexp(X(i, j), -xe) : X(i, j);
      D(i, j) = D(j, i) = sign * 0.5 * kEps * std::abs(x);
    }
  Eigen::MatrixXd Ac = c.A - c.B * K;
  if (scaled) Ac = Ldexp(Ac, -ae);
  Eigen::MatrixXd change;
  if (equation == Equation::kCare) {
    const Eigen::MatrixXd T = Ac.transpose() * (c.has_e ? Eigen::MatrixXd(D * c.E) : D);
    change = T + T.transpose();
  } else if (c.has_e) {
    const Eigen::MatrixXd E = scaled ? Ldexp(c.E, -ae) : c.E;
    change = Ac.transpose() * D * Ac - E.transpose() * D * E;
  } else {
    change = Ac.transpose() * D * Ac - (scaled ? Ldexp(D, -2 * ae) : D);
  }
  return change.norm() / terms_norm;
}

double ConditionEstimate(const ScaledResidual& residual, double inverse_norm,
                         const Eigen::MatrixXd& X) {
  if (residual.exponent == 0 && residual.x_exponent == 0) {
    const double x_norm = SafeNorm(X);
    return x_norm > 0.0 ? residual.value.terms_norm * inverse_norm / x_norm
                        : std::numeric_limits<double>::quiet_NaN();
  }
  // terms_norm = 2^exponent value.terms_norm and ||X|| = 2^x_exponent ||X / 2^x_exponent||.
  const double x_norm = SafeNorm(Ldexp(X, -residual.x_exponent));
  if (!(x_norm > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return std::ldexp(residual.value.terms_norm / x_norm * inverse_norm,
                    residual.exponent - residual.x_exponent);
}

double InvertedMatrixRcond(Equation equation, const Coefficients& c, const Eigen::MatrixXd& X) {
  Eigen::MatrixXd M = c.R;
  if (equation == Equation::kDare) M += c.B.transpose() * X * c.B;
  M = 0.5 * (M + M.transpose()).eval();
  return lapack::ReciprocalCondition(M);
}

}  // namespace galata::riccati::detail
