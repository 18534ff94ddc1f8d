// Ceres on programs that are not trim problems: any templated functor reaches it through the
// Jacobian its program function carries, with no registration of the functor's type.
#include <cmath>

#include <gtest/gtest.h>

#include "galata/dispatch/dispatch.hpp"

namespace galata {
namespace {

// Rosenbrock's function as residuals: r = (10 (x1 - x0^2), 1 - x0), zero only at (1, 1).
struct RosenbrockResiduals {
  int num_inputs() const { return 2; }
  int num_outputs() const { return 2; }
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = 10.0 * (x[1] - x[0] * x[0]);
    r[1] = 1.0 - x[0];
    return true;
  }
};

// y = a exp(b t) through five exact samples of a = 2, b = -0.5: the residuals vanish there.
struct ExponentialFit {
  int num_inputs() const { return 2; }
  int num_outputs() const { return 5; }
  template <typename T>
  bool operator()(const T* p, T* r) const {
    using std::exp;
    for (int i = 0; i < 5; ++i) {
      const double t = 0.5 * i;
      r[i] = p[0] * exp(p[1] * t) - 2.0 * std::exp(-0.5 * t);
    }
    return true;
  }
};

// A function for double only: no Jacobian route.
struct DoubleOnly {
  int num_inputs() const { return 1; }
  int num_outputs() const { return 1; }
  bool operator()(const double* x, double* r) const {
    r[0] = x[0] - 3.0;
    return true;
  }
};

Program Make(std::shared_ptr<const ProgramFunction> f, std::vector<VariableSpec> v) {
  Program p;
  p.name = "test";
  p.variables = std::move(v);
  p.equations = std::move(f);
  p.tolerance = 1e-12;
  return p;
}

TEST(CeresGeneric, SolvesRosenbrocksResidualsFromTheClassicStart) {
  const Program p = Make(MakeProgramFunction(RosenbrockResiduals{}), {{"x0", -1.2}, {"x1", 1.0}});
  const SolveResult r = Solve(p, SolverId::kCeres);
  ASSERT_TRUE(r.ok()) << ToString(r.status) << ": " << r.message;
  EXPECT_NEAR((*r.solution)(0), 1.0, 1e-12);
  EXPECT_NEAR((*r.solution)(1), 1.0, 1e-12);
  EXPECT_NE(r.method.find("exact Jacobian (forward-mode dual numbers)"), std::string::npos) << r.method;
}

TEST(CeresGeneric, FitsAnExponentialToExactSamples) {
  const Program p = Make(MakeProgramFunction(ExponentialFit{}), {{"a", 1.0}, {"b", 0.0}});
  const SolveResult r = Solve(p, SolverId::kCeres);
  ASSERT_TRUE(r.ok()) << ToString(r.status) << ": " << r.message;
  EXPECT_NEAR((*r.solution)(0), 2.0, 1e-10);
  EXPECT_NEAR((*r.solution)(1), -0.5, 1e-10);
}

TEST(CeresGeneric, RespectsBoundsOnAGenericProgram) {
  // Bounded away from the root at x0 = 1: the least-squares point sits on the bound.
  const Program p = Make(MakeProgramFunction(RosenbrockResiduals{}), {{"x0", -1.2, -2.0, 0.5}, {"x1", 1.0}});
  const SolveResult r = Solve(p, SolverId::kCeres);
  EXPECT_FALSE(r.ok());  // the residual cannot vanish within the bounds
  EXPECT_LE(r.last_iterate(0), 0.5 + 1e-12);
}

TEST(CeresGeneric, RefusesAFunctionWithoutAJacobianAndSaysWhy) {
  const Program p = Make(MakeProgramFunction(DoubleOnly{}), {{"x", 0.0}});
  const SolveResult r = Solve(p, SolverId::kCeres);
  EXPECT_EQ(r.status, SolveStatus::kUnsupported);
  EXPECT_NE(r.message.find("carry no exact Jacobian"), std::string::npos) << r.message;
  // Newton differentiates numerically and solves it.
  EXPECT_TRUE(Solve(p, SolverId::kNewton).ok());
}

TEST(ProgramJacobian, TheDualNumberJacobianIsTheClosedForm) {
  const auto f = MakeProgramFunction(ExponentialFit{});
  ASSERT_TRUE(f->has_jacobian());
  const double x[2] = {1.5, -0.25};
  double y[5], j[10];
  ASSERT_TRUE(f->EvaluateWithJacobian(x, y, j));
  for (int i = 0; i < 5; ++i) {
    const double t = 0.5 * i;
    EXPECT_DOUBLE_EQ(j[2 * i], std::exp(-0.25 * t));            // d/da
    EXPECT_DOUBLE_EQ(j[2 * i + 1], 1.5 * t * std::exp(-0.25 * t));  // d/db
    double value[5];
    ASSERT_TRUE(f->Evaluate(x, value));
    EXPECT_EQ(y[i], value[i]);
  }
  EXPECT_FALSE(MakeProgramFunction(DoubleOnly{})->has_jacobian());
}

}  // namespace
}  // namespace galata
