// Balancing, QL, condition estimates and the symmetric indefinite factorization.
#include <algorithm>
#include <cstring>
#include <vector>

#include "buffers.hpp"
#include "galata/lapack/lapack.hpp"

namespace galata::lapack {

using detail::Aligned;
using detail::Copy;
using detail::Doubles;
using detail::Int;
using detail::Store;
using detail::ToVector;
using detail::Workspace;

Eigen::VectorXd BalanceByScaling(Eigen::MatrixXd& A) {
  const lapack_int n = Int(A.rows()), ld = std::max(1, n);
  if (n == 0) return Eigen::VectorXd();
  Doubles a = Copy(A), scale(static_cast<std::size_t>(n));
  lapack_int ilo = 0, ihi = 0;
  if (LAPACKE_dgebal_work(LAPACK_COL_MAJOR, 'S', n, a.get(), ld, &ilo, &ihi, scale.get()) != 0)
    return Eigen::VectorXd();
  Store(a, A);
  return ToVector(scale, n);
}

int ApplyQlTranspose(const Eigen::MatrixXd& C, std::vector<Eigen::MatrixXd*> targets) {
  const lapack_int rows = Int(C.rows()), cols = Int(C.cols());
  if (cols == 0) return 0;
  Doubles ql = Copy(C), tau(static_cast<std::size_t>(std::min(rows, cols)));
  double query = 0.0;
  lapack_int info = LAPACKE_dgeqlf_work(LAPACK_COL_MAJOR, rows, cols, ql.get(), rows, tau.get(),
                                        &query, -1);
  if (info != 0) return info;
  Doubles work(Workspace(query, static_cast<std::size_t>(cols) + 1));
  info = LAPACKE_dgeqlf_work(LAPACK_COL_MAJOR, rows, cols, ql.get(), rows, tau.get(), work.get(),
                             static_cast<lapack_int>(work.size()));
  if (info != 0) return info;
  for (Eigen::MatrixXd* t : targets) {
    Doubles c = Copy(*t);
    const lapack_int nc = Int(t->cols());
    info = LAPACKE_dormql_work(LAPACK_COL_MAJOR, 'L', 'T', rows, nc, cols, ql.get(), rows,
                               tau.get(), c.get(), rows, &query, -1);
    if (info != 0) return info;
    Doubles w(Workspace(query, static_cast<std::size_t>(nc) + 1));
    info = LAPACKE_dormql_work(LAPACK_COL_MAJOR, 'L', 'T', rows, nc, cols, ql.get(), rows,
                               tau.get(), c.get(), rows, w.get(), static_cast<lapack_int>(w.size()));
    if (info != 0) return info;
    Store(c, *t);
  }
  return 0;
}

double ReciprocalCondition(const Eigen::MatrixXd& M) {
  const lapack_int n = Int(M.rows());
  if (n == 0) return 1.0;
  if (!M.allFinite()) return 0.0;
  const double anorm = M.cwiseAbs().colwise().sum().maxCoeff();
  if (anorm == 0.0) return 0.0;
  const std::size_t un = static_cast<std::size_t>(n);
  Doubles lu = Copy(M), work(4 * un + 4);
  Aligned<lapack_int> ipiv(un), iwork(un + 1);
  if (LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, n, n, lu.get(), n, ipiv.get()) != 0) return 0.0;
  double rcond = 0.0;
  if (LAPACKE_dgecon_work(LAPACK_COL_MAJOR, '1', n, lu.get(), n, anorm, &rcond, work.get(),
                          iwork.get()) != 0)
    return 0.0;
  return rcond;
}

namespace {
// DSYTRF's blocked workspace: 64 columns, its block size on every LAPACK galata has met.
std::size_t SytrfWorkspace(int order) { return 64 * static_cast<std::size_t>(std::max(order, 1)); }
}  // namespace

int FactorSymmetricIndefinite(double* a, int order, int* pivots) {
  const std::size_t nn = static_cast<std::size_t>(order) * static_cast<std::size_t>(order);
  Doubles f = Copy(a, nn), work(SytrfWorkspace(order));
  Aligned<lapack_int> ipiv(static_cast<std::size_t>(order));
  const lapack_int info =
      LAPACKE_dsytrf_work(LAPACK_COL_MAJOR, 'L', order, f.get(), std::max(order, 1), ipiv.get(),
                          work.get(), static_cast<lapack_int>(work.size()));
  std::memcpy(a, f.get(), sizeof(double) * nn);
  for (int i = 0; i < order; ++i) pivots[i] = static_cast<int>(ipiv[static_cast<std::size_t>(i)]);
  return static_cast<int>(info);
}

int SolveSymmetricIndefinite(const double* factor, int order, const int* pivots, double* rhs) {
  const std::size_t n = static_cast<std::size_t>(order);
  Doubles f = Copy(factor, n * n), b = Copy(rhs, n);
  Aligned<lapack_int> ipiv(n);
  for (std::size_t i = 0; i < n; ++i) ipiv[i] = pivots[i];
  const lapack_int info = LAPACKE_dsytrs_work(LAPACK_COL_MAJOR, 'L', order, 1, f.get(),
                                              std::max(order, 1), ipiv.get(), b.get(),
                                              std::max(order, 1));
  std::memcpy(rhs, b.get(), sizeof(double) * n);
  return static_cast<int>(info);
}

}  // namespace galata::lapack
