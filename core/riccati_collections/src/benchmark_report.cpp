#include "galata/riccati_collections/benchmark_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "galata/core/linear_algebra_provider.hpp"

#include "galata/riccati/care.hpp"
#include "galata/riccati/dare.hpp"
#include "galata/riccati_collections/carex.hpp"
#include "galata/riccati_collections/darex.hpp"

namespace galata::riccati {

namespace {

std::string Sci(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2e", v);
  return buffer;
}

std::string Route(const RiccatiResult& r) {
  auto name = [](RiccatiMethod m) {
    return m == RiccatiMethod::kHamiltonianSchur ? "Hamiltonian Schur"
           : m == RiccatiMethod::kCayleySchur    ? "Cayley Schur"
           : m == RiccatiMethod::kDoubling       ? "doubling"
                                                 : "pencil QZ";
  };
  std::string route = name(r.method_used);
  if (r.method_used == RiccatiMethod::kDoubling)
    route += " (" + std::to_string(r.doubling_steps) + " steps)";
  if (r.fell_back()) route += " (after " + r.routes.front().method + ")";
  if (r.status == RiccatiStatus::kSolved || r.iterations > 0) {
    route += "; " + std::to_string(r.iterations - r.newton_steps) + " chord";
    if (r.newton_steps > 0) route += " + " + std::to_string(r.newton_steps) + " Newton";
  }
  if (r.residual_precision == ResidualPrecision::kExtended) route += "; long-double residuals";
  return route;
}

std::string Row(const BenchmarkRun& run, bool include_timings) {
  const RiccatiResult& r = run.result;
  std::ostringstream os;
  os << "| " << run.label << " | " << run.n << " | " << run.m << " | " << ToString(r.status);
  if (run.expected != ExpectedOutcome::kStabilisingSolution)
    os << " (expected: " << ToString(run.expected) << ")";
  if (!run.outcome_as_expected) os << " **UNEXPECTED**";
  os << " | ";
  if (std::isfinite(r.residual)) {
    os << Sci(r.residual);
    if (r.residual_precision == ResidualPrecision::kExtended)
      os << " (double: " << Sci(r.normalized_residual_double) << ")";
  } else {
    os << "-";
  }
  os << " | " << (std::isfinite(r.residual_floor_estimate) ? Sci(r.residual_floor_estimate) : "-");
  os << " | " << (run.relative_error ? Sci(*run.relative_error) : "-");
  os << " | ";
  if (std::isfinite(r.stability_margin))
    os << (r.stability_margin > 0.0 ? "stable, margin " : "NOT stable, margin ")
       << Sci(r.stability_margin);
  else
    os << "-";
  os << " | " << (std::isfinite(r.condition_estimate) ? Sci(r.condition_estimate) : "-");
  os << " | " << Route(r);
  if (include_timings) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1f", 1e3 * r.wall_time_s);
    os << " | " << buffer;
  }
  os << " |\n";
  return os.str();
}

struct Worst {
  double residual = 0.0, error = 0.0;
  std::string residual_at = "-", error_at = "-";
  int solved = 0, refused_as_expected = 0, unexpected = 0;
};

std::string Section(const char* title, const std::vector<BenchmarkExample>& examples,
                    bool include_timings) {
  std::ostringstream os;
  os << "## " << title << "\n\n";
  os << "| Example | n | m | Status | Normalized residual | Floor | Error vs exact | Closed loop | "
        "Condition | Method |"
     << (include_timings ? " Time [ms] |" : "") << "\n";
  os << "|---|---|---|---|---|---|---|---|---|---|" << (include_timings ? "---|" : "") << "\n";
  Worst w;
  for (const BenchmarkExample& e : examples) {
    const BenchmarkRun run = RunBenchmarkExample(e);
    os << Row(run, include_timings);
    if (!run.outcome_as_expected) ++w.unexpected;
    if (run.result.ok()) {
      ++w.solved;
      if (run.result.residual > w.residual) {
        w.residual = run.result.residual;
        w.residual_at = run.label;
      }
      if (run.relative_error && *run.relative_error > w.error) {
        w.error = *run.relative_error;
        w.error_at = run.label;
      }
    } else if (run.outcome_as_expected) {
      ++w.refused_as_expected;
    }
  }
  os << "\n" << examples.size() << " instances: " << w.solved << " solved and verified, "
     << w.refused_as_expected << " refused as the mathematics requires, " << w.unexpected
     << " unexpected outcomes. Worst normalized residual " << Sci(w.residual) << " ("
     << w.residual_at << "); worst error against an exact solution " << Sci(w.error) << " ("
     << w.error_at << ").\n\n";
  return os.str();
}

}  // namespace

