#include "galata/analyses/trim.hpp"

#include <limits>

namespace galata {

TrimResult Trim(const AircraftModel& model, const TrimProblem& problem, SolverId solver,
                const SolverOptions& options) {
  TrimResult t;
  t.problem = problem;
  const Program program = LowerTrimProblem(model, problem);
  t.equation_names = program.equation_names;
  for (const auto& v : program.variables) t.variable_names.push_back(v.name);
  t.solve = Solve(program, solver, options);
  t.equation_values.resize(program.num_equations());
  if (t.solve.last_iterate.size() == program.num_variables() &&
      !program.equations->Evaluate(t.solve.last_iterate.data(), t.equation_values.data()))
    t.equation_values.setConstant(std::numeric_limits<double>::quiet_NaN());
  if (t.solve.ok())
    t.point = MakeTrimPoint(model, problem, ExpandTrimSolution(model, problem, *t.solve.solution));
  return t;
}

}  // namespace galata
