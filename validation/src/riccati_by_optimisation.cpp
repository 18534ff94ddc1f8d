#include "galata/validation/riccati_by_optimisation.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <limits>

#include "galata/problems/riccati_program.hpp"
#include "galata/riccati/care.hpp"
#include "galata/riccati/dare.hpp"
#include "galata/riccati/residual.hpp"
#include "galata/riccati_collections/carex.hpp"
#include "galata/riccati_collections/darex.hpp"
#include "galata/dispatch/dispatch.hpp"

namespace galata::validation {

namespace {

constexpr double kProgramTolerance = 1e-10;  // on each entry of Ric(X) - L L'

RiccatiRouteComparison Compare(const riccati::BenchmarkExample& e) {
  RiccatiRouteComparison c;
  c.label = e.label;
  c.n = e.n();
  c.m = e.m();
  const bool continuous = e.collection == riccati::Collection::kCarex;
  const riccati::RiccatiResult direct = continuous ? riccati::SolveCare(e.A, e.B, e.Q, e.R, e.S)
                                                   : riccati::SolveDare(e.A, e.B, e.Q, e.R, e.S);
  c.direct_solved = direct.ok();
  c.direct_normalized_residual = direct.residual;
  c.direct_condition_estimate = direct.condition_estimate;

  const Program program = MakeRiccatiInequalityProgram(
      continuous ? RiccatiKind::kContinuous : RiccatiKind::kDiscrete, e.A, e.B, e.Q, e.R, e.S, kProgramTolerance);
  SolverOptions options;
  options.max_iterations = 500;
  const SolveResult s = Solve(program, SolverId::kIpopt, options);
  c.ipopt_status = s.status;
  c.ipopt_native_status = s.native_status;
  c.ipopt_iterations = s.iterations;
  c.ipopt_wall_time_s = s.wall_time_s;

  c.relative_difference = std::numeric_limits<double>::quiet_NaN();
  c.agreement_bound = std::numeric_limits<double>::quiet_NaN();
  if (c.direct_solved && s.ok()) {
    const Eigen::MatrixXd x = RiccatiSolutionFromProgram(c.n, *s.solution);
    const Eigen::MatrixXd& reference = *direct.solution;
    const double scale = reference.norm();
    c.relative_difference = (x - reference).norm() / scale;
    // First-order forward error of each route: condition estimate times its normalized
    // residual (Byers 1985); a factor of 10 covers the estimate's looseness.
    const riccati::RiccatiResidual r =
        continuous ? riccati::CareResidual(e.A, e.B, e.Q, e.R, e.S, Eigen::MatrixXd(), x)
                   : riccati::DareResidual(e.A, e.B, e.Q, e.R, e.S, Eigen::MatrixXd(), x);
    c.ipopt_normalized_residual = r.normalized;
    const double cond = std::isfinite(direct.condition_estimate) ? direct.condition_estimate : 1.0;
    c.agreement_bound = 10.0 * cond * (r.normalized + direct.residual) + 1e-14;
  }
  return c;
}

}  // namespace

std::vector<RiccatiRouteComparison> CompareRiccatiRoutesOnSmallExamples() {
  std::vector<RiccatiRouteComparison> out;
  for (const auto& examples : {riccati::CarexDefaults(), riccati::DarexDefaults()})
    for (const riccati::BenchmarkExample& e : examples)
      if (e.n() <= 4 && e.expected == riccati::ExpectedOutcome::kStabilisingSolution &&
          Eigen::LLT<Eigen::MatrixXd>(e.R).info() == Eigen::Success)
        out.push_back(Compare(e));
  return out;
}

}  // namespace galata::validation
