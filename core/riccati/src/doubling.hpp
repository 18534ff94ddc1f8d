#pragma once
// The structure-preserving doubling route (E = I).
#include <string>

#include "riccati_engine.hpp"
#include "subspace.hpp"

namespace galata::riccati::detail {

// Whether the structure-preserving doubling applies: R positive definite with rcond(R) >=
// rcond_threshold and Q - S R^-1 S' positive semidefinite (then every iterate's I + G H is
// nonsingular). `why` says what fails.
bool DoublingApplies(const Coefficients& c, double rcond_threshold, std::string* why);
// X from the structure-preserving doubling algorithm on the symplectic pencil in standard
// form (Chu, Fan, Lin & Wang, Int. J. Control 77, 2004; Lin & Xu, SIAM J. Matrix Anal. Appl.
// 28, 2006), for the CARE on the Cayley transform of its Hamiltonian (Chu, Fan & Lin, Linear
// Algebra Appl. 396, 2005), and the real Schur form of its closed loop for refinement and the
// condition estimate. kNumericalFailure when it does not apply, does not converge within
// max_steps (eigenvalues on or near the stability boundary) or leaves an unstable closed loop.
SubspaceResult DoublingSubspace(Equation equation, const Coefficients& c, double rcond_threshold,
                                int max_steps);

}  // namespace galata::riccati::detail
