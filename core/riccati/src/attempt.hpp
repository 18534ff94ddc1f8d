#pragma once
// One complete attempt with one route: subspace step, refinement, verification. The caller
// (SolveRiccati) diagnoses failures and decides on a fallback.
#include "galata/riccati/options.hpp"
#include "galata/riccati/result.hpp"
#include "riccati_engine.hpp"
#include "scaling.hpp"

namespace galata::riccati::detail {

struct Attempt {
  RiccatiResult result;
  bool subspace_failed = false;    // failed before a candidate X existed
  bool uncertified_split = false;  // ... because its eigenvalues could not be classified
  // The subspace's basis was ill conditioned (rcond(E U1) below singular_rcond): cond(U1) is
  // about ||X~||, a property of the solution that another route to the same subspace shares.
  bool ill_conditioned_basis = false;
};

// The doubling's step limit: it squares the closed loop's spectral radius rho at every step,
// so 30 steps resolve 1 - rho down to about 1e-8; closer to the boundary the QZ route decides.
inline constexpr int kMaxDoublingSteps = 30;

// c in the caller's coordinates, s = scaling.Apply(c).
Attempt RunRoute(Equation equation, const Coefficients& c, const Scaling& scaling,
                 const Coefficients& s, RiccatiMethod method, const RiccatiOptions& options);

}  // namespace galata::riccati::detail
