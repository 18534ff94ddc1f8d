// The Ipopt adaptor on programs with an objective, where its Lagrangian Hessian comes from
// second differences: closed-form optima.
#include <cmath>

#include <gtest/gtest.h>

#include "galata/solvers/solver.hpp"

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

TEST(IpoptAdaptor, NonQuadraticObjectiveReachesTheLambertWOptimum) {
  Program p = TwoVariableProgram(2.0, -3.0);
  p.objective = MakeProgramFunction(ExpObjective{});
  p.equations = MakeProgramFunction(SumIsOne{});
  const SolveResult r = Solve(p, "ipopt");
  ASSERT_TRUE(r.converged()) << r.native_status << " " << r.message;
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
  const SolveResult r = Solve(p, "ipopt");
  ASSERT_TRUE(r.converged()) << r.native_status << " " << r.message;
  EXPECT_NEAR((*r.solution)(0), -1.0, 1e-9);
  EXPECT_NEAR((*r.solution)(1), -1.0, 1e-9);
  EXPECT_LE(r.iterations, 15);  // Newton-like with the exact curvature
}

}  // namespace
}  // namespace galata
