#include "subspace.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>
#include <utility>

#include <Eigen/Cholesky>

#include "lapack.hpp"
#include "quasi_triangular.hpp"

namespace galata::riccati::detail {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Eigenvalues this close to the boundary (relative) get a condition number and a perturbation
// radius; the others are classified by their sign alone.
constexpr double kCandidateBand = 1e-4;

Eigen::MatrixXd Flip(const Eigen::MatrixXd& M) { return M.reverse(); }  // J M J

struct Split {
  std::vector<int> stable;
  int stable_count = 0;
  int boundary_count = 0;
  double closest_distance = std::numeric_limits<double>::infinity();
  double closest_radius = 0.0;
};

std::string Describe(const Split& split, int n, bool discrete) {
  std::ostringstream os;
  os.precision(3);
  if (split.boundary_count > 0) {
    os << split.boundary_count << " eigenvalue(s) within " << "their perturbation radius of the "
       << (discrete ? "unit circle" : "imaginary axis") << " (closest at distance "
       << split.closest_distance << ", radius " << split.closest_radius
       << "): no stabilising solution";
  } else {
    os << "the spectrum does not split: " << split.stable_count << " of " << 2 * n
       << " eigenvalues are stable, " << n << " needed";
  }
  return os.str();
}

// One eigenvalue: its distance to the boundary and whether it is stable.
struct Classified {
  double distance;
  bool stable;
  bool finite;
};

// The cross term eliminated through the Cholesky factor L of R (positive definite):
// A^ = A - B R^-1 S', G = B R^-1 B' = W'W with W = L^-1 B', Q^ = Q - S R^-1 S' (not
// symmetrized). Shared by the Hamiltonian matrix and the doubling's standard form.
struct WithoutCrossTerm {
  Eigen::MatrixXd A, G, Q;
};
WithoutCrossTerm EliminateCrossTerm(const Coefficients& c, const Eigen::LLT<Eigen::MatrixXd>& llt) {
  const Eigen::MatrixXd Wt = llt.matrixL().solve(c.B.transpose());  // L^-1 B'
  WithoutCrossTerm out{c.A, Wt.transpose() * Wt, c.Q};
  if (c.has_s) {
    const Eigen::MatrixXd V = llt.matrixL().solve(c.S.transpose());  // L^-1 S'
    out.A -= Wt.transpose() * V;
    out.Q -= V.transpose() * V;
  }
  return out;
}

Classified Classify(std::complex<double> lambda, bool finite, bool discrete) {
  if (!finite) return {std::numeric_limits<double>::infinity(), false, false};
  if (discrete) return {std::abs(std::abs(lambda) - 1.0), std::abs(lambda) < 1.0, true};
  return {std::abs(lambda.real()), lambda.real() < 0.0, true};
}

}  // namespace

Eigen::MatrixXd ChordFactor::Solve(const Eigen::MatrixXd& C) const {
  Eigen::MatrixXd Y = U1.transpose() * C * U1;
  if (cayley) {
    const Eigen::MatrixXd IT = Eigen::MatrixXd::Identity(Lambda.rows(), Lambda.cols()) - Lambda;
    Y = 0.5 * (IT.transpose() * Y * IT);
  }
  return SolveTransformed(std::move(Y));
}

Eigen::MatrixXd ChordFactor::SolveOuter(const Eigen::VectorXd& u, const Eigen::VectorXd& v) const {
  // U1'(u v')U1 = (U1'u)(U1'v)', and the Cayley congruence keeps it rank one: two matrix-vector
  // products where Solve spends four matrix products.
  Eigen::VectorXd a = U1.transpose() * u, b = U1.transpose() * v;
  if (cayley) {
    a -= Lambda.transpose() * a.eval();
    b -= Lambda.transpose() * b.eval();
    a *= 0.5;
  }
  return SolveTransformed(a * b.transpose());
}

