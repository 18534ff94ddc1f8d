#include "lapack_eigen.hpp"

#include <lapacke.h>

#include <cmath>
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
  // The first-order bound grows without limit as an eigenvalue approaches a defective one
  // (rcond -> 0), where the true error is of order (eps ||A||)^(1/k) for a k-fold cluster.
  // Elsner's theorem bounds every eigenvalue's variation rigorously for any matrix:
  // (||A|| + ||A + E||)^(1 - 1/m) ||E||^(1/m) with m the order of the block QR worked on and
  // ||E|| <= m eps ||A|| its backward error (||A||_2 <= sqrt(m) ||A||_1): no bound exceeds it.
  const int m = static_cast<int>(ihi - ilo + 1);
  const double norm2 = std::sqrt(static_cast<double>(m)) * abnrm;
  const double backward = m * eps * norm2;
  const double elsner = std::pow(2.0 * norm2 + backward, 1.0 - 1.0 / m) * std::pow(backward, 1.0 / m);
  auto isolated = [&](lapack_int i) { return i + 1 < ilo || i + 1 > ihi || ilo == ihi; };
  for (lapack_int i = 0; i < n; ++i)
    out.values(i) = {wr[static_cast<std::size_t>(i)], wi[static_cast<std::size_t>(i)]};
  for (lapack_int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (isolated(i)) {
      out.error_bounds(i) = 0.0;
      continue;
    }
    double bound = rconde[k] > 0.0 ? eps * abnrm / rconde[k] : std::numeric_limits<double>::infinity();
    // The first-order bound is blind to clusters: a k-fold defective eigenvalue is computed as
    // k values about ||A|| (m eps)^(1/k) apart, each with a modest condition number. Where k
    // computed values lie that close together, the bound is that radius.
    // Folds whose radius stays below 1% of ||A|| (up to about 6): beyond, any compact spectrum
    // would count as one cluster.
    for (int fold = 2; fold <= m; ++fold) {
      const double radius = 2.0 * norm2 * std::pow(m * eps, 1.0 / fold);
      if (radius > 1e-2 * norm2) break;
      int near = 0;
      for (lapack_int j = 0; j < n; ++j)
        if (!isolated(j) && std::abs(out.values(j) - out.values(i)) <= radius) ++near;
      if (near >= fold) bound = std::max(bound, radius);
    }
    out.error_bounds(i) = std::min(bound, elsner);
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
