#pragma once
// One interface, one result type and one dispatch point for every solver. Solve() is the only
// way a Program is solved in galata (CLI and tests alike): it validates the program, runs the
// adaptor, and then checks the answer itself, so that a solver's own "success" counts only
// when the residual is within the program's tolerance and the bounds hold.
#include <iosfwd>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "galata/problems/program.hpp"
#include "galata/solvers/solve_status.hpp"

namespace galata {

// Every solver galata has. Parsed from text only at the CLI and file boundary.
enum class SolverId { kNewton, kCeres, kIpopt, kNlopt };
const char* ToString(SolverId id);
std::ostream& operator<<(std::ostream& out, SolverId id);
// "newton", "ceres", "ipopt" or "nlopt"; throws std::invalid_argument naming the choices.
SolverId ParseSolverId(const std::string& name);
const std::vector<SolverId>& AllSolvers();
// The solvers of equations r(x) = 0 (trim): newton, ceres, ipopt.
const std::vector<SolverId>& EquationSolvers();
std::vector<std::string> SolverNames(const std::vector<SolverId>& ids);

// An Ipopt option passed through unchanged, with the type Ipopt declares for it.
struct IpoptOption {
  std::string name;
  std::variant<int, double, std::string> value;
};

// NLopt's derivative-free local algorithms, for programs with an objective and bounds only.
enum class LocalAlgorithm { kBobyqa, kCobyla, kNelderMead, kSubplex };
const char* ToString(LocalAlgorithm algorithm);

struct LocalSearchOptions {
  LocalAlgorithm algorithm = LocalAlgorithm::kBobyqa;
  double x_relative_tolerance = 1e-10;
  double f_relative_tolerance = 0.0;  // 0: not used
  int max_evaluations = 200;
  std::vector<double> initial_step;  // empty: NLopt's default
  // Throws std::invalid_argument naming the field; `dimension` checks initial_step.
  void Validate(std::size_t dimension) const;
};

struct SolverOptions {
  int max_iterations = 200;
  double max_wall_time_s = 30.0;
  std::vector<IpoptOption> ipopt_options;  // ignored by the other solvers
  // Ipopt's equation Jacobian: the program's exact one (dual numbers) when it has one, or
  // Richardson central differences (the default, ADR 0006 has the comparison).
  bool ipopt_exact_jacobian = false;
  LocalSearchOptions local_search;  // nlopt only
  void Validate() const;
};

// Evidence: method (the algorithm, its derivatives and its linear algebra), message,
// iterations, evaluations (of equations/objective, derivatives included), residual = max |r_i|
// at last_iterate, tolerance, wall_time_s.
struct SolveResult : Evidence {
  SolveStatus status = SolveStatus::kNotRun;
  std::string solver = "none";
  std::string native_status = "solve was not called";
  double constraint_violation = std::numeric_limits<double>::infinity();  // bound violation
  double objective = std::numeric_limits<double>::quiet_NaN();
  std::optional<Eigen::VectorXd> solution;  // set only when status == kConverged
  Eigen::VectorXd last_iterate;             // diagnostics only
  Outcome outcome() const { return ToOutcome(status); }
  bool ok() const { return status == SolveStatus::kConverged; }
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  // Empty when the solver can handle the program; otherwise the reason it cannot.
  virtual std::string Unsupported(const Program& program) const = 0;
  // The adaptor proper: status from its native-status table, last_iterate, counts. Solve()
  // fills in the rest and verifies the answer.
  virtual SolveResult Run(const Program& program, const SolverOptions& options) const = 0;
};

// Solving through a solver chosen by id: galata/dispatch/dispatch.hpp.
SolveResult Solve(const Program& program, const Solver& solver, const SolverOptions& options = {});

// The verification Solve() applies: a result claiming convergence is downgraded to
// kResidualTooLarge when max |r| exceeds the tolerance and to kInfeasible when a bound is
// violated by more than 1e-9 (relative to the bound's magnitude, at least 1).
void VerifyResult(const Program& program, SolveResult& result);

}  // namespace galata
