#include "newton_solver.hpp"

namespace galata {

SolveStatus FromNewtonStatus(NewtonStatus status) {
  switch (status) {
    case NewtonStatus::kNotRun: return SolveStatus::kNotRun;
    case NewtonStatus::kConverged: return SolveStatus::kConverged;
    case NewtonStatus::kMaxIterations: return SolveStatus::kMaxIterations;
    case NewtonStatus::kLineSearchFailed: return SolveStatus::kStalled;
    case NewtonStatus::kSingularJacobian: return SolveStatus::kNumericalFailure;
    case NewtonStatus::kEvaluationFailed: return SolveStatus::kNumericalFailure;
  }
  return SolveStatus::kNumericalFailure;
}

namespace {

class NewtonSolver final : public Solver {
 public:
  std::string name() const override { return "newton"; }
  std::string Unsupported(const Program& p) const override {
    if (p.objective) return "Newton solves equations only; it cannot minimise an objective (use ipopt)";
    if (!p.is_square())
      return "Newton needs as many equations as free variables (" + std::to_string(p.num_equations()) +
             " equations, " + std::to_string(p.num_variables()) + " variables)";
    return {};
  }
  SolveResult Run(const Program& p, const SolverOptions& options) const override {
    int evaluations = 0;
    const VectorFunction f = [&p, &evaluations](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
      ++evaluations;
      y.resize(p.num_equations());
      return p.equations->Evaluate(x.data(), y.data());
    };
    NewtonOptions o;
    o.tolerance = p.tolerance;
    o.max_iterations = options.max_iterations;
    o.lower = p.Lower();
    o.upper = p.Upper();
    const NewtonResult n = SolveNewton(f, p.Start(), o);
    SolveResult r;
    r.status = FromNewtonStatus(n.status);
    r.native_status = ToString(n.status);
    r.message = n.message;
    r.method = "Newton with backtracking line search, steps truncated at the bounds; central-difference Jacobian";
    r.iterations = n.iterations;
    r.evaluations = evaluations;
    r.last_iterate = n.last_iterate;
    return r;
  }
};

}  // namespace

std::unique_ptr<Solver> MakeNewtonSolver() { return std::make_unique<NewtonSolver>(); }

}  // namespace galata
