#pragma once
// Frequency response G(j w) (continuous) or G(exp(j w Ts)) (discrete) on a list of
// frequencies, per input/output channel, with the phase unwrapped along the list.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "galata/core/state_space.hpp"
#include "galata/robustness/status.hpp"

namespace galata::robustness {

struct ChannelResponse {
  int output = 0;                    // index of the output (row of G)
  int input = 0;                     // index of the input (column of G)
  std::vector<double> magnitude;     // |G_ij|; +inf at a pole on the axis
  std::vector<double> magnitude_db;  // 20 log10 |G_ij|
  std::vector<double> phase_deg;     // unwrapped: consecutive values differ by < 180 deg
};

// Evidence: method, evaluations (frequencies). A direct evaluation: ok once computed (a
// frequency on a pole is listed in pole_hits, not a failure).
struct FrequencyResponseResult : Evidence {
  AnalysisStatus status = AnalysisStatus::kNotRun;
  std::vector<double> frequency_rad_s;
  std::vector<Eigen::MatrixXcd> response;  // one outputs x inputs matrix per frequency
  std::vector<ChannelResponse> channels;   // every (output, input) pair, output-major
  std::vector<int> pole_hits;         // indices where a frequency falls on a pole: G is not finite
  int num_states = 0;
  double sample_time_s = 0.0;
  Outcome outcome() const { return ToOutcome(status); }
  bool ok() const { return status == AnalysisStatus::kConverged; }
};

// Throws std::invalid_argument for a malformed system or a negative or non-finite frequency.
FrequencyResponseResult FrequencyResponse(const StateSpace& system,
                                          const std::vector<double>& frequency_rad_s);

// Unwraps principal phases (deg): adds the multiple of 360 that keeps each step within
// (-180, 180]. The first value is kept as given. Non-finite entries are passed through and
// do not break the unwrapping of the entries after them.
std::vector<double> UnwrapPhaseDeg(const std::vector<double>& principal_deg);

// Logarithmically spaced frequencies, both ends included (points >= 2).
std::vector<double> LogSpace(double low_rad_s, double high_rad_s, int points);

}  // namespace galata::robustness
