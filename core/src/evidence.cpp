#include "galata/core/evidence.hpp"

namespace galata {

const char* ToString(Outcome outcome) {
  switch (outcome) {
    case Outcome::kNotRun: return "not_run";
    case Outcome::kOk: return "ok";
    case Outcome::kUnstable: return "unstable";
    case Outcome::kNotConverged: return "not_converged";
    case Outcome::kResidualTooLarge: return "residual_too_large";
    case Outcome::kStalled: return "stalled";
    case Outcome::kInfeasible: return "infeasible";
    case Outcome::kNoSolution: return "no_solution";
    case Outcome::kNotCertified: return "not_certified";
    case Outcome::kNumericalFailure: return "numerical_failure";
    case Outcome::kNotApplicable: return "not_applicable";
  }
  return "unknown";
}

const char* ToString(TimeDomain domain) {
  return domain == TimeDomain::kDiscrete ? "discrete" : "continuous";
}

}  // namespace galata
