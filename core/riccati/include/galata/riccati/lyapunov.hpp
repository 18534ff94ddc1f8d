#pragma once
// Lyapunov and Stein equations by the Bartels-Stewart approach: a real Schur (or QZ) form of
// A (or of the pencil (A, E)), a quasi-triangular solve by block forward substitution, and the
// back transformation (Bartels & Stewart, CACM 15, 1972; Penzl, Adv. Comput. Math. 8, 1998,
// for the generalized forms).
//   SolveLyapunov(A, Q):     A'X + XA + Q = 0         SolveStein(A, Q):     A'XA - X + Q = 0
//   SolveLyapunov(A, Q, E):  A'XE + E'XA + Q = 0      SolveStein(A, Q, E):  A'XA - E'XE + Q = 0
#include <limits>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "galata/riccati/status.hpp"

namespace galata::riccati {

// Evidence: method, message, residual = ||Res||_F / (sum of the Frobenius norms of the
// terms) in double precision, tolerance (its gate).
struct LyapunovResult : Evidence {
  LyapunovStatus status = LyapunovStatus::kNotRun;
  std::optional<Eigen::MatrixXd> solution;  // set only when status == kSolved
  Eigen::MatrixXd unverified_candidate;     // diagnostics only
  Outcome outcome() const { return ToOutcome(status); }
  bool ok() const { return status == LyapunovStatus::kSolved; }
};

// Q must be symmetric; the solution is symmetric. residual_tolerance gates acceptance.
LyapunovResult SolveLyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q,
                             double residual_tolerance = 1e-10);
LyapunovResult SolveLyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q,
                             const Eigen::MatrixXd& E, double residual_tolerance = 1e-10);
LyapunovResult SolveStein(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q,
                          double residual_tolerance = 1e-10);
LyapunovResult SolveStein(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q,
                          const Eigen::MatrixXd& E, double residual_tolerance = 1e-10);

}  // namespace galata::riccati