Eigen::MatrixXd ChordFactor::SolveTransformed(Eigen::MatrixXd Y) const {
  if (discrete) SolveQuasiTriangular(&Lambda, &Lambda, nullptr, nullptr, -1.0, blocks, Y);
  else SolveQuasiTriangular(&Lambda, nullptr, nullptr, &Lambda, 1.0, blocks, Y);
  return FromTransformed(Y);  // D = P^-T Y P^-1 with P = E U1
}

Eigen::MatrixXd ChordFactor::FromTransformed(const Eigen::MatrixXd& Y) const {
  if (orthogonal) return U1 * Y * U1.transpose();
  const Eigen::MatrixXd Z = lu_pt.solve(Y);
  return lu_pt.solve(Z.transpose()).transpose();
}

Eigen::MatrixXd ChordFactor::ToTransformed(const Eigen::MatrixXd& C) const {
  if (orthogonal) return U1.transpose() * C * U1;
  const Eigen::MatrixXd Z = lu_p.solve(C);
  return lu_p.solve(Z.transpose()).transpose();
}

Eigen::MatrixXd ChordFactor::SolveAdjoint(const Eigen::MatrixXd& C) const {
  // W = U1 V U1' with Lambda V + V Lambda' = P^-1 C P^-T (continuous) or
  // Lambda V Lambda' - V = P^-1 C P^-T (discrete); reversing rows and columns (J) turns
  // these lower quasi-triangular equations into upper ones in J Lambda' J.
  Eigen::MatrixXd C1 = ToTransformed(C);
  if (cayley) {
    const Eigen::MatrixXd IT = Eigen::MatrixXd::Identity(Lambda.rows(), Lambda.cols()) - Lambda;
    C1 = 0.5 * (IT * C1 * IT.transpose());
  }
  Eigen::MatrixXd V = Flip(C1);
  if (discrete)
    SolveQuasiTriangular(&Lambda_flip, &Lambda_flip, nullptr, nullptr, -1.0, blocks_flip, V);
  else
    SolveQuasiTriangular(&Lambda_flip, nullptr, nullptr, &Lambda_flip, 1.0, blocks_flip, V);
  V = Flip(V);
  return U1 * V * U1.transpose();
}

