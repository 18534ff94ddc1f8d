// The Riccati equation through the generic Ipopt adaptor, against closed forms.
#include <cmath>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "galata/problems/riccati_program.hpp"
#include "galata/dispatch/dispatch.hpp"
#include "galata/testing/matrix_compare.hpp"

namespace galata {
namespace {

using galata::testing::MatrixNear;

Eigen::MatrixXd SolveByIpopt(RiccatiKind kind, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                             const Eigen::MatrixXd& q, const Eigen::MatrixXd& r) {
  const Program p = MakeRiccatiInequalityProgram(kind, a, b, q, r);
  SolverOptions o;
  o.max_iterations = 500;
  const SolveResult s = Solve(p, SolverId::kIpopt, o);
  EXPECT_TRUE(s.ok()) << ToString(s.status) << " " << s.native_status << " " << s.message;
  return s.ok() ? RiccatiSolutionFromProgram(static_cast<int>(a.rows()), *s.solution)
                       : Eigen::MatrixXd::Constant(a.rows(), a.rows(), NAN);
}

TEST(RiccatiByIpopt, ScalarCareHasTheClosedFormStabilisingRoot) {
  // a x + x a - x^2 b^2 / r + q = 0 with a = 1, b = 1, q = 1, r = 1: x = 1 + sqrt(2).
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(1, 1);
  const Eigen::MatrixXd x = SolveByIpopt(RiccatiKind::kContinuous, one, one, one, one);
  EXPECT_NEAR(x(0, 0), 1.0 + std::sqrt(2.0), 1e-8);
}

TEST(RiccatiByIpopt, DoubleIntegratorLqrMatchesItsClosedForm) {
  // A = [0 1; 0 0], B = [0; 1], Q = I, R = 1: X = [sqrt(3) 1; 1 sqrt(3)].
  Eigen::MatrixXd a(2, 2), b(2, 1);
  a << 0, 1, 0, 0;
  b << 0, 1;
  const Eigen::MatrixXd x = SolveByIpopt(RiccatiKind::kContinuous, a, b, Eigen::MatrixXd::Identity(2, 2),
                                         Eigen::MatrixXd::Ones(1, 1));
  Eigen::MatrixXd exact(2, 2);
  exact << std::sqrt(3.0), 1, 1, std::sqrt(3.0);
  EXPECT_TRUE(MatrixNear(x, exact, 1e-7));
}

TEST(RiccatiByIpopt, ScalarDareHasTheClosedFormStabilisingRoot) {
  // x = a^2 x - a^2 b^2 x^2 / (r + b^2 x) + q, a = 2, b = 1, q = 1, r = 1:
  // x^2 - 4x - 1 = 0 -> x = 2 + sqrt(5).
  Eigen::MatrixXd a(1, 1);
  a << 2.0;
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(1, 1);
  const Eigen::MatrixXd x = SolveByIpopt(RiccatiKind::kDiscrete, a, one, one, one);
  EXPECT_NEAR(x(0, 0), 2.0 + std::sqrt(5.0), 1e-8);
}

TEST(RiccatiByIpopt, RefusesAnIndefiniteR) {
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(1, 1);
  EXPECT_THROW(MakeRiccatiInequalityProgram(RiccatiKind::kContinuous, one, one, one, -one), std::invalid_argument);
}

}  // namespace
}  // namespace galata
