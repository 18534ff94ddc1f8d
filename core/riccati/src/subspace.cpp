#include "subspace.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>

#include "cross_term.hpp"
#include "format.hpp"
#include "galata/lapack/lapack.hpp"
#include "power_of_two.hpp"
#include "spectral_split.hpp"

namespace galata::riccati::detail {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

}  // namespace

// Shared by both routes once the ordered basis is known: X = U2 (E U1)^-1. A basis whose
// rcond is below singular_rcond still gives a candidate (flagged): ||X|| about 1e13 makes
// rcond(U1) about 1e-15 by itself (issue 17), and whether that X is the stabilising solution
// to the required accuracy is for the verification to say, not the rcond.
void FinishSubspace(const Coefficients& c, const Eigen::MatrixXd& basis, double singular_rcond,
                    SubspaceResult& out) {
  const Eigen::Index n = c.A.rows();
  out.chord.U1 = basis.topRows(n);
  const Eigen::MatrixXd U2 = basis.bottomRows(n);
  const Eigen::MatrixXd P = c.has_e ? Eigen::MatrixXd(c.E * out.chord.U1) : out.chord.U1;
  out.rcond = lapack::ReciprocalCondition(P);
  out.chord.lu_pt.compute(P.transpose());
  out.chord.lu_p.compute(P);
  const std::string singular = "the basis U1 of the stable subspace is singular in double "
                               "precision (rcond(E U1) = " + Sig(out.rcond) + ")";
  if (!(out.rcond > 0.0)) {
    out.status = RiccatiStatus::kNotFoundToAccuracy;
    out.message = singular + ": X = U2 (E U1)^-1 cannot be formed";
    return;
  }
  Eigen::MatrixXd X = out.chord.lu_pt.solve(U2.transpose()).transpose();
  X = 0.5 * (X + X.transpose()).eval();
  if (!X.allFinite()) {
    out.status = RiccatiStatus::kNotFoundToAccuracy;
    out.message = singular + ": X = U2 (E U1)^-1 has non-finite entries";
    return;
  }
  out.X = X;
  out.ill_conditioned_basis = !(out.rcond >= singular_rcond);
  out.chord.FinishBlocks();
  out.status = RiccatiStatus::kSolved;
  out.message = out.ill_conditioned_basis
                    ? "stable subspace computed; its basis is ill conditioned (rcond(E U1) = " +
                          Sig(out.rcond) + ", below " + Sig(singular_rcond) + ")"
                    : "stable subspace computed";
}

// The stable invariant subspace of a real matrix whose stability boundary is the imaginary
// axis (the Hamiltonian, or the Cayley transform of a symplectic pencil): Schur form,
// classification with perturbation radii, reordering. `what` names the matrix in messages.
bool OrderedStableSchur(const Eigen::MatrixXd& H, Eigen::Index n, double boundary_factor,
                        const char* what, lapack::RealSchur& schur, SubspaceResult& out) {
  schur = lapack::ComputeRealSchur(H, true);
  if (schur.info != 0) {
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = "the QR algorithm (DGEES) did not converge, info " + std::to_string(schur.info);
    return false;
  }
  const double norm_h = SafeNorm(H);
  const int size = static_cast<int>(2 * n);
  Split split;
  split.stable.assign(size, 0);
  std::vector<int> candidates(size, 0);
  bool any_candidate = false;
  for (int i = 0; i < size; ++i) {
    const Classified k = Classify({schur.wr(i), schur.wi(i)}, true, false);
    split.stable[i] = k.stable ? 1 : 0;
    if (k.distance <= kCandidateBand * norm_h) {
      candidates[i] = 1;
      any_candidate = true;
    }
  }
  if (any_candidate) {
    // First-order radius of a computed eigenvalue: eps ||H||_F / s_i (Wilkinson).
    const std::vector<double> s = lapack::EigenvalueConditions(schur, candidates);
    for (int i = 0; i < size; ++i) {
      if (!candidates[i]) continue;
      const double radius = (s[i] > 0.0) ? kEps * norm_h / s[i]
                                          : std::numeric_limits<double>::infinity();
      split.Add(std::abs(schur.wr(i)), radius, norm_h, boundary_factor);
    }
  }
  for (int i = 0; i < size; ++i) split.stable_count += split.stable[i];
  if (!CertifiedSplit(split, static_cast<int>(n), false, what, out)) return false;
  if (lapack::ReorderRealSchur(schur, split.stable) != 0) {
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = "reordering the Schur form (DTRSEN) failed: eigenvalues too close to swap";
    return false;
  }
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(schur.wr(i) < 0.0)) {
      out.status = RiccatiStatus::kNumericalFailure;
      out.message = "the reordered Schur form lost the stable/unstable split";
      return false;
    }
  return true;
}

SubspaceResult HamiltonianSubspace(const Coefficients& c, double boundary_factor,
                                   double singular_rcond) {
  SubspaceResult out;
  const Eigen::Index n = c.A.rows();
  // H = [A^ -G; -Q^ -A^'] with G = B R^-1 B', A^ = A - B R^-1 S', Q^ = Q - S R^-1 S',
  // through the Cholesky factor of R (positive definite: checked by the caller).
  const WithoutCrossTerm w = EliminateCrossTerm(c, Eigen::LLT<Eigen::MatrixXd>(c.R));
  Eigen::MatrixXd H(2 * n, 2 * n);
  H.topLeftCorner(n, n) = w.A;
  H.topRightCorner(n, n) = -w.G;
  H.bottomLeftCorner(n, n) = -0.5 * (w.Q + w.Q.transpose());
  H.bottomRightCorner(n, n) = -w.A.transpose();
  lapack::RealSchur schur;
  if (!OrderedStableSchur(H, n, boundary_factor, "Hamiltonian", schur, out)) return out;
  out.chord.Lambda = schur.T.topLeftCorner(n, n);
  FinishSubspace(c, schur.U.leftCols(n), singular_rcond, out);
  return out;
}

}  // namespace galata::riccati::detail
