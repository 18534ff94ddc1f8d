#pragma once
// The subspace step: the stable invariant subspace of the Hamiltonian matrix or of the Cayley
// transform of the compressed pencil, or the stable deflating subspace of the compressed
// extended pencil; X = U2 (E U1)^-1. It leaves behind a factorization that solves the
// closed-loop Lyapunov/Stein equations of the refinement and of the condition estimate.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "galata/riccati/status.hpp"
#include "riccati_engine.hpp"

namespace galata::riccati::detail {

// The closed loop of the computed subspace satisfies A_c U1 = E U1 Lambda with
//   Hamiltonian Schur:  Lambda = T11
//   pencil QZ:          Lambda = T11^-1 S11   (upper quasi-triangular like S11)
//   Cayley Schur:       Lambda = (I + T11)(I - T11)^-1, kept as T11
//   doubling:           Lambda = T, U1 = U from the real Schur form A_c = U T U' (E = I)
// which turns Omega(D) = A_c'DE + E'DA_c (CARE) or A_c'DA_c - E'DE (DARE) into a
// quasi-triangular equation for Y = (E U1)' D (E U1): Lambda'Y + Y Lambda = U1'CU1, or
// Lambda'Y Lambda - Y = U1'CU1; for the Cayley form the Stein equation becomes
// T'Y + YT = (I - T)'(U1'CU1)(I - T)/2 (multiply by (I - T)' and (I - T)).
struct ChordFactor {
  bool available = false;
  bool discrete = false;  // Stein (Lambda'Y Lambda - Y) rather than Lyapunov
  bool cayley = false;    // Lambda holds the Cayley variable T11 (then discrete is false)
  bool orthogonal = false;  // U1 is orthogonal and E = I: P^-1 = U1', no LU needed
  Eigen::MatrixXd Lambda, Lambda_flip;  // Lambda_flip = J Lambda' J, for the adjoint
  std::vector<int> blocks, blocks_flip;
  Eigen::MatrixXd U1;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_p, lu_pt;  // LU of P = E U1 and of P' (not orthogonal)

  // Solves Omega(D) = C, and the adjoint Omega*(W) = C (W -> A_c W E' + E W A_c', or
  // A_c W A_c' - E W E'). Neither symmetrizes; C may be any n x n matrix.
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& C) const;
  Eigen::MatrixXd SolveAdjoint(const Eigen::MatrixXd& C) const;
  // Solve(u v'), the rank-one inputs of the condition estimate, for less.
  Eigen::MatrixXd SolveOuter(const Eigen::VectorXd& u, const Eigen::VectorXd& v) const;

 private:
  // P^-T Y P^-1 and P^-1 C P^-T.
  Eigen::MatrixXd FromTransformed(const Eigen::MatrixXd& Y) const;
  Eigen::MatrixXd ToTransformed(const Eigen::MatrixXd& C) const;
  // The quasi-triangular solve and the back transformation, from Y = U1' C U1 (Cayley: the
  // congruence by I - Lambda, halved) on.
  Eigen::MatrixXd SolveTransformed(Eigen::MatrixXd Y) const;
};

struct SubspaceResult {
  RiccatiStatus status = RiccatiStatus::kNotRun;  // kSolved here means: candidate X available
  std::string message;
  Eigen::MatrixXd X;               // in the coordinates of the coefficients passed in
  double rcond = 0.0;              // of E U1 (1 for the doubling, whose basis is [I; X])
  int doubling_steps = 0;          // doubling route only
  double cayley_shift = 0.0;       // doubling route, CARE: the Cayley transform's gamma
  ChordFactor chord;
};

SubspaceResult HamiltonianSubspace(const Coefficients& c, double boundary_factor,
                                   double singular_rcond);
// QZ route (cayley = false) or Cayley route (cayley = true, DARE only; returns
// kNumericalFailure when L + M is too ill-conditioned to transform).
SubspaceResult PencilSubspace(Equation equation, const Coefficients& c, double boundary_factor,
                              double singular_rcond, bool cayley);

// Doubling route (E = I): whether the structure-preserving doubling applies, that is
// R positive definite with rcond(R) >= rcond_threshold and Q - S R^-1 S' positive
// semidefinite (then every iterate's I + G H is nonsingular). `why` says what fails.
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
