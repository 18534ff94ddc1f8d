#include "doubling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "cross_term.hpp"
#include "format.hpp"
#include "galata/lapack/lapack.hpp"
#include "power_of_two.hpp"

namespace galata::riccati::detail {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();


// The CARE's Hamiltonian [A -G; -H -A'] in the standard symplectic form of its Cayley
// transform (H + gamma I)(H - gamma I)^-1, which maps the left half plane into the unit disc
// (Chu, Fan & Lin, Linear Algebra Appl. 396, 2005):
//   A_g = A - gamma I,  W = A_g + G A_g^-T H,
//   A0 = I + 2 gamma W^-1,  G0 = 2 gamma A_g^-1 G W^-T,  H0 = 2 gamma W^-T H A_g^-1.
// The closed loop's eigenvalue lambda becomes (lambda + gamma)/(lambda - gamma), whose
// magnitude the doubling squares. For a real spectrum in [-hi, -lo] the largest of those
// magnitudes is smallest at gamma = sqrt(lo hi); hi and lo are estimated by eight steps of the
// power method on the Hamiltonian and on its inverse (the growth of the last four), which is
// all the accuracy a choice of gamma needs.
bool CayleyStart(Eigen::MatrixXd& A, Eigen::MatrixXd& G, Eigen::MatrixXd& H, double& gamma,
                 SubspaceResult& out) {
  const Eigen::Index n = A.rows();
  auto fail = [&](const std::string& why) {
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = "the doubling's Cayley transform failed: " + why;
    return false;
  };
  Eigen::MatrixXd Ham(2 * n, 2 * n);
  Ham << A, -G, -H, -A.transpose();
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu_h(Ham);
  if (!(lu_h.matrixLU().diagonal().cwiseAbs().minCoeff() > 0.0))
    return fail("the Hamiltonian is singular (an eigenvalue at 0)");
  // The spectral radius from the growth of a fixed start vector (no eigenvector of a real
  // Hamiltonian is orthogonal to all of it in practice; a poor start only costs steps).
  auto radius = [&](const auto& apply) {
    Eigen::VectorXd v(2 * n);
    for (Eigen::Index i = 0; i < 2 * n; ++i) v(i) = 1.0 + 0.5 * std::sin(static_cast<double>(i + 1));
    v.normalize();
    double log_growth = 0.0;
    for (int k = 0; k < 8; ++k) {
      const Eigen::VectorXd w = apply(v);
      const double norm = w.norm();
      if (!(norm > 0.0) || !std::isfinite(norm)) return std::numeric_limits<double>::quiet_NaN();
      if (k >= 4) log_growth += std::log(norm);
      v = w / norm;
    }
    return std::exp(log_growth / 4.0);
  };
  const double hi = radius([&](const Eigen::VectorXd& v) { return Eigen::VectorXd(Ham * v); });
  const double inverse = radius([&](const Eigen::VectorXd& v) { return Eigen::VectorXd(lu_h.solve(v)); });
  gamma = std::sqrt(hi / inverse);
  if (!(gamma > 0.0) || !std::isfinite(gamma))
    return fail("no Cayley shift: the Hamiltonian's spectral radius estimates are not finite");
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd Ag = A - gamma * I;
  if (!(lapack::ReciprocalCondition(Ag) >= 1e-8)) return fail("A - gamma I is ill conditioned");
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu_a(Ag), lu_at(Ag.transpose());
  const Eigen::MatrixXd AgtH = lu_at.solve(H);  // A_g^-T H; its transpose is H A_g^-1
  const Eigen::MatrixXd W = Ag + G * AgtH;
  if (!(lapack::ReciprocalCondition(W) >= 1e-8))
    return fail("A_g + G A_g^-T H is ill conditioned (gamma near an eigenvalue)");
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu_w(W);
  const Eigen::MatrixXd Winv = lu_w.inverse();
  const Eigen::MatrixXd G0 = 2.0 * gamma * (lu_a.solve(G) * Winv.transpose());
  const Eigen::MatrixXd H0 = 2.0 * gamma * (Winv.transpose() * AgtH.transpose());
  A = I + 2.0 * gamma * Winv;
  G = 0.5 * (G0 + G0.transpose());
  H = 0.5 * (H0 + H0.transpose());
  return true;
}

}  // namespace

bool DoublingApplies(const Coefficients& c, double rcond_threshold, std::string* why) {
  auto refuse = [&](const std::string& reason) {
    if (why != nullptr) *why = reason;
    return false;
  };
  if (c.has_e) return refuse("it needs E = I");
  Eigen::LLT<Eigen::MatrixXd> llt(c.R);
  if (llt.info() != Eigen::Success) return refuse("R is not positive definite");
  const double r_rcond = lapack::ReciprocalCondition(c.R);
  if (!(r_rcond >= rcond_threshold)) {
    return refuse("R is ill conditioned (rcond " + Sig(r_rcond) + ", below " +
                  Sig(rcond_threshold) + ")");
  }
  Eigen::MatrixXd Qhat = EliminateCrossTerm(c, llt).Q;
  // Semidefinite up to rounding: Cholesky succeeds after a shift of 100 n eps ||Qhat||_F.
  Qhat = 0.5 * (Qhat + Qhat.transpose()).eval();
  const double shift = 100.0 * static_cast<double>(Qhat.rows()) * kEps * Qhat.norm();
  Qhat.diagonal().array() += std::max(shift, std::numeric_limits<double>::min());
  if (Eigen::LLT<Eigen::MatrixXd>(Qhat).info() != Eigen::Success)
    return refuse("Q - S R^-1 S' is indefinite");
  return true;
}

