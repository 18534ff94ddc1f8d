#pragma once
// Sensitivity S = (I + L)^-1 and complementary sensitivity T = L (I + L)^-1 of a square loop
// under negative unit feedback, their exact peaks M_S and M_T, and the classical margins the
// peaks guarantee for a SISO loop (S. Skogestad and I. Postlethwaite, Multivariable Feedback
// Control, 2nd ed., Wiley 2005, eqs. (2.47), (2.48), p. 36).
#include <limits>
#include <string>
#include <vector>

#include "galata/core/state_space.hpp"
#include "galata/robustness/hinf_norm.hpp"
#include "galata/robustness/stability.hpp"
#include "galata/robustness/status.hpp"

namespace galata::robustness {

struct GuaranteedMargins {
  bool available = false;
  std::string reason;  // why they are refused; empty when available
  // GM >= M_S/(M_S - 1) and PM >= 2 arcsin(1/(2 M_S)) (2.47); GM >= 1 + 1/M_T and
  // PM >= 2 arcsin(1/(2 M_T)) (2.48). A bound is +inf (180 deg) where the formula leaves
  // its domain (M_S <= 1, or a peak below 1/2).
  double gain_margin_from_ms = std::numeric_limits<double>::quiet_NaN();
  double phase_margin_deg_from_ms = std::numeric_limits<double>::quiet_NaN();
  double gain_margin_from_mt = std::numeric_limits<double>::quiet_NaN();
  double phase_margin_deg_from_mt = std::numeric_limits<double>::quiet_NaN();
};

// The SISO bounds for given peaks (throws std::invalid_argument unless both are >= 0).
GuaranteedMargins SkogestadGuaranteedMargins(double ms, double mt);

struct SensitivityOptions {
  double relative_tolerance = 1e-12;
  int max_iterations = 50;
  LevelSetMethod method = LevelSetMethod::kAuto;
};

// Evidence: method, iterations and evaluations of the two exact peaks together (ms_evidence and
// mt_evidence have each one's), message (why it stopped).
struct SensitivityReport : Evidence {
  AnalysisStatus status = AnalysisStatus::kNotRun;
  double ms = std::numeric_limits<double>::quiet_NaN();  // ||S||_inf (+inf if unstable)
  double ms_frequency_rad_s = std::numeric_limits<double>::quiet_NaN();
  double mt = std::numeric_limits<double>::quiet_NaN();  // ||T||_inf
  double mt_frequency_rad_s = std::numeric_limits<double>::quiet_NaN();
  HinfNormResult ms_evidence, mt_evidence;
  GuaranteedMargins guaranteed;  // refused, with the reason, for a MIMO loop
  bool closed_loop_stable = false;
  StabilityVerdict closed_loop_stability = StabilityVerdict::kNotCertified;
  Outcome outcome() const { return ToOutcome(status); }
  bool ok() const { return status == AnalysisStatus::kConverged; }
};

// Exact peaks by the level-set iteration, each value read frequency by frequency without an
// inverse: sigma_max(S) = 1/sigma_min(I + L), T from solving (I + L) T = L. Throws
// std::invalid_argument unless the loop is square.
SensitivityReport SensitivityPeaks(const StateSpace& loop, const SensitivityOptions& options = {});

struct SensitivityTraces {
  std::vector<double> frequency_rad_s;
  std::vector<double> s_max;  // sigma_max(S(jw))
  std::vector<double> t_max;  // sigma_max(T(jw))
};
SensitivityTraces SensitivityResponse(const StateSpace& loop,
                                      const std::vector<double>& frequency_rad_s);

}  // namespace galata::robustness
