#include "galata/solvers/solver.hpp"
#include "galata/core/format.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace galata {

void SolverOptions::Validate() const {
  if (max_iterations < 1) throw std::invalid_argument("SolverOptions: max_iterations must be at least 1");
  if (!(max_wall_time_s > 0.0)) throw std::invalid_argument("SolverOptions: max_wall_time_s must be positive");
}

void VerifyResult(const Program& program, SolveResult& r) {
  r.tolerance = program.tolerance;
  if (r.last_iterate.size() != program.num_variables()) {
    r.solution.reset();
    if (r.status == SolveStatus::kConverged) r.status = SolveStatus::kNumericalFailure;
    return;
  }
  r.residual_norm = program.ResidualNorm(r.last_iterate);
  r.constraint_violation = program.BoundViolation(r.last_iterate);
  if (program.objective) {
    double f = 0.0;
    if (program.objective->Evaluate(r.last_iterate.data(), &f)) r.objective = f;
  }
  double bound_slack = 0.0;
  for (int i = 0; i < program.num_variables(); ++i) {
    const auto& v = program.variables[i];
    const double scale = std::max({1.0, std::isfinite(v.lower) ? std::abs(v.lower) : 0.0,
                                   std::isfinite(v.upper) ? std::abs(v.upper) : 0.0});
    bound_slack = std::max(bound_slack, 1e-9 * scale);
  }
  if (r.status == SolveStatus::kConverged) {
    if (!(r.residual_norm <= program.tolerance)) {
      r.status = SolveStatus::kResidualTooLarge;
      r.message = "the solver reported success (" + r.native_status + ") but max |r| = " +
                  FormatNumber(r.residual_norm, 3) + " exceeds the tolerance " +
                  FormatNumber(program.tolerance, 3);
    } else if (r.constraint_violation > bound_slack) {
      r.status = SolveStatus::kInfeasible;
      r.message = "the solver's point violates a bound by " + std::to_string(r.constraint_violation);
    }
  }
  if (r.status == SolveStatus::kConverged) {
    r.solution = r.last_iterate;
  } else {
    r.solution.reset();
  }
}

SolveResult Solve(const Program& program, const Solver& solver, const SolverOptions& options) {
  program.Validate();
  options.Validate();
  const auto start = std::chrono::steady_clock::now();
  SolveResult r;
  const std::string why = solver.Unsupported(program);
  if (!why.empty()) {
    r.status = SolveStatus::kUnsupported;
    r.native_status = "not attempted";
    r.message = solver.name() + " cannot solve this problem: " + why;
    r.last_iterate = program.Start();
  } else {
    try {
      r = solver.Run(program, options);
    } catch (const std::exception& e) {
      r = SolveResult{};
      r.status = SolveStatus::kNumericalFailure;
      r.native_status = "exception";
      r.message = e.what();
      r.last_iterate = program.Start();
    }
  }
  r.solver = solver.name();
  VerifyResult(program, r);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace galata
