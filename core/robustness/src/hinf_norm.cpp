#include "galata/robustness/hinf_norm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <string>
#include <stdexcept>

#include "checks.hpp"
#include "galata/robustness/frequency_grid.hpp"
#include "galata/robustness/frequency_response.hpp"
#include "local_maximum.hpp"

namespace galata::robustness {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

void HinfNormOptions::Validate() const {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("HinfNormOptions: " + what);
  };
  if (!(relative_tolerance >= kMinRelativeTolerance) || !(relative_tolerance <= kMaxRelativeTolerance)) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "relative_tolerance must be within [%.3g, %.3g] (4 eps, and a bracket that still "
                  "deserves the name exact), got %.6g",
                  kMinRelativeTolerance, kMaxRelativeTolerance, relative_tolerance);
    fail(buf);
  }
  if (max_iterations < 1) fail("max_iterations must be at least 1");
  for (std::size_t i = 0; i < initial_frequencies_rad_s.size(); ++i)
    if (!(initial_frequencies_rad_s[i] >= 0.0))
      fail("initial_frequencies_rad_s[" + std::to_string(i) + "] must be non-negative");
}

HinfNormResult ExactPeak(const PeakQuantity& quantity, const HinfNormOptions& options) {
  options.Validate();
  const FrequencyEvaluator& r = quantity.realization();
  HinfNormResult out;
  out.tolerance = options.relative_tolerance;
  out.residual_measure = "relative width of the bracket, (upper - lower) / upper";
  out.method = "level_set";
  out.band_high_rad_s = r.nyquist_rad_s();

  // The norm of an unstable system is infinite: say so rather than return the L-inf value,
  // and say so only when the poles show it (stability.hpp).
  const StabilityCertificate& stability = r.Stability();
  const Eigen::VectorXcd& poles = stability.poles;
  if (!stability.ok) {
    out.status = AnalysisStatus::kNumericalFailure;
    out.message = "the eigenvalues of the realisation could not be computed";
    return out;
  }
  switch (stability.verdict) {
    case StabilityVerdict::kStable:
      break;
    case StabilityVerdict::kUnstable:
    case StabilityVerdict::kOnBoundary:
      out.status = AnalysisStatus::kUnstable;
      out.norm = kInf;
      out.lower_bound = kInf;
      out.message = stability.Describe() + ": the H-infinity norm is infinite";
      return out;
    case StabilityVerdict::kNotCertified:
      out.status = AnalysisStatus::kNotCertified;
      out.message = stability.Describe() + ": whether the H-infinity norm is finite is not known";
      return out;
  }

  // Starting values: the ends of the axis, the caller's frequencies and every mode.
  const double w_max = r.nyquist_rad_s();
  double best = quantity.ValueAtInfinity();
  double best_w = r.is_discrete() ? w_max : kInf;
  out.evaluations = 1;
  std::vector<double> tried;
  auto consider = [&](double w) {
    if (!(w >= 0.0) || !std::isfinite(w)) return;
    w = std::min(w, w_max);
    const double v = quantity.Evaluate(w);
    ++out.evaluations;
    tried.push_back(w);
    if (v > best) {
      best = v;
      best_w = w;
    }
  };
  consider(0.0);
  for (double w : options.initial_frequencies_rad_s) consider(w);
  for (const auto& p : ContinuousEquivalentPoles(poles, r.sample_time_s())) {
    if (p.imag() < 0.0) continue;  // one of each conjugate pair
    // A lightly damped mode peaks near its damped frequency, a real pole's corner at |p|.
    consider(p.imag() > 0.0 ? p.imag() : std::abs(p));
  }
  if (!std::isfinite(best)) {
    out.status = AnalysisStatus::kNumericalFailure;
    out.message = "the gain is not finite on the axis although the realisation is stable";
    return out;
  }
  if (best == 0.0) {
    for (double w : LogSpace(1e-3, 1e3, 61))
      consider(r.is_discrete() ? w * w_max / 1e3 : w * r.frequency_scale());
    if (best == 0.0) {
      out.status = AnalysisStatus::kConverged;
      out.norm = 0.0;
      out.lower_bound = 0.0;
      out.upper_bound = 0.0;
      out.residual = 0.0;
      out.frequency_rad_s = 0.0;
      out.is_exact = true;
      out.message = "the gain is zero at every frequency tried; the system has no transmission";
      return out;
    }
  }
  // Local refinement only raises the level of the next step (every value is attained), so
  // that a level-set step is seldom spent on climbing a peak already found.
  auto refine = [&](double lo, double hi, double w0) {
    if (!(hi > lo) || !std::isfinite(w0)) return;
    const bool logarithmic = lo > 0.0;
    auto f = [&](double x) { return quantity.Evaluate(logarithmic ? std::exp(x) : x); };
    const detail::LocalMaximum m =
        logarithmic ? detail::BrentMaximize(f, std::log(lo), std::log(hi), std::log(w0), best,
                                            1e-12, 1e-10, 60)
                    : detail::BrentMaximize(f, lo, hi, w0, best, 1e-10, 1e-14 * hi, 60);
    out.evaluations += m.evaluations;
    if (m.value > best) {
      best = m.value;
      best_w = logarithmic ? std::exp(m.x) : m.x;
    }
  };
  if (std::isfinite(best_w)) {
    std::sort(tried.begin(), tried.end());
    const auto at = std::lower_bound(tried.begin(), tried.end(), best_w);
    const double lo = at == tried.begin() ? 0.0 : *(at - 1);
    double hi = std::min(w_max, 10.0 * std::max(best_w, 1e-300));
    for (auto it = at; it != tried.end(); ++it)
      if (*it > best_w) {
        hi = *it;
        break;
      }
    if (best_w > lo && best_w < hi) refine(lo, hi, best_w);
  }

  CrossingOptions crossing;
  crossing.method = options.method;
  crossing.refine = false;  // midpoints need the intervals, not polished end points
  for (int it = 1; it <= options.max_iterations; ++it) {
    const double gamma = best * (1.0 + options.relative_tolerance);
    const Crossings c = SingularValueCrossings(r, gamma, crossing);
    out.iterations = it;
    out.method = "level_set/" + c.method;
    out.eigenproblem_size = c.eigenproblem_size;
    if (c.status != AnalysisStatus::kConverged) {
      out.status = AnalysisStatus::kNumericalFailure;
      out.lower_bound = best;
      char level[32];
      std::snprintf(level, sizeof level, "%.17g", gamma);
      out.message = std::string("the level-set eigenvalue problem failed at gamma = ") + level;
      return out;
    }
    // Between consecutive crossings the gain stays on one side of gamma; the ends of the axis
    // are below it (they are in `best`), so only interior intervals can be above.
    double mid_best = 0.0, mid_w = 0.0;
    const std::vector<double>& w = c.frequency_rad_s;
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
      const double m = 0.5 * (w[i] + w[i + 1]);
      const double v = quantity.Evaluate(m);
      ++out.evaluations;
      if (v > mid_best) {
        mid_best = v;
        mid_w = m;
      }
    }
    if (!(mid_best > gamma)) {
      out.status = AnalysisStatus::kConverged;
      out.norm = best;
      out.frequency_rad_s = best_w;
      out.lower_bound = best;
      out.upper_bound = gamma;
      out.residual = (gamma - best) / gamma;
      out.is_exact = true;
      if (std::isinf(best_w)) out.message = "the peak is the feedthrough D, approached as w -> inf";
      return out;
    }
    best = mid_best;
    best_w = mid_w;
    for (std::size_t i = 0; i + 1 < w.size(); ++i)
      if (mid_w > w[i] && mid_w < w[i + 1]) refine(w[i], w[i + 1], mid_w);
  }
  out.status = AnalysisStatus::kMaxIterations;
  out.lower_bound = best;
  out.message = "no bracket within the tolerance after " + std::to_string(options.max_iterations) +
             " level-set steps; only the lower bound is valid";
  return out;
}

HinfNormResult HinfNorm(const StateSpace& system, const HinfNormOptions& options) {
  detail::ValidateSystem(system, "HinfNorm");
  return ExactPeak(PeakQuantity::SigmaMax(system), options);
}

}  // namespace galata::robustness