namespace {

// S^-1 T for S upper quasi-triangular (1x1 and 2x2 diagonal blocks, as in a real generalized
// Schur form) and T upper triangular, by block back substitution. The result is block upper
// triangular with the blocks of S; entries below them are never computed and stay exactly 0.
Eigen::MatrixXd QuasiTriangularLeftSolve(const Eigen::MatrixXd& S, const Eigen::MatrixXd& T) {
  const Eigen::Index n = S.rows();
  const std::vector<int> starts = DiagonalBlockStarts(S);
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

// Shared by both routes once the ordered basis is known: X = U2 (E U1)^-1.
void FinishSubspace(const Coefficients& c, const Eigen::MatrixXd& basis, double singular_rcond,
                    SubspaceResult& out) {
  const Eigen::Index n = c.A.rows();
  out.chord.U1 = basis.topRows(n);
  const Eigen::MatrixXd U2 = basis.bottomRows(n);
  const Eigen::MatrixXd P = c.has_e ? Eigen::MatrixXd(c.E * out.chord.U1) : out.chord.U1;
  out.rcond = ReciprocalCondition(P);
  out.chord.lu_pt.compute(P.transpose());
  out.chord.lu_p.compute(P);
  if (!(out.rcond >= singular_rcond)) {
    std::ostringstream os;
    os.precision(3);
    os << "the basis U1 of the stable subspace is numerically singular (rcond(E U1) = "
       << out.rcond << ", below " << singular_rcond
       << "): either no stabilising solution exists or it is too ill-conditioned to compute "
          "in double precision";
    out.status = RiccatiStatus::kNoStabilisingSolution;
    out.message = os.str();
    return;
  }
  Eigen::MatrixXd X = out.chord.lu_pt.solve(U2.transpose()).transpose();
  X = 0.5 * (X + X.transpose()).eval();
  if (!X.allFinite()) {
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = "the subspace solution has non-finite entries";
    return;
  }
  out.X = X;
  out.chord.blocks = DiagonalBlockStarts(out.chord.Lambda);
  out.chord.Lambda_flip = Flip(out.chord.Lambda.transpose());
  out.chord.blocks_flip = DiagonalBlockStarts(out.chord.Lambda_flip);
  out.chord.available = true;
  out.status = RiccatiStatus::kSolved;
  out.message = "stable subspace computed";
}

}  // namespace

namespace {

// The stable invariant subspace of a real matrix whose stability boundary is the imaginary
// axis (the Hamiltonian, or the Cayley transform of a symplectic pencil): Schur form,
// classification with perturbation radii, reordering. `what` names the matrix in messages.
bool OrderedStableSchur(const Eigen::MatrixXd& H, Eigen::Index n, double boundary_factor,
                        const char* what, RealSchur& schur, SubspaceResult& out) {
  schur = ComputeRealSchur(H, true);
  if (schur.info != 0) {
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = "the QR algorithm (DGEES) did not converge, info " + std::to_string(schur.info);
    return false;
  }
  const double norm_h = H.norm();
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
    const std::vector<double> s = EigenvalueConditions(schur, candidates);
    for (int i = 0; i < size; ++i) {
      if (!candidates[i]) continue;
      const double radius = (s[i] > 0.0) ? kEps * norm_h / s[i]
                                          : std::numeric_limits<double>::infinity();
      const double distance = std::abs(schur.wr(i));
      if (distance <= boundary_factor * radius) ++split.boundary_count;
      if (distance < split.closest_distance) {
        split.closest_distance = distance;
        split.closest_radius = radius;
      }
    }
  }
  for (int i = 0; i < size; ++i) split.stable_count += split.stable[i];
  if (split.boundary_count > 0 || split.stable_count != n) {
    out.status = RiccatiStatus::kEigenvaluesOnBoundary;
    out.message = std::string(what) + ": " + Describe(split, static_cast<int>(n), false);
    return false;
  }
  if (ReorderRealSchur(schur, split.stable) != 0) {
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

}  // namespace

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
  RealSchur schur;
  if (!OrderedStableSchur(H, n, boundary_factor, "Hamiltonian", schur, out)) return out;
  out.chord.Lambda = schur.T.topLeftCorner(n, n);
  FinishSubspace(c, schur.U.leftCols(n), singular_rcond, out);
  return out;
}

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
  if (ApplyQlTranspose(L.rightCols(m), {&Lx, &Mx}) != 0) {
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
    const double rcond = ReciprocalCondition(sum);
    if (!(rcond >= 1e-8)) {
      std::ostringstream os;
      os.precision(3);
      os << "the Cayley transform is ill conditioned: rcond(L + M) = " << rcond;
      out.status = RiccatiStatus::kNumericalFailure;
      out.message = os.str();
      return out;
    }
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(sum);
    const Eigen::MatrixXd Cay = lu.solve(Lc - Mc);
    RealSchur schur;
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
  // bottom and DTGSEN must move all of it past the other (n^2 swaps, as long as the QZ
  // itself at n = 100), while for M - mu L it comes out on top already. An eigenvalue z = 0
  // (A singular) is mu = infinity there, beta = 0: stable, and handled below.
  const bool reversed = discrete;
  GeneralizedSchur qz = reversed ? ComputeGeneralizedSchur(Mc, Lc, false, true)
                                 : ComputeGeneralizedSchur(Lc, Mc, false, true);
  if (qz.info != 0) {
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = "the QZ algorithm (DGGES) did not converge, info " + std::to_string(qz.info);
    return out;
  }
  const double norm_l = Lc.norm(), norm_m = Mc.norm();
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
    const std::vector<double> s = EigenvalueConditions(qz, candidates);
    for (int i = 0; i < size; ++i) {
      if (!candidates[i]) continue;
      // First-order radius of lambda = alpha/beta for a perturbation eps ||(L, M)||:
      // eps (||L|| + |lambda| ||M||) sqrt(1 + |lambda|^2) / s, s the chordal condition.
      const double mag = std::abs(lambda[i]);
      const double radius = (s[i] > 0.0) ? kEps * (norm_l + mag * norm_m) *
                                               std::sqrt(1.0 + mag * mag) / s[i]
                                         : std::numeric_limits<double>::infinity();
      const double distance = Classify(lambda[i], true, discrete).distance;
      if (distance <= boundary_factor * radius) ++split.boundary_count;
      if (distance < split.closest_distance) {
        split.closest_distance = distance;
        split.closest_radius = radius;
      }
    }
  }
  for (int i = 0; i < size; ++i) split.stable_count += split.stable[i];
  if (split.boundary_count > 0 || split.stable_count != n) {
    out.status = RiccatiStatus::kEigenvaluesOnBoundary;
    out.message = std::string(discrete ? "symplectic" : "Hamiltonian") + " pencil: " +
                  Describe(split, static_cast<int>(n), discrete);
    return out;
  }
  if (ReorderGeneralizedSchur(qz, split.stable, false) != 0) {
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

namespace {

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
  if (!(ReciprocalCondition(Ag) >= 1e-8)) return fail("A - gamma I is ill conditioned");
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu_a(Ag), lu_at(Ag.transpose());
  const Eigen::MatrixXd AgtH = lu_at.solve(H);  // A_g^-T H; its transpose is H A_g^-1
  const Eigen::MatrixXd W = Ag + G * AgtH;
  if (!(ReciprocalCondition(W) >= 1e-8))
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
  const double r_rcond = ReciprocalCondition(c.R);
  if (!(r_rcond >= rcond_threshold)) {
    std::ostringstream os;
    os.precision(3);
    os << "R is ill conditioned (rcond " << r_rcond << ", below " << rcond_threshold << ")";
    return refuse(os.str());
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
    const double h = H.norm(), previous = change;
    change = h > 0.0 ? dH.norm() / h : dH.norm();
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
    std::ostringstream os;
    os.precision(3);
    os << "the doubling did not converge in " << max_steps << " steps (last relative change "
       << change << "): eigenvalues on or near the unit circle";
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = os.str();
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
  RealSchur schur = ComputeRealSchur(c.A - c.B * K, true);
  if (schur.info != 0) {
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = "the QR algorithm did not converge on the closed loop, info " +
                  std::to_string(schur.info);
    return out;
  }
  double worst = care ? -std::numeric_limits<double>::infinity() : 0.0;
  for (Eigen::Index i = 0; i < n; ++i)
    worst = care ? std::max(worst, schur.wr(i))
                 : std::max(worst, std::abs(std::complex<double>(schur.wr(i), schur.wi(i))));
  if (!(care ? worst < 0.0 : worst < 1.0)) {
    std::ostringstream os;
    os.precision(3);
    os << "the doubling's X does not stabilise: " << (care ? "max Re(lambda)" : "max |lambda|")
       << " of the closed loop = " << worst;
    out.status = RiccatiStatus::kNumericalFailure;
    out.message = os.str();
    return out;
  }
  out.X = X;
  out.rcond = 1.0;
  out.chord.discrete = !care;
  out.chord.orthogonal = true;
  out.chord.U1 = std::move(schur.U);
  out.chord.Lambda = std::move(schur.T);
  out.chord.blocks = DiagonalBlockStarts(out.chord.Lambda);
  out.chord.Lambda_flip = Flip(out.chord.Lambda.transpose());
  out.chord.blocks_flip = DiagonalBlockStarts(out.chord.Lambda_flip);
  out.chord.available = true;
  out.status = RiccatiStatus::kSolved;
  out.message = "doubling converged in " + std::to_string(step) + " steps";
  return out;
}

}  // namespace galata::riccati::detail
