#include "ceres_solver.hpp"

#include <typeinfo>

#include <ceres/ceres.h>

#include "galata/problems/trim_problem.hpp"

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

// Adapts a galata functor (bool operator()(const T* x, T* r)) to Ceres' dynamic signature.
template <typename Functor>
struct DynamicAdapter {
  explicit DynamicAdapter(const Functor& f) : f_(f) {}
  template <typename T>
  bool operator()(T const* const* parameters, T* residuals) const {
    return f_(parameters[0], residuals);
  }
  Functor f_;
};

template <typename Functor>
ceres::CostFunction* MakeDynamicCost(const ProgramFunction& f) {
  const auto& typed = *static_cast<const Functor*>(f.functor());
  auto* cost = new ceres::DynamicAutoDiffCostFunction<DynamicAdapter<Functor>, 8>(
      new DynamicAdapter<Functor>(typed));
  cost->AddParameterBlock(f.num_inputs());
  cost->SetNumResiduals(f.num_outputs());
  return cost;
}

// The templated functors Ceres can differentiate. A Program whose equations are another
// functor type is refused rather than differentiated numerically behind the user's back.
ceres::CostFunction* MakeCost(const ProgramFunction& f) {
  if (f.functor_type() == typeid(TrimEquations)) return MakeDynamicCost<TrimEquations>(f);
  return nullptr;
}

class CeresSolver final : public Solver {
 public:
  std::string name() const override { return "ceres"; }
  std::string Unsupported(const Program& p) const override {
    if (p.objective) return "Ceres solves least-squares problems; minimising an objective subject to equations needs ipopt";
    if (p.num_equations() < p.num_variables())
      return "the problem is under-determined (" + std::to_string(p.num_equations()) + " equations, " +
             std::to_string(p.num_variables()) + " variables); fix variables or use ipopt with an objective";
    if (p.equations->functor_type() != typeid(TrimEquations))
      return std::string("no autodiff registration for the functor type ") + p.equations->functor_type().name();
    return {};
  }
  SolveResult Run(const Program& p, const SolverOptions& options) const override {
    Eigen::VectorXd x = p.Start();
    ceres::Problem::Options po;
    ceres::Problem problem(po);
    problem.AddResidualBlock(MakeCost(*p.equations), nullptr, x.data());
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
               "), autodiff Jacobian (Jets), " + ceres::LinearSolverTypeToString(summary.linear_solver_type_used);
    r.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
    r.evaluations = summary.num_residual_evaluations + summary.num_jacobian_evaluations;
    r.last_iterate = x;
    return r;
  }
};

struct FlightDynamicsCost {
  explicit FlightDynamicsCost(const AircraftModel& model) : f(model) {}
  template <typename T>
  bool operator()(const T* x, const T* u, T* xdot) const {
    return f(x, u, xdot);
  }
  FlightDynamics f;
};

}  // namespace

std::unique_ptr<Solver> MakeCeresSolver() { return std::make_unique<CeresSolver>(); }

Linearization LinearizeByAutodiff(const AircraftModel& model, const Eigen::VectorXd& x0,
                                  const Eigen::VectorXd& u0) {
  if (x0.size() != kNumFlightStates || u0.size() != kNumFlightInputs)
    throw std::invalid_argument("LinearizeByAutodiff: expected 12 states and 4 inputs");
  ceres::AutoDiffCostFunction<FlightDynamicsCost, kNumFlightStates, kNumFlightStates, kNumFlightInputs>
      cost(new FlightDynamicsCost(model));
  const double* parameters[2] = {x0.data(), u0.data()};
  Eigen::Matrix<double, kNumFlightStates, 1> xdot;
  Eigen::Matrix<double, kNumFlightStates, kNumFlightStates, Eigen::RowMajor> a;
  Eigen::Matrix<double, kNumFlightStates, kNumFlightInputs, Eigen::RowMajor> b;
  double* jacobians[2] = {a.data(), b.data()};
  if (!cost.Evaluate(parameters, xdot.data(), jacobians) || !a.allFinite() || !b.allFinite())
    throw std::runtime_error("LinearizeByAutodiff: the model cannot be evaluated at the point");
  Linearization lin;
  lin.method = "autodiff_ceres_jet";
  lin.x0 = x0;
  lin.u0 = u0;
  lin.A = a;
  lin.B = b;
  lin.function_evaluations = 1;
  return lin;
}

}  // namespace galata
