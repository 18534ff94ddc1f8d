#include "galata/robustness/stability.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "eigenvalue_bounds.hpp"

namespace galata::robustness {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string Pole(std::complex<double> p) {
  return Num(p.real()) + (p.imag() < 0.0 ? " - " : " + ") + Num(std::abs(p.imag())) + "j";
}

// Signed distance of a pole to the boundary, positive inside. Discrete poles are given as
// mu = z - 1: 1 - |1 + mu| = -(2 Re mu + |mu|^2) / (1 + |1 + mu|), without cancellation at
// z = 1.
double Distance(std::complex<double> p, bool discrete) {
  if (!discrete) return -p.real();
  const double m = std::abs(p);
  return -(2.0 * p.real() + m * m) / (1.0 + std::abs(1.0 + p));
}

StabilityCertificate Certify(const Eigen::MatrixXd& m, bool discrete) {
  StabilityCertificate out;
  out.domain = discrete ? TimeDomain::kDiscrete : TimeDomain::kContinuous;
  const Eigen::Index n = m.rows();
  out.spectral_abscissa = discrete ? 0.0 : -kInf;
  if (n == 0) {
    out.ok = true;
    out.verdict = StabilityVerdict::kStable;
    return out;
  }
  if (!m.allFinite()) return out;
  const detail::ConditionedEigenvalues e = detail::EigenvaluesWithErrorBounds(m);
  if (!e.ok) return out;
  out.ok = true;
  out.poles.resize(n);
  out.working_eigenvalues = e.values;
  out.error_bounds = e.error_bounds;
  bool unstable = false, boundary = false, undecided = false;
  double nearest = kInf, worst = kInf;
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> mu = e.values(i);
    out.poles(i) = discrete ? 1.0 + mu : mu;
    out.spectral_abscissa = std::max(out.spectral_abscissa,
                                     discrete ? std::abs(out.poles(i)) : out.poles(i).real());
    const double d = Distance(mu, discrete), b = e.error_bounds(i);
    // The verdict's pole: the most clearly outside one, else the nearest to the boundary.
    if (d < -b) {
      if (!unstable || d < worst) {
        worst = d;
        out.decisive = i;
      }
      unstable = true;
    } else if (!unstable && d - b < nearest) {
      nearest = d - b;
      out.decisive = i;
    }
    if (d == 0.0 && b == 0.0) boundary = true;
    else if (std::abs(d) <= b) undecided = true;
  }
  out.decisive_distance = Distance(e.values(out.decisive), discrete);
  out.decisive_bound = e.error_bounds(out.decisive);
  out.verdict = unstable   ? StabilityVerdict::kUnstable
                : boundary ? StabilityVerdict::kOnBoundary
                : undecided ? StabilityVerdict::kNotCertified
                            : StabilityVerdict::kStable;
  return out;
}

}  // namespace

const char* ToString(StabilityVerdict verdict) {
  switch (verdict) {
    case StabilityVerdict::kStable:
      return "stable";
    case StabilityVerdict::kUnstable:
      return "unstable";
    case StabilityVerdict::kOnBoundary:
      return "on_boundary";
    case StabilityVerdict::kNotCertified:
      return "not_certified";
  }
  return "unknown";
}

std::string StabilityCertificate::Describe() const {
  if (!ok) return "stability not certified: the eigenvalues could not be computed";
  const bool discrete = domain == TimeDomain::kDiscrete;
  const char* region = discrete ? "the unit circle" : "the imaginary axis";
  if (decisive < 0) return "stable: there are no poles";
  const std::string pole = Pole(poles(decisive));
  const std::string figures = "distance " + Num(std::abs(decisive_distance)) + ", error bound " +
                              Num(decisive_bound);
  switch (verdict) {
    case StabilityVerdict::kStable:
      return "stable: every pole is inside " + std::string(region) +
             " by more than its error bound (nearest " + pole + ", " + figures + ")";
    case StabilityVerdict::kUnstable:
      return "unstable: the pole " + pole + " is outside " + region +
             " by more than its error bound (" + figures + ")";
    case StabilityVerdict::kOnBoundary:
      return std::string("not asymptotically stable: a pole lies exactly on ") + region +
             " (an exact, isolated eigenvalue)";
    case StabilityVerdict::kNotCertified:
      break;
  }
  // Name the undecided pole, not the nearest certified one.
  for (Eigen::Index i = 0; i < poles.size(); ++i) {
    const double d = Distance(working_eigenvalues(i), discrete);
    if (std::abs(d) <= error_bounds(i))
      return "stability cannot be certified in floating point: the pole " + Pole(poles(i)) +
             " lies within its error bound of " + region + " (distance " + Num(std::abs(d)) +
             ", error bound " + Num(error_bounds(i)) + ")";
  }
  return "stability cannot be certified in floating point";
}

StabilityCertificate CertifyContinuousStability(const Eigen::MatrixXd& a) {
  return Certify(a, false);
}

StabilityCertificate CertifyDiscreteStability(const Eigen::MatrixXd& a_minus_identity) {
  return Certify(a_minus_identity, true);
}

StabilityCertificate CertifyStability(const Eigen::MatrixXd& a, TimeDomain domain) {
  if (domain == TimeDomain::kContinuous) return Certify(a, false);
  return Certify(a - Eigen::MatrixXd::Identity(a.rows(), a.cols()), true);
}

}  // namespace galata::robustness
