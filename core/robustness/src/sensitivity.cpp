#include "galata/robustness/sensitivity.hpp"

#include <cmath>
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

double PhaseBoundDeg(double peak) {
  if (peak <= 0.5) return 180.0;
  return 2.0 * std::asin(1.0 / (2.0 * peak)) * 180.0 / std::numbers::pi;
}

void RequireSquare(const StateSpace& loop, const char* caller) {
  detail::ValidateSystem(loop, caller);
  if (loop.num_inputs() != loop.num_outputs())
    throw std::invalid_argument(std::string(caller) + ": a loop transfer must be square, got " +
                                std::to_string(loop.num_outputs()) + "x" +
                                std::to_string(loop.num_inputs()));
}

}  // namespace

GuaranteedMargins SkogestadGuaranteedMargins(double ms, double mt) {
  if (!(ms >= 0.0) || !(mt >= 0.0))
    throw std::invalid_argument("SkogestadGuaranteedMargins: need M_S >= 0 and M_T >= 0, got " +
                                std::to_string(ms) + ", " + std::to_string(mt));
  GuaranteedMargins g;
  g.available = true;
  g.gain_margin_from_ms = ms > 1.0 ? ms / (ms - 1.0) : kInf;
  g.phase_margin_deg_from_ms = PhaseBoundDeg(ms);
  g.gain_margin_from_mt = mt > 0.0 ? 1.0 + 1.0 / mt : kInf;
  g.phase_margin_deg_from_mt = PhaseBoundDeg(mt);
  return g;
}

SensitivityReport SensitivityPeaks(const StateSpace& loop, const SensitivityOptions& options) {
  RequireSquare(loop, "SensitivityPeaks");
  SensitivityReport out;
  const bool siso = loop.num_inputs() == 1;
  if (!siso)
    out.guaranteed.reason =
        "refused for a " + std::to_string(loop.num_inputs()) + "x" +
        std::to_string(loop.num_inputs()) +
        " loop: Skogestad & Postlethwaite give eqs. (2.47)-(2.48) for SISO loops only; a "
        "MIMO loop with large one-loop-at-a-time margins can still be destabilised by small "
        "simultaneous changes in several channels";
  const ClosedLoopStability cl = CheckClosedLoopStability(loop);
  if (!cl.well_posed) {
    out.status = AnalysisStatus::kIllPosed;
    out.message = "I + D is singular: the closed loop is not well posed";
    return out;
  }
  out.closed_loop_stable = cl.stable && cl.ok;
  out.closed_loop_stability = cl.verdict();
  if (!out.closed_loop_stable) {
    if (!cl.ok) {
      out.status = AnalysisStatus::kNumericalFailure;
      out.message = "the closed-loop eigenvalues could not be computed";
    } else if (cl.verdict() == StabilityVerdict::kNotCertified) {
      out.status = AnalysisStatus::kNotCertified;
      out.message = "closed loop " + cl.certificate.Describe() +
                 ": whether S and T have finite H-infinity norms is not known";
    } else {
      out.status = AnalysisStatus::kUnstable;
      out.ms = out.mt = kInf;
      out.message = "closed loop " + cl.certificate.Describe() +
                 ": S and T have no finite H-infinity norm";
    }
    if (siso) out.guaranteed.reason = "the closed loop is not certified stable";
    return out;
  }
  HinfNormOptions hinf;
  hinf.relative_tolerance = options.relative_tolerance;
  hinf.max_iterations = options.max_iterations;
  hinf.method = options.method;
  out.ms_evidence = ExactPeak(PeakQuantity::Sensitivity(loop), hinf);
  out.mt_evidence = ExactPeak(PeakQuantity::ComplementarySensitivity(loop), hinf);
  const bool ok = out.ms_evidence.status == AnalysisStatus::kConverged &&
                  out.mt_evidence.status == AnalysisStatus::kConverged;
  out.status = ok ? AnalysisStatus::kConverged
                  : (out.ms_evidence.status != AnalysisStatus::kConverged ? out.ms_evidence.status
                                                                          : out.mt_evidence.status);
  out.method = out.ms_evidence.method;
  out.iterations = out.ms_evidence.iterations + out.mt_evidence.iterations;
  out.evaluations = out.ms_evidence.evaluations + out.mt_evidence.evaluations;
  out.tolerance = out.ms_evidence.tolerance;
  if (!ok)
    out.message = (out.ms_evidence.ok() ? "M_T: " + out.mt_evidence.message
                                        : "M_S: " + out.ms_evidence.message);
  out.ms = out.ms_evidence.norm;
  out.ms_frequency_rad_s = out.ms_evidence.frequency_rad_s;
  out.mt = out.mt_evidence.norm;
  out.mt_frequency_rad_s = out.mt_evidence.frequency_rad_s;
  if (siso && ok) {
    out.guaranteed = SkogestadGuaranteedMargins(out.ms, out.mt);
  } else if (siso) {
    out.guaranteed.reason = "the peaks were not computed to tolerance";
  }
  return out;
}

SensitivityTraces SensitivityResponse(const StateSpace& loop,
                                      const std::vector<double>& frequency_rad_s) {
  RequireSquare(loop, "SensitivityResponse");
  for (std::size_t k = 0; k < frequency_rad_s.size(); ++k)
    if (!std::isfinite(frequency_rad_s[k]) || frequency_rad_s[k] < 0.0)
      throw std::invalid_argument("SensitivityResponse: frequency_rad_s[" + std::to_string(k) +
                                  "] must be finite and non-negative");
  const PeakQuantity s = PeakQuantity::Sensitivity(loop);
  const PeakQuantity t = PeakQuantity::ComplementarySensitivity(loop);
  SensitivityTraces out;
  out.frequency_rad_s = frequency_rad_s;
  for (double w : frequency_rad_s) {
    out.s_max.push_back(s.Evaluate(w));
    out.t_max.push_back(t.Evaluate(w));
  }
  return out;
}

}  // namespace galata::robustness
