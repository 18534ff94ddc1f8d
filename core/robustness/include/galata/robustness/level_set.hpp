#pragma once
// Every frequency at which a gain crosses a level, from the eigenvalues of a matrix or pencil
// whose real (unit-circle) roots are exactly those frequencies, so that none can be missed
// between grid points.
//
// SISO routes (the fast ones, kSquaredSiso). |G| = gamma  <=>  Re F = 0 for the Cayley
// transform F = (1 - K)/(1 + K), K = G/gamma (|K| = 1 iff (1-K)/(1+K) is imaginary). On the
// axis Re (jwI - A)^-1 = -A (w^2 I + A^2)^-1, so Re F is a rational function of mu = w^2
// realised with n states: its roots are the eigenvalues of an n x n matrix (or an (n+1)
// pencil when the feedthrough of F is small). Im G(jw) = -w C (w^2 I + A^2)^-1 B gives the
// phase crossings as the zeros of an n-state system in mu. On the unit circle the same holds
// in nu = cos(w Ts), with Re (zI - A)^-1 = (nu I - A)(A^2 - 2 nu A + I)^-1. Real roots of a
// real problem stay real under rounding, so the classification needs no tolerance except at
// double roots; the squaring costs accuracy as (|A|/w)^2, which Newton steps on the exact
// condition recover (CrossingOptions::refine).
//
// General route (kPencil, and MIMO): the extended Hamiltonian pencil (continuous) or the
// symplectic pencil (discrete) of size 2n + m, solved by QZ (Boyd & Balakrishnan 1990). For
// MIMO under kAuto, a continuous system whose sigma_max(D) is at most gamma / sqrt(2) uses the
// 2n x 2n Hamiltonian matrix with the input eliminated instead (QR, not QZ).
#include <string>
#include <vector>

#include "galata/robustness/frequency_evaluator.hpp"
#include "galata/robustness/status.hpp"

namespace galata::robustness {

enum class LevelSetMethod {
  kAuto,         // kSquaredSiso for SISO; MIMO: the Hamiltonian matrix, else kPencil
  kSquaredSiso,  // n x n (or n + 1) real problem in w^2 or cos(w Ts); SISO only
  kPencil,       // Hamiltonian / symplectic pencil of size 2n + m, any system
};
const char* ToString(LevelSetMethod method);

struct CrossingOptions {
  LevelSetMethod method = LevelSetMethod::kAuto;
  // SISO only: polish each candidate by Newton steps on the exact scalar condition, then drop
  // a candidate whose relative residual stays above verify_tolerance.
  bool refine = true;
  double verify_tolerance = 1e-8;
  void Validate() const;
};

struct Crossings {
  AnalysisStatus status = AnalysisStatus::kNotRun;
  std::vector<double> frequency_rad_s;  // ascending, in [0, nyquist]
  std::vector<double> residual;         // relative residual of the condition at each one
  std::string method;                   // which matrix or pencil the roots came from
  int eigenproblem_size = 0;
  int candidates = 0;  // roots accepted as real / on the axis before refinement
};

// Frequencies where a singular value of G equals gamma > 0 (|G| = gamma for SISO).
Crossings SingularValueCrossings(const FrequencyEvaluator& g, double gamma,
                                 const CrossingOptions& options = {});

// SISO: frequencies where Im G = 0 and G is finite, including w = 0 and (discrete) the
// Nyquist frequency, where a real system is always real. w -> infinity is the caller's to
// check (G -> D).
Crossings RealAxisCrossings(const FrequencyEvaluator& g, const CrossingOptions& options = {});

}  // namespace galata::robustness
