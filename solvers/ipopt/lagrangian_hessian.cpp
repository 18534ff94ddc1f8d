#include "lagrangian_hessian.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace galata::ipopt_detail {

bool DifferencedLagrangianHessian(const Program& p, const double* x, double sigma, const double* y,
                                  double* values, int& evaluations) {
  const int n = p.num_variables(), m = p.num_equations();
  const Eigen::Map<const Eigen::VectorXd> x0(x, n);
  const Eigen::Map<const Eigen::VectorXd> yc(y, m);
  Eigen::VectorXd z = x0, c(m);
  auto lagrangian = [&](double& out) {
    double f = 0.0;
    if (sigma != 0.0 && p.objective && !p.objective->Evaluate(z.data(), &f)) return false;
    if (m > 0 && !p.equations->Evaluate(z.data(), c.data())) return false;
    ++evaluations;
    out = sigma * f + (m > 0 ? yc.dot(c) : 0.0);
    return std::isfinite(out);
  };
  Eigen::VectorXd h(n);
  for (int i = 0; i < n; ++i) h(i) = 1.2e-4 * std::max(std::abs(x[i]), p.variables[i].scale);
  auto shifted = [&](int i, double si, int j, double sj, double& out) {
    z(i) += si * h(i);
    z(j) += sj * h(j);
    const bool ok = lagrangian(out);
    z = x0;
    return ok;
  };
  double l0 = 0.0;
  if (!lagrangian(l0)) return false;
  for (int i = 0, k = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j, ++k) {
      double pp, pm, mp, mm;
      if (i == j) {
        if (!shifted(i, 1.0, i, 0.0, pp) || !shifted(i, -1.0, i, 0.0, mm)) return false;
        values[k] = (pp - 2.0 * l0 + mm) / (h(i) * h(i));
      } else {
        if (!shifted(i, 1.0, j, 1.0, pp) || !shifted(i, 1.0, j, -1.0, pm) ||
            !shifted(i, -1.0, j, 1.0, mp) || !shifted(i, -1.0, j, -1.0, mm))
          return false;
        values[k] = (pp - pm - mp + mm) / (4.0 * h(i) * h(j));
      }
    }
  return true;
}

}  // namespace galata::ipopt_detail
