#include "galata/solvers/solve_status.hpp"

namespace galata {

const char* ToString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kNotRun: return "not_run";
    case SolveStatus::kConverged: return "converged";
    case SolveStatus::kResidualTooLarge: return "residual_too_large";
    case SolveStatus::kMaxIterations: return "max_iterations";
    case SolveStatus::kInfeasible: return "infeasible";
    case SolveStatus::kStalled: return "stalled";
    case SolveStatus::kNumericalFailure: return "numerical_failure";
    case SolveStatus::kInvalidProblem: return "invalid_problem";
    case SolveStatus::kUnsupported: return "unsupported";
  }
  return "unknown";
}

Outcome ToOutcome(SolveStatus status) {
  switch (status) {
    case SolveStatus::kNotRun: return Outcome::kNotRun;
    case SolveStatus::kConverged: return Outcome::kOk;
    case SolveStatus::kResidualTooLarge: return Outcome::kResidualTooLarge;
    case SolveStatus::kMaxIterations: return Outcome::kNotConverged;
    case SolveStatus::kInfeasible: return Outcome::kInfeasible;
    case SolveStatus::kStalled: return Outcome::kStalled;
    case SolveStatus::kNumericalFailure: return Outcome::kNumericalFailure;
    case SolveStatus::kInvalidProblem: return Outcome::kNotApplicable;
    case SolveStatus::kUnsupported: return Outcome::kNotApplicable;
  }
  return Outcome::kNotRun;
}

}  // namespace galata
