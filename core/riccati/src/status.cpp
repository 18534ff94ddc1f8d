#include "galata/riccati/status.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "format.hpp"
#include "galata/riccati/options.hpp"

namespace galata::riccati {

const char* ToString(RiccatiStatus status) {
  switch (status) {
    case RiccatiStatus::kNotRun: return "not run";
    case RiccatiStatus::kSolved: return "solved";
    case RiccatiStatus::kResidualTooLarge: return "residual too large";
    case RiccatiStatus::kNotFoundToAccuracy: return "not found to the required accuracy";
    case RiccatiStatus::kNotStabilisable: return "not stabilisable";
    case RiccatiStatus::kNotDetectable: return "not detectable";
    case RiccatiStatus::kEigenvaluesOnBoundary: return "eigenvalues on the stability boundary";
    case RiccatiStatus::kNoStabilisingSolution: return "no stabilising solution";
    case RiccatiStatus::kSingularR: return "singular R";
    case RiccatiStatus::kIndefiniteR: return "indefinite R";
    case RiccatiStatus::kSingularE: return "singular E";
    case RiccatiStatus::kNumericalFailure: return "numerical failure";
  }
  return "unknown";
}

const char* ToString(LyapunovStatus status) {
  switch (status) {
    case LyapunovStatus::kNotRun: return "not run";
    case LyapunovStatus::kSolved: return "solved";
    case LyapunovStatus::kResidualTooLarge: return "residual too large";
    case LyapunovStatus::kSingular: return "singular";
    case LyapunovStatus::kNumericalFailure: return "numerical failure";
  }
  return "unknown";
}

Outcome ToOutcome(RiccatiStatus status) {
  switch (status) {
    case RiccatiStatus::kNotRun: return Outcome::kNotRun;
    case RiccatiStatus::kSolved: return Outcome::kOk;
    case RiccatiStatus::kResidualTooLarge: return Outcome::kResidualTooLarge;
    case RiccatiStatus::kNotFoundToAccuracy: return Outcome::kNotCertified;
    case RiccatiStatus::kNotStabilisable:
    case RiccatiStatus::kNotDetectable:
    case RiccatiStatus::kEigenvaluesOnBoundary:
    case RiccatiStatus::kNoStabilisingSolution: return Outcome::kNoSolution;
    case RiccatiStatus::kSingularR:
    case RiccatiStatus::kIndefiniteR:
    case RiccatiStatus::kSingularE: return Outcome::kNotApplicable;
    case RiccatiStatus::kNumericalFailure: return Outcome::kNumericalFailure;
  }
  return Outcome::kNotRun;
}

Outcome ToOutcome(LyapunovStatus status) {
  switch (status) {
    case LyapunovStatus::kNotRun: return Outcome::kNotRun;
    case LyapunovStatus::kSolved: return Outcome::kOk;
    case LyapunovStatus::kResidualTooLarge: return Outcome::kResidualTooLarge;
    case LyapunovStatus::kSingular: return Outcome::kNotCertified;
    case LyapunovStatus::kNumericalFailure: return Outcome::kNumericalFailure;
  }
  return Outcome::kNotRun;
}

const char* ToString(RiccatiMethod method) {
  switch (method) {
    case RiccatiMethod::kAuto: return "auto";
    case RiccatiMethod::kHamiltonianSchur: return "Hamiltonian Schur";
    case RiccatiMethod::kCayleySchur: return "Cayley Schur";
    case RiccatiMethod::kExtendedPencil: return "extended pencil QZ";
    case RiccatiMethod::kDoubling: return "doubling";
  }
  return "unknown";
}

void RiccatiOptions::Validate() const {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("RiccatiOptions::Validate: " + what);
  };
  auto positive = [&](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      fail(std::string(name) + " must be finite and positive, is " + detail::Sig(v, 6));
  };
  positive(residual_tolerance, "residual_tolerance");
  if (residual_tolerance >= 1.0)
    fail("residual_tolerance must be below 1 (a normalized residual of 1 means no agreement), is " +
         detail::Sig(residual_tolerance, 6));
  if (!(refinement_target >= 0.0) || !std::isfinite(refinement_target))
    fail("refinement_target must be finite and non-negative, is " +
         detail::Sig(refinement_target, 6));
  if (max_refinement_iterations < 0 || max_refinement_iterations > 100)
    fail("max_refinement_iterations must be in [0, 100], is " +
         std::to_string(max_refinement_iterations));
  positive(boundary_factor, "boundary_factor");
  positive(singular_rcond, "singular_rcond");
  if (singular_rcond >= 1.0) fail("singular_rcond must be below 1");
  positive(pencil_rcond_threshold, "pencil_rcond_threshold");
  if (pencil_rcond_threshold >= 1.0) fail("pencil_rcond_threshold must be below 1");
}

}  // namespace galata::riccati
