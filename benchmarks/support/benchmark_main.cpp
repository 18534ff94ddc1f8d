// The one main() of galata's benchmark executables: Google Benchmark's, with the LAPACK and
// BLAS provider recorded in the run's context (ADR 0007), so every result names what it ran on.
#include <benchmark/benchmark.h>

#include "galata/core/linear_algebra_provider.hpp"

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("lapack_blas", galata::CurrentLinearAlgebraProvider().name);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
