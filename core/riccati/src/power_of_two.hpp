#pragma once
// Exact power-of-two arithmetic for scaling decisions: multiplying by 2^k commutes with
// rounding (barring overflow and underflow), so a scaled problem is the same problem in other
// units, and a norm or a tolerance computed after such a scaling is finite whenever the
// quantity it measures is representable at all.
#include <algorithm>
#include <climits>
#include <cmath>

#include <Eigen/Core>

namespace galata::riccati::detail {

// floor(log2 |x|) for finite nonzero x; INT_MIN for 0 or non-finite x (no magnitude).
inline int Log2Magnitude(double x) {
  return (x != 0.0 && std::isfinite(x)) ? std::ilogb(x) : INT_MIN;
}

// The exponent of the largest entry of M (INT_MIN for a zero or empty matrix).
inline int Log2MaxAbs(const Eigen::MatrixXd& M) {
  return M.size() == 0 ? INT_MIN : Log2Magnitude(M.cwiseAbs().maxCoeff());
}

// round(log2 x) for finite positive x, clamped to [-1000, 1000]; 0 otherwise.
inline int NearestLog2(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) return 0;
  return static_cast<int>(std::clamp(std::lround(std::log2(x)), -1000L, 1000L));
}

// The power of two nearest to x in the logarithm; 1 for non-positive or non-finite x.
inline double NearestPowerOfTwo(double x) { return std::ldexp(1.0, NearestLog2(x)); }

// ||M||_F without overflow or harmful underflow. Eigen's norm() squares the entries; it is used
// as is (same bits as before) while the largest entry lies in [2^-450, 2^450], and on M / 2^k
// otherwise, k the exponent of the largest entry.
inline double SafeNorm(const Eigen::MatrixXd& M) {
  if (M.size() == 0) return 0.0;
  const double big = M.cwiseAbs().maxCoeff();
  if (big == 0.0 || !std::isfinite(big)) return big;
  const int k = std::ilogb(big);
  if (k >= -450 && k <= 450) return M.norm();
  return std::ldexp(M.unaryExpr([k](double v) { return std::ldexp(v, -k); }).norm(), k);
}

// ldexp on every entry: exact unless an entry overflows or underflows.
inline Eigen::MatrixXd Ldexp(const Eigen::MatrixXd& M, int k) {
  if (k == 0) return M;
  return M.unaryExpr([k](double v) { return std::ldexp(v, k); });
}

}  // namespace galata::riccati::detail
