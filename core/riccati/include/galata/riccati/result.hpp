#pragma once
// The answer of SolveCare / SolveDare and the evidence for it.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "galata/core/evidence.hpp"
#include "galata/riccati/options.hpp"
#include "galata/riccati/residual.hpp"
#include "galata/riccati/status.hpp"

namespace galata::riccati {

// Evidence: method (the route and its refinement, in words), message, iterations
// (refinement steps: chord steps on the subspace's closed loop, Newton steps included),
// residual (below), tolerance (its gate), wall_time_s, and routes: every route kAuto tried, in
// order, the last one answering (a faster route whose answer failed verification comes first).
struct RiccatiResult : Evidence {
  RiccatiStatus status = RiccatiStatus::kNotRun;

  // Set only when status == kSolved: the stabilising solution X (symmetric) and the gain K of
  // the feedback u = -K x (CARE: K = R^-1 (B'XE + S'); DARE: K = (R + B'XB)^-1 (B'XA + S')).
  std::optional<Eigen::MatrixXd> solution;
  std::optional<Eigen::MatrixXd> gain;

  // Diagnostics only, NOT an answer: the last X that was computed, whatever its status.
  Eigen::MatrixXd unverified_candidate;

  // Eigenvalues of A - BK (of the pencil (A - BK, E) for a descriptor system) at the candidate.
  Eigen::VectorXcd closed_loop_eigenvalues;
  // CARE: -max Re(lambda); DARE: 1 - max |lambda|. Positive means stable.
  double stability_margin = std::numeric_limits<double>::quiet_NaN();

  // `residual` is ||Res(X)||_F divided by the sum of the Frobenius norms of the equation's
  // terms, in the caller's coordinates, evaluated in `residual_precision`;
  // normalized_residual_double is the same quantity evaluated in double precision (what a
  // double-precision check of X reports: it can miss the true residual by about cond(R) eps
  // when R is nearly singular).
  ResidualPrecision residual_precision = ResidualPrecision::kDouble;
  double normalized_residual_double = std::numeric_limits<double>::infinity();
  // The first-order change of the normalized residual when the entries of X move by half a
  // unit in the last place: the floor no double-precision X can be expected to beat.
  double residual_floor_estimate = std::numeric_limits<double>::quiet_NaN();
  // First-order relative condition number estimate: ||dX||_F / ||X||_F is bounded by about
  // condition_estimate * normalized_residual (Byers 1985, with sep estimated in the 1-norm).
  double condition_estimate = std::numeric_limits<double>::quiet_NaN();
  // Reciprocal condition number of the basis U1 of the stable subspace (X = U2 (E U1)^-1);
  // 1 for the doubling, whose basis is [I; X].
  double subspace_rcond = std::numeric_limits<double>::quiet_NaN();
  // Steps of the structure-preserving doubling (kDoubling), 0 for the direct routes.
  int doubling_steps = 0;
  // Relative size of the last refinement correction, ||dX||_F / ||X||_F (0 if none).
  double last_relative_correction = 0.0;

  RiccatiMethod method_used = RiccatiMethod::kAuto;  // the route that answered
  int newton_steps = 0;  // refinement steps that were Newton (Kleinman/Hewer) steps
  std::vector<double> residual_history;  // normalized residual of each accepted iterate

  // kAuto only: a faster route's failed answer was replaced (routes has more than one entry).
  bool fell_back() const { return routes.size() > 1; }
  Outcome outcome() const { return ToOutcome(status); }
  bool ok() const { return status == RiccatiStatus::kSolved; }
};

}  // namespace galata::riccati
