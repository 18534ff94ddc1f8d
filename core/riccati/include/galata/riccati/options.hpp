#pragma once
// Options of SolveCare / SolveDare: typed, with in-class defaults and a Validate().
#include <string>

namespace galata::riccati {

enum class RiccatiMethod {
  // The route by equation, size and structure, with fallbacks: any answer is verified, and
  // when it fails (or the route refuses) the next route of the chain runs and is reported
  // instead, the pencil QZ last. Thresholds and chains: docs/adr/0003-riccati-routes.md.
  kAuto,
  kHamiltonianSchur,  // ordered real Schur form of the 2n Hamiltonian matrix (CARE, E = I only)
  kCayleySchur,       // DARE only: ordered real Schur form of the Cayley transform
                      // (L + M)^-1 (L - M) of the compressed pencil (unit circle -> axis);
                      // unreliable on strongly non-normal problems (its boundary test then
                      // refuses and kAuto falls back)
  kExtendedPencil,    // QZ of the (2n+m) extended pencil compressed to 2n (never forms R^-1)
  kDoubling,          // E = I: the structure-preserving doubling algorithm on the symplectic
                      // pencil in standard form (DARE: Chu, Fan, Lin & Wang 2004; CARE: of the
                      // Hamiltonian's Cayley transform, Chu, Fan & Lin 2005), then the real
                      // Schur form of the closed loop for refinement and the condition
                      // estimate. Needs R positive definite (rcond above
                      // pencil_rcond_threshold) and Q - S R^-1 S' semidefinite, and refuses
                      // (kNumericalFailure) without them, when it has not converged in 30
                      // steps (eigenvalues within about 1e-8 of the boundary, which the
                      // direct routes classify) or when its X does not stabilise; an answer
                      // above a normalized residual of 1e-13 is kResidualTooLarge
};
const char* ToString(RiccatiMethod method);

// When the refinement evaluates residuals in long double (ResidualPrecision::kExtended).
enum class ExtendedPrecision {
  kNever,
  // From the start when R (CARE) or R + B'XB (DARE) has rcond below 1e-3 (the double
  // evaluation then errs by about eps cond); after double-precision refinement when it
  // stagnates above 1e-13, or when the forward-error bound, condition estimate x normalized
  // residual, is above 1e-12 (the forward error then keeps shrinking with the residual).
  kAuto,
  kAlways,
};

struct RiccatiOptions {
  RiccatiMethod method = RiccatiMethod::kAuto;
  // Exact (power-of-two) state, input and solution scaling that balances the Hamiltonian
  // (symplectic) structure before the Schur/QZ step (Benner, SIAM J. Sci. Comput. 22, 2001).
  bool scale = true;
  // Newton refinement (Kleinman for CARE, Hewer for DARE) after the subspace step.
  bool refine = true;
  int max_refinement_iterations = 12;
  // Refinement stops when the normalized residual is at or below this (2^11 times lower with
  // long-double residuals), or below the floor set by rounding X to double
  // (RiccatiResult::residual_floor_estimate), or when a step fails to halve it. Below about
  // 1e-15 a double-precision evaluation is rounding noise, which an ill-conditioned closed
  // loop would amplify into X.
  double refinement_target = 1e-15;
  // Acceptance gate on the normalized residual ||Res||_F / (sum of the terms' ||.||_F).
  double residual_tolerance = 1e-10;
  // A pencil eigenvalue closer to the stability boundary than this many first-order
  // perturbation radii (eps ||H|| / s_i, s_i its reciprocal condition number) is on it, if
  // that radius is below the spectrum's scale; a larger one certifies nothing
  // (kNotFoundToAccuracy). The diagnosis's PBH tests use boundary_factor n eps ||[A E]||_F.
  double boundary_factor = 10.0;
  // Reciprocal condition below which R (CARE) or E is singular. A subspace basis U1 below it is
  // ill conditioned: its X is kept only if its own closed loop is stable, then refined and
  // verified like any other, and kAuto does not repeat the subspace step on the pencil.
  double singular_rcond = 1e-14;
  // kAuto uses the extended pencil when rcond(R) is below this.
  double pencil_rcond_threshold = 1e-8;
  ExtendedPrecision extended_precision = ExtendedPrecision::kAuto;
  // Estimate the condition number (a Hager-Higham estimate of the closed-loop Lyapunov/Stein
  // operator's inverse, three operator applications).
  bool estimate_condition = true;

  // Throws std::invalid_argument naming the option and the allowed range.
  void Validate() const;
};

}  // namespace galata::riccati
