#pragma once
// The subspace step: the stable invariant subspace of the Hamiltonian matrix or of the Cayley
// transform of the compressed pencil, or the stable deflating subspace of the compressed
// extended pencil; X = U2 (E U1)^-1. It leaves behind a factorization that solves the
// closed-loop Lyapunov/Stein equations of the refinement and of the condition estimate.
#include <string>

#include <Eigen/Core>

#include "chord_factor.hpp"
#include "galata/lapack/lapack.hpp"
#include "galata/riccati/status.hpp"
#include "riccati_engine.hpp"

namespace galata::riccati::detail {

struct SubspaceResult {
  RiccatiStatus status = RiccatiStatus::kNotRun;  // kSolved here means: candidate X available
  std::string message;
  Eigen::MatrixXd X;               // in the coordinates of the coefficients passed in
  double rcond = 0.0;              // of E U1 (1 for the doubling, whose basis is [I; X])
  // rcond(E U1) below singular_rcond: X = U2 (E U1)^-1 is a candidate whose accuracy only the
  // verification can judge, and the chord factor (through E U1) is not to be trusted.
  bool ill_conditioned_basis = false;
  // The eigenvalues could not be classified (a perturbation radius that is not meaningful, or
  // a split that rounding produced): the subspace step itself decides nothing.
  bool uncertified_split = false;
  int doubling_steps = 0;          // doubling route only
  double cayley_shift = 0.0;       // doubling route, CARE: the Cayley transform's gamma
  ChordFactor chord;
};

// Shared by the routes once the ordered basis [U1; U2] is known: X = U2 (E U1)^-1, the chord
// factor, and the verdict on the basis' conditioning.
void FinishSubspace(const Coefficients& c, const Eigen::MatrixXd& basis, double singular_rcond,
                    SubspaceResult& out);
// The ordered stable Schur form of a real matrix whose stability boundary is the imaginary
// axis; false (with the status and message in out) unless its split is certified.
bool OrderedStableSchur(const Eigen::MatrixXd& H, Eigen::Index n, double boundary_factor, const char* what,
                        lapack::RealSchur& schur, SubspaceResult& out);

SubspaceResult HamiltonianSubspace(const Coefficients& c, double boundary_factor,
                                   double singular_rcond);
// QZ route (cayley = false) or Cayley route (cayley = true, DARE only; returns
// kNumericalFailure when L + M is too ill-conditioned to transform).
SubspaceResult PencilSubspace(Equation equation, const Coefficients& c, double boundary_factor,
                              double singular_rcond, bool cayley);

}  // namespace galata::riccati::detail
