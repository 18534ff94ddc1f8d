#include "galata/robustness/frequency_grid.hpp"
#include "galata/core/format.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "checks.hpp"
#include "galata/robustness/frequency_response.hpp"
#include "galata/lapack/lapack.hpp"

namespace galata::robustness {

void FrequencyGridOptions::Validate() const {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("FrequencyGridOptions: " + what);
  };
  if (points_per_decade < 2) fail("points_per_decade must be at least 2");
  if (!(margin_decades >= 0.0) || !std::isfinite(margin_decades))
    fail("margin_decades must be finite and non-negative");
  if (!(damping_threshold >= 0.0) || !std::isfinite(damping_threshold))
    fail("damping_threshold must be finite and non-negative");
  if (points_per_mode < 0) fail("points_per_mode must be non-negative");
  const bool automatic = low_rad_s == 0.0 && high_rad_s == 0.0;
  if (!automatic && !(low_rad_s > 0.0 && high_rad_s > low_rad_s && std::isfinite(high_rad_s)))
    fail("an explicit band needs 0 < low_rad_s < high_rad_s, finite (got " +
         FormatNumber(low_rad_s) + ", " + FormatNumber(high_rad_s) + ")");
}

std::vector<std::complex<double>> ContinuousEquivalentPoles(const Eigen::VectorXcd& eigenvalues,
                                                            double sample_time_s) {
  std::vector<std::complex<double>> out;
  for (Eigen::Index i = 0; i < eigenvalues.size(); ++i) {
    const std::complex<double> p = eigenvalues(i);
    if (!std::isfinite(p.real()) || !std::isfinite(p.imag())) continue;
    if (sample_time_s > 0.0) {
      if (std::abs(p) == 0.0) continue;  // a pure delay has no continuous equivalent
      out.push_back(std::log(p) / sample_time_s);
    } else {
      out.push_back(p);
    }
  }
  return out;
}

FrequencyGrid MakeFrequencyGrid(const std::vector<std::complex<double>>& poles,
                                double nyquist_rad_s, const FrequencyGridOptions& options) {
  options.Validate();
  if (!(nyquist_rad_s > 0.0))
    throw std::invalid_argument("MakeFrequencyGrid: nyquist_rad_s must be positive");
  FrequencyGrid grid;
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const auto& p : poles) {
    const double wn = std::abs(p);
    if (wn > 0.0 && std::isfinite(wn)) {
      lo = std::min(lo, wn);
      hi = std::max(hi, wn);
    }
  }
  const double widen = std::pow(10.0, options.margin_decades);
  if (options.low_rad_s > 0.0) {
    lo = options.low_rad_s;
    hi = options.high_rad_s;
  } else if (hi == 0.0) {
    // No dynamics with a natural frequency: a default band around 1 rad/s (or below Nyquist).
    lo = 1e-2;
    hi = 1e2;
  } else {
    lo /= widen;
    hi *= widen;
  }
  if (std::isfinite(nyquist_rad_s)) {
    hi = std::min(hi, nyquist_rad_s);
    if (lo >= hi) lo = hi * 1e-3;
  }
  if (hi <= lo) hi = lo * 10.0;
  grid.band_low_rad_s = lo;
  grid.band_high_rad_s = hi;
  const int points =
      std::max(2, static_cast<int>(std::ceil(std::log10(hi / lo) * options.points_per_decade)) + 1);
  std::vector<double> w = LogSpace(lo, hi, points);
  grid.log_points = points;
  for (const auto& p : poles) {
    const double wn = std::abs(p);
    if (!(wn > 0.0) || !std::isfinite(wn) || p.imag() <= 0.0) continue;
    const double zeta = -p.real() / wn;
    if (zeta >= options.damping_threshold || options.points_per_mode == 0) continue;
    ++grid.lightly_damped_modes;
    // The resonance of a mode with |zeta| << 1 lies within w_n (1 +- a few zeta).
    const double width = std::max(std::abs(zeta), 1e-8);
    const int k = options.points_per_mode;
    for (int i = 0; i < k; ++i) {
      const double t = k == 1 ? 0.0 : -4.0 + 8.0 * i / (k - 1);
      const double wi = wn * std::exp(t * width);
      if (wi >= lo && wi <= hi) {
        w.push_back(wi);
        ++grid.mode_points;
      }
    }
    if (p.imag() >= lo && p.imag() <= hi) {
      w.push_back(p.imag());
      ++grid.mode_points;
    }
  }
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  grid.frequency_rad_s = std::move(w);
  return grid;
}

FrequencyGrid MakeFrequencyGrid(const StateSpace& system, const FrequencyGridOptions& options) {
  detail::ValidateSystem(system, "MakeFrequencyGrid");
  const lapack::Spectrum e = lapack::GeneralEigenvalues(system.A);
  const double nyquist = system.is_discrete() ? std::acos(-1.0) / system.sample_time_s
                                              : std::numeric_limits<double>::infinity();
  return MakeFrequencyGrid(ContinuousEquivalentPoles(e.values, system.sample_time_s), nyquist,
                           options);
}

}  // namespace galata::robustness
