#include "galata/robustness/status.hpp"

namespace galata::robustness {

const char* ToString(AnalysisStatus status) {
  switch (status) {
    case AnalysisStatus::kNotRun:
      return "not_run";
    case AnalysisStatus::kConverged:
      return "converged";
    case AnalysisStatus::kMaxIterations:
      return "max_iterations";
    case AnalysisStatus::kUnstable:
      return "unstable";
    case AnalysisStatus::kIllPosed:
      return "ill_posed";
    case AnalysisStatus::kNumericalFailure:
      return "numerical_failure";
    case AnalysisStatus::kNotApplicable:
      return "not_applicable";
    case AnalysisStatus::kNotCertified:
      return "not_certified";
  }
  return "unknown";
}

Outcome ToOutcome(AnalysisStatus status) {
  switch (status) {
    case AnalysisStatus::kNotRun: return Outcome::kNotRun;
    case AnalysisStatus::kConverged: return Outcome::kOk;
    case AnalysisStatus::kMaxIterations: return Outcome::kNotConverged;
    case AnalysisStatus::kUnstable: return Outcome::kUnstable;
    case AnalysisStatus::kIllPosed: return Outcome::kNotApplicable;
    case AnalysisStatus::kNumericalFailure: return Outcome::kNumericalFailure;
    case AnalysisStatus::kNotApplicable: return Outcome::kNotApplicable;
    case AnalysisStatus::kNotCertified: return Outcome::kNotCertified;
  }
  return Outcome::kNotRun;
}

}  // namespace galata::robustness
