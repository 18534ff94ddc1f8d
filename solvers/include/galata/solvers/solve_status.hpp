#pragma once
// The one status every solver reports, whatever its native vocabulary. Each adaptor maps its
// native statuses through one table, tested entry by entry.
#include <string>

#include "galata/core/evidence.hpp"

namespace galata {

enum class SolveStatus {
  kNotRun,             // the default: a result nobody filled in reads as failure
  kConverged,          // the solver met its own criterion AND the residual is within tolerance
  kResidualTooLarge,   // the solver stopped "successfully", but the residual exceeds tolerance
  kMaxIterations,      // iteration, evaluation or time budget exhausted
  kInfeasible,         // bounds and constraints cannot all be met
  kStalled,            // no further progress possible (line search, roundoff, trust region)
  kNumericalFailure,   // NaN/Inf, singular system or an internal numerical error
  kInvalidProblem,     // the problem is malformed for this solver
  kUnsupported,        // the solver cannot handle this kind of problem (e.g. non-square)
};

const char* ToString(SolveStatus status);
Outcome ToOutcome(SolveStatus status);

}  // namespace galata
