// Schur forms, their reordering and the condition numbers of their eigenvalues.
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

#include <Eigen/Eigenvalues>

#include "buffers.hpp"
#include "galata/lapack/lapack.hpp"

namespace galata::lapack {

using detail::Aligned;
using detail::Copy;
using detail::Doubles;
using detail::Int;
using detail::Logicals;
using detail::Store;
using detail::ToMatrix;
using detail::ToVector;
using detail::Workspace;

namespace {

// Condition numbers come out packed in the order of the selected eigenvalues, a complex pair
// taking two consecutive slots with the same value.
std::vector<double> Unpack(const Aligned<lapack_logical>& select, const Eigen::VectorXd& wi,
                           const Doubles& packed, std::size_t packed_count) {
  const std::size_t n = select.size();
  std::vector<double> out(n, std::numeric_limits<double>::quiet_NaN());
  std::size_t k = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const bool pair = wi(static_cast<Eigen::Index>(j)) != 0.0 && j + 1 < n;
    const bool chosen = select[j] || (pair && select[j + 1]);
    if (chosen && k < packed_count) {
      out[j] = packed[k];
      if (pair) out[j + 1] = packed[k + 1 < packed_count ? k + 1 : k];
      k += pair ? 2 : 1;
    }
    if (pair) ++j;
  }
  return out;
}

lapack_int SelectedColumns(const Aligned<lapack_logical>& sel, const Eigen::VectorXd& wi) {
  const lapack_int n = Int(wi.size());
  lapack_int mm = 0;
  for (lapack_int j = 0; j < n; ++j) {
    if (wi(j) != 0.0 && j + 1 < n) {
      if (sel[static_cast<std::size_t>(j)] || sel[static_cast<std::size_t>(j) + 1]) mm += 2;
      ++j;
    } else if (sel[static_cast<std::size_t>(j)]) {
      mm += 1;
    }
  }
  return mm;
}

}  // namespace

namespace {

// Below order 75 DHSEQR runs its double-shift QR, DLAHQR (IPARMQ's NMIN), which in the LAPACK
// Debian ships is slower than Eigen's double-shift QR on the same matrix, so those Schur forms
// come from Eigen, standardized as LAPACK's own. Below order 16 the time is immaterial either
// way and DGEES stays: its balancing permutation and DLAHQR's deflation test (Ahues &
// Tisseur), which Eigen lacks, keep graded examples accurate. The measurements:
// docs/adr/0003-riccati-routes.md.
constexpr Eigen::Index kEigenSchurMinOrder = 16;
constexpr Eigen::Index kSmallSchurOrder = 75;

// Eigen's real Schur form brought to LAPACK's canonical form, which DTRSEN, DTRSNA and DTREVC
// require: each 2x2 diagonal block with equal diagonal entries and off-diagonal entries of
// opposite sign, a block with real eigenvalues split. DHSEQR on the 2x2 block alone does
// exactly that (DLAHQR ends every 2x2 block with DLANV2) and returns the rotation Z, applied
// here to the rest of T and to U.
RealSchur SmallRealSchur(const Eigen::MatrixXd& A, bool want_vectors) {
  RealSchur f;
  const Eigen::Index n = A.rows();
  Eigen::RealSchur<Eigen::MatrixXd> schur(A, want_vectors);
  if (schur.info() != Eigen::Success) {
    f.info = 1;
    return f;
  }
  f.info = 0;
  f.T = schur.matrixT();
  if (want_vectors) f.U = schur.matrixU();
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 2; i < n; ++i) f.T(i, j) = 0.0;
  f.wr.resize(n);
  f.wi.resize(n);
  for (Eigen::Index i = 0; i < n;) {
    if (i + 1 == n || f.T(i + 1, i) == 0.0) {
      f.wr(i) = f.T(i, i);
      f.wi(i) = 0.0;
      ++i;
      continue;
    }
    Doubles h(4), z(4), wr(2), wi(2), work(8);
    h[0] = f.T(i, i);
    h[1] = f.T(i + 1, i);
    h[2] = f.T(i, i + 1);
    h[3] = f.T(i + 1, i + 1);
    if (LAPACKE_dhseqr_work(LAPACK_COL_MAJOR, 'S', 'I', 2, 1, 2, h.get(), 2, wr.get(), wi.get(),
                            z.get(), 2, work.get(), 8) != 0) {
      f.info = 1;
      return f;
    }
    const Eigen::Matrix2d Z = Eigen::Map<const Eigen::Matrix2d>(z.get());
    f.T(i, i) = h[0];
    f.T(i + 1, i) = h[1];
    f.T(i, i + 1) = h[2];
    f.T(i + 1, i + 1) = h[3];
    if (i + 2 < n)
      f.T.block(i, i + 2, 2, n - i - 2) = (Z.transpose() * f.T.block(i, i + 2, 2, n - i - 2)).eval();
    if (i > 0) f.T.block(0, i, i, 2) = (f.T.block(0, i, i, 2) * Z).eval();
    if (want_vectors) f.U.middleCols(i, 2) = (f.U.middleCols(i, 2) * Z).eval();
    f.wr(i) = wr[0];
    f.wi(i) = wi[0];
    f.wr(i + 1) = wr[1];
    f.wi(i + 1) = wi[1];
    i += 2;
  }
  return f;
}

}  // namespace

