#include "galata/riccati_collections/weakly_controllable.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

namespace galata::riccati {

namespace {

// Normal deviates by Box-Muller from std::mt19937, whose sequence the standard fixes (the
// standard's distributions are implementation-defined, and the family must be reproducible).
class Normal {
 public:
  explicit Normal(std::uint32_t seed) : gen_(seed) {}
  double operator()() {
    const double u1 = (static_cast<double>(gen_()) + 0.5) / 4294967296.0;
    const double u2 = (static_cast<double>(gen_()) + 0.5) / 4294967296.0;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  Eigen::MatrixXd Matrix(Eigen::Index rows, Eigen::Index cols) {
    Eigen::MatrixXd M(rows, cols);
    for (Eigen::Index j = 0; j < cols; ++j)
      for (Eigen::Index i = 0; i < rows; ++i) M(i, j) = (*this)();
    return M;
  }

 private:
  std::mt19937 gen_;
};

}  // namespace

WeaklyControllableCare MakeWeaklyControllableCare(const WeaklyControllableOptions& o) {
  const int n = o.states, m = o.inputs, p = o.outputs, k = o.unstable_modes;
  if (k < 1 || k >= n || m < 1 || p < 1 || !(o.weak_gain > 0.0) || !std::isfinite(o.weak_gain))
    throw std::invalid_argument(
        "MakeWeaklyControllableCare: need 1 <= unstable_modes < states, inputs >= 1, outputs >= 1 "
        "and a finite positive weak_gain; got states " + std::to_string(n) + ", unstable_modes " +
        std::to_string(k) + ", inputs " + std::to_string(m) + ", outputs " + std::to_string(p));
  Normal normal(o.seed);
  WeaklyControllableCare g;
  g.V = Eigen::HouseholderQR<Eigen::MatrixXd>(normal.Matrix(n, n)).householderQ();
  const int ns = n - k;
  Eigen::MatrixXd As = normal.Matrix(ns, ns) / std::sqrt(static_cast<double>(ns));
  const double abscissa = Eigen::EigenSolver<Eigen::MatrixXd>(As, false).eigenvalues().real().maxCoeff();
  As.diagonal().array() -= abscissa + 0.5;
  g.stable_abscissa = Eigen::EigenSolver<Eigen::MatrixXd>(As, false).eigenvalues().real().maxCoeff();
  Eigen::MatrixXd Az = Eigen::MatrixXd::Zero(n, n);
  Az.topLeftCorner(ns, ns) = As;
  for (int i = 0; i < k; ++i) {
    const double lambda = k == 1 ? 1.0 : 0.2 + 0.8 * i / (k - 1);
    Az(ns + i, ns + i) = lambda;
    g.unstable_eigenvalues.push_back(lambda);
  }
  Eigen::MatrixXd Bz = normal.Matrix(n, m);
  Bz.bottomRows(k) *= o.weak_gain;
  const Eigen::MatrixXd Cz = normal.Matrix(p, n);
  for (int i = 0; i < k; ++i) {
    g.input_row_norms.push_back(Bz.row(ns + i).norm());
    g.output_column_norms.push_back(Cz.col(ns + i).norm());
  }
  g.A = g.V * Az * g.V.transpose();
  g.B = g.V * Bz;
  g.C = Cz * g.V.transpose();
  g.Q = g.C.transpose() * g.C;
  g.Q = 0.5 * (g.Q + g.Q.transpose()).eval();
  g.R = Eigen::MatrixXd::Identity(m, m);
  return g;
}

}  // namespace galata::riccati
