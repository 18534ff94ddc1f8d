// Same binary, same input: bit-identical output (house rule 7).
#include <cstring>

#include <gtest/gtest.h>

#include "galata/riccati/care.hpp"
#include "galata/riccati/dare.hpp"
#include "galata/riccati/lyapunov.hpp"

namespace galata::riccati {
namespace {

using Eigen::MatrixXd;

bool BitIdentical(const MatrixXd& a, const MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

MatrixXd Chain(int n) {
  MatrixXd A = MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1.0;
  for (int i = 0; i < n; ++i) A(i, 0) -= 0.1 * (i + 1);
  return A;
}

TEST(RiccatiDeterminism, RepeatedSolvesAreBitIdentical) {
  const int n = 30;
  const MatrixXd A = Chain(n), B = MatrixXd::Ones(n, 2), Q = MatrixXd::Identity(n, n);
  const MatrixXd R = MatrixXd::Identity(2, 2);
  const RiccatiResult c1 = SolveCare(A, B, Q, R), c2 = SolveCare(A, B, Q, R);
  ASSERT_TRUE(c1.ok() && c2.ok());
  EXPECT_TRUE(BitIdentical(*c1.solution, *c2.solution));
  EXPECT_EQ(c1.residual, c2.residual);
  EXPECT_EQ(c1.condition_estimate, c2.condition_estimate);
  const MatrixXd Ad = 0.3 * A;
  const RiccatiResult d1 = SolveDare(Ad, B, Q, R), d2 = SolveDare(Ad, B, Q, R);
  ASSERT_TRUE(d1.ok() && d2.ok());
  EXPECT_TRUE(BitIdentical(*d1.solution, *d2.solution));
  const LyapunovResult l1 = SolveLyapunov(A - 5.0 * Q, Q), l2 = SolveLyapunov(A - 5.0 * Q, Q);
  EXPECT_TRUE(BitIdentical(*l1.solution, *l2.solution));
}

}  // namespace
}  // namespace galata::riccati
