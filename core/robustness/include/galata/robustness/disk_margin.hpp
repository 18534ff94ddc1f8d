#pragma once
// Disk margins (P. Seiler, A. Packard and P. Gahinet, "An Introduction to Disk Margins", IEEE
// Control Systems Magazine 40(5), 2020; arXiv:2003.04771). The loop L is perturbed to f L with
// f in the disk D(alpha, sigma) = { (1 + (1 - sigma)/2 delta) / (1 - (1 + sigma)/2 delta) :
// |delta| <= alpha }. The closed loop stays stable for every such f iff alpha < alpha_max =
// 1 / ||S + (sigma - 1)/2||_inf, computed here as an exact H-infinity norm.
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "galata/core/state_space.hpp"
#include "galata/robustness/hinf_norm.hpp"
#include "galata/robustness/stability.hpp"
#include "galata/robustness/status.hpp"

namespace galata::robustness {

struct DiskMarginOptions {
  double relative_tolerance = 1e-12;  // of the H-infinity norm behind alpha
  int max_iterations = 50;
  LevelSetMethod method = LevelSetMethod::kAuto;
};

// Evidence: method, iterations and evaluations of the H-infinity computation behind alpha
// (`norm` has the rest), message (why it stopped, or how the peak is attained).
struct DiskMarginResult : Evidence {
  AnalysisStatus status = AnalysisStatus::kNotRun;
  double skew = 0.0;
  double alpha = std::numeric_limits<double>::quiet_NaN();     // alpha_max; 0 if unstable
  double gain_min = std::numeric_limits<double>::quiet_NaN();  // real-axis intercepts of the
  double gain_max = std::numeric_limits<double>::quiet_NaN();  // disk (gain_max may be +inf)
  double phase_margin_deg = std::numeric_limits<double>::quiet_NaN();  // phi_m
  double frequency_rad_s = std::numeric_limits<double>::quiet_NaN();   // omega_0
  // The destabilising perturbation on the boundary of the disk, at omega_0:
  // delta0 = 1 / (S(j w0) + (sigma - 1)/2), |delta0| = alpha, and the loop gain f0 it maps
  // to, with 1 + f0 L(j w0) = 0.
  std::complex<double> delta0{std::numeric_limits<double>::quiet_NaN(), 0.0};
  std::complex<double> f0{std::numeric_limits<double>::quiet_NaN(), 0.0};
  double peak = std::numeric_limits<double>::quiet_NaN();  // ||S + (sigma - 1)/2||_inf
  HinfNormResult norm;                                     // the evidence behind alpha
  bool closed_loop_stable = false;
  StabilityVerdict closed_loop_stability = StabilityVerdict::kNotCertified;
  Outcome outcome() const { return ToOutcome(status); }
  bool ok() const { return status == AnalysisStatus::kConverged; }
};

// The skews accepted: S + (skew - 1)/2 loses log10 |skew| digits to cancellation, three at
// the limit; beyond it the disk is a half-plane to within 1e-3 and nothing is gained.
inline constexpr double kMaxAbsSkew = 1e3;
// Throws std::invalid_argument (naming the caller and the limit) unless |skew| <= kMaxAbsSkew.
void RequireSkewInRange(double skew, const char* caller);

// SISO loop L; throws std::invalid_argument for a MIMO loop (use LoopAtATimeDiskMargins) or a
// non-finite skew.
DiskMarginResult DiskMargin(const StateSpace& loop, double skew = 0.0,
                            const DiskMarginOptions& options = {});

// One disk margin per channel of a square MIMO loop, each loop broken in turn with the others
// closed (BreakLoop). Optimistic for simultaneous perturbations of several channels.
std::vector<DiskMarginResult> LoopAtATimeDiskMargins(const StateSpace& loop, double skew = 0.0,
                                                     const DiskMarginOptions& options = {});

// Closed forms of the disk D(alpha, sigma): its real-axis intercepts (gain_max = +inf once
// alpha (1 + sigma)/2 >= 1) and its largest phase phi_m on the unit circle, from
// cos phi_m = (4 - alpha^2 (1 + sigma^2)) / (4 + alpha^2 (1 - sigma^2)), 180 deg once the
// whole circle is inside (alpha >= 2/|sigma|).
struct DiskGainRange {
  double min = 1.0;
  double max = 1.0;
};
DiskGainRange DiskGainRangeFromAlpha(double alpha, double skew);
double DiskPhaseMarginDeg(double alpha, double skew);

}  // namespace galata::robustness
