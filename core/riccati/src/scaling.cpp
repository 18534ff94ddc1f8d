#include "scaling.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "power_of_two.hpp"

namespace galata::riccati::detail {

namespace {

// The power of two nearest to x, within 2^+-400, for the balancing sweeps (one step of the
// state scaling never moves further); 1 for non-positive or non-finite x.
double SweepFactor(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) return 1.0;
  const long e = std::lround(std::log2(x));
  return std::ldexp(1.0, static_cast<int>(std::max(-400L, std::min(400L, e))));
}

// Outside this range of the scaled Hamiltonian's largest entry the CARE is rescaled in time.
constexpr int kTimeScalingRange = 200;

}  // namespace

Coefficients Scaling::Apply(const Coefficients& c) const {
  Coefficients s = c;
  const Eigen::VectorXd dinv = d.cwiseInverse();
  s.A = dinv.asDiagonal() * c.A * d.asDiagonal();
  if (alpha != 1.0) s.A /= alpha;
  s.E = dinv.asDiagonal() * c.E * d.asDiagonal();
  s.B = dinv.asDiagonal() * c.B * t.asDiagonal();
  s.Q = (d.asDiagonal() * c.Q * d.asDiagonal()) / sigma;
  if (alpha != 1.0) s.Q /= alpha;
  s.R = (t.asDiagonal() * c.R * t.asDiagonal()) / sigma;
  if (alpha != 1.0) s.R *= alpha;
  s.S = (d.asDiagonal() * c.S * t.asDiagonal()) / sigma;
  return s;
}

Eigen::MatrixXd Scaling::SolutionToOriginal(const Eigen::MatrixXd& X_scaled) const {
  const Eigen::VectorXd dinv = d.cwiseInverse();
  return sigma * (dinv.asDiagonal() * X_scaled * dinv.asDiagonal());
}

Eigen::MatrixXd Scaling::ResidualToScaled(const Eigen::MatrixXd& residual, int exponent) const {
  const Eigen::Index n = residual.rows();
  const int shift = exponent - sigma_exponent - alpha_exponent;
  Eigen::MatrixXd out(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i)
      out(i, j) = std::ldexp(residual(i, j), d_exponent(i) + d_exponent(j) + shift);
  return out;
}

Eigen::MatrixXd Scaling::ToScaledCongruence(const Eigen::MatrixXd& M) const {
  return d.asDiagonal() * M * d.asDiagonal();
}

Eigen::MatrixXd Scaling::FromScaledCongruence(const Eigen::MatrixXd& M) const {
  const Eigen::VectorXd dinv = d.cwiseInverse();
  return dinv.asDiagonal() * M * dinv.asDiagonal();
}

Scaling IdentityScaling(Eigen::Index n, Eigen::Index m) {
  Scaling s;
  s.d = Eigen::VectorXd::Ones(n);
  s.t = Eigen::VectorXd::Ones(m);
  s.d_exponent = Eigen::VectorXi::Zero(n);
  return s;
}

Scaling ComputeScaling(Equation equation, const Coefficients& c) {
  const Eigen::Index n = c.A.rows(), m = c.B.cols();
  Scaling s = IdentityScaling(n, m);
  // diag(T R T) about one, over the whole exponent range (R = 1e-300 needs T = 2^498).
  for (Eigen::Index i = 0; i < m; ++i)
    if (c.R(i, i) > 0.0) s.t(i) = NearestPowerOfTwo(1.0 / std::sqrt(c.R(i, i)));
  const Eigen::MatrixXd Bt = c.B * s.t.asDiagonal();
  const Eigen::MatrixXd Rt = s.t.asDiagonal() * c.R * s.t.asDiagonal();
  // G = B R^-1 B' when R is safely positive definite, else B B' as its proxy.
  Eigen::MatrixXd G;
  Eigen::LLT<Eigen::MatrixXd> llt(Rt);
  bool use_r = llt.info() == Eigen::Success;
  if (use_r) {
    const Eigen::MatrixXd L = llt.matrixL();
    double lo = L(0, 0), hi = L(0, 0);
    for (Eigen::Index i = 1; i < m; ++i) {
      lo = std::min(lo, L(i, i));
      hi = std::max(hi, L(i, i));
    }
    use_r = lo > 1e-4 * hi;
  }
  if (use_r) {
    const Eigen::MatrixXd W = llt.matrixL().solve(Bt.transpose());
    G = W.transpose() * W;
  } else {
    G = Bt * Bt.transpose();
  }
  // Row i of the structured scaling sees A(i, :) d/d_i and G(i, :)/(d_i d); column i sees
  // A(:, i) d_i/d and Q(:, i) d_i d (G, Q symmetric; the diagonal of A is invariant). The
  // transposes give contiguous rows.
  Eigen::MatrixXd absAt = c.A.transpose().cwiseAbs(), absA = c.A.cwiseAbs();
  absAt.diagonal().setZero();
  absA.diagonal().setZero();
  if (c.has_e) {
    Eigen::MatrixXd absE = c.E.cwiseAbs(), absEt = c.E.transpose().cwiseAbs();
    absE.diagonal().setZero();
    absEt.diagonal().setZero();
    absA += absE;
    absAt += absEt;
  }
  const Eigen::MatrixXd absG = G.cwiseAbs(), absQ = c.Q.cwiseAbs();
  Eigen::VectorXd& d = s.d;
  Eigen::VectorXd dinv = d.cwiseInverse();
  for (int sweep = 0; sweep < 40; ++sweep) {
    bool changed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double row = absAt.col(i).dot(d) * dinv(i) + absG.col(i).dot(dinv) * dinv(i);
      const double col = absA.col(i).dot(dinv) * d(i) + absQ.col(i).dot(d) * d(i);
      if (row == 0.0 || col == 0.0) continue;
      const double f = SweepFactor(std::sqrt(row / col));
      if (f != 1.0 && row / f + col * f < 0.95 * (row + col)) {
        d(i) *= f;
        dinv(i) = 1.0 / d(i);
        changed = true;
      }
    }
    if (!changed) break;
  }
  for (Eigen::Index i = 0; i < n; ++i) s.d_exponent(i) = std::ilogb(d(i));
  const Eigen::MatrixXd Gd = dinv.asDiagonal() * G * dinv.asDiagonal();
  const Eigen::MatrixXd Qd = d.asDiagonal() * c.Q * d.asDiagonal();
  const double g = SafeNorm(Gd), q = SafeNorm(Qd);
  if (g > 0.0 && q > 0.0) {
    // sqrt(q / g) without forming q / g (1e150 / 1e-150 would overflow).
    s.sigma_exponent = NearestLog2(std::sqrt(q) / std::sqrt(g));
    s.sigma = std::ldexp(1.0, s.sigma_exponent);
  }
  if (equation == Equation::kCare) {
    // The largest entry of the scaled Hamiltonian [A~ -G~; -Q~ -A~'] before time scaling.
    const double h = std::max({(dinv.asDiagonal() * c.A * d.asDiagonal()).cwiseAbs().maxCoeff(),
                               s.sigma * Gd.cwiseAbs().maxCoeff(),
                               Qd.cwiseAbs().maxCoeff() / s.sigma});
    const int e = Log2Magnitude(h);
    if (e != Log2Magnitude(0.0) && (e < -kTimeScalingRange || e > kTimeScalingRange)) {
      s.alpha_exponent = NearestLog2(h);
      s.alpha = std::ldexp(1.0, s.alpha_exponent);
    }
  }
  return s;
}

}  // namespace galata::riccati::detail
