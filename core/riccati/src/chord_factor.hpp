#pragma once
// The factorization of the closed-loop Lyapunov/Stein operator that the refinement's chord
// steps and the condition estimate use, from the subspace step or from the real Schur form of
// the closed loop itself.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

namespace galata::riccati::detail {

// The closed loop of the computed subspace satisfies A_c U1 = E U1 Lambda with
//   Hamiltonian Schur:  Lambda = T11
//   pencil QZ:          Lambda = T11^-1 S11   (upper quasi-triangular like S11)
//   Cayley Schur:       Lambda = (I + T11)(I - T11)^-1, kept as T11
//   closed loop:        Lambda = T, U1 = U from the real Schur form A_c = U T U' (E = I)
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
  // Lambda_flip and the block structures, once Lambda is set.
  void FinishBlocks();

 private:
  // P^-T Y P^-1 and P^-1 C P^-T.
  Eigen::MatrixXd FromTransformed(const Eigen::MatrixXd& Y) const;
  Eigen::MatrixXd ToTransformed(const Eigen::MatrixXd& C) const;
  // The quasi-triangular solve and the back transformation, from Y = U1' C U1 (Cayley: the
  // congruence by I - Lambda, halved) on.
  Eigen::MatrixXd SolveTransformed(Eigen::MatrixXd Y) const;
};

// The orthogonal factorization from the real Schur form of the closed loop A_c (E = I).
// `worst` receives max Re(lambda) (continuous) or max |lambda| (discrete); false with a
// message when the QR algorithm does not converge.
bool ClosedLoopChord(const Eigen::MatrixXd& Ac, bool discrete, ChordFactor& chord, double& worst,
                     std::string& message);

}  // namespace galata::riccati::detail
