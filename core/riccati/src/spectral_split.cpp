#include "spectral_split.hpp"

#include <cmath>

#include "format.hpp"

namespace galata::riccati::detail {

// False (with the status and message in out) unless the split is certified: no eigenvalue on
// the boundary, every radius meaningful, n stable eigenvalues. Only a certified boundary
// eigenvalue says that no stabilising solution exists.
bool CertifiedSplit(const Split& split, int n, bool discrete, const std::string& what,
                    SubspaceResult& out) {
  const char* boundary = discrete ? "unit circle" : "imaginary axis";
  if (split.boundary_count > 0) {
    out.status = RiccatiStatus::kEigenvaluesOnBoundary;
    out.message = what + ": " + std::to_string(split.boundary_count) +
                  " eigenvalue(s) within their perturbation radius of the " + boundary +
                  " (closest at distance " + Sig(split.closest_distance) + ", radius " +
                  Sig(split.closest_radius) + "): no stabilising solution";
    return false;
  }
  if (split.uncertain_count > 0) {
    out.status = RiccatiStatus::kNotFoundToAccuracy;
    out.uncertified_split = true;
    out.message = what + ": the stable subspace cannot be certified: " +
                  std::to_string(split.uncertain_count) + " eigenvalue(s) near the " + boundary +
                  " have a first-order perturbation radius beyond the spectrum's scale " +
                  "(closest at distance " + Sig(split.uncertain_distance) + ", radius " +
                  (std::isfinite(split.uncertain_radius) ? Sig(split.uncertain_radius)
                                                         : std::string("not representable")) +
                  ", scale " + Sig(split.uncertain_scale) + ")";
    return false;
  }
  if (split.stable_count != n) {
    out.status = RiccatiStatus::kNotFoundToAccuracy;
    out.uncertified_split = true;
    out.message = what + ": the computed spectrum does not split (" +
                  std::to_string(split.stable_count) + " of " + std::to_string(2 * n) +
                  " eigenvalues stable, " + std::to_string(n) +
                  " needed) although none is within its perturbation radius of the " + boundary +
                  ": the split cannot be certified in double precision";
    return false;
  }
  return true;
}

Classified Classify(std::complex<double> lambda, bool finite, bool discrete) {
  if (!finite) return {std::numeric_limits<double>::infinity(), false, false};
  if (discrete) return {std::abs(std::abs(lambda) - 1.0), std::abs(lambda) < 1.0, true};
  return {std::abs(lambda.real()), lambda.real() < 0.0, true};
}

}  // namespace galata::riccati::detail
