#include "galata/robustness/frequency_response.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "checks.hpp"
#include "galata/robustness/frequency_evaluator.hpp"

namespace galata::robustness {

FrequencyResponseResult FrequencyResponse(const StateSpace& system,
                                          const std::vector<double>& frequency_rad_s) {
  detail::ValidateSystem(system, "FrequencyResponse");
  for (std::size_t k = 0; k < frequency_rad_s.size(); ++k) {
    if (!std::isfinite(frequency_rad_s[k]) || frequency_rad_s[k] < 0.0)
      throw std::invalid_argument("FrequencyResponse: frequency_rad_s[" + std::to_string(k) +
                                  "] must be finite and non-negative");
  }
  const FrequencyEvaluator evaluator(system);
  FrequencyResponseResult out;
  out.frequency_rad_s = frequency_rad_s;
  out.num_states = system.num_states();
  out.sample_time_s = system.sample_time_s;
  out.method = "hessenberg";  // Laub (1981): one reduction, O(n^2) per frequency
  out.evaluations = static_cast<long>(frequency_rad_s.size());
  out.response.reserve(frequency_rad_s.size());
  for (std::size_t k = 0; k < frequency_rad_s.size(); ++k) {
    out.response.push_back(evaluator.Evaluate(frequency_rad_s[k]));
    // A frequency within a pole's error bound of a pole on the axis is a hit even when the
    // rounding left the solve just short of singular (a huge finite value).
    if (!out.response.back().allFinite() || evaluator.NearPole(frequency_rad_s[k])) {
      out.response.back().setConstant(
          std::complex<double>(std::numeric_limits<double>::infinity(), 0.0));
      out.pole_hits.push_back(static_cast<int>(k));
    }
  }
  const int p = system.num_outputs(), m = system.num_inputs();
  for (int i = 0; i < p; ++i) {
    for (int j = 0; j < m; ++j) {
      ChannelResponse ch;
      ch.output = i;
      ch.input = j;
      std::vector<double> principal;
      for (const Eigen::MatrixXcd& g : out.response) {
        const std::complex<double> v = g(i, j);
        const bool finite = std::isfinite(v.real()) && std::isfinite(v.imag());
        const double mag = finite ? std::abs(v) : std::numeric_limits<double>::infinity();
        ch.magnitude.push_back(mag);
        ch.magnitude_db.push_back(20.0 * std::log10(mag));
        principal.push_back(finite ? std::arg(v) * 180.0 / std::numbers::pi
                                   : std::numeric_limits<double>::quiet_NaN());
      }
      ch.phase_deg = UnwrapPhaseDeg(principal);
      out.channels.push_back(std::move(ch));
    }
  }
  out.status = AnalysisStatus::kConverged;
  return out;
}

std::vector<double> UnwrapPhaseDeg(const std::vector<double>& principal_deg) {
  std::vector<double> out(principal_deg.size());
  double offset = 0.0;
  double previous = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < principal_deg.size(); ++k) {
    const double p = principal_deg[k];
    if (!std::isfinite(p)) {
      out[k] = p;
      continue;
    }
    double value = p + offset;
    if (std::isfinite(previous)) {
      const double turns = std::round((previous - value) / 360.0);
      offset += 360.0 * turns;
      value += 360.0 * turns;
      // round() puts an exact half turn either way; keep steps in (-180, 180].
      if (value - previous <= -180.0) {
        offset += 360.0;
        value += 360.0;
      }
    }
    out[k] = value;
    previous = value;
  }
  return out;
}

std::vector<double> LogSpace(double low_rad_s, double high_rad_s, int points) {
  if (!(low_rad_s > 0.0) || !(high_rad_s > low_rad_s) || !std::isfinite(high_rad_s) || points < 2)
  {
    char buf[160];
    std::snprintf(buf, sizeof buf, "LogSpace: need 0 < low (%.6g) < high (%.6g), finite, and points (%d) >= 2",
                  low_rad_s, high_rad_s, points);
    throw std::invalid_argument(buf);
  }
  std::vector<double> w(static_cast<std::size_t>(points));
  const double a = std::log10(low_rad_s), b = std::log10(high_rad_s);
  for (int k = 0; k < points; ++k)
    w[static_cast<std::size_t>(k)] = std::pow(10.0, a + (b - a) * k / (points - 1));
  w.front() = low_rad_s;
  w.back() = high_rad_s;
  return w;
}

}  // namespace galata::robustness