RealSchur ComputeRealSchur(const Eigen::MatrixXd& A, bool want_vectors) {
  if (A.rows() >= kEigenSchurMinOrder && A.rows() < kSmallSchurOrder && A.allFinite())
    return SmallRealSchur(A, want_vectors);
  RealSchur f;
  const lapack_int n = Int(A.rows()), ld = std::max(1, n);
  const std::size_t un = static_cast<std::size_t>(n);
  Doubles t = Copy(A), u(want_vectors ? un * un : 1), wr(un), wi(un);
  lapack_int sdim = 0;
  double query = 0.0;
  const char jobvs = want_vectors ? 'V' : 'N';
  const lapack_int ldvs = want_vectors ? ld : 1;
  f.info = LAPACKE_dgees_work(LAPACK_COL_MAJOR, jobvs, 'N', nullptr, n, t.get(), ld, &sdim,
                              wr.get(), wi.get(), u.get(), ldvs, &query, -1, nullptr);
  if (f.info != 0) return f;
  Doubles work(Workspace(query, 3 * un + 1));
  f.info = LAPACKE_dgees_work(LAPACK_COL_MAJOR, jobvs, 'N', nullptr, n, t.get(), ld, &sdim,
                              wr.get(), wi.get(), u.get(), ldvs, work.get(),
                              static_cast<lapack_int>(work.size()), nullptr);
  f.T = ToMatrix(t, n, n);
  if (want_vectors) f.U = ToMatrix(u, n, n);
  f.wr = ToVector(wr, n);
  f.wi = ToVector(wi, n);
  return f;
}

GeneralizedSchur ComputeGeneralizedSchur(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                         bool want_q, bool want_z) {
  GeneralizedSchur f;
  const lapack_int n = Int(A.rows()), ld = std::max(1, n);
  const std::size_t un = static_cast<std::size_t>(n);
  Doubles s = Copy(A), t = Copy(B), q(want_q ? un * un : 1), z(want_z ? un * un : 1);
  Doubles ar(un), ai(un), be(un);
  lapack_int sdim = 0;
  double query = 0.0;
  const char jq = want_q ? 'V' : 'N', jz = want_z ? 'V' : 'N';
  const lapack_int ldq = want_q ? ld : 1, ldz = want_z ? ld : 1;
  f.info = LAPACKE_dgges_work(LAPACK_COL_MAJOR, jq, jz, 'N', nullptr, n, s.get(), ld, t.get(), ld,
                              &sdim, ar.get(), ai.get(), be.get(), q.get(), ldq, z.get(), ldz,
                              &query, -1, nullptr);
  if (f.info != 0) return f;
  Doubles work(Workspace(query, 8 * un + 16));
  f.info = LAPACKE_dgges_work(LAPACK_COL_MAJOR, jq, jz, 'N', nullptr, n, s.get(), ld, t.get(), ld,
                              &sdim, ar.get(), ai.get(), be.get(), q.get(), ldq, z.get(), ldz,
                              work.get(), static_cast<lapack_int>(work.size()), nullptr);
  f.S = ToMatrix(s, n, n);
  f.T = ToMatrix(t, n, n);
  if (want_q) f.Q = ToMatrix(q, n, n);
  if (want_z) f.Z = ToMatrix(z, n, n);
  f.alphar = ToVector(ar, n);
  f.alphai = ToVector(ai, n);
  f.beta = ToVector(be, n);
  return f;
}

int ReorderRealSchur(RealSchur& f, const std::vector<int>& select) {
  const lapack_int n = Int(f.T.rows()), ld = std::max(1, n);
  const std::size_t un = static_cast<std::size_t>(n);
  Aligned<lapack_logical> sel = Logicals(select);
  Doubles t = Copy(f.T), u = Copy(f.U), wr = Copy(f.wr), wi = Copy(f.wi);
  lapack_int m = 0;
  double s = 0.0, sep = 0.0;
  // The _work interface with our own arrays: LAPACKE_dtrsen passes no IWORK for JOB = 'N',
  // yet DTRSEN writes IWORK(1).
  Doubles work(un + 1);
  Aligned<lapack_int> iwork(un + 1);
  const int info = LAPACKE_dtrsen_work(LAPACK_COL_MAJOR, 'N', 'V', sel.get(), n, t.get(), ld,
                                       u.get(), ld, wr.get(), wi.get(), &m, &s, &sep, work.get(),
                                       static_cast<lapack_int>(work.size()), iwork.get(),
                                       static_cast<lapack_int>(iwork.size()));
  Store(t, f.T);
  Store(u, f.U);
  Store(wr, f.wr);
  Store(wi, f.wi);
  return info;
}

