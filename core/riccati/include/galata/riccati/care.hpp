#pragma once
// The stabilising solution of the continuous-time algebraic Riccati equation
//   A'XE + E'XA - (E'XB + S) R^-1 (B'XE + S') + Q = 0,
// with A - BK (pencil (A - BK, E)) stable for K = R^-1 (B'XE + S').
// Method: ordered Schur form of the Hamiltonian matrix, or QZ of the extended (2n+m) pencil
// compressed to 2n without forming R^-1 (Arnold & Laub, Proc. IEEE 72, 1984; Van Dooren,
// SIAM J. Sci. Stat. Comput. 2, 1981), then Newton refinement (Kleinman, IEEE TAC 13, 1968,
// with the exact line search of Benner & Byers, IEEE TAC 43, 1998), or the structure-preserving
// doubling of the Hamiltonian's Cayley transform (Chu, Fan & Lin, Linear Algebra Appl. 396,
// 2005; RiccatiMethod::kDoubling). RiccatiMethod::kAuto chooses the route and its fallbacks as
// docs/adr/0003-riccati-routes.md records. The answer is accepted only after its residual and
// the closed-loop eigenvalues are checked.
#include <Eigen/Core>

#include "galata/riccati/options.hpp"
#include "galata/riccati/result.hpp"

namespace galata::riccati {

// Throws std::invalid_argument for inconsistent sizes, NaN/Inf entries or asymmetric Q, R.
RiccatiResult SolveCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                        const RiccatiOptions& options = {});
// With the cross term S (n x m).
RiccatiResult SolveCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                        const Eigen::MatrixXd& S, const RiccatiOptions& options = {});
// With S (n x m, or empty for zero) and the descriptor matrix E (n x n, or empty for I).
RiccatiResult SolveCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                        const Eigen::MatrixXd& S, const Eigen::MatrixXd& E,
                        const RiccatiOptions& options = {});

}  // namespace galata::riccati
