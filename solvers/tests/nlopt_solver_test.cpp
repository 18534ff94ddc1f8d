// NLopt as a solver behind the dispatch point: a program with an objective and bounds only.
#include <gtest/gtest.h>

#include "galata/dispatch/dispatch.hpp"

namespace galata {
namespace {

// (x - 0.3)^2 + 4 (y + 0.2)^2 - 2: minimum -2 at (0.3, -0.2).
struct Bowl {
  int num_inputs() const { return 2; }
  int num_outputs() const { return 1; }
  bool operator()(const double* x, double* f) const {
    f[0] = (x[0] - 0.3) * (x[0] - 0.3) + 4.0 * (x[1] + 0.2) * (x[1] + 0.2) - 2.0;
    return true;
  }
};

struct SumIsOne {
  int num_inputs() const { return 2; }
  int num_outputs() const { return 1; }
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] + x[1] - 1.0;
    return true;
  }
};

Program BowlProgram(double lower = -1.0, double upper = 1.0) {
  Program p;
  p.name = "bowl";
  p.variables = {{"x", 0.9, lower, upper}, {"y", 0.5, lower, upper}};
  p.objective = MakeProgramFunction(Bowl{});
  return p;
}

TEST(NloptSolver, MinimisesABowlWithEveryAlgorithmThroughMakeSolver) {
  for (LocalAlgorithm a : {LocalAlgorithm::kBobyqa, LocalAlgorithm::kCobyla, LocalAlgorithm::kNelderMead,
                           LocalAlgorithm::kSubplex}) {
    SolverOptions o;
    o.local_search.algorithm = a;
    o.local_search.max_evaluations = 2000;
    const std::unique_ptr<Solver> solver = MakeSolver(SolverId::kNlopt);
    EXPECT_EQ(solver->name(), "nlopt");
    const SolveResult r = Solve(BowlProgram(), *solver, o);
    ASSERT_TRUE(r.ok()) << ToString(a) << ": " << r.native_status << " " << r.message;
    EXPECT_NEAR((*r.solution)(0), 0.3, 1e-6) << ToString(a);
    EXPECT_NEAR((*r.solution)(1), -0.2, 1e-6) << ToString(a);
    EXPECT_NEAR(r.objective, -2.0, 1e-10) << ToString(a);
    EXPECT_EQ(r.residual, 0.0);  // no equations
    EXPECT_GT(r.evaluations, 0);
    EXPECT_NE(r.method.find(ToString(a)), std::string::npos) << r.method;
  }
}

TEST(NloptSolver, AMinimumOnABoundStaysOnIt) {
  const SolveResult r = Solve(BowlProgram(0.5, 1.0), SolverId::kNlopt);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR((*r.solution)(0), 0.5, 1e-8);
  EXPECT_NEAR((*r.solution)(1), 0.5, 1e-8);
}

TEST(NloptSolver, RefusesEquationsAndUnboundedVariablesWithTheReason) {
  Program with_equations = BowlProgram();
  with_equations.equations = MakeProgramFunction(SumIsOne{});
  const SolveResult a = Solve(with_equations, SolverId::kNlopt);
  EXPECT_EQ(a.status, SolveStatus::kUnsupported);
  EXPECT_NE(a.message.find("take bounds only"), std::string::npos) << a.message;

  Program unbounded = BowlProgram();
  unbounded.variables[1].upper = std::numeric_limits<double>::infinity();
  const SolveResult b = Solve(unbounded, SolverId::kNlopt);
  EXPECT_EQ(b.status, SolveStatus::kUnsupported);
  EXPECT_NE(b.message.find("variable 'y'"), std::string::npos) << b.message;
}

TEST(NloptSolver, AProgramWithAnObjectiveAndNoEquationsIsLegalAndOthersSayWhatTheyNeed) {
  const Program p = BowlProgram();
  EXPECT_NO_THROW(p.Validate());
  const SolveResult ceres = Solve(p, SolverId::kCeres);
  EXPECT_EQ(ceres.status, SolveStatus::kUnsupported);
  Program empty = p;
  empty.objective.reset();
  EXPECT_THROW(empty.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace galata
