#pragma once
// The evidence every numerical result carries, in one shape (ADR 0010). Each result type
// derives from Evidence, keeps its own status enum for the detail its layer needs, and maps
// that status into the one Outcome; `ok()` is the one spelling of success.
#include <limits>
#include <string>
#include <vector>

namespace galata {

enum class Outcome {
  kNotRun,             // the default: a result nobody filled in reads as failure
  kOk,                 // computed and verified to the stated tolerance
  kUnstable,           // shown unstable: the quantity is infinite or undefined, by certificate
  kNotConverged,       // an iteration, evaluation or time budget ran out
  kResidualTooLarge,   // a candidate exists, but its residual exceeds the tolerance
  kStalled,            // no further progress possible (line search, roundoff, trust region)
  kInfeasible,         // bounds or constraints are not met at the point reached
  kNoSolution,         // certified: no answer exists (not stabilisable, boundary eigenvalues)
  kNotCertified,       // a decision the answer depends on cannot be made in floating point
  kNumericalFailure,   // NaN/Inf, a singular system or a failed factorisation
  kNotApplicable,      // the question does not apply to this input (e.g. SISO-only)
};
const char* ToString(Outcome outcome);  // "not_run", "ok", "unstable", ...

// One enum for continuous and discrete time, wherever the distinction is made.
enum class TimeDomain { kContinuous, kDiscrete };
const char* ToString(TimeDomain domain);  // "continuous", "discrete"

// One route an analysis tried, in the order tried. The last route produced the answer.
struct Route {
  std::string method;
  Outcome outcome = Outcome::kNotRun;
  std::string message;  // why this route was left, or empty for the route that answered
};

struct Evidence {
  std::string method;    // the route that produced the answer: algorithm, derivatives, algebra
  std::string message;   // how it ended, in words: the reason when it did not succeed
  int iterations = 0;    // the method's own steps (Newton steps, level-set steps, ...)
  long evaluations = 0;  // function, frequency or equation evaluations spent
  // The figure the answer was checked against `tolerance`, and what it measures.
  double residual = std::numeric_limits<double>::quiet_NaN();
  std::string residual_measure;
  double tolerance = std::numeric_limits<double>::quiet_NaN();
  double wall_time_s = std::numeric_limits<double>::quiet_NaN();  // NaN: not measured
  std::vector<Route> routes;  // every route tried; empty when there was one route
};

}  // namespace galata
