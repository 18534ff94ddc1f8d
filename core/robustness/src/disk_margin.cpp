#include "galata/robustness/disk_margin.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "checks.hpp"
#include "galata/robustness/loop_transforms.hpp"
#include "galata/robustness/peak_quantity.hpp"

namespace galata::robustness {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

DiskGainRange DiskGainRangeFromAlpha(double alpha, double skew) {
  if (!(alpha >= 0.0) || !std::isfinite(skew))
    throw std::invalid_argument("DiskGainRangeFromAlpha: need alpha >= 0 and a finite skew");
  // f(delta) = (1 + a delta)/(1 - b delta) increases with delta (f' = 1/(1 - b delta)^2):
  // the intercepts are f(-alpha) and f(alpha) unless the pole delta = 1/b lies in between.
  const double a = 0.5 * (1.0 - skew), b = 0.5 * (1.0 + skew);
  DiskGainRange r;
  r.max = (b > 0.0 && b * alpha >= 1.0) ? kInf : (1.0 + a * alpha) / (1.0 - b * alpha);
  r.min =
      (b < 0.0 && -b * alpha >= 1.0) ? 0.0 : std::max(0.0, (1.0 - a * alpha) / (1.0 + b * alpha));
  return r;
}

double DiskPhaseMarginDeg(double alpha, double skew) {
  if (!(alpha >= 0.0) || !std::isfinite(skew))
    throw std::invalid_argument("DiskPhaseMarginDeg: need alpha >= 0 and a finite skew");
  // e^{j phi} is in the disk iff |delta(e^{j phi})|^2 = (2 - 2 cos phi)/|a + b e^{j phi}|^2 <=
  // alpha^2, a ratio that grows with phi and reaches 4/sigma^2 at phi = 180 deg.
  if (std::isinf(alpha) || alpha * std::abs(skew) >= 2.0) return 180.0;
  const double a2 = alpha * alpha;
  const double c = (4.0 - a2 * (1.0 + skew * skew)) / (4.0 + a2 * (1.0 - skew * skew));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

void RequireSkewInRange(double skew, const char* caller) {
  if (!(std::abs(skew) <= kMaxAbsSkew)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: skew must be finite and within [-%g, %g], got %.17g", caller,
                  kMaxAbsSkew, kMaxAbsSkew, skew);
    throw std::invalid_argument(buf);
  }
}

DiskMarginResult DiskMargin(const StateSpace& loop, double skew, const DiskMarginOptions& options) {
  detail::ValidateSystem(loop, "DiskMargin");
  if (loop.num_inputs() != 1 || loop.num_outputs() != 1)
    throw std::invalid_argument(
        "DiskMargin: the loop must be SISO (1x1), got " + std::to_string(loop.num_outputs()) + "x" +
        std::to_string(loop.num_inputs()) + "; use LoopAtATimeDiskMargins for a MIMO loop");
  RequireSkewInRange(skew, "DiskMargin");
  DiskMarginResult out;
  out.skew = skew;
  const ClosedLoopStability cl = CheckClosedLoopStability(loop);
  if (!cl.well_posed) {
    out.status = AnalysisStatus::kIllPosed;
    out.message = "1 + D = 0: the closed loop is not well posed";
    return out;
  }
  if (!cl.ok) {
    out.status = AnalysisStatus::kNumericalFailure;
    out.message = "the closed-loop eigenvalues could not be computed";
    return out;
  }
  out.closed_loop_stable = cl.stable;
  out.closed_loop_stability = cl.verdict();
  if (cl.verdict() == StabilityVerdict::kNotCertified) {
    out.status = AnalysisStatus::kNotCertified;
    out.message = "the nominal closed loop's " + cl.certificate.Describe() +
               ": the disk margin is zero if it is unstable, and is not computed";
    return out;
  }
  if (!cl.stable) {
    // f = 1 (delta = 0) already destabilises: the disk margin is zero by definition.
    out.status = AnalysisStatus::kUnstable;
    out.alpha = 0.0;
    out.gain_min = out.gain_max = 1.0;
    out.phase_margin_deg = 0.0;
    out.message = "the nominal closed loop is " + cl.certificate.Describe() +
               ": the disk margin is zero";
    return out;
  }
  const PeakQuantity q = PeakQuantity::DiskMargin(loop, skew);
  HinfNormOptions hinf;
  hinf.relative_tolerance = options.relative_tolerance;
  hinf.max_iterations = options.max_iterations;
  hinf.method = options.method;
  out.norm = ExactPeak(q, hinf);
  static_cast<Evidence&>(out) = out.norm;  // the evidence behind alpha
  out.message.clear();
  out.status = out.norm.status;
  if (out.norm.status != AnalysisStatus::kConverged) {
    out.message = "the peak of S + (skew - 1)/2 was not bracketed: " + out.norm.message;
    return out;
  }
  out.peak = out.norm.norm;
  out.frequency_rad_s = out.norm.frequency_rad_s;
  const std::complex<double> s_shifted = std::isinf(out.frequency_rad_s)
                                             ? q.realization().ValueAtInfinity()(0, 0)
                                             : q.realization().Evaluate(out.frequency_rad_s)(0, 0);
  if (out.peak == 0.0) {
    out.alpha = kInf;
    out.message = "S + (skew - 1)/2 is identically zero: no disk destabilises the loop";
  } else {
    out.alpha = 1.0 / out.peak;
    out.delta0 = 1.0 / s_shifted;
    const double a = 0.5 * (1.0 - skew), b = 0.5 * (1.0 + skew);
    const std::complex<double> den = 1.0 - b * out.delta0;
    // On a disk whose boundary passes through infinity (alpha |b| = 1) the destabilising gain
    // is infinite: +inf, never inf + nan j.
    if (std::abs(den) <= 8.0 * std::numeric_limits<double>::epsilon() * (1.0 + std::abs(b * out.delta0)))
      out.f0 = {kInf, 0.0};
    else
      out.f0 = (1.0 + a * out.delta0) / den;
  }
  if (std::isinf(out.frequency_rad_s))
    out.message = "the peak is approached as w -> inf";
  if (std::isinf(out.f0.real()))
    out.message += std::string(out.message.empty() ? "" : "; ") +
                "the destabilising loop gain f0 is infinite (the disk's boundary passes through "
                "infinity)";
  const DiskGainRange range = DiskGainRangeFromAlpha(out.alpha, skew);
  out.gain_min = range.min;
  out.gain_max = range.max;
  out.phase_margin_deg = DiskPhaseMarginDeg(out.alpha, skew);
  return out;
}

std::vector<DiskMarginResult> LoopAtATimeDiskMargins(const StateSpace& loop, double skew,
                                                     const DiskMarginOptions& options) {
  detail::ValidateSystem(loop, "LoopAtATimeDiskMargins");
  RequireSkewInRange(skew, "LoopAtATimeDiskMargins");
  if (loop.num_inputs() != loop.num_outputs())
    throw std::invalid_argument("LoopAtATimeDiskMargins: a loop transfer must be square, got " +
                                std::to_string(loop.num_outputs()) + "x" +
                                std::to_string(loop.num_inputs()));
  std::vector<DiskMarginResult> out;
  for (int k = 0; k < loop.num_inputs(); ++k) {
    if (!CanBreakLoop(loop, k)) {
      DiskMarginResult ill;
      ill.skew = skew;
      ill.status = AnalysisStatus::kIllPosed;
      ill.message = "with the other loops closed, I + D of those loops is singular: not well posed";
      out.push_back(ill);
      continue;
    }
    out.push_back(DiskMargin(BreakLoop(loop, k), skew, options));
  }
  return out;
}

}  // namespace galata::robustness
