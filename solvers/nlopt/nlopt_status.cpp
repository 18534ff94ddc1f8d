#include "nlopt_status.hpp"

#include <nlopt.h>

#include <array>

namespace galata::solver_nlopt {

namespace {

// The adaptor forces a stop only when the objective threw or returned a non-finite value,
// so a forced stop is a numerical failure, not a success.
constexpr std::array<NloptStatusMapping, 11> kTable{{
    {NLOPT_SUCCESS, "SUCCESS", SolveStatus::kConverged},
    {NLOPT_STOPVAL_REACHED, "STOPVAL_REACHED", SolveStatus::kConverged},
    {NLOPT_FTOL_REACHED, "FTOL_REACHED", SolveStatus::kConverged},
    {NLOPT_XTOL_REACHED, "XTOL_REACHED", SolveStatus::kConverged},
    {NLOPT_MAXEVAL_REACHED, "MAXEVAL_REACHED", SolveStatus::kMaxIterations},
    {NLOPT_MAXTIME_REACHED, "MAXTIME_REACHED", SolveStatus::kMaxIterations},
    {NLOPT_FAILURE, "FAILURE", SolveStatus::kNumericalFailure},
    {NLOPT_INVALID_ARGS, "INVALID_ARGS", SolveStatus::kInvalidProblem},
    {NLOPT_OUT_OF_MEMORY, "OUT_OF_MEMORY", SolveStatus::kNumericalFailure},
    {NLOPT_ROUNDOFF_LIMITED, "ROUNDOFF_LIMITED", SolveStatus::kStalled},
    {NLOPT_FORCED_STOP, "FORCED_STOP", SolveStatus::kNumericalFailure},
}};

const NloptStatusMapping* Find(int native) {
  for (const NloptStatusMapping& m : kTable)
    if (m.native == native) return &m;
  return nullptr;
}

}  // namespace

std::span<const NloptStatusMapping> NloptStatusTable() { return kTable; }

SolveStatus MapNloptStatus(int native) {
  const NloptStatusMapping* m = Find(native);
  return m ? m->status : SolveStatus::kNumericalFailure;
}

const char* NloptStatusName(int native) {
  const NloptStatusMapping* m = Find(native);
  return m ? m->name : "UNKNOWN";
}

}  // namespace galata::solver_nlopt
