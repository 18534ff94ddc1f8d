#include "galata/riccati/lqr.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>

#include "galata/testing/matrix_compare.hpp"

namespace galata::riccati {
namespace {

using Eigen::MatrixXd;
using galata::testing::MatrixNear;

TEST(Lqr, DoubleIntegratorMatchesTheClosedForm) {
  // x'' = u with Q = diag(q1, q2), R = r: K = [sqrt(q1/r), sqrt(q2/r + 2 sqrt(q1/r))] and
  // P = [k1 k2 r ... ] from P B = K' r; closed-loop poles solve s^2 + k2 s + k1 = 0.
  const MatrixXd A = (MatrixXd(2, 2) << 0.0, 1.0, 0.0, 0.0).finished();
  const MatrixXd B = (MatrixXd(2, 1) << 0.0, 1.0).finished();
  for (const auto& [q1, q2, r] : {std::tuple{1.0, 1.0, 1.0}, std::tuple{4.0, 0.0, 0.25},
                                  std::tuple{100.0, 10.0, 0.01}}) {
    MatrixXd Q = MatrixXd::Zero(2, 2);
    Q(0, 0) = q1;
    Q(1, 1) = q2;
    const LqrResult lqr = Lqr(A, B, Q, MatrixXd::Constant(1, 1, r));
    ASSERT_TRUE(lqr.ok()) << lqr.riccati.message;
    const double k1 = std::sqrt(q1 / r), k2 = std::sqrt(q2 / r + 2.0 * k1);
    EXPECT_TRUE(MatrixNear(*lqr.gain, (MatrixXd(1, 2) << k1, k2).finished(), 0.0, 1e-14));
    const MatrixXd P = (MatrixXd(2, 2) << r * k1 * k2, r * k1, r * k1, r * k2).finished();
    EXPECT_TRUE(MatrixNear(*lqr.solution, P, 0.0, 1e-14));
    for (Eigen::Index i = 0; i < 2; ++i) {
      const std::complex<double> s = lqr.closed_loop_poles(i);
      EXPECT_NEAR(std::abs(s * s + k2 * s + k1), 0.0, 1e-12 * (1.0 + k1));
    }
  }
}

TEST(Lqr, ClosedLoopPolesAreTheEigenvaluesOfAMinusBK) {
  const MatrixXd A = (MatrixXd(3, 3) << 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, -2.0, 0.5).finished();
  const MatrixXd B = (MatrixXd(3, 1) << 0.0, 0.0, 1.0).finished();
  const LqrResult lqr = Lqr(A, B, MatrixXd::Identity(3, 3), MatrixXd::Identity(1, 1));
  ASSERT_TRUE(lqr.ok());
  Eigen::VectorXcd expected = Eigen::EigenSolver<MatrixXd>(A - B * *lqr.gain).eigenvalues();
  Eigen::VectorXcd got = lqr.closed_loop_poles;
  auto by_real = [](Eigen::VectorXcd v) {
    std::sort(v.data(), v.data() + v.size(), [](auto a, auto b) {
      return a.real() < b.real() || (a.real() == b.real() && a.imag() < b.imag());
    });
    return v;
  };
  EXPECT_TRUE(MatrixNear(by_real(got), by_real(expected), 1e-12, 0.0));
}

TEST(DLqr, ScalarMatchesTheClosedForm) {
  // K = a b x / (r + b^2 x) with x the stabilising root of the scalar DARE.
  const double a = 1.2, b = 0.5, q = 2.0, r = 0.3;
  const LqrResult lqr = DLqr(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, b),
                             MatrixXd::Constant(1, 1, q), MatrixXd::Constant(1, 1, r));
  ASSERT_TRUE(lqr.ok()) << lqr.riccati.message;
  const double t = r * (a * a - 1.0) + q * b * b;
  const double x = (t + std::sqrt(t * t + 4.0 * b * b * q * r)) / (2.0 * b * b);
  EXPECT_NEAR((*lqr.gain)(0, 0), a * b * x / (r + b * b * x), 1e-15);
  EXPECT_LT(std::abs(lqr.closed_loop_poles(0)), 1.0);
}

TEST(Lqr, FailureLeavesTheGainEmptyAndKeepsTheEvidence) {
  const MatrixXd A = (MatrixXd(2, 2) << 1.0, 0.0, 0.0, -1.0).finished();
  const MatrixXd B = (MatrixXd(2, 1) << 0.0, 1.0).finished();
  const LqrResult lqr = Lqr(A, B, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1));
  EXPECT_FALSE(lqr.ok());
  EXPECT_FALSE(lqr.gain.has_value());
  EXPECT_FALSE(lqr.solution.has_value());
  EXPECT_EQ(lqr.closed_loop_poles.size(), 0);
  EXPECT_EQ(lqr.riccati.status, RiccatiStatus::kNotStabilisable);
}

}  // namespace
}  // namespace galata::riccati
