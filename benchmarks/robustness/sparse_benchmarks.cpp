// Speed of the sparse route and of the multiloop disk margin (targets from issue 15; timings
// are never asserted in tests; measurements in docs/adr/0013-sparse-systems.md):
//   sparse frequency response of the 1-D heat equation, n = 10^5, 200 frequencies: <= 2 s
//   multiloop disk margin of a 2x2 loop with 10 states: <= 20 ms (measured 7.8 ms; 27.6 ms before
//   the spectral radius of one or two blocks was taken in closed form)
// and the dense/sparse crossover of a 200-frequency response on a spring chain, which sets
// kSparseRouteMinStates, and the exact certificate's cost, which sets kExactCertificateMaxStates.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "galata/analyses/multiloop_disk_margin.hpp"
#include "galata/analyses/sparse_cases.hpp"
#include "galata/analyses/sparse_systems.hpp"
#include "galata/robustness/frequency_response.hpp"
#include "galata/robustness/hinf_norm.hpp"

namespace {

using galata::SparseStateSpace;
namespace rb = galata::robustness;

void BM_SparseHeatFrequencyResponse200(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const SparseStateSpace s = galata::sparse_cases::HeatEquation(n, {n / 5, 7 * n / 10});
  const std::vector<double> w = rb::LogSpace(1.0, 1e10, 200);
  const int threads = static_cast<int>(state.range(1));
  for (auto _ : state) benchmark::DoNotOptimize(galata::SparseFrequencyResponse(s, w, threads));
}
// Second argument: workers (0: one per core, 2 on this machine).
BENCHMARK(BM_SparseHeatFrequencyResponse200)
    ->ArgsProduct({{1000, 10000, 100000}, {1, 0}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_SparseHeatPeak(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const SparseStateSpace s = galata::sparse_cases::HeatEquation(n, {n / 5, 7 * n / 10});
  for (auto _ : state) benchmark::DoNotOptimize(galata::SparsePeak(s));
}
BENCHMARK(BM_SparseHeatPeak)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_SparseChainFrequencyResponse200(benchmark::State& state) {
  const SparseStateSpace s = galata::sparse_cases::SpringChain(static_cast<int>(state.range(0)) / 2, 1.0, 100.0, 0.5);
  const std::vector<double> w = rb::LogSpace(0.01, 100.0, 200);
  for (auto _ : state) benchmark::DoNotOptimize(galata::SparseFrequencyResponse(s, w));
}
BENCHMARK(BM_SparseChainFrequencyResponse200)->Arg(50)->Arg(100)->Arg(150)->Arg(200)->Arg(400)->Arg(2000)->Arg(200000)
    ->Unit(benchmark::kMillisecond);

void BM_DenseChainFrequencyResponse200(benchmark::State& state) {
  const galata::StateSpace s = galata::ToDense(galata::sparse_cases::SpringChain(static_cast<int>(state.range(0)) / 2, 1.0, 100.0, 0.5));
  const std::vector<double> w = rb::LogSpace(0.01, 100.0, 200);
  for (auto _ : state) benchmark::DoNotOptimize(rb::FrequencyResponse(s, w));
}
BENCHMARK(BM_DenseChainFrequencyResponse200)->Arg(50)->Arg(100)->Arg(150)->Arg(200)->Arg(400)->Unit(benchmark::kMillisecond);

void BM_DenseChainHinfNorm(benchmark::State& state) {
  const galata::StateSpace s = galata::ToDense(galata::sparse_cases::SpringChain(static_cast<int>(state.range(0)) / 2, 1.0, 100.0, 20.0));
  for (auto _ : state) benchmark::DoNotOptimize(rb::HinfNorm(s));
}
BENCHMARK(BM_DenseChainHinfNorm)->Arg(100)->Arg(200)->Arg(300)->Arg(400)->Unit(benchmark::kMillisecond);

// A 2x2 loop with 10 states: two lightly coupled fifth-order channels (seeded).
galata::StateSpace Loop2x2With10States() {
  std::mt19937 gen(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  galata::StateSpace s;
  s.A = Eigen::MatrixXd::Zero(10, 10);
  for (int c = 0; c < 2; ++c)
    for (int i = 0; i < 5; ++i) {
      s.A(5 * c + i, 5 * c + i) = -(1.0 + i);
      if (i + 1 < 5) s.A(5 * c + i, 5 * c + i + 1) = 1.0;
    }
  s.B = Eigen::MatrixXd::Zero(10, 2);
  s.B(4, 0) = 3.0;
  s.B(9, 1) = 2.0;
  s.C = Eigen::MatrixXd::Zero(2, 10);
  for (int i = 0; i < 10; ++i) s.C(i / 5, i) = 1.0 + 0.2 * normal(gen);
  s.C(0, 7) = 0.3;
  s.C(1, 2) = -0.4;
  s.D = Eigen::MatrixXd::Zero(2, 2);
  return s;
}

void BM_MultiloopDiskMargin2x2(benchmark::State& state) {
  const galata::StateSpace loop = Loop2x2With10States();
  for (auto _ : state) benchmark::DoNotOptimize(galata::MultiloopDiskMargin(loop));
}
BENCHMARK(BM_MultiloopDiskMargin2x2)->Unit(benchmark::kMillisecond);

}  // namespace
