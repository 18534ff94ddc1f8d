#pragma once
// Runs the Riccati solvers over CAREX/DAREX and reports per example: n, m, the normalized
// residual, the error against the exact solution where one is known, closed-loop stability,
// method, status and (optionally) time. docs/riccati-benchmark.md is this report.
#include <optional>
#include <string>
#include <vector>

#include "galata/riccati/options.hpp"
#include "galata/riccati/result.hpp"
#include "galata/riccati_collections/benchmark_example.hpp"

namespace galata::riccati {

struct BenchmarkRun {
  std::string label;
  int n = 0, m = 0;
  RiccatiResult result;
  // ||X - X_exact||_F / ||X_exact||_F, when the collection has an exact solution and X exists.
  std::optional<double> relative_error;
  ExpectedOutcome expected = ExpectedOutcome::kStabilisingSolution;
  // True when the outcome is the one the mathematics predicts: a verified solution where one
  // exists and is resolvable, a refusal status otherwise.
  bool outcome_as_expected = false;
};

// Solves one example (SolveCare for CAREX, SolveDare for DAREX) with the given options.
BenchmarkRun RunBenchmarkExample(const BenchmarkExample& example,
                                 const RiccatiOptions& options = {});

// The Markdown report over CarexValidationSet() and DarexValidationSet(). Everything but the
// time column is bit-reproducible; include_timings = false leaves that column out.
std::string RenderRiccatiBenchmarkMarkdown(bool include_timings);

}  // namespace galata::riccati
