#include "galata/robustness/peak.hpp"

#include <stdexcept>

namespace galata::robustness {

Peak GridPeak(const PeakQuantity& quantity, const FrequencyGrid& grid,
              std::vector<double>* values) {
  if (grid.frequency_rad_s.empty()) throw std::invalid_argument("GridPeak: the grid is empty");
  if (values) values->clear();
  Peak peak;
  peak.method = "grid";
  peak.band_low_rad_s = grid.band_low_rad_s;
  peak.band_high_rad_s = grid.band_high_rad_s;
  peak.value = -1.0;
  for (double w : grid.frequency_rad_s) {
    const double v = quantity.Evaluate(w);
    if (values) values->push_back(v);
    ++peak.evaluations;
    if (v > peak.value) {
      peak.value = v;
      peak.frequency_rad_s = w;
    }
  }
  peak.status =
      std::isfinite(peak.value) ? AnalysisStatus::kConverged : AnalysisStatus::kNumericalFailure;
  return peak;
}

const char* ToString(PeakBound bound) { return bound == PeakBound::kExact ? "exact" : "lower_bound"; }

Peak PeakFromExact(const HinfNormResult& exact) {
  Peak peak;
  peak.status = exact.status;
  peak.method = exact.method;
  peak.evaluations = exact.evaluations;
  peak.iterations = exact.iterations;
  peak.tolerance = exact.tolerance;
  peak.band_low_rad_s = exact.band_low_rad_s;
  peak.band_high_rad_s = exact.band_high_rad_s;
  if (exact.status == AnalysisStatus::kConverged) {
    peak.value = exact.norm;
    peak.frequency_rad_s = exact.frequency_rad_s;
    peak.bound = PeakBound::kExact;
  } else {
    peak.value = exact.lower_bound;
    peak.frequency_rad_s = exact.frequency_rad_s;
  }
  return peak;
}

}  // namespace galata::robustness