BenchmarkRun RunBenchmarkExample(const BenchmarkExample& example, const RiccatiOptions& options) {
  BenchmarkRun run;
  run.label = example.label;
  run.n = example.n();
  run.m = example.m();
  run.expected = example.expected;
  run.result = example.collection == Collection::kCarex
                   ? SolveCare(example.A, example.B, example.Q, example.R, example.S,
                               Eigen::MatrixXd(), options)
                   : SolveDare(example.A, example.B, example.Q, example.R, example.S,
                               Eigen::MatrixXd(), options);
  if (example.exact_solution && run.result.solution)
    run.relative_error =
        (*run.result.solution - *example.exact_solution).norm() / example.exact_solution->norm();
  const bool should_solve = example.expected == ExpectedOutcome::kStabilisingSolution;
  run.outcome_as_expected = run.result.ok() == should_solve;
  if (!should_solve && example.expected_status && run.result.status != *example.expected_status)
    run.outcome_as_expected = false;
  return run;
}

std::string RenderRiccatiBenchmarkMarkdown(bool include_timings) {
  std::ostringstream os;
  os << "# Riccati solvers on the CAREX and DAREX collections\n\n"
     << "Generated by galata from `RenderRiccatiBenchmarkMarkdown` (galata::riccati_collections); "
        "do not edit. Every example of CAREX (Abels & Benner, SLICOT Working Note 1999-14) and "
        "DAREX (SLICOT Working Note 1999-16) at its default parameters, at extreme parameters "
        "along the limits the collections name, and the scalable ones at several sizes, "
        "generated by galata's own code from the definitions in SLICOT BB01AD/BB02AD and solved "
        "by `SolveCare`/`SolveDare` with default options. LAPACK and BLAS: "
     << CurrentLinearAlgebraProvider().name << " (ADR 0007; `galata --version` names the shared objects).\n\n"
     << "- *Normalized residual*: ||Res(X)||_F over the sum of the Frobenius norms of the "
        "equation's terms, evaluated in long double where R (CARE) or R + B'XB (DARE) is "
        "ill-conditioned (the double-precision value is then shown too).\n"
     << "- *Floor*: the residual change when the entries of X move by half a unit in the last "
        "place; no double-precision X can be expected to do better.\n"
     << "- *Error vs exact*: ||X - X_exact||_F / ||X_exact||_F where the collection gives a "
        "closed form (DAREX 1.4 with the corrected X(3,3) = -9.9).\n"
     << "- *Closed loop*: eigenvalues of A - BK; margin -max Re (CARE) or 1 - max |.| (DARE).\n"
     << "- *Condition*: first-order relative condition estimate; forward error is about "
        "condition x residual.\n"
     << "- A *refusal* (no solution returned) is the expected outcome where no stabilising "
        "solution exists or its defining property is below double precision; the status says "
        "which.\n";
  if (include_timings)
    os << "- *Time*: wall time of one solve on the machine that generated this page (not "
          "reproducible; the CI compares the page without this column).\n";
  os << "\n";
  os << Section("CAREX (continuous-time)", CarexValidationSet(), include_timings);
  os << Section("DAREX (discrete-time)", DarexValidationSet(), include_timings);
  return os.str();
}

}  // namespace galata::riccati
