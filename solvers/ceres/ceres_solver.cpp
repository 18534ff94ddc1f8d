#include "ceres_solver.hpp"

#include <ceres/ceres.h>

namespace galata {

SolveStatus FromCeresTermination(const std::string& t) {
  // CONVERGENCE means a tolerance on the cost, gradient or step was met, which is not the same
  // as a zero residual: Solve() still checks the residual against the program's tolerance.
  if (t == "CONVERGENCE") return SolveStatus::kConverged;
  if (t == "USER_SUCCESS") return SolveStatus::kConverged;
  if (t == "NO_CONVERGENCE") return SolveStatus::kMaxIterations;
  if (t == "FAILURE") return SolveStatus::kNumericalFailure;
  if (t == "USER_FAILURE") return SolveStatus::kNumericalFailure;
  return SolveStatus::kNumericalFailure;
}

namespace {

// Any program's equations as a Ceres cost: values and the Jacobian the program function
// carries (exact, by dual numbers), so Ceres needs to know nothing of the functor's type.
class ProgramCost final : public ceres::CostFunction {
 public:
  explicit ProgramCost(const ProgramFunction& f) : f_(f) {
    set_num_residuals(f.num_outputs());
    mutable_parameter_block_sizes()->push_back(f.num_inputs());
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    if (jacobians == nullptr || jacobians[0] == nullptr) return f_.Evaluate(parameters[0], residuals);
    return f_.EvaluateWithJacobian(parameters[0], residuals, jacobians[0]);
  }

 private:
  const ProgramFunction& f_;
};

class CeresSolver final : public Solver {
 public:
  std::string name() const override { return "ceres"; }
  std::string Unsupported(const Program& p) const override {
    if (!p.equations) return "Ceres solves equations in the least-squares sense; the problem has none";
    if (p.objective) return "Ceres solves least-squares problems; minimising an objective subject to equations needs ipopt";
    if (p.num_equations() < p.num_variables())
      return "the problem is under-determined (" + std::to_string(p.num_equations()) + " equations, " +
             std::to_string(p.num_variables()) + " variables); fix variables or use ipopt with an objective";
    if (!p.equations->has_jacobian())
      return "the equations carry no exact Jacobian (their functor is not templated on the scalar type)";
    return {};
  }
  SolveResult Run(const Program& p, const SolverOptions& options) const override {
    Eigen::VectorXd x = p.Start();
    ceres::Problem::Options po;
    ceres::Problem problem(po);
    problem.AddResidualBlock(new ProgramCost(*p.equations), nullptr, x.data());
    for (int i = 0; i < p.num_variables(); ++i) {
      if (std::isfinite(p.variables[i].lower)) problem.SetParameterLowerBound(x.data(), i, p.variables[i].lower);
      if (std::isfinite(p.variables[i].upper)) problem.SetParameterUpperBound(x.data(), i, p.variables[i].upper);
    }
    ceres::Solver::Options o;
    o.linear_solver_type = ceres::DENSE_QR;
    o.max_num_iterations = options.max_iterations;
    o.max_solver_time_in_seconds = options.max_wall_time_s;
    o.function_tolerance = 1e-16;
    o.gradient_tolerance = 1e-20;
    o.parameter_tolerance = 1e-16;
    o.num_threads = 1;
    o.logging_type = ceres::SILENT;
    o.minimizer_progress_to_stdout = false;
    ceres::Solver::Summary summary;
    ceres::Solve(o, &problem, &summary);
    SolveResult r;
    const std::string termination = ceres::TerminationTypeToString(summary.termination_type);
    r.status = FromCeresTermination(termination);
    r.native_status = termination;
    r.message = summary.message;
    r.method = std::string("Ceres ") + ceres::MinimizerTypeToString(summary.minimizer_type) + " (" +
               ceres::TrustRegionStrategyTypeToString(summary.trust_region_strategy_type) +
               "), exact Jacobian (forward-mode dual numbers), " + ceres::LinearSolverTypeToString(summary.linear_solver_type_used);
    r.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
    r.evaluations = summary.num_residual_evaluations + summary.num_jacobian_evaluations;
    r.last_iterate = x;
    return r;
  }
};

}  // namespace

std::unique_ptr<Solver> MakeCeresSolver() { return std::make_unique<CeresSolver>(); }

}  // namespace galata
