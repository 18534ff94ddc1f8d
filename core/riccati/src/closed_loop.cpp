#include "closed_loop.hpp"

#include <algorithm>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "galata/lapack/lapack.hpp"
#include "matrix_equation.hpp"
#include "power_of_two.hpp"

namespace galata::riccati::detail {

namespace {

// Exact line search along a Newton direction of the CARE (Benner & Byers 1998): with
// Res(X + t D) = (1 - t) Res - t^2 V, minimise ||.||_F^2 over t in [0, 2].
double CareLineSearch(const Eigen::MatrixXd& residual, const Eigen::MatrixXd& V) {
  const double a = residual.squaredNorm(), b = (residual.array() * V.array()).sum(),
               g = V.squaredNorm();
  auto f = [&](double t) {
    return a * (1 - t) * (1 - t) - 2 * b * (1 - t) * t * t + g * t * t * t * t;
  };
  double best_t = 1.0, best_f = f(1.0);
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.01 * k;
    if (f(t) < best_f) {
      best_f = f(t);
      best_t = t;
    }
  }
  for (int it = 0; it < 20; ++it) {  // Newton on f'(t) from the best grid point
    const double t = best_t;
    const double d1 = -2 * a * (1 - t) - 2 * b * (2 * t - 3 * t * t) + 4 * g * t * t * t;
    const double d2 = 2 * a - 2 * b * (2 - 6 * t) + 12 * g * t * t;
    if (!(d2 > 0.0)) break;
    const double next = std::min(2.0, std::max(0.0, t - d1 / d2));
    if (f(next) < best_f) {
      best_f = f(next);
      best_t = next;
    } else {
      break;
    }
  }
  return best_t > 0.0 ? best_t : 1.0;
}

}  // namespace

bool SolveSymmetric(const Eigen::MatrixXd& M, const Eigen::MatrixXd& rhs, Eigen::MatrixXd& out,
                    double singular_rcond) {
  Eigen::LLT<Eigen::MatrixXd> llt(M);
  if (llt.info() == Eigen::Success) {
    out = llt.solve(rhs);
    return out.allFinite();
  }
  if (!(lapack::ReciprocalCondition(M) >= singular_rcond)) return false;
  out = Eigen::PartialPivLU<Eigen::MatrixXd>(M).solve(rhs);
  return out.allFinite();
}

// The feedback gain K for the solution X: CARE R^-1 (B'XE + S'); DARE (R + B'XB)^-1 (B'XA + S').
bool Gain(Equation equation, const Coefficients& c, const Eigen::MatrixXd& X, double singular_rcond,
          Eigen::MatrixXd& K) {
  if (equation == Equation::kCare) {
    const Eigen::MatrixXd F = (c.has_e ? Eigen::MatrixXd(c.E.transpose() * X) : X) * c.B + c.S;
    return SolveSymmetric(c.R, F.transpose(), K, singular_rcond);
  }
  const Eigen::MatrixXd XB = X * c.B;
  const Eigen::MatrixXd F = c.A.transpose() * XB + c.S;
  Eigen::MatrixXd M = c.R + c.B.transpose() * XB;
  M = 0.5 * (M + M.transpose()).eval();
  return SolveSymmetric(M, F.transpose(), K, singular_rcond);
}

Eigen::MatrixXd ClosedLoop(Equation equation, const Coefficients& c, const Eigen::MatrixXd& X,
                           const Eigen::MatrixXd& K) {
  Eigen::MatrixXd direct = c.A - c.B * K;
  if (equation != Equation::kDare) return direct;
  Eigen::LLT<Eigen::MatrixXd> llt(c.R);
  if (llt.info() != Eigen::Success) return direct;
  const Eigen::Index n = c.A.rows();
  const Eigen::MatrixXd Wt = llt.matrixL().solve(c.B.transpose());  // L^-1 B'
  Eigen::MatrixXd Ahat = c.A;
  if (c.has_s) Ahat -= Wt.transpose() * llt.matrixL().solve(c.S.transpose());
  const Eigen::MatrixXd IGX = Eigen::MatrixXd::Identity(n, n) + Wt.transpose() * (Wt * X);
  const double rcond = lapack::ReciprocalCondition(IGX);
  if (!(rcond > 0.0)) return direct;
  Eigen::MatrixXd pushed = Eigen::PartialPivLU<Eigen::MatrixXd>(IGX).solve(Ahat);
  if (!pushed.allFinite()) return direct;
  // First-order error sizes (in units of eps): ||A|| + ||B|| ||K|| for the difference, and
  // cond(I + GX) ||A_c|| for the solve. The direct form stays wherever it is not worse.
  const double direct_error = SafeNorm(c.A) + SafeNorm(c.B) * SafeNorm(K);
  const double pushed_error = SafeNorm(pushed) / rcond;
  return pushed_error < direct_error ? pushed : direct;
}

bool NewtonStep(Equation equation, const Coefficients& s, const Eigen::MatrixXd& X,
                const Eigen::MatrixXd& residual, double singular_rcond, Eigen::MatrixXd& delta) {
  Eigen::MatrixXd K;
  if (!Gain(equation, s, X, singular_rcond, K)) return false;
  const Eigen::MatrixXd Ac = s.A - s.B * K;
  MatrixEquationSolution sol = SolveMatrixEquation(equation == Equation::kDare, Ac,
                                                   s.has_e ? &s.E : nullptr, -residual);
  if (!sol.decomposed || sol.perturbed || !sol.Y.allFinite()) return false;
  delta = 0.5 * (sol.Y + sol.Y.transpose());
  if (equation == Equation::kCare) {
    Eigen::LLT<Eigen::MatrixXd> llt(s.R);
    if (llt.info() == Eigen::Success) {
      const Eigen::MatrixXd DE = s.has_e ? Eigen::MatrixXd(delta * s.E) : delta;
      const Eigen::MatrixXd W = llt.matrixL().solve(s.B.transpose() * DE);
      delta *= CareLineSearch(residual, W.transpose() * W);
    }
  }
  return true;
}

}  // namespace galata::riccati::detail
