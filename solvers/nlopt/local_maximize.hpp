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

// Evidence: method (the NLopt algorithm), evaluations of the objective, message (why the
// run stopped early, if it did).
struct LocalMaximizeResult : Evidence {
  SolveStatus status = SolveStatus::kNotRun;
  std::string native_status;  // NLopt's result code by name ("XTOL_REACHED", ...)
  // The best point the objective was evaluated at (the start if it never improved) and its
  // value: whatever the status, a value the function really takes.
  std::vector<double> x;
  double value = -std::numeric_limits<double>::infinity();
  Outcome outcome() const { return ToOutcome(status); }
  bool ok() const { return status == SolveStatus::kConverged; }
};

using Objective = std::function<double(const std::vector<double>&)>;

// Throws std::invalid_argument when the sizes differ, a bound or the start is not finite, or
// the start lies outside [lower, upper].
LocalMaximizeResult MaximizeLocally(const Objective& objective, const std::vector<double>& start,
                                    const std::vector<double>& lower,
                                    const std::vector<double>& upper,
                                    const LocalSearchOptions& options = {});

}  // namespace galata::solver_nlopt
