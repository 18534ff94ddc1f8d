#pragma once
// Trimming an aircraft: lower the TrimProblem, solve it through the dispatch point, and
// describe the result as a trim point. A trim counts only when the solve converged AND the
// residual is within the problem's tolerance.
#include <optional>
#include <string>
#include <vector>

#include "galata/problems/trim_problem.hpp"
#include "galata/dispatch/dispatch.hpp"

namespace galata {

// The evidence is the solve's (SolveResult is an Evidence).
struct TrimResult {
  TrimProblem problem;
  SolveResult solve;
  std::optional<TrimPoint> point;       // only when trimmed
  std::vector<std::string> variable_names;  // the free variables, in solver order
  std::vector<std::string> equation_names;
  Eigen::VectorXd equation_values;      // at the last iterate
  Outcome outcome() const { return solve.outcome(); }
  bool ok() const { return solve.ok() && point.has_value(); }
};

TrimResult Trim(const AircraftModel& model, const TrimProblem& problem, SolverId solver,
                const SolverOptions& options = {});

}  // namespace galata
