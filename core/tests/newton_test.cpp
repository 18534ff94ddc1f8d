#include "galata/core/newton.hpp"

#include <cmath>

#include <Eigen/SVD>
#include <gtest/gtest.h>

namespace galata {
namespace {

TEST(Newton, SolvesALinearSystemInOneStep) {
  Eigen::Matrix2d a;
  a << 4, 1, 2, 3;
  const Eigen::Vector2d b(1, 2);
  const VectorFunction f = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    y = a * x - b;
    return true;
  };
  const JacobianFunction jac = [&](const Eigen::VectorXd&, Eigen::MatrixXd& j) {
    j = a;
    return true;
  };
  const NewtonResult r = SolveNewton(f, Eigen::Vector2d(10, -10), {}, jac);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LE((a * *r.root - b).norm(), 1e-12);
  EXPECT_NEAR(r.jacobian_condition, a.jacobiSvd().singularValues()(0) / a.jacobiSvd().singularValues()(1), 1e-6);
}

TEST(Newton, ConvergesQuadraticallyOnASmoothNonlinearSystem) {
  // x^2 + y^2 = 4, x y = 1: a root near (1.932, 0.518).
  const VectorFunction f = [](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    y.resize(2);
    y << x(0) * x(0) + x(1) * x(1) - 4, x(0) * x(1) - 1;
    return true;
  };
  NewtonOptions o;
  o.tolerance = 1e-14;
  const NewtonResult r = SolveNewton(f, Eigen::Vector2d(2, 0.3), o);
  ASSERT_TRUE(r.ok()) << r.message;
  const double x = std::sqrt(2 + std::sqrt(3.0)), y = 1 / x;  // closed form
  EXPECT_NEAR((*r.root)(0), x, 1e-14);
  EXPECT_NEAR((*r.root)(1), y, 1e-14);
  // Quadratic convergence: e_{k+1} <= C e_k^2 once close; the exponent approaches 2.
  const auto& h = r.residual_history;
  ASSERT_GE(h.size(), 4u);
  bool saw_quadratic = false;
  for (std::size_t k = 1; k + 1 < h.size(); ++k) {
    if (h[k + 1] > 1e-13 && h[k] < 1e-2) {
      const double order = std::log(h[k + 1]) / std::log(h[k]);
      EXPECT_GT(order, 1.8) << k;
      saw_quadratic = true;
    }
  }
  EXPECT_TRUE(saw_quadratic);
}

TEST(Newton, ReportsFailureRatherThanReturningAWrongRoot) {
  // x^2 + 1 = 0 has no real root. The best |F| is 1 at x = 0; it must not be returned.
  const VectorFunction f = [](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    y.resize(1);
    y << x(0) * x(0) + 1;
    return true;
  };
  Eigen::VectorXd x0(1);
  x0 << 1.7;
  const NewtonResult r = SolveNewton(f, x0);
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.root.has_value());
  EXPECT_NE(r.status, NewtonStatus::kNotRun);
  EXPECT_GE(r.residual, 1.0);
  EXPECT_FALSE(r.message.empty());
}

TEST(Newton, ReportsANonFiniteResidualAsAnEvaluationFailure) {
  const VectorFunction f = [](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    y.resize(1);
    y << std::log(x(0));
    return true;
  };
  Eigen::VectorXd x0(1);
  x0 << -1.0;
  const NewtonResult r = SolveNewton(f, x0);
  EXPECT_EQ(r.status, NewtonStatus::kEvaluationFailed);
  EXPECT_FALSE(r.root.has_value());
}

TEST(Newton, StopsAtTheIterationLimitWithoutClaimingARoot) {
  const VectorFunction f = [](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    y.resize(1);
    y << std::atan(x(0) - 3.0);
    return true;
  };
  Eigen::VectorXd x0(1);
  x0 << 0.0;
  NewtonOptions o;
  o.max_iterations = 1;
  const NewtonResult r = SolveNewton(f, x0, o);
  EXPECT_EQ(r.status, NewtonStatus::kMaxIterations);
  EXPECT_FALSE(r.root.has_value());
}

TEST(Newton, KeepsIteratesWithinBounds) {
  // Root at x = 2, bounded to [0, 3]; a wild start is clipped to the box first.
  const VectorFunction f = [](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    y.resize(1);
    y << x(0) * x(0) * x(0) - 8.0;
    return true;
  };
  NewtonOptions o;
  o.lower = Eigen::VectorXd::Constant(1, 0.0);
  o.upper = Eigen::VectorXd::Constant(1, 3.0);
  Eigen::VectorXd x0(1);
  x0 << 50.0;
  const NewtonResult r = SolveNewton(f, x0, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR((*r.root)(0), 2.0, 1e-11);
}

TEST(Newton, RejectsInvalidOptions) {
  const VectorFunction f = [](const Eigen::VectorXd& x, Eigen::VectorXd& y) { y = x; return true; };
  NewtonOptions o;
  o.tolerance = -1;
  EXPECT_THROW(SolveNewton(f, Eigen::VectorXd::Zero(1), o), std::invalid_argument);
}

}  // namespace
}  // namespace galata
