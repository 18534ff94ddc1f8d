// The Ipopt adaptor on programs with an objective, where its Lagrangian Hessian comes from
// second differences: closed-form optima.
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <gtest/gtest.h>

#include "galata/dispatch/dispatch.hpp"
#include "coupled_problem.hpp"
#include "ipopt/lagrangian_hessian.hpp"

namespace galata {
namespace {

// min exp(x) + y^2 subject to x + y = 1: stationarity exp(x) = 2y with y = 1 - x, so
// t = 1 - x solves t e^t = e / 2, t = W(e / 2) (Lambert W).
struct ExpObjective {
  int num_inputs() const { return 2; }
  int num_outputs() const { return 1; }
  template <typename T>
  bool operator()(const T* x, T* f) const {
    using std::exp;
    f[0] = exp(x[0]) + x[1] * x[1];
    return true;
  }
};
struct SumIsOne {
  int num_inputs() const { return 2; }
  int num_outputs() const { return 1; }
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] + x[1] - T(1.0);
    return true;
  }
};
// min x + y subject to x^2 + y^2 = 2: the minimum is (-1, -1).
struct SumObjective {
  int num_inputs() const { return 2; }
  int num_outputs() const { return 1; }
  template <typename T>
  bool operator()(const T* x, T* f) const {
    f[0] = x[0] + x[1];
    return true;
  }
};
struct OnTheCircle {
  int num_inputs() const { return 2; }
  int num_outputs() const { return 1; }
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] * x[0] + x[1] * x[1] - T(2.0);
    return true;
  }
};

Program TwoVariableProgram(double x0, double y0) {
  Program p;
  p.name = "two variables";
  p.variables = {{"x", x0}, {"y", y0}};
  p.equation_names = {"c"};
  p.tolerance = 1e-10;
  return p;
}

double LambertW(double z) {  // principal branch, z > 0, by Newton on w e^w = z
  double w = std::log1p(z);
  for (int k = 0; k < 50; ++k) w -= (w * std::exp(w) - z) / ((w + 1.0) * std::exp(w));
  return w;
}

using testing::CoupledEquations;
using testing::CoupledObjective;


TEST(IpoptAdaptor, DifferencedLagrangianHessianMatchesTheClosedFormWithCrossTerms) {
  Program p;
  p.variables = {{"x0", 0.0}, {"x1", 0.0}, {"x2", 0.0}};
  p.equation_names = {"c0", "c1"};
  p.objective = MakeProgramFunction(CoupledObjective{});
  p.equations = MakeProgramFunction(CoupledEquations{});
  const double x[3] = {0.7, -1.3, 0.4}, y[2] = {1.3, -0.4}, sigma = 0.7;
  const double e = std::exp(x[2]);
  Eigen::Matrix3d H;  // sigma d2f + y0 d2c0 + y1 d2c1
  H(0, 0) = sigma * 2.0 + y[1] * (-2.0 * x[2]);
  H(1, 0) = sigma * 1.0;
  H(1, 1) = sigma * 4.0 + y[1] * 2.0;
  H(2, 0) = sigma * e + y[0] * 1.0 + y[1] * (-2.0 * x[0]);
  H(2, 1) = 0.0;
  H(2, 2) = sigma * x[0] * e;
  std::vector<double> lower(6);
  int evaluations = 0;
  ASSERT_TRUE(ipopt_detail::DifferencedLagrangianHessian(p, x, sigma, y, lower.data(), evaluations));
  EXPECT_EQ(evaluations, 2 * 3 * 3 + 1);
  for (int i = 0, k = 0; i < 3; ++i)
    for (int j = 0; j <= i; ++j, ++k)
      EXPECT_NEAR(lower[k], H(i, j), 1e-6 * std::max(1.0, std::abs(H(i, j)))) << "(" << i << ", " << j << ")";
}

// min sum_i (x_i - t_i)^2, t_i = i / 100, subject to sum_i x_i = 0: x_i = t_i - mean(t).
// Seventy variables, beyond
// the differenced-Hessian default, so Ipopt's quasi-Newton is used unless the caller asks for
// the exact Hessian, which must then be the differenced one and not silently zero.
struct DistanceToRamp {
  int n = 70;
  int num_inputs() const { return n; }
  int num_outputs() const { return 1; }
  template <typename T>
  bool operator()(const T* x, T* f) const {
    f[0] = T(0.0);
    for (int i = 0; i < n; ++i) f[0] += (x[i] - T(0.01 * i)) * (x[i] - T(0.01 * i));
    return true;
  }
};
struct SumIsZero {
  int n = 70;
  int num_inputs() const { return n; }
  int num_outputs() const { return 1; }
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = T(0.0);
    for (int i = 0; i < n; ++i) c[0] += x[i];
    return true;
  }
};

TEST(IpoptAdaptor, ANativeExactHessianOptionIsHonouredOnLargePrograms) {
  Program p;
  for (int i = 0; i < 70; ++i) p.variables.push_back({"x" + std::to_string(i), 0.0});
  p.equation_names = {"sum"};
  p.objective = MakeProgramFunction(DistanceToRamp{});
  p.equations = MakeProgramFunction(SumIsZero{});
  p.tolerance = 1e-9;
  const SolveResult quasi_newton = Solve(p, SolverId::kIpopt);
  EXPECT_NE(quasi_newton.method.find("limited-memory"), std::string::npos) << quasi_newton.method;
  SolverOptions exact;
  exact.ipopt_options = {{"hessian_approximation", "exact"}};
  const SolveResult r = Solve(p, SolverId::kIpopt, exact);
  ASSERT_TRUE(r.ok()) << r.native_status << " " << r.message;
  EXPECT_NE(r.method.find("central differences of the Lagrangian"), std::string::npos) << r.method;
  EXPECT_LE(r.iterations, 5);  // a quadratic program with its exact Hessian
  for (int i = 0; i < 70; ++i) EXPECT_NEAR((*r.solution)(i), 0.01 * (i - 34.5), 1e-9) << i;
}

TEST(IpoptAdaptor, NonQuadraticObjectiveReachesTheLambertWOptimum) {
  Program p = TwoVariableProgram(2.0, -3.0);
  p.objective = MakeProgramFunction(ExpObjective{});
  p.equations = MakeProgramFunction(SumIsOne{});
  const SolveResult r = Solve(p, SolverId::kIpopt);
  ASSERT_TRUE(r.ok()) << r.native_status << " " << r.message;
  const double t = LambertW(std::exp(1.0) / 2.0);
  EXPECT_NEAR((*r.solution)(0), 1.0 - t, 1e-8);
  EXPECT_NEAR((*r.solution)(1), t, 1e-8);
  EXPECT_NE(r.method.find("central differences of the Lagrangian"), std::string::npos) << r.method;
}

TEST(IpoptAdaptor, QuadraticConstraintCurvatureGivesTheMinimumOnTheCircle) {
  // The objective is linear: all curvature is the constraint's, y * 2I, which only a Hessian
  // of the Lagrangian (not of the objective) sees.
  Program p = TwoVariableProgram(-0.5, -1.2);
  p.objective = MakeProgramFunction(SumObjective{});
  p.equations = MakeProgramFunction(OnTheCircle{});
  const SolveResult r = Solve(p, SolverId::kIpopt);
  ASSERT_TRUE(r.ok()) << r.native_status << " " << r.message;
  EXPECT_NEAR((*r.solution)(0), -1.0, 1e-9);
  EXPECT_NEAR((*r.solution)(1), -1.0, 1e-9);
  EXPECT_LE(r.iterations, 15);  // Newton-like with the exact curvature
}

}  // namespace
}  // namespace galata
