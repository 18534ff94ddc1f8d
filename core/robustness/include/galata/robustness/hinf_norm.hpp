#pragma once
// The exact H-infinity norm by the Hamiltonian level-set iteration (S. Boyd and
// V. Balakrishnan, Systems & Control Letters 15, 1990; N. A. Bruinsma and M. Steinbuch,
// Systems & Control Letters 14, 1990): at a level gamma above a known value, the crossings
// of sigma_max with gamma bound the intervals where the gain exceeds it; their midpoints give
// a higher value, and the iteration converges quadratically. It stops when no interval is
// left above gamma_lb (1 + tolerance): the norm is then bracketed to that relative tolerance.
#include <limits>
#include <string>
#include <vector>

#include "galata/core/state_space.hpp"
#include "galata/robustness/level_set.hpp"
#include "galata/robustness/peak_quantity.hpp"
#include "galata/robustness/status.hpp"

namespace galata::robustness {

// The relative tolerances accepted: 4 eps (what double can meet) to 1e-3, so that a result
// called exact is bracketed to at least 0.1 %.
inline constexpr double kMinRelativeTolerance = 4.0 * 2.220446049250313e-16;
inline constexpr double kMaxRelativeTolerance = 1e-3;

struct HinfNormOptions {
  double relative_tolerance = 1e-12;
  int max_iterations = 50;
  LevelSetMethod method = LevelSetMethod::kAuto;
  // Frequencies tried before the first level-set step (e.g. a refined grid peak).
  std::vector<double> initial_frequencies_rad_s;
  void Validate() const;  // throws std::invalid_argument naming the field and the range
};

// Evidence: method ("level_set/<crossing method>"), message (why it stopped, or how the peak
// is attained), iterations (level-set steps, one eigenvalue problem each), evaluations
// (frequency-wise), residual = the bracket's relative width (upper - lower) / upper, and
// tolerance = the relative tolerance it was held to.
struct HinfNormResult : Evidence {
  AnalysisStatus status = AnalysisStatus::kNotRun;
  // Attained value, within relative_tolerance of the norm when converged; +inf when the
  // system is unstable; NaN when the iteration did not converge (see the bounds).
  double norm = std::numeric_limits<double>::quiet_NaN();
  // Where it is attained; +inf for a continuous system whose peak is its feedthrough D.
  double frequency_rad_s = std::numeric_limits<double>::quiet_NaN();
  double lower_bound = 0.0;  // always a value the gain actually takes
  double upper_bound = std::numeric_limits<double>::infinity();
  double band_low_rad_s = 0.0;  // the band searched: all of [0, inf) or [0, pi/Ts]
  double band_high_rad_s = std::numeric_limits<double>::infinity();
  int eigenproblem_size = 0;  // of the last level-set step
  // True when converged: a certified bracket [lower_bound, upper_bound] whose relative width
  // is the tolerance, at most kMaxRelativeTolerance; never a grid bound.
  bool is_exact = false;
  Outcome outcome() const { return ToOutcome(status); }
  bool ok() const { return status == AnalysisStatus::kConverged; }
};

// ||G||_inf of a continuous or discrete system.
HinfNormResult HinfNorm(const StateSpace& system, const HinfNormOptions& options = {});

// The exact peak of any PeakQuantity: crossings from its realisation, values from its own
// frequency-wise evaluation.
HinfNormResult ExactPeak(const PeakQuantity& quantity, const HinfNormOptions& options = {});

}  // namespace galata::robustness
