#include "galata/robustness/margins.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "checks.hpp"
#include "galata/robustness/frequency_evaluator.hpp"
#include "galata/robustness/loop_transforms.hpp"

namespace galata::robustness {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = 180.0 / std::numbers::pi;

GainMargin MakeGainMargin(double value, double frequency_rad_s) {
  GainMargin g;
  g.value = value;
  g.value_db = 20.0 * std::log10(value);
  g.frequency_rad_s = frequency_rad_s;
  g.kind = value >= 1.0 ? GainMarginKind::kUpper : GainMarginKind::kLower;
  return g;
}

// 180 + arg D wrapped into (-180, 180]: the phase margin of the crossover at w -> inf.
double PhaseAtInfinityDeg(double d) { return d > 0.0 ? 180.0 : 0.0; }

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// |L(jw)| = 1 at every frequency. |L|^2 - 1 is a rational function of w^2 whose numerator has
// degree at most n, so it vanishes identically when it vanishes at n + 2 distinct frequencies;
// those are spread over (0, inf) around the poles' scale. L -> D requires |D| = 1.
bool UnitGainEverywhere(const FrequencyEvaluator& g) {
  const double d = g.feedthrough()(0, 0);
  if (std::abs(std::abs(d) - 1.0) > 0.0) return false;
  const int n = g.num_states();
  if (n == 0) return true;
  double log_sum = 0.0;
  int count = 0;
  for (Eigen::Index i = 0; i < g.Poles().size(); ++i) {
    const double m = std::abs(g.Poles()(i));
    if (m > 0.0 && std::isfinite(m)) {
      log_sum += std::log(m);
      ++count;
    }
  }
  const double scale = count > 0 ? std::exp(log_sum / count) : g.frequency_scale();
  for (int k = 0; k < n + 2; ++k) {
    const double w = scale * std::tan(std::numbers::pi * (k + 0.5) / (2.0 * (n + 2)));
    const std::complex<double> l = g.Evaluate(w)(0, 0);
    if (!(std::abs(std::abs(l) - 1.0) <= 1e-10)) return false;
  }
  return true;
}

}  // namespace

const char* ToString(GainMarginKind kind) {
  return kind == GainMarginKind::kUpper ? "upper" : "lower";
}

