#pragma once
// The stabilising solution of the discrete-time algebraic Riccati equation
//   A'XA - E'XE - (A'XB + S) (R + B'XB)^-1 (B'XA + S') + Q = 0,
// with the pencil (A - BK, E) stable (inside the unit circle), K = (R + B'XB)^-1 (B'XA + S').
// R may be singular as long as R + B'XB is not. Method: QZ of the extended symplectic pencil
// compressed to 2n (Van Dooren, SIAM J. Sci. Stat. Comput. 2, 1981) or the Schur form of its
// Cayley transform, then Newton refinement (Hewer, IEEE TAC 16, 1971), or the structure-preserving
// doubling (Chu, Fan, Lin & Wang, Int. J. Control 77, 2004; RiccatiMethod::kDoubling).
// RiccatiMethod::kAuto chooses the route and its fallbacks as docs/adr/0003-riccati-routes.md
// records. Accepted only after the residual and stability checks.
#include <Eigen/Core>

#include "galata/riccati/options.hpp"
#include "galata/riccati/result.hpp"

namespace galata::riccati {

// Throws std::invalid_argument for inconsistent sizes, NaN/Inf entries or asymmetric Q, R.
RiccatiResult SolveDare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                        const RiccatiOptions& options = {});
RiccatiResult SolveDare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                        const Eigen::MatrixXd& S, const RiccatiOptions& options = {});
// S (n x m) or empty for zero; E (n x n) or empty for the identity.
RiccatiResult SolveDare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                        const Eigen::MatrixXd& S, const Eigen::MatrixXd& E,
                        const RiccatiOptions& options = {});

}  // namespace galata::riccati
