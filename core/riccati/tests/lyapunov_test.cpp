#include "galata/riccati/lyapunov.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "galata/testing/matrix_compare.hpp"
#include "test_support.hpp"

namespace galata::riccati {
namespace {

using Eigen::MatrixXd;
using galata::testing::MatrixNear;

// A stable matrix with a complex pair (a 2x2 Schur block) and two real eigenvalues.
MatrixXd StableWithComplexPair() {
  return (MatrixXd(4, 4) << -1.0, 2.0, 0.5, 0.0, -2.0, -1.0, 0.0, 0.3, 0.1, 0.0, -3.0, 1.0,
          0.0, 0.2, 0.0, -0.5).finished();
}

MatrixXd SymmetricPositive(int n) {
  MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = 1.0 / (1.0 + i + j);  // Hilbert-like, positive
  return M + MatrixXd::Identity(n, n);
}

TEST(Lyapunov, ScalarEquationMatchesTheClosedForm) {
  // a x + x a + q = 0  =>  x = -q / (2 a).
  for (double a : {-0.5, -3.0, -1e3}) {
    const LyapunovResult r = SolveLyapunov(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, 2.0));
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_NEAR((*r.solution)(0, 0), -2.0 / (2.0 * a), 1e-15 * std::abs(1.0 / a));
  }
}

TEST(Lyapunov, DiagonalMatrixGivesMinusQijOverTheSumOfEigenvalues) {
  const Eigen::Vector3d lambda(-1.0, -2.5, -7.0);
  const MatrixXd A = lambda.asDiagonal();
  const MatrixXd Q = SymmetricPositive(3);
  MatrixXd expected(3, 3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) expected(i, j) = -Q(i, j) / (lambda(i) + lambda(j));
  const LyapunovResult r = SolveLyapunov(A, Q);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(MatrixNear(*r.solution, expected, 0.0, 1e-15));
}

TEST(Lyapunov, ComplexEigenvaluesAgreeWithTheKroneckerSolution) {
  const MatrixXd A = StableWithComplexPair();
  const MatrixXd Q = SymmetricPositive(4);
  const LyapunovResult r = SolveLyapunov(A, Q);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(MatrixNear(*r.solution, testing::KroneckerLyapunov(A, Q, MatrixXd::Identity(4, 4)),
                         0.0, 1e-13));
  EXPECT_LT(r.residual, 1e-15);
  EXPECT_TRUE(MatrixNear(*r.solution, r.solution->transpose(), 0.0, 0.0));
}

TEST(Lyapunov, GeneralizedEquationAgreesWithTheKroneckerSolution) {
  const MatrixXd A = StableWithComplexPair();
  const MatrixXd E = (MatrixXd(4, 4) << 2.0, 0.1, 0.0, 0.3, 0.0, 1.0, 0.2, 0.0, 0.1, 0.0, 1.5,
                      0.0, 0.0, 0.4, 0.0, 0.8).finished();
  const MatrixXd Q = SymmetricPositive(4);
  const LyapunovResult r = SolveLyapunov(A, Q, E);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(MatrixNear(*r.solution, testing::KroneckerLyapunov(A, Q, E), 0.0, 1e-13));
  EXPECT_LT(r.residual, 1e-15);
}

TEST(Lyapunov, LargerRandomEquationHasAResidualAtRoundingLevel) {
  const int n = 40;
  MatrixXd A = MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = std::sin(1.0 + i * 7 + j * 3);  // deterministic
  A -= (A.cwiseAbs().rowwise().sum().maxCoeff() + 1.0) * MatrixXd::Identity(n, n);  // stable
  const LyapunovResult r = SolveLyapunov(A, SymmetricPositive(n));
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_LT(r.residual, 1e-14);
}

TEST(Lyapunov, OperatorWithEigenvaluesSummingToZeroIsReportedSingular) {
  // lambda = 1 and -1: lambda_1 + lambda_2 = 0, the operator has a null space.
  const MatrixXd A = (MatrixXd(2, 2) << 1.0, 0.0, 0.0, -1.0).finished();
  const LyapunovResult r = SolveLyapunov(A, MatrixXd::Identity(2, 2));
  EXPECT_EQ(r.status, LyapunovStatus::kSingular);
  EXPECT_FALSE(r.solution.has_value());
}

TEST(Lyapunov, BadInputThrowsNamingTheFunctionAndTheSizes) {
  const MatrixXd A = MatrixXd::Identity(3, 3) * -1.0;
  try {
    SolveLyapunov(A, MatrixXd::Identity(2, 2));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("SolveLyapunov"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3x3"), std::string::npos) << e.what();
  }
  MatrixXd Q = MatrixXd::Identity(3, 3);
  Q(0, 1) = 1.0;  // not symmetric
  EXPECT_THROW(SolveLyapunov(A, Q), std::invalid_argument);
  Q = MatrixXd::Identity(3, 3);
  Q(2, 2) = std::nan("");
  EXPECT_THROW(SolveLyapunov(A, Q), std::invalid_argument);
  EXPECT_THROW(SolveLyapunov(A, MatrixXd::Identity(3, 3), MatrixXd::Identity(2, 2)),
               std::invalid_argument);
  EXPECT_THROW(SolveLyapunov(A, MatrixXd::Identity(3, 3), 0.0), std::invalid_argument);
}

TEST(Stein, ScalarEquationMatchesTheClosedForm) {
  // a x a - x + q = 0  =>  x = q / (1 - a^2).
  for (double a : {0.0, 0.5, -0.9, 0.999}) {
    const LyapunovResult r = SolveStein(MatrixXd::Constant(1, 1, a), MatrixXd::Constant(1, 1, 3.0));
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_NEAR((*r.solution)(0, 0), 3.0 / (1.0 - a * a), 1e-15 * 3.0 / (1.0 - a * a) * 10);
  }
}

TEST(Stein, DiagonalMatrixGivesQijOverOneMinusTheProductOfEigenvalues) {
  const Eigen::Vector3d lambda(0.1, -0.5, 0.9);
  const MatrixXd Q = SymmetricPositive(3);
  MatrixXd expected(3, 3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) expected(i, j) = Q(i, j) / (1.0 - lambda(i) * lambda(j));
  const LyapunovResult r = SolveStein(MatrixXd(lambda.asDiagonal()), Q);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(MatrixNear(*r.solution, expected, 0.0, 1e-15));
}

TEST(Stein, ComplexEigenvaluesAgreeWithTheKroneckerSolution) {
  const MatrixXd A = 0.2 * StableWithComplexPair();  // spectral radius below one
  ASSERT_LT(testing::SpectralRadius(A), 1.0);
  const MatrixXd Q = SymmetricPositive(4);
  const LyapunovResult r = SolveStein(A, Q);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(MatrixNear(*r.solution, testing::KroneckerStein(A, Q, MatrixXd::Identity(4, 4)),
                         0.0, 1e-13));
  EXPECT_LT(r.residual, 1e-15);
}

TEST(Stein, GeneralizedEquationAgreesWithTheKroneckerSolution) {
  const MatrixXd A = 0.2 * StableWithComplexPair();
  const MatrixXd E = (MatrixXd(4, 4) << 2.0, 0.1, 0.0, 0.3, 0.0, 1.0, 0.2, 0.0, 0.1, 0.0, 1.5,
                      0.0, 0.0, 0.4, 0.0, 0.8).finished();
  const MatrixXd Q = SymmetricPositive(4);
  const LyapunovResult r = SolveStein(A, Q, E);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(MatrixNear(*r.solution, testing::KroneckerStein(A, Q, E), 0.0, 1e-13));
  EXPECT_LT(r.residual, 1e-15);
}

TEST(Stein, OperatorWithEigenvaluesOfProductOneIsReportedSingular) {
  const MatrixXd A = (MatrixXd(2, 2) << 2.0, 0.0, 0.0, 0.5).finished();  // 2 * 0.5 = 1
  const LyapunovResult r = SolveStein(A, MatrixXd::Identity(2, 2));
  EXPECT_EQ(r.status, LyapunovStatus::kSingular);
  EXPECT_FALSE(r.solution.has_value());
}

TEST(Stein, BadInputThrowsNamingTheFunction) {
  try {
    SolveStein(MatrixXd::Zero(2, 3), MatrixXd::Identity(2, 2));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("SolveStein"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2x3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace galata::riccati
