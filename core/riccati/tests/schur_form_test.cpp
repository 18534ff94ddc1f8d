// The real Schur forms behind every Riccati route: at orders 16..74 they come from Eigen's QR
// brought to LAPACK's canonical form, otherwise from DGEES. Both must be what DTRSEN,
// DTRSNA and DTREVC expect, and reorderable.
#include <algorithm>
#include <complex>
#include <random>
#include <vector>

#include <Eigen/QR>
#include <gtest/gtest.h>

#include "galata/lapack/lapack.hpp"

namespace galata::riccati::detail {
namespace {

using Eigen::MatrixXd;

// Q D Q' with Q orthogonal (Householder QR of a matrix from std::mt19937, whose sequence the
// standard fixes) and D block diagonal: rotations a +- i w, real eigenvalues, and 2x2 blocks
// with real eigenvalues ([1 4; 1 1]: 3 and -1) that the canonical form must split.
struct Known {
  MatrixXd A;
  std::vector<std::complex<double>> eigenvalues;
};

Known MakeKnown(int blocks) {
  const int n = 3 * blocks;
  MatrixXd D = MatrixXd::Zero(n, n);
  Known k;
  for (int b = 0; b < blocks; ++b) {
    const int i = 3 * b;
    const double a = -2.0 + 0.37 * b, w = 0.5 + 0.11 * b;
    if (b % 3 == 2) {
      D.block<2, 2>(i, i) << 1.0 + a, 4.0, 1.0, 1.0 + a;
      k.eigenvalues.push_back({3.0 + a, 0.0});
      k.eigenvalues.push_back({-1.0 + a, 0.0});
    } else {
      D.block<2, 2>(i, i) << a, w, -w, a;
      k.eigenvalues.push_back({a, w});
      k.eigenvalues.push_back({a, -w});
    }
    D(i + 2, i + 2) = 0.3 - 0.21 * b;
    k.eigenvalues.push_back({0.3 - 0.21 * b, 0.0});
    if (i + 3 < n) D(i, i + 3) = 0.5;  // coupling between blocks
  }
  std::mt19937 gen(1216);
  MatrixXd G(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) G(i, j) = static_cast<double>(gen()) / 4294967296.0 - 0.5;
  const MatrixXd Q = Eigen::HouseholderQR<MatrixXd>(G).householderQ();
  k.A = Q * D * Q.transpose();
  return k;
}

std::vector<std::complex<double>> Sorted(std::vector<std::complex<double>> v) {
  std::sort(v.begin(), v.end(), [](auto x, auto y) {
    return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
  });
  return v;
}

void ExpectCanonical(const lapack::RealSchur& f, const MatrixXd& A, const char* what) {
  const Eigen::Index n = A.rows();
  ASSERT_EQ(f.info, 0) << what;
  const double tol = 10.0 * static_cast<double>(n) * 2.2e-16;  // backward stable: O(n eps)
  EXPECT_LT((f.U.transpose() * f.U - MatrixXd::Identity(n, n)).norm(), tol) << what;
  EXPECT_LT((f.U * f.T * f.U.transpose() - A).norm(), tol * A.norm()) << what;
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 2; i < n; ++i) ASSERT_EQ(f.T(i, j), 0.0) << what;
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    if (f.T(i + 1, i) == 0.0) {
      EXPECT_EQ(f.wi(i), 0.0) << what << " at " << i;
      continue;
    }
    // A 2x2 block: standardized, complex eigenvalues, and not followed by another.
    EXPECT_EQ(f.T(i, i), f.T(i + 1, i + 1)) << what << " at " << i;
    EXPECT_LT(f.T(i, i + 1) * f.T(i + 1, i), 0.0) << what << " at " << i;
    EXPECT_GT(f.wi(i), 0.0) << what << " at " << i;
    EXPECT_EQ(f.wi(i + 1), -f.wi(i)) << what << " at " << i;
    if (i + 2 < n) EXPECT_EQ(f.T(i + 2, i + 1), 0.0) << what << " at " << i;
    ++i;
  }
}

TEST(RealSchurForm, IsLapacksCanonicalFormWithTheKnownEigenvaluesOnBothPaths) {
  for (const int blocks : {3, 8, 24, 27}) {  // n = 9 and 81 (DGEES); 24 and 72 (Eigen's QR)
    const Known k = MakeKnown(blocks);
    const lapack::RealSchur f = lapack::ComputeRealSchur(k.A, true);
    const std::string what = "n = " + std::to_string(k.A.rows());
    ExpectCanonical(f, k.A, what.c_str());
    std::vector<std::complex<double>> computed;
    for (Eigen::Index i = 0; i < k.A.rows(); ++i) computed.push_back({f.wr(i), f.wi(i)});
    const auto want = Sorted(k.eigenvalues), got = Sorted(computed);
    for (std::size_t i = 0; i < want.size(); ++i)
      EXPECT_LT(std::abs(got[i] - want[i]), 1e-12) << what << ": eigenvalue " << want[i];
    const lapack::RealSchur values_only = lapack::ComputeRealSchur(k.A, false);
    ASSERT_EQ(values_only.info, 0);
    for (Eigen::Index i = 0; i < k.A.rows(); ++i) {
      EXPECT_EQ(values_only.wr(i), f.wr(i)) << what;  // the same QR, without U
      EXPECT_EQ(values_only.wi(i), f.wi(i)) << what;
    }
  }
}

TEST(RealSchurForm, ReordersTheLeftHalfPlaneToTheLeadingBlock) {
  for (const int blocks : {8, 27}) {
    const Known k = MakeKnown(blocks);
    lapack::RealSchur f = lapack::ComputeRealSchur(k.A, true);
    std::vector<int> select(k.A.rows());
    int count = 0;
    for (Eigen::Index i = 0; i < k.A.rows(); ++i) count += select[i] = f.wr(i) < 0.0 ? 1 : 0;
    ASSERT_EQ(lapack::ReorderRealSchur(f, select), 0);
    const std::string what = "n = " + std::to_string(k.A.rows()) + " reordered";
    ExpectCanonical(f, k.A, what.c_str());
    for (int i = 0; i < static_cast<int>(k.A.rows()); ++i)
      EXPECT_EQ(f.wr(i) < 0.0, i < count) << what << " at " << i;
  }
}

}  // namespace
}  // namespace galata::riccati::detail