SubspaceResult DoublingSubspace(Equation equation, const Coefficients& c, double rcond_threshold,
                                int max_steps) {
  SubspaceResult out;
  std::string why;
  if (!DoublingApplies(c, rcond_threshold, &why)) {
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = "the doubling route does not apply: " + why +
                  " (the direct routes, kAuto or kExtendedPencil, do not need it)";
    return out;
  }
  const Eigen::Index n = c.A.rows();
  const bool care = equation == Equation::kCare;
  // Standard symplectic form (DARE): A0 = A - B R^-1 S', G0 = B R^-1 B', H0 = Q - S R^-1 S',
  // and then
  //   W = I + G H,  A <- A W^-1 A,  G <- G + A W^-1 G A',  H <- H + A' H W^-1 A,
  // which squares the pencil's eigenvalues at every step; H converges to X quadratically at
  // the rate of the closed loop's spectral radius squared, A to 0.
  WithoutCrossTerm w = EliminateCrossTerm(c, Eigen::LLT<Eigen::MatrixXd>(c.R));
  Eigen::MatrixXd Ak = std::move(w.A), G = std::move(w.G), H = std::move(w.Q);
  H = 0.5 * (H + H.transpose()).eval();
  if (care && !CayleyStart(Ak, G, H, out.cayley_shift, out)) return out;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(n);
  Eigen::MatrixXd W(n, n), V1(n, n), V2(n, n), T(n, n), dH(n, n);
  double change = std::numeric_limits<double>::infinity();
  int step = 0;
  bool converged = false;
  while (step < max_steps) {
    ++step;
    W.setIdentity();
    W.noalias() += G * H;
    lu.compute(W);
    V1 = lu.solve(Ak);
    V2 = lu.solve(G);
    T.noalias() = H * V1;
    dH.noalias() = Ak.transpose() * T;
    T.noalias() = Ak * V2;
    G.noalias() += T * Ak.transpose();
    T.noalias() = Ak * V1;
    Ak.swap(T);
    H += dH;
    H = 0.5 * (H + H.transpose()).eval();
    G = 0.5 * (G + G.transpose()).eval();
    if (!H.allFinite() || !G.allFinite() || !Ak.allFinite()) {
      out.doubling_steps = step;
      out.status = RiccatiStatus::kNumericalFailure;
      out.message = "the doubling produced non-finite numbers at step " + std::to_string(step);
      return out;
    }
    const double h = SafeNorm(H), previous = change, dh = SafeNorm(dH);
    change = h > 0.0 ? dh / h : dh;
    // Converged at the rounding level, once the convergence is visibly quadratic below 1e-8
    // (the error left is then about the next step's change, change^2), or once the change
    // stagnates below 1e-10: rounding in the update, not the iteration, sets it there (CAREX
    // 4.4, condition 1e13: 2e-12, 3e-12, 3e-12). Near the boundary the change halves a step
    // instead. Refinement and the 1e-13 gate judge the result.
    if (change <= kEps || (change <= 1e-8 && change <= previous * std::sqrt(previous)) ||
        (change <= 1e-10 && change >= 0.9 * previous)) {
      converged = true;
      break;
    }
  }
  out.doubling_steps = step;
  if (!converged) {
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = "the doubling did not converge in " + std::to_string(max_steps) +
                  " steps (last relative change " + Sig(change) +
                  "): eigenvalues on or near the unit circle";
    return out;
  }
  // The closed loop A_c = A - B K, K = R^-1 (B'X + S') (CARE) or (R + B'XB)^-1 (B'XA + S')
  // (DARE), and its real Schur form A_c = U T U': the Lyapunov or Stein operator's
  // factorization (U1 = U, Lambda = T).
  const Eigen::MatrixXd& X = H;
  const Eigen::MatrixXd XB = X * c.B;
  Eigen::MatrixXd M = c.R;
  if (!care) M += c.B.transpose() * XB;
  M = 0.5 * (M + M.transpose()).eval();
  const Eigen::MatrixXd F = (care ? XB : Eigen::MatrixXd(c.A.transpose() * XB)) + c.S;
  Eigen::LLT<Eigen::MatrixXd> m_llt(M);
  if (m_llt.info() != Eigen::Success) {
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = "R + B'XB is not positive definite at the doubling's X";
    return out;
  }
  const Eigen::MatrixXd K = m_llt.solve(F.transpose());
  double worst = 0.0;
  std::string failure;
  if (!ClosedLoopChord(c.A - c.B * K, !care, out.chord, worst, failure)) {
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = failure;
    return out;
  }
  if (!(care ? worst < 0.0 : worst < 1.0)) {
    out.chord = ChordFactor{};
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = std::string("the doubling's X does not stabilise: ") +
                  (care ? "max Re(lambda)" : "max |lambda|") + " of the closed loop = " +
                  Sig(worst);
    return out;
  }
  out.X = X;
  out.rcond = 1.0;
  out.status = RiccatiStatus::kSolved;
  out.message = "doubling converged in " + std::to_string(step) + " steps";
  return out;
}

}  // namespace galata::riccati::detail
