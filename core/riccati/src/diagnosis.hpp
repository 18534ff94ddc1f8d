#pragma once
// Why no stabilising solution was found: PBH rank tests (Hautus) on the modes of (A, E) on or
// beyond the stability boundary, run only after a failure. The tests are made in the solver's
// exactly (power-of-two) scaled coordinates with B (Q) brought to the size of [A E], so that
// they are scale-invariant and every tolerance is finite.
#include <optional>
#include <string>

#include "galata/riccati/status.hpp"
#include "riccati_engine.hpp"
#include "scaling.hpp"

namespace galata::riccati::detail {

struct Diagnosis {
  // kNotStabilisable or kNotDetectable when certified: sigma_min([A - lambda E, B]) (or
  // [A^ - lambda E; Q^]) <= boundary_factor n eps ||[A E]||_F, that is, the pair is within
  // rounding of one with that mode uncontrollable (unobservable). Otherwise kNotRun, with the
  // least controllable mode beyond the boundary as evidence in `message` (or no message).
  RiccatiStatus status = RiccatiStatus::kNotRun;
  std::string message;
  bool certified() const { return status != RiccatiStatus::kNotRun; }
};

// c in the caller's coordinates, scaling as the solver computed it. A^ = A - B R^-1 S',
// Q^ = Q - S R^-1 S' (detectability only when R is positive definite or S = 0).
Diagnosis DiagnoseStructure(Equation equation, const Coefficients& c, const Scaling& scaling,
                            double boundary_factor);

}  // namespace galata::riccati::detail
