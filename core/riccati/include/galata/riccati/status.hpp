#pragma once
// How a Riccati, Lyapunov or Stein solve ended. Outcomes are statuses, never exceptions; only
// malformed input (sizes, NaN/Inf, asymmetric Q or R) throws std::invalid_argument.

#include "galata/core/evidence.hpp"

namespace galata::riccati {

enum class RiccatiStatus {
  kNotRun,                  // the default: a result nobody filled in reads as failure
  kSolved,                  // stabilising X: residual within tolerance AND closed loop stable
  kResidualTooLarge,        // a stabilising candidate whose residual exceeds the tolerance
  // No X verified to the required accuracy, and no certificate that none exists: a candidate
  // whose closed loop is not stable, a basis U1 that is singular in double precision, or a
  // classification of eigenvalues that rounding cannot decide. The message has the figures.
  kNotFoundToAccuracy,
  // The three certified refusals: each names a mode or eigenvalue within rounding (a finite,
  // meaningful perturbation bound) of the stability boundary.
  kNotStabilisable,         // (A, B) has a mode on or beyond the stability boundary that is
                            // uncontrollable to within rounding (PBH, balanced coordinates)
  kNotDetectable,           // (Q, A) has a mode on the stability boundary that is unobservable
                            // to within rounding
  kEigenvaluesOnBoundary,   // Hamiltonian/symplectic pencil eigenvalues within their perturbation
                            // radius of the imaginary axis (unit circle): no stabilising solution
  // Kept for source compatibility; SolveCare and SolveDare no longer report it, since neither
  // a non-stabilising computed X nor a numerically singular basis shows that no stabilising
  // solution exists (they are kNotFoundToAccuracy).
  kNoStabilisingSolution,
  kSingularR,               // CARE: R singular; DARE: R + B'XB singular at the solution
  kIndefiniteR,             // CARE: R has a negative eigenvalue (no LQ interpretation)
  kSingularE,               // descriptor matrix E singular
  kNumericalFailure,        // QR/QZ did not converge, reordering failed, non-finite numbers
};
const char* ToString(RiccatiStatus status);
Outcome ToOutcome(RiccatiStatus status);

enum class LyapunovStatus {
  kNotRun,
  kSolved,             // residual within tolerance
  kResidualTooLarge,   // computed, but the residual exceeds the tolerance
  kSingular,           // the operator is (numerically) singular: lambda_i + lambda_j = 0
                       // (continuous) or lambda_i lambda_j = 1 (discrete)
  kNumericalFailure,   // Schur/QZ did not converge or non-finite numbers
};
const char* ToString(LyapunovStatus status);
Outcome ToOutcome(LyapunovStatus status);

}  // namespace galata::riccati
