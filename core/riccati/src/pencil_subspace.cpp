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

// S^-1 T for S upper quasi-triangular (1x1 and 2x2 diagonal blocks, as in a real generalized
// Schur form) and T upper triangular, by block back substitution. The result is block upper
// triangular with the blocks of S; entries below them are never computed and stay exactly 0.
Eigen::MatrixXd QuasiTriangularLeftSolve(const Eigen::MatrixXd& S, const Eigen::MatrixXd& T) {
  const Eigen::Index n = S.rows();
  const std::vector<int> starts = lapack::DiagonalBlockStarts(S);
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, n);
  for (auto it = starts.rbegin(); it != starts.rend(); ++it) {
    const Eigen::Index i = *it, size = (i + 1 < n && S(i + 1, i) != 0.0) ? 2 : 1;
    const Eigen::Index after = i + size, cols = n - i;
    Eigen::MatrixXd rhs = T.block(i, i, size, cols);
    if (after < n)
      rhs.noalias() -= S.block(i, after, size, n - after) * out.block(after, i, n - after, cols);
    if (size == 1) {
      out.block(i, i, 1, cols) = rhs / S(i, i);
    } else {
      const Eigen::Matrix2d block = S.block<2, 2>(i, i);
      out.block(i, i, 2, cols) = block.partialPivLu().solve(rhs);
    }
  }
  return out;
}

}  // namespace