int ReorderGeneralizedSchur(GeneralizedSchur& f, const std::vector<int>& select, bool want_q) {
  const lapack_int n = Int(f.S.rows()), ld = std::max(1, n);
  const std::size_t un = static_cast<std::size_t>(n);
  Aligned<lapack_logical> sel = Logicals(select);
  Doubles s = Copy(f.S), t = Copy(f.T), z = Copy(f.Z), q = want_q ? Copy(f.Q) : Doubles(1);
  Doubles ar = Copy(f.alphar), ai = Copy(f.alphai), be = Copy(f.beta);
  lapack_int m = 0;
  double pl = 0.0, pr = 0.0, dif[2] = {0.0, 0.0};
  Doubles work(4 * un + 16);
  Aligned<lapack_int> iwork(un + 6);
  const int info = LAPACKE_dtgsen_work(
      LAPACK_COL_MAJOR, 0, want_q ? 1 : 0, 1, sel.get(), n, s.get(), ld, t.get(), ld, ar.get(),
      ai.get(), be.get(), q.get(), want_q ? ld : 1, z.get(), ld, &m, &pl, &pr, dif, work.get(),
      static_cast<lapack_int>(work.size()), iwork.get(), static_cast<lapack_int>(iwork.size()));
  Store(s, f.S);
  Store(t, f.T);
  Store(z, f.Z);
  if (want_q) Store(q, f.Q);
  Store(ar, f.alphar);
  Store(ai, f.alphai);
  Store(be, f.beta);
  return info;
}

std::vector<double> EigenvalueConditions(const RealSchur& f, const std::vector<int>& select) {
  const lapack_int n = Int(f.T.rows());
  const std::size_t un = static_cast<std::size_t>(n);
  Aligned<lapack_logical> sel = Logicals(select);
  const lapack_int mm = SelectedColumns(sel, f.wi);
  if (mm == 0) return std::vector<double>(un, std::numeric_limits<double>::quiet_NaN());
  const std::size_t umm = static_cast<std::size_t>(mm);
  Doubles t = Copy(f.T), vl(un * umm), vr(un * umm), work(3 * un + 3);
  lapack_int m = 0;
  if (LAPACKE_dtrevc_work(LAPACK_COL_MAJOR, 'B', 'S', sel.get(), n, t.get(), n, vl.get(), n,
                          vr.get(), n, mm, &m, work.get()) != 0)
    return std::vector<double>(un, 0.0);  // no estimate: treat as infinitely ill-conditioned
  Doubles s(umm), sep(umm), work2(un * (un + 6) + 1);
  Aligned<lapack_int> iwork(2 * un + 2);
  if (LAPACKE_dtrsna_work(LAPACK_COL_MAJOR, 'E', 'S', sel.get(), n, t.get(), n, vl.get(), n,
                          vr.get(), n, s.get(), sep.get(), mm, &m, work2.get(), n,
                          iwork.get()) != 0)
    return std::vector<double>(un, 0.0);
  return Unpack(sel, f.wi, s, umm);
}

std::vector<double> EigenvalueConditions(const GeneralizedSchur& f,
                                         const std::vector<int>& select) {
  const lapack_int n = Int(f.S.rows());
  const std::size_t un = static_cast<std::size_t>(n);
  Aligned<lapack_logical> sel = Logicals(select);
  const lapack_int mm = SelectedColumns(sel, f.alphai);
  if (mm == 0) return std::vector<double>(un, std::numeric_limits<double>::quiet_NaN());
  const std::size_t umm = static_cast<std::size_t>(mm);
  Doubles s = Copy(f.S), t = Copy(f.T), vl(un * umm), vr(un * umm), work(6 * un + 6);
  lapack_int m = 0;
  if (LAPACKE_dtgevc_work(LAPACK_COL_MAJOR, 'B', 'S', sel.get(), n, s.get(), n, t.get(), n,
                          vl.get(), n, vr.get(), n, mm, &m, work.get()) != 0)
    return std::vector<double>(un, 0.0);
  Doubles cond(umm), dif(umm), work2(2 * un * (un + 2) + 16);
  Aligned<lapack_int> iwork(un + 6);
  if (LAPACKE_dtgsna_work(LAPACK_COL_MAJOR, 'E', 'S', sel.get(), n, s.get(), n, t.get(), n,
                          vl.get(), n, vr.get(), n, cond.get(), dif.get(), mm, &m, work2.get(),
                          static_cast<lapack_int>(work2.size()), iwork.get()) != 0)
    return std::vector<double>(un, 0.0);
  return Unpack(sel, f.alphai, cond, umm);
}

std::vector<int> DiagonalBlockStarts(const Eigen::MatrixXd& T) {
  std::vector<int> starts;
  const int n = static_cast<int>(T.rows());
  for (int i = 0; i < n;) {
    starts.push_back(i);
    i += (i + 1 < n && T(i + 1, i) != 0.0) ? 2 : 1;
  }
  return starts;
}

}  // namespace galata::lapack
