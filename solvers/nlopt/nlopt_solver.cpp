#include "nlopt_solver.hpp"

#include <cmath>
#include <stdexcept>

#include "local_maximize.hpp"

namespace galata {

namespace {

class NloptSolver final : public Solver {
 public:
  std::string name() const override { return "nlopt"; }
  std::string Unsupported(const Program& p) const override {
    if (!p.objective) return "NLopt minimises an objective; the problem has none";
    if (p.equations)
      return "NLopt's derivative-free local algorithms take bounds only; the problem has " +
             std::to_string(p.num_equations()) + " equations (use ipopt)";
    for (const auto& v : p.variables)
      if (!std::isfinite(v.lower) || !std::isfinite(v.upper))
        return "NLopt's local algorithms need finite bounds; variable '" + v.name + "' has none";
    return {};
  }
  SolveResult Run(const Program& p, const SolverOptions& options) const override {
    const ProgramFunction& f = *p.objective;
    // Maximise -f: NLopt maximises by minimising the negation, so -(-f) is f itself.
    const solver_nlopt::Objective negated = [&f](const std::vector<double>& x) {
      double value = 0.0;
      if (!f.Evaluate(x.data(), &value)) throw std::runtime_error("the objective cannot be evaluated");
      return -value;
    };
    const Eigen::VectorXd start = p.Start(), lower = p.Lower(), upper = p.Upper();
    auto vec = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
    const solver_nlopt::LocalMaximizeResult m =
        solver_nlopt::MaximizeLocally(negated, vec(start), vec(lower), vec(upper), options.local_search);
    SolveResult r;
    r.status = m.status;
    r.native_status = m.native_status;
    r.message = m.message;
    r.method = m.method + " (derivative-free local search within the bounds)";
    r.iterations = m.evaluations;
    r.evaluations = m.evaluations;
    // The best point evaluated: a value the objective really takes, whatever the status.
    r.last_iterate = Eigen::Map<const Eigen::VectorXd>(m.x.data(), static_cast<Eigen::Index>(m.x.size()));
    r.objective = -m.value;
    return r;
  }
};

}  // namespace

std::unique_ptr<Solver> MakeNloptSolver() { return std::make_unique<NloptSolver>(); }

}  // namespace galata
