#pragma once
// The outcome of a robustness computation. An algorithm's outcome is a status, never an
// exception; exceptions are for bad input only.

#include "galata/core/evidence.hpp"

namespace galata::robustness {

enum class AnalysisStatus {
  kNotRun,            // the default: a result nobody filled in reads as failure
  kConverged,         // computed to the stated tolerance
  kMaxIterations,     // the iteration budget ran out: only the reported bounds are valid
  kUnstable,          // the system or the closed loop is not stable (a norm is then infinite)
  kIllPosed,          // the feedback loop is not well posed: I + D is singular
  kNumericalFailure,  // an eigenvalue solver failed or a non-finite value appeared
  kNotApplicable,     // the quantity is not defined for this system (e.g. a SISO-only bound)
  kNotCertified,      // a decision it depends on (stability) cannot be made in floating point
};

const char* ToString(AnalysisStatus status);
Outcome ToOutcome(AnalysisStatus status);

}  // namespace galata::robustness