SubspaceResult PencilSubspace(Equation equation, const Coefficients& c, double boundary_factor,
                              double singular_rcond, bool cayley) {
  SubspaceResult out;
  const bool discrete = equation == Equation::kDare;
  const Eigen::Index n = c.A.rows(), m = c.B.cols();
  const Eigen::Index N = 2 * n + m;
  // Extended pencil L - s M (CARE) or L - z M (DARE), unknowns [x; lambda; u]:
  //   CARE: L = [A 0 B; -Q -A' -S; S' B' R],  M = [E 0 0; 0 E' 0; 0 0 0]
  //   DARE: L = [A 0 B; -Q E' -S; S' 0 R],    M = [E 0 0; 0 A' 0; 0 -B' 0]
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(N, N), M = Eigen::MatrixXd::Zero(N, N);
  L.block(0, 0, n, n) = c.A;
  L.block(0, 2 * n, n, m) = c.B;
  L.block(n, 0, n, n) = -c.Q;
  L.block(n, 2 * n, n, m) = -c.S;
  L.block(2 * n, 0, m, n) = c.S.transpose();
  L.block(2 * n, 2 * n, m, m) = c.R;
  M.block(0, 0, n, n) = c.E;
  if (!discrete) {
    L.block(n, n, n, n) = -c.A.transpose();
    L.block(2 * n, n, m, n) = c.B.transpose();
    M.block(n, n, n, n) = c.E.transpose();
  } else {
    L.block(n, n, n, n) = c.E.transpose();
    M.block(n, n, n, n) = c.A.transpose();
    M.block(2 * n, n, m, n) = -c.B.transpose();
  }
  // Compression: an orthogonal W with W'[B; -S; R] = [0; L11] removes the m algebraic
  // equations; the top 2n rows of W'[L M] (first 2n columns) keep the finite spectrum and
  // the deflating subspace in [x; lambda] (Van Dooren 1981; SLICOT SB02OY).
  Eigen::MatrixXd Lx = L.leftCols(2 * n), Mx = M.leftCols(2 * n);
  if (lapack::ApplyQlTranspose(L.rightCols(m), {&Lx, &Mx}) != 0) {
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = "the QL compression of the extended pencil failed";
    return out;
  }
  const Eigen::MatrixXd Lc = Lx.topRows(2 * n), Mc = Mx.topRows(2 * n);

  if (cayley) {
    // z -> s = (z - 1)/(z + 1) maps the unit disc to the left half plane: the stable
    // subspace of L - zM is that of (L + M)^-1 (L - M) for Re s < 0. A real Schur form
    // costs about half a QZ; the transform needs L + M well conditioned (z = -1 is no
    // eigenvalue), and the caller falls back to QZ when the answer fails verification.
    const Eigen::MatrixXd sum = Lc + Mc;
    const double rcond = lapack::ReciprocalCondition(sum);
    if (!(rcond >= 1e-8)) {
      out.status = RiccatiStatus::kNumericalFailure;
      out.message = "the Cayley transform is ill conditioned: rcond(L + M) = " + Sig(rcond);
      return out;
    }
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(sum);
    const Eigen::MatrixXd Cay = lu.solve(Lc - Mc);
    lapack::RealSchur schur;
    if (!OrderedStableSchur(Cay, n, boundary_factor, "Cayley transform of the symplectic pencil",
                            schur, out))
      return out;
    out.chord.cayley = true;
    out.chord.Lambda = schur.T.topLeftCorner(n, n);
    FinishSubspace(c, schur.U.leftCols(n), singular_rcond, out);
    return out;
  }

  // The DARE's pencil is factorized reversed, M - mu L with mu = 1/z: QZ deflates the
  // eigenvalues of smallest magnitude last, so for L - zM the stable half comes out at the
  // bottom and DTGSEN must move all of it past the other (n^2 swaps; ADR 0003), while for
  // M - mu L it comes out on top already. An eigenvalue z = 0 (A singular) is mu = infinity
  // there, beta = 0: stable, and handled below.
  const bool reversed = discrete;
  lapack::GeneralizedSchur qz = reversed ? lapack::ComputeGeneralizedSchur(Mc, Lc, false, true)
                                 : lapack::ComputeGeneralizedSchur(Lc, Mc, false, true);
  if (qz.info != 0) {
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = "the QZ algorithm (DGGES) did not converge, info " + std::to_string(qz.info);
    return out;
  }
  const double norm_l = SafeNorm(Lc), norm_m = SafeNorm(Mc);
  const double scale = norm_m > 0.0 ? norm_l / norm_m : norm_l;
  const int size = static_cast<int>(2 * n);
  // The eigenvalue z of L - zM at position i of the generalized Schur form.
  auto eigenvalue = [&](int i, bool& finite) {
    const std::complex<double> alpha(qz.alphar(i), qz.alphai(i));
    if (!reversed) {
      finite = qz.beta(i) != 0.0;
      return finite ? alpha / qz.beta(i) : std::complex<double>(0.0, 0.0);
    }
    finite = alpha != 0.0;
    return finite ? qz.beta(i) / alpha : std::complex<double>(0.0, 0.0);
  };
  Split split;
  split.stable.assign(size, 0);
  std::vector<int> candidates(size, 0);
  std::vector<std::complex<double>> lambda(size);
  std::vector<bool> finite(size);
  bool any_candidate = false;
  for (int i = 0; i < size; ++i) {
    bool f = false;
    lambda[i] = eigenvalue(i, f);
    finite[i] = f;
  }
  for (int i = 0; i < size; ++i) {
    // Classify a complex pair by its first member so that both halves agree.
    const int lead = (i > 0 && qz.alphai(i) < 0.0) ? i - 1 : i;
    const Classified k = Classify(lambda[lead], finite[lead], discrete);
    split.stable[i] = k.stable ? 1 : 0;
    const double band = discrete ? kCandidateBand * (1.0 + std::abs(lambda[i]))
                                 : kCandidateBand * (std::abs(lambda[i]) + scale);
    if (k.finite && k.distance <= band) {
      candidates[i] = 1;
      any_candidate = true;
    }
  }
  if (any_candidate) {
    // The chordal condition of (alpha, beta) is the same for the pencil and its reverse.
    const std::vector<double> s = lapack::EigenvalueConditions(qz, candidates);
    for (int i = 0; i < size; ++i) {
      if (!candidates[i]) continue;
      // First-order radius of lambda = alpha/beta for a perturbation eps ||(L, M)||:
      // eps (||L|| + |lambda| ||M||) sqrt(1 + |lambda|^2) / s, s the chordal condition.
      const double mag = std::abs(lambda[i]);
      const double chordal = mag < 1e150 ? std::sqrt(1.0 + mag * mag) : mag;
      const double radius = (s[i] > 0.0) ? kEps * (norm_l + mag * norm_m) * chordal / s[i]
                                         : std::numeric_limits<double>::infinity();
      const double distance = Classify(lambda[i], true, discrete).distance;
      split.Add(distance, radius, discrete ? 1.0 + mag : scale + mag, boundary_factor);
    }
  }
  for (int i = 0; i < size; ++i) split.stable_count += split.stable[i];
  if (!CertifiedSplit(split, static_cast<int>(n), discrete,
                      std::string(discrete ? "symplectic" : "Hamiltonian") + " pencil", out))
    return out;
  if (lapack::ReorderGeneralizedSchur(qz, split.stable, false) != 0) {
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = "reordering the generalized Schur form (DTGSEN) failed";
    return out;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    bool f = false;
    const std::complex<double> z = eigenvalue(static_cast<int>(i), f);
    if (!f || !Classify(z, true, discrete).stable) {
      out.status = RiccatiStatus::kNumericalFailure;
      out.message = "the reordered generalized Schur form lost the stable/unstable split";
      return out;
    }
  }
  out.chord.discrete = discrete;
  if (!reversed) {
    // Lambda = T11^-1 S11: T11 is upper triangular with the nonzero betas of the stable
    // eigenvalues on its diagonal, and back substitution keeps the exact zeros of S11 below
    // its 2x2 blocks, so Lambda has the quasi-triangular structure of S11.
    out.chord.Lambda = qz.T.topLeftCorner(n, n).triangularView<Eigen::Upper>().solve(
        qz.S.topLeftCorner(n, n));
  } else {
    // M Z1 = Q1 S11 and L Z1 = Q1 T11, so L Z1 = M Z1 Lambda with Lambda = S11^-1 T11.
    out.chord.Lambda = QuasiTriangularLeftSolve(qz.S.topLeftCorner(n, n),
                                                qz.T.topLeftCorner(n, n));
  }
  FinishSubspace(c, qz.Z.leftCols(n), singular_rcond, out);
  return out;
}

}  // namespace galata::riccati::detail
