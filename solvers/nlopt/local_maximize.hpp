#pragma once
// The NLopt adaptor's engine (private to solvers/nlopt): bounded local maximisation of a
// scalar function of one or a few variables with NLopt's derivative-free local algorithms.
// Exceptions from the objective never cross NLopt's C callback: they are caught there, the
// run is stopped, and the result says so.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "galata/solvers/solver.hpp"

namespace galata::solver_nlopt {

using LocalMaximizeOptions = LocalSearchOptions;

struct LocalMaximizeResult {
  SolveStatus status = SolveStatus::kNotRun;
  std::string solver = "nlopt";
  std::string algorithm;
  int native_status = 0;
  std::string native_status_name;
  int evaluations = 0;
  // The best point the objective was evaluated at (the start if it never improved) and its
  // value: whatever the status, a value the function really takes.
  std::vector<double> x;
  double value = -std::numeric_limits<double>::infinity();
  std::string message;  // why the run stopped early, if it did
};

using Objective = std::function<double(const std::vector<double>&)>;

// Throws std::invalid_argument when the sizes differ, a bound or the start is not finite, or
// the start lies outside [lower, upper].
LocalMaximizeResult MaximizeLocally(const Objective& objective, const std::vector<double>& start,
                                    const std::vector<double>& lower,
                                    const std::vector<double>& upper,
                                    const LocalMaximizeOptions& options = {});

}  // namespace galata::solver_nlopt
