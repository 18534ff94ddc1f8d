#pragma once
// Newton's method for square nonlinear systems F(x) = 0, with a backtracking (Armijo) line
// search on the merit 1/2 |F|^2 (Nocedal & Wright, Numerical Optimization, 2nd ed., 2006,
// Sec. 11.2). It reports how it ended; a point that is not a root is never returned as one.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "galata/core/evidence.hpp"
#include "galata/core/jacobian.hpp"

namespace galata {

enum class NewtonStatus {
  kNotRun,
  kConverged,
  kMaxIterations,
  kLineSearchFailed,  // no decrease along the Newton direction: a local minimum of |F| or worse
  kSingularJacobian,
  kEvaluationFailed,
};
const char* ToString(NewtonStatus status);
Outcome ToOutcome(NewtonStatus status);

// J = dF/dx at x (m x n, m == n); returns false if it cannot be evaluated.
using JacobianFunction = std::function<bool(const Eigen::VectorXd& x, Eigen::MatrixXd& jacobian)>;

struct NewtonOptions {
  double tolerance = 1e-10;  // converged when max_i |F_i(x)| <= tolerance
  int max_iterations = 50;
  double armijo = 1e-4;
  double backtrack = 0.5;
  double min_step = 1e-10;  // smallest line-search step before declaring failure
  // Variables are kept within these bounds by truncating the step (empty: unbounded).
  Eigen::VectorXd lower, upper;
  void Validate(int num_variables) const;
};

// Evidence: iterations, evaluations (of F), residual = max |F_i| at last_iterate, tolerance,
// message.
struct NewtonResult : Evidence {
  NewtonStatus status = NewtonStatus::kNotRun;
  std::optional<Eigen::VectorXd> root;  // set only when status == kConverged
  Eigen::VectorXd last_iterate;         // diagnostics only: NOT a solution unless converged
  int jacobian_evaluations = 0;
  std::vector<double> residual_history;  // max |F_i| at each iterate, starting point first
  double jacobian_condition = 0.0;       // 2-norm condition number of J at the last iterate
  Outcome outcome() const { return ToOutcome(status); }
  bool ok() const { return status == NewtonStatus::kConverged; }
};

// With no Jacobian function, J is formed by central differences (without extrapolation).
NewtonResult SolveNewton(const VectorFunction& f, const Eigen::VectorXd& x0,
                         const NewtonOptions& options = {}, const JacobianFunction& jacobian = {});

}  // namespace galata
