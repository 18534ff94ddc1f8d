#include "lapack_eigen.hpp"

#include <lapacke.h>

#include <limits>
#include <vector>

namespace galata::robustness::detail {

Eigenvalues GeneralEigenvalues(Eigen::MatrixXd matrix) {
  Eigenvalues out;
  const lapack_int n = static_cast<lapack_int>(matrix.rows());
  out.values.resize(n);
  if (n == 0) {
    out.ok = true;
    return out;
  }
  std::vector<double> wr(static_cast<std::size_t>(n)), wi(static_cast<std::size_t>(n));
  double unused = 0.0;
  const lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', n, matrix.data(), n, wr.data(),
                                        wi.data(), &unused, 1, &unused, 1);
  for (lapack_int i = 0; i < n; ++i)
    out.values(i) = {wr[static_cast<std::size_t>(i)], wi[static_cast<std::size_t>(i)]};
  out.ok = info == 0 && out.values.allFinite();
  return out;
}

ConditionedEigenvalues EigenvaluesWithErrorBounds(Eigen::MatrixXd matrix) {
  ConditionedEigenvalues out;
  const lapack_int n = static_cast<lapack_int>(matrix.rows());
  out.values.resize(n);
  out.error_bounds.resize(n);
  if (n == 0) {
    out.ok = true;
    return out;
  }
  const auto un = static_cast<std::size_t>(n);
  std::vector<double> wr(un), wi(un), scale(un), rconde(un), rcondv(un), vl(un * un), vr(un * un);
  lapack_int ilo = 0, ihi = 0;
  double abnrm = 0.0;
  // Condition numbers of the eigenvalues need both eigenvector sets (SENSE = 'E').
  const lapack_int info = LAPACKE_dgeevx(LAPACK_COL_MAJOR, 'B', 'V', 'V', 'E', n, matrix.data(), n,
                                         wr.data(), wi.data(), vl.data(), n, vr.data(), n, &ilo,
                                         &ihi, scale.data(), &abnrm, rconde.data(), rcondv.data());
  const double eps = std::numeric_limits<double>::epsilon();
  for (lapack_int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out.values(i) = {wr[k], wi[k]};
    const bool isolated = i + 1 < ilo || i + 1 > ihi || ilo == ihi;
    out.error_bounds(i) = isolated ? 0.0
                          : rconde[k] > 0.0 ? eps * abnrm / rconde[k]
                                            : std::numeric_limits<double>::infinity();
  }
  out.ok = info == 0 && out.values.allFinite();
  return out;
}

Eigenvalues HessenbergEigenvalues(Eigen::MatrixXd hessenberg) {
  Eigenvalues out;
  const lapack_int n = static_cast<lapack_int>(hessenberg.rows());
  out.values.resize(n);
  if (n == 0) {
    out.ok = true;
    return out;
  }
  std::vector<double> wr(static_cast<std::size_t>(n)), wi(static_cast<std::size_t>(n));
  double unused = 0.0;
  const lapack_int info = LAPACKE_dhseqr(LAPACK_COL_MAJOR, 'E', 'N', n, 1, n, hessenberg.data(), n,
                                         wr.data(), wi.data(), &unused, 1);
  for (lapack_int i = 0; i < n; ++i)
    out.values(i) = {wr[static_cast<std::size_t>(i)], wi[static_cast<std::size_t>(i)]};
  out.ok = info == 0 && out.values.allFinite();
  return out;
}

GeneralizedEigenvalues PencilEigenvalues(Eigen::MatrixXd m, Eigen::MatrixXd n) {
  GeneralizedEigenvalues out;
  const lapack_int size = static_cast<lapack_int>(m.rows());
  out.alpha.resize(size);
  out.beta.resize(size);
  if (size == 0) {
    out.ok = true;
    return out;
  }
  std::vector<double> ar(static_cast<std::size_t>(size)), ai(static_cast<std::size_t>(size)),
      be(static_cast<std::size_t>(size));
  double unused = 0.0;
  // Permute and scale the pencil first (DGGBAL, Ward 1981): the pencils built from a system
  // mix blocks like A, B B^T and C^T C whose scales can differ by many orders of magnitude.
  std::vector<double> lscale(static_cast<std::size_t>(size)),
      rscale(static_cast<std::size_t>(size));
  lapack_int ilo = 0, ihi = 0;
  double abnrm = 0.0, bbnrm = 0.0;
  const lapack_int info =
      LAPACKE_dggevx(LAPACK_COL_MAJOR, 'B', 'N', 'N', 'N', size, m.data(), size, n.data(), size,
                     ar.data(), ai.data(), be.data(), &unused, 1, &unused, 1, &ilo, &ihi,
                     lscale.data(), rscale.data(), &abnrm, &bbnrm, nullptr, nullptr);
  for (lapack_int i = 0; i < size; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out.alpha(i) = {ar[k], ai[k]};
    out.beta(i) = be[k];
  }
  out.ok = info == 0 && out.alpha.allFinite() && out.beta.allFinite();
  return out;
}

}  // namespace galata::robustness::detail
