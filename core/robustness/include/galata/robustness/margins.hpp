#pragma once
// Classical gain, phase and delay margins of a SISO open loop L under negative unit feedback.
// EVERY crossover is reported: phase crossovers (Im L = 0, Re L < 0) and gain crossovers
// (|L| = 1) are the real roots of eigenvalue problems (level_set.hpp), refined by Newton
// steps on the exact condition, not samples of a grid.
//
// Loops whose gain does not roll off (continuous time, L -> D as w -> inf):
// - |D| = 1: a gain crossover at infinite frequency, listed with frequency +inf, phase margin
//   180 + arg D (180 deg for D = 1) and delay margin 0: with any delay tau > 0 the delayed
//   loop 1 + L(s) e^{-s tau} has infinitely many roots whose real parts tend to 0, so it is
//   not exponentially stable.
// - |D| > 1: no gain crossover there, but the delay margin is 0 (at frequency +inf): any
//   delay tau > 0 gives roots near Re s = ln|D| / tau > 0.
// - |L| = 1 at every frequency (L = D = 1, or an all-pass loop): every frequency is a gain
//   crossover; the phase margin is its least value over the axis (180 deg for L = 1, 0 where
//   an all-pass L reaches -1), reported at frequency +inf, and the delay margin is 0.
// docs/adr/0004-margins-and-stability-decisions.md gives the derivations.
#include <limits>
#include <string>
#include <vector>

#include "galata/core/state_space.hpp"
#include "galata/robustness/level_set.hpp"
#include "galata/robustness/stability.hpp"
#include "galata/robustness/status.hpp"

namespace galata::robustness {

enum class GainMarginKind { kUpper, kLower };
const char* ToString(GainMarginKind kind);  // "upper" | "lower"

struct GainMargin {
  double value = std::numeric_limits<double>::infinity();  // 1/|L| at the phase crossover
  double value_db = std::numeric_limits<double>::infinity();
  double frequency_rad_s = 0.0;  // +inf: the crossover of a continuous loop's D < 0
  // kUpper: the loop gain may rise by `value` (> 1); kLower: it may fall to `value` (< 1).
  GainMarginKind kind = GainMarginKind::kUpper;
};

struct PhaseMargin {
  double value_deg = 0.0;        // 180 + arg L, wrapped into (-180, 180]
  double frequency_rad_s = 0.0;  // the gain crossover, |L| = 1; +inf when L -> |D| = 1
  // The smallest added delay that puts this crossover on -1: 1 + L(jw) e^{-jw tau} = 0.
  double delay_margin_s = std::numeric_limits<double>::infinity();
};

struct MarginOptions {
  LevelSetMethod method = LevelSetMethod::kAuto;
};

// Evidence: method (the eigenvalue problems the crossovers came from), message (why it did
// not converge, if it did not). `notes` are observations on the crossovers found.
struct MarginReport : Evidence {
  AnalysisStatus status = AnalysisStatus::kNotRun;
  std::vector<GainMargin> gain_margins;    // ascending frequency
  std::vector<PhaseMargin> phase_margins;  // ascending frequency
  // Governing values: the gain margin nearest 1 in dB, the phase margin smallest in
  // magnitude, the smallest delay margin. +inf (JSON null) when there is no such crossover.
  double gain_margin = std::numeric_limits<double>::infinity();
  double gain_margin_db = std::numeric_limits<double>::infinity();
  double gain_margin_frequency_rad_s = std::numeric_limits<double>::quiet_NaN();
  // The loop-gain interval around 1 bounded by the nearest phase crossovers.
  double lower_gain_margin = 0.0;
  double upper_gain_margin = std::numeric_limits<double>::infinity();
  double phase_margin_deg = std::numeric_limits<double>::infinity();
  double phase_margin_frequency_rad_s = std::numeric_limits<double>::quiet_NaN();
  double delay_margin_s = std::numeric_limits<double>::infinity();
  double delay_margin_frequency_rad_s = std::numeric_limits<double>::quiet_NaN();
  bool closed_loop_stable = false;  // certified (closed_loop_stability says how)
  double closed_loop_spectral_abscissa = std::numeric_limits<double>::quiet_NaN();
  StabilityVerdict closed_loop_stability = StabilityVerdict::kNotCertified;
  bool unit_gain_everywhere = false;  // |L| = 1 at every frequency: a crossover band
  std::vector<std::string> notes;
  Outcome outcome() const { return ToOutcome(status); }
  bool ok() const { return status == AnalysisStatus::kConverged; }
};

// Throws std::invalid_argument unless the loop is a valid 1x1 system.
MarginReport StabilityMargins(const StateSpace& loop, const MarginOptions& options = {});

}  // namespace galata::robustness
