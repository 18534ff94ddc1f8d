#pragma once
// A reported peak and how it was obtained. A grid or locally refined maximum is a LOWER bound
// on the supremum (a robustness margin computed from it is optimistic); only a level-set
// certified peak is exact.
#include <limits>
#include <string>
#include <vector>

#include "galata/robustness/frequency_grid.hpp"
#include "galata/robustness/hinf_norm.hpp"
#include "galata/robustness/peak_quantity.hpp"
#include "galata/robustness/status.hpp"

namespace galata::robustness {

// What a reported peak is: the supremum itself (certified by the level-set check), or a value
// the gain really takes, below the supremum or equal to it.
enum class PeakBound { kLowerBound, kExact };
const char* ToString(PeakBound bound);  // "lower_bound", "exact"

// Evidence: method ("grid", "grid+local", "level_set/..."), evaluations (frequency-wise),
// iterations (level-set steps, when exact), tolerance (relative, when exact).
struct Peak : Evidence {
  AnalysisStatus status = AnalysisStatus::kNotRun;
  double value = std::numeric_limits<double>::quiet_NaN();
  double frequency_rad_s = std::numeric_limits<double>::quiet_NaN();
  PeakBound bound = PeakBound::kLowerBound;
  double band_low_rad_s = 0.0;        // the band searched
  double band_high_rad_s = 0.0;
  bool is_exact() const { return bound == PeakBound::kExact; }
  Outcome outcome() const { return ToOutcome(status); }
  bool ok() const { return status == AnalysisStatus::kConverged; }
};

// The maximum over the grid's points: a lower bound. `values`, if given, receives the value
// at every grid point.
Peak GridPeak(const PeakQuantity& quantity, const FrequencyGrid& grid,
              std::vector<double>* values = nullptr);

// The peak an exact computation certified (or the lower bound it reached, if it did not).
Peak PeakFromExact(const HinfNormResult& exact);

}  // namespace galata::robustness
