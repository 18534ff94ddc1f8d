#pragma once
// Linear-quadratic regulators from the Riccati solvers: the gain K of u = -K x minimising
//   continuous: integral of x'Qx + 2x'Su + u'Ru dt      (Lqr, through SolveCare)
//   discrete:   sum of x'Qx + 2x'Su + u'Ru              (DLqr, through SolveDare)
#include <optional>

#include <Eigen/Core>

#include "galata/riccati/options.hpp"
#include "galata/riccati/result.hpp"

namespace galata::riccati {

// The evidence is the Riccati solve's (RiccatiResult is an Evidence).
struct LqrResult {
  std::optional<Eigen::MatrixXd> gain;       // K; set only when riccati.ok()
  std::optional<Eigen::MatrixXd> solution;   // the Riccati solution (often called S or P)
  Eigen::VectorXcd closed_loop_poles;        // eigenvalues of A - BK (empty unless solved)
  RiccatiResult riccati;                     // the full evidence of the Riccati solve
  Outcome outcome() const { return riccati.outcome(); }
  bool ok() const { return riccati.ok(); }
};

// S may be empty (no cross term). Same input checks as SolveCare / SolveDare.
LqrResult Lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
              const Eigen::MatrixXd& R, const Eigen::MatrixXd& S = Eigen::MatrixXd(),
              const RiccatiOptions& options = {});
LqrResult DLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
               const Eigen::MatrixXd& R, const Eigen::MatrixXd& S = Eigen::MatrixXd(),
               const RiccatiOptions& options = {});

}  // namespace galata::riccati
