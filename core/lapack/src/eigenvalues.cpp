// Eigenvalues of matrices and pencils, with and without balancing and condition numbers.
#include <cmath>
#include <complex>
#include <limits>

#include "buffers.hpp"
#include "galata/lapack/lapack.hpp"

namespace galata::lapack {

using detail::Aligned;
using detail::Copy;
using detail::Doubles;
using detail::Int;
using detail::Workspace;

Eigen::VectorXcd SchurEigenvalues(const Eigen::MatrixXd& A, int& info) {
  RealSchur f = ComputeRealSchur(A, false);
  info = f.info;
  Eigen::VectorXcd out(A.rows());
  for (Eigen::Index i = 0; i < A.rows(); ++i) out(i) = {f.wr(i), f.wi(i)};
  return out;
}

Eigen::VectorXcd QzEigenvalues(const Eigen::MatrixXd& A, const Eigen::MatrixXd& E, int& info) {
  const lapack_int n = Int(A.rows()), ld = std::max(1, n);
  const std::size_t un = static_cast<std::size_t>(n);
  Doubles a = Copy(A), e = Copy(E), ar(un), ai(un), be(un), dummy(1);
  double query = 0.0;
  info = LAPACKE_dggev_work(LAPACK_COL_MAJOR, 'N', 'N', n, a.get(), ld, e.get(), ld, ar.get(),
                            ai.get(), be.get(), dummy.get(), 1, dummy.get(), 1, &query, -1);
  Eigen::VectorXcd out(n);
  if (info != 0) return out;
  Doubles work(Workspace(query, 8 * un + 16));
  info = LAPACKE_dggev_work(LAPACK_COL_MAJOR, 'N', 'N', n, a.get(), ld, e.get(), ld, ar.get(),
                            ai.get(), be.get(), dummy.get(), 1, dummy.get(), 1, work.get(),
                            static_cast<lapack_int>(work.size()));
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < un; ++i)
    out(static_cast<Eigen::Index>(i)) =
        be[i] != 0.0 ? std::complex<double>(ar[i] / be[i], ai[i] / be[i])
                     : std::complex<double>(inf, 0.0);
  return out;
}

Spectrum GeneralEigenvalues(const Eigen::MatrixXd& A) {
  Spectrum out;
  const lapack_int n = Int(A.rows()), ld = std::max(1, n);
  const std::size_t un = static_cast<std::size_t>(n);
  out.values.resize(n);
  if (n == 0) {
    out.ok = true;
    return out;
  }
  Doubles a = Copy(A), wr(un), wi(un), dummy(1);
  double query = 0.0;
  lapack_int info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', n, a.get(), ld, wr.get(),
                                       wi.get(), dummy.get(), 1, dummy.get(), 1, &query, -1);
  if (info != 0) return out;
  Doubles work(Workspace(query, 3 * un + 1));
  info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', n, a.get(), ld, wr.get(), wi.get(),
                            dummy.get(), 1, dummy.get(), 1, work.get(),
                            static_cast<lapack_int>(work.size()));
  for (std::size_t i = 0; i < un; ++i) out.values(static_cast<Eigen::Index>(i)) = {wr[i], wi[i]};
  out.ok = info == 0 && out.values.allFinite();
  return out;
}

BalancedSpectrum BalancedEigenvalues(const Eigen::MatrixXd& A) {
  BalancedSpectrum out;
  const lapack_int n = Int(A.rows()), ld = std::max(1, n);
  const std::size_t un = static_cast<std::size_t>(n);
  out.values.resize(n);
  out.rcond.resize(n);
  if (n == 0) {
    out.ok = true;
    return out;
  }
  // Condition numbers of the eigenvalues need both eigenvector sets (SENSE = 'E').
  Doubles a = Copy(A), wr(un), wi(un), scale(un), rconde(un), rcondv(un), vl(un * un), vr(un * un);
  Aligned<lapack_int> iwork(2 * un);
  lapack_int ilo = 0, ihi = 0;
  double abnrm = 0.0, query = 0.0;
  lapack_int info = LAPACKE_dgeevx_work(LAPACK_COL_MAJOR, 'B', 'V', 'V', 'E', n, a.get(), ld,
                                        wr.get(), wi.get(), vl.get(), ld, vr.get(), ld, &ilo, &ihi,
                                        scale.get(), &abnrm, rconde.get(), rcondv.get(), &query,
                                        -1, iwork.get());
  if (info != 0) return out;
  Doubles work(Workspace(query, un * (un + 6) + 1));
  info = LAPACKE_dgeevx_work(LAPACK_COL_MAJOR, 'B', 'V', 'V', 'E', n, a.get(), ld, wr.get(),
                             wi.get(), vl.get(), ld, vr.get(), ld, &ilo, &ihi, scale.get(),
                             &abnrm, rconde.get(), rcondv.get(), work.get(),
                             static_cast<lapack_int>(work.size()), iwork.get());
  for (std::size_t i = 0; i < un; ++i) {
    out.values(static_cast<Eigen::Index>(i)) = {wr[i], wi[i]};
    out.rcond(static_cast<Eigen::Index>(i)) = rconde[i];
  }
  out.ilo = static_cast<int>(ilo);
  out.ihi = static_cast<int>(ihi);
  out.balanced_norm1 = abnrm;
  out.ok = info == 0 && out.values.allFinite();
  return out;
}

PencilSpectrum PencilEigenvalues(const Eigen::MatrixXd& M, const Eigen::MatrixXd& N) {
  PencilSpectrum out;
  const lapack_int n = Int(M.rows()), ld = std::max(1, n);
  const std::size_t un = static_cast<std::size_t>(n);
  out.alpha.resize(n);
  out.beta.resize(n);
  if (n == 0) {
    out.ok = true;
    return out;
  }
  Doubles m = Copy(M), nn = Copy(N), ar(un), ai(un), be(un), lscale(un), rscale(un), dummy(1),
      rconde(1), rcondv(1);
  Aligned<lapack_int> iwork(un + 6);
  Aligned<lapack_logical> bwork(un);
  lapack_int ilo = 0, ihi = 0;
  double abnrm = 0.0, bbnrm = 0.0, query = 0.0;
  lapack_int info = LAPACKE_dggevx_work(
      LAPACK_COL_MAJOR, 'B', 'N', 'N', 'N', n, m.get(), ld, nn.get(), ld, ar.get(), ai.get(),
      be.get(), dummy.get(), 1, dummy.get(), 1, &ilo, &ihi, lscale.get(), rscale.get(), &abnrm,
      &bbnrm, rconde.get(), rcondv.get(), &query, -1, iwork.get(), bwork.get());
  if (info != 0) return out;
  Doubles work(Workspace(query, 6 * un + 1));
  info = LAPACKE_dggevx_work(LAPACK_COL_MAJOR, 'B', 'N', 'N', 'N', n, m.get(), ld, nn.get(), ld,
                             ar.get(), ai.get(), be.get(), dummy.get(), 1, dummy.get(), 1, &ilo,
                             &ihi, lscale.get(), rscale.get(), &abnrm, &bbnrm, rconde.get(),
                             rcondv.get(), work.get(), static_cast<lapack_int>(work.size()),
                             iwork.get(), bwork.get());
  for (std::size_t i = 0; i < un; ++i) {
    out.alpha(static_cast<Eigen::Index>(i)) = {ar[i], ai[i]};
    out.beta(static_cast<Eigen::Index>(i)) = be[i];
  }
  out.ok = info == 0 && out.alpha.allFinite() && out.beta.allFinite();
  return out;
}

}  // namespace galata::lapack
