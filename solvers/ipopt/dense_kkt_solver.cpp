#include "dense_kkt_solver.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <vector>

#include <HSLLoader.h>

#include "galata/lapack/lapack.hpp"

namespace galata::ipopt_detail {
namespace {

std::atomic<long long> factorizations{0};

// IW holds [offset of the dense factor in A, n, spare, pivots...].
constexpr int kIwHeader = 3;

void ClearInfo(int* info) { std::fill(info, info + 20, 0); }

}  // namespace

void DenseMa27Id(int* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
  cntl[0] = 0.1;  // MA27's default pivot threshold; Bunch-Kaufman chooses its own pivots
}

void DenseMa27Ad(int* n, int* nz, const int* irn, const int* icn, int*, int*, int*, int*,
                 int* nsteps, int*, int*, double*, int* info, double* ops) {
  ClearInfo(info);
  if (*n < 1 || *nz < 0) {
    info[0] = *n < 1 ? -1 : -2;  // MA27: N or NZ out of range
    return;
  }
  for (int k = 0; k < *nz; ++k)
    if (irn[k] < 1 || irn[k] > *n || icn[k] < 1 || icn[k] > *n) {
      info[0] = 1;  // an index out of range: Ipopt treats it as fatal and says so
      info[1] = k + 1;
      return;
    }
  const long long order = *n;
  const long long la = *nz + order * (order + 1);
  if (la > std::numeric_limits<int>::max() / 8) {  // Ipopt allocates 5 x NRLNEC as an int
    info[0] = -4;
    return;
  }
  info[4] = static_cast<int>(la);  // NRLNEC: values, the dense factor, the scaling
  info[5] = kIwHeader + *n;                   // NIRNEC: header and pivots
  info[8] = static_cast<int>(order * order);  // reals held by the factor
  info[9] = *n;
  *nsteps = 1;
  *ops = static_cast<double>(order * order * order) / 3.0;
}

void DenseMa27Bd(int* n, int* nz, const int* irn, const int* icn, double* a, int* la, int* iw,
                 int* liw, int*, int*, int* maxfrt, int*, int*, double*, int* info) {
  factorizations.fetch_add(1, std::memory_order_relaxed);
  ClearInfo(info);
  const int order = *n;
  const long long needed = *nz + static_cast<long long>(order) * (order + 1);
  if (*liw < kIwHeader + order) {
    info[0] = -3;
    info[1] = kIwHeader + order;
    return;
  }
  if (*la < needed) {
    info[0] = -4;
    info[1] = static_cast<int>(needed);
    return;
  }
  // Assemble the lower triangle (duplicates are summed, either triangle accepted, as MA27).
  const long long nn = static_cast<long long>(order) * order;
  double* f = a + *nz;
  double* scale = f + nn;
  std::fill(f, f + nn, 0.0);
  auto at = [&](int i, int j) -> double& { return f[i + static_cast<long long>(j) * order]; };
  for (int k = 0; k < *nz; ++k) {
    if (!std::isfinite(a[k])) {
      info[0] = -5;  // MA27: the matrix could not be factorized
      return;
    }
    at(std::max(irn[k], icn[k]) - 1, std::min(irn[k], icn[k]) - 1) += a[k];
  }
  // Symmetric equilibration (Ruiz, with power-of-two factors so that S A S is exact): the
  // factor is of S A S with every row's largest entry in [1/2, 4), as MUMPS's automatic
  // scaling does for Ipopt in spirit; it keeps badly scaled KKT systems accurate. A
  // congruence, so the inertia is A's.
  std::fill(scale, scale + order, 1.0);
  std::vector<double> row_max(order), factor(order);
  for (int sweep = 0; sweep < 20; ++sweep) {
    std::fill(row_max.begin(), row_max.end(), 0.0);
    for (int j = 0; j < order; ++j)
      for (int i = j; i < order; ++i) {
        const double v = std::abs(at(i, j));
        row_max[i] = std::max(row_max[i], v);
        row_max[j] = std::max(row_max[j], v);
      }
    bool changed = false;
    for (int i = 0; i < order; ++i) {
      // row max 2^e becomes about 2^(e - 2 (e / 2)); a zero row is left alone
      const int e = row_max[i] > 0.0 ? std::ilogb(row_max[i]) : 0;
      factor[i] = std::ldexp(1.0, -(e / 2));
      changed = changed || e / 2 != 0;
      scale[i] *= factor[i];
    }
    if (!changed) break;
    for (int j = 0; j < order; ++j)
      for (int i = j; i < order; ++i) at(i, j) *= factor[i] * factor[j];
  }
  int* ipiv = iw + kIwHeader;
  iw[0] = *nz;
  iw[1] = order;
  iw[2] = 0;
  const int status = lapack::FactorSymmetricIndefinite(f, order, ipiv);
  if (status < 0) {
    info[0] = -5;
    return;
  }
  // Inertia from D (1x1 and 2x2 blocks). As MA27 with its default CNTL(3) = 0, only an exactly
  // zero eigenvalue of D counts as zero (LAPACK's info > 0): the matrix is then reported rank
  // deficient and Ipopt regularises it.
  int negative = 0, zero = 0;
  auto classify = [&](double lambda) {
    if (!(lambda != 0.0)) ++zero;
    else if (lambda < 0.0) ++negative;
  };
  for (int k = 0; k < order;) {
    if (ipiv[k] > 0 || k + 1 == order) {
      classify(at(k, k));
      k += 1;
    } else {
      const double d = at(k, k), b = at(k + 1, k), c = at(k + 1, k + 1);
      const double mean = 0.5 * (d + c), radius = std::hypot(0.5 * (d - c), b);
      classify(mean + radius);
      classify(mean - radius);
      k += 2;
    }
  }
  info[14] = negative;
  if (zero > 0) {
    info[0] = 3;  // rank deficient: Ipopt regularises and factorizes again
    info[1] = order - zero;
  }
  info[8] = order * order;
  *maxfrt = 1;
}

void DenseMa27Cd(int* n, double* a, int*, int* iw, int*, double*, int*, double* rhs, int*, int*,
                 int*, double*) {
  // x = S (S A S)^-1 S b
  const int order = *n;
  const double* f = a + iw[0];
  const double* scale = f + static_cast<long long>(order) * order;
  for (int i = 0; i < order; ++i) rhs[i] *= scale[i];
  lapack::SolveSymmetricIndefinite(f, order, iw + kIwHeader, rhs);
  for (int i = 0; i < order; ++i) rhs[i] *= scale[i];
}

long long DenseKktFactorizations() { return factorizations.load(std::memory_order_relaxed); }

void RegisterDenseKktSolverWithIpopt() {
  static std::once_flag once;
  std::call_once(once, [] { LSL_setMA27(&DenseMa27Ad, &DenseMa27Bd, &DenseMa27Cd, &DenseMa27Id); });
}

}  // namespace galata::ipopt_detail
