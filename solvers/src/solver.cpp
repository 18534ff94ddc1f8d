#include "galata/solvers/solver.hpp"
#include "galata/core/format.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ostream>
#include <stdexcept>

namespace galata {

const char* ToString(SolverId id) {
  switch (id) {
    case SolverId::kNewton: return "newton";
    case SolverId::kCeres: return "ceres";
    case SolverId::kIpopt: return "ipopt";
    case SolverId::kNlopt: return "nlopt";
  }
  return "unknown";
}

std::ostream& operator<<(std::ostream& out, SolverId id) { return out << ToString(id); }

const std::vector<SolverId>& AllSolvers() {
  static const std::vector<SolverId> all = {SolverId::kNewton, SolverId::kCeres, SolverId::kIpopt, SolverId::kNlopt};
  return all;
}

const std::vector<SolverId>& EquationSolvers() {
  static const std::vector<SolverId> equations = {SolverId::kNewton, SolverId::kCeres, SolverId::kIpopt};
  return equations;
}

std::vector<std::string> SolverNames(const std::vector<SolverId>& ids) {
  std::vector<std::string> names;
  for (SolverId id : ids) names.emplace_back(ToString(id));
  return names;
}

SolverId ParseSolverId(const std::string& name) {
  for (SolverId id : AllSolvers())
    if (name == ToString(id)) return id;
  std::string list;
  for (const auto& n : SolverNames(AllSolvers())) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown solver '" + name + "'; choose one of: " + list);
}

const char* ToString(LocalAlgorithm algorithm) {
  switch (algorithm) {
    case LocalAlgorithm::kBobyqa: return "bobyqa";
    case LocalAlgorithm::kCobyla: return "cobyla";
    case LocalAlgorithm::kNelderMead: return "nelder_mead";
    case LocalAlgorithm::kSubplex: return "subplex";
  }
  return "unknown";
}

void LocalSearchOptions::Validate(std::size_t dimension) const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("LocalSearchOptions: " + what); };
  if (!(x_relative_tolerance >= 0.0) || !std::isfinite(x_relative_tolerance))
    fail("x_relative_tolerance must be finite and non-negative");
  if (!(f_relative_tolerance >= 0.0) || !std::isfinite(f_relative_tolerance))
    fail("f_relative_tolerance must be finite and non-negative");
  if (max_evaluations < 1) fail("max_evaluations must be at least 1");
  if (!initial_step.empty() && initial_step.size() != dimension)
    fail("initial_step has " + std::to_string(initial_step.size()) + " entries for " + std::to_string(dimension) +
         " variables");
  for (double s : initial_step)
    if (!(s > 0.0) || !std::isfinite(s)) fail("initial_step entries must be positive and finite");
}

void SolverOptions::Validate() const {
  if (max_iterations < 1) throw std::invalid_argument("SolverOptions: max_iterations must be at least 1");
  if (!(max_wall_time_s > 0.0)) throw std::invalid_argument("SolverOptions: max_wall_time_s must be positive");
}

void VerifyResult(const Program& program, SolveResult& r) {
  r.tolerance = program.tolerance;
  r.residual_measure = "max |r_i| over the equations";
  if (r.last_iterate.size() != program.num_variables()) {
    r.solution.reset();
    if (r.status == SolveStatus::kConverged) r.status = SolveStatus::kNumericalFailure;
    return;
  }
  r.residual = program.ResidualNorm(r.last_iterate);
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
    if (!(r.residual <= program.tolerance)) {
      r.status = SolveStatus::kResidualTooLarge;
      r.message = "the solver reported success (" + r.native_status + ") but max |r| = " +
                  FormatNumber(r.residual, 3) + " exceeds the tolerance " +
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