MarginReport StabilityMargins(const StateSpace& loop, const MarginOptions& options) {
  detail::ValidateSystem(loop, "StabilityMargins");
  if (loop.num_inputs() != 1 || loop.num_outputs() != 1)
    throw std::invalid_argument("StabilityMargins: the loop must be SISO (1x1), got " +
                                std::to_string(loop.num_outputs()) + "x" +
                                std::to_string(loop.num_inputs()) +
                                "; break a MIMO loop one channel at a time (BreakLoop)");
  MarginReport out;
  const ClosedLoopStability cl = CheckClosedLoopStability(loop);
  if (!cl.well_posed) {
    out.status = AnalysisStatus::kIllPosed;
    out.notes.push_back("1 + D = 0: the closed loop is not well posed");
    out.message = out.notes.back();
    return out;
  }
  if (!cl.ok) {
    out.status = AnalysisStatus::kNumericalFailure;
    out.notes.push_back("the closed-loop eigenvalues could not be computed");
    out.message = out.notes.back();
    return out;
  }
  out.closed_loop_stable = cl.stable;
  out.closed_loop_stability = cl.verdict();
  out.closed_loop_spectral_abscissa = cl.spectral_abscissa;
  if (!cl.stable)
    out.notes.push_back("closed loop " + cl.certificate.Describe() +
                        ": its margins do not measure a distance to instability");

  const FrequencyEvaluator g(loop);
  CrossingOptions crossing;
  crossing.method = options.method;
  const Crossings phase = RealAxisCrossings(g, crossing);
  const Crossings gain = SingularValueCrossings(g, 1.0, crossing);
  out.method = "phase crossovers: " + phase.method + "; gain crossovers: " + gain.method;
  if (phase.status != AnalysisStatus::kConverged || gain.status != AnalysisStatus::kConverged) {
    out.status = AnalysisStatus::kNumericalFailure;
    out.notes.push_back("a crossover eigenvalue problem failed");
    out.message = out.notes.back();
    return out;
  }

  for (double w : phase.frequency_rad_s) {
    const std::complex<double> l = g.Evaluate(w)(0, 0);
    if (l.real() < 0.0) out.gain_margins.push_back(MakeGainMargin(-1.0 / l.real(), w));
  }
  const double d = loop.D(0, 0);
  const bool continuous = !loop.is_discrete();
  if (continuous && d < 0.0) {
    out.gain_margins.push_back(MakeGainMargin(-1.0 / d, kInf));
    out.notes.push_back("L -> D < 0 as w -> inf: a phase crossover at infinite frequency");
  }
  out.unit_gain_everywhere = continuous && UnitGainEverywhere(g);
  if (out.unit_gain_everywhere) {
    // Every frequency is a gain crossover: the least phase margin over the axis is 0 where L
    // reaches -1 (a phase crossover with Re L < 0), else that of L -> D = 1, 180 deg.
    for (const GainMargin& gm : out.gain_margins)
      if (std::isfinite(gm.frequency_rad_s)) out.phase_margins.push_back({0.0, gm.frequency_rad_s, 0.0});
    if (out.phase_margins.empty()) out.phase_margins.push_back({PhaseAtInfinityDeg(d), kInf, 0.0});
    out.notes.push_back(
        "|L| = 1 at every frequency: every frequency is a gain crossover; the phase margin is "
        "its least value over the axis, and the delay margin is 0");
  } else {
    for (double w : gain.frequency_rad_s) {
      const std::complex<double> l = g.Evaluate(w)(0, 0);
      PhaseMargin pm;
      pm.frequency_rad_s = w;
      double deg = 180.0 + std::arg(l) * kDeg;
      if (deg > 180.0) deg -= 360.0;
      pm.value_deg = deg;
      const double rad = (deg >= 0.0 ? deg : deg + 360.0) / kDeg;
      pm.delay_margin_s = w > 0.0 ? rad / w : kInf;
      out.phase_margins.push_back(pm);
    }
    if (continuous && std::abs(d) == 1.0) {
      out.phase_margins.push_back({PhaseAtInfinityDeg(d), kInf, 0.0});
      out.notes.push_back(
          "|D| = 1: |L| -> 1 as w -> inf, a gain crossover at infinite frequency; with any "
          "delay the delayed loop has roots whose real parts tend to 0: delay margin 0");
    }
  }

  for (const GainMargin& gm : out.gain_margins) {
    if (gm.kind == GainMarginKind::kUpper)
      out.upper_gain_margin = std::min(out.upper_gain_margin, gm.value);
    else
      out.lower_gain_margin = std::max(out.lower_gain_margin, gm.value);
    if (std::abs(gm.value_db) < std::abs(out.gain_margin_db)) {
      out.gain_margin = gm.value;
      out.gain_margin_db = gm.value_db;
      out.gain_margin_frequency_rad_s = gm.frequency_rad_s;
    }
  }
  for (const PhaseMargin& pm : out.phase_margins) {
    if (std::abs(pm.value_deg) < std::abs(out.phase_margin_deg)) {
      out.phase_margin_deg = pm.value_deg;
      out.phase_margin_frequency_rad_s = pm.frequency_rad_s;
    }
    if (pm.delay_margin_s < out.delay_margin_s) {
      out.delay_margin_s = pm.delay_margin_s;
      out.delay_margin_frequency_rad_s = pm.frequency_rad_s;
    }
  }
  if (continuous && std::abs(d) > 1.0) {
    out.delay_margin_s = 0.0;
    out.delay_margin_frequency_rad_s = kInf;
    out.notes.push_back("|L| -> |D| = " + Num(std::abs(d)) +
                        " > 1 as w -> inf: any delay tau > 0 gives closed-loop roots near Re s "
                        "= ln|D| / tau > 0, so the delay margin is 0");
  }
  if (out.gain_margins.empty())
    out.notes.push_back("no phase crossover with Re L < 0: the gain margin is infinite");
  if (out.phase_margins.empty())
    out.notes.push_back(continuous && std::abs(d) > 1.0
                            ? "|L| stays above 1: no gain crossover, the phase margin is infinite"
                            : "|L| never crosses 1: the phase and delay margins are infinite");
  out.status = AnalysisStatus::kConverged;
  return out;
}

}  // namespace galata::robustness
