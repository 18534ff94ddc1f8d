// Speed of the robustness numerics (targets from the issue; timings are never asserted in
// tests). Systems are seeded random stable systems and lightly damped modal systems.
//   margin report, SISO, n <= 10: < 0.5 ms          n = 100: < 20 ms
//   exact H-infinity norm at 1e-12, n = 10 / 50 / 200: < 0.4 / 4.3 / 125 ms (SLICOT AB13DD
//   at 1e-10 on this machine class)
//   2000-point frequency response of a 200-state SISO system: < 100 ms
#include <benchmark/benchmark.h>


#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>
#include <vector>

#include "galata/robustness/disk_margin.hpp"
#include "galata/robustness/frequency_response.hpp"
#include "galata/robustness/hinf_norm.hpp"
#include "galata/robustness/loop_transforms.hpp"
#include "galata/robustness/margins.hpp"
#include "galata/robustness/peak_quantity.hpp"
#include "galata/robustness/sensitivity.hpp"
#include "galata/analyses/peak_search.hpp"

namespace {

using galata::StateSpace;
namespace rb = galata::robustness;

// An n x n matrix of normal(0, 1/n) entries shifted so that its rightmost eigenvalue is at -0.05.
Eigen::MatrixXd RandomStableA(int n, std::mt19937& gen, std::normal_distribution<double>& normal) {
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n * n; ++i) a.data()[i] = normal(gen) / std::sqrt(static_cast<double>(n));
  const Eigen::VectorXcd e = Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues();
  a.diagonal().array() -= e.real().maxCoeff() + 0.05;
  return a;
}

// Random A (fixed seed) shifted so that its rightmost eigenvalue is at -0.05.
StateSpace RandomStable(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  StateSpace s;
  s.A = RandomStableA(n, gen, normal);
  s.B.resize(n, 1);
  s.C.resize(1, n);
  for (int i = 0; i < n; ++i) {
    s.B(i, 0) = normal(gen);
    s.C(0, i) = normal(gen);
  }
  s.D = Eigen::MatrixXd::Zero(1, 1);
  return s;
}

// RandomStable with m inputs and p outputs (the side-by-side shapes against SLICOT's
// AB13DD: 5 x 5, n = 10, 50, 200), D = 0.
StateSpace RandomStableMimo(int n, int m, int p, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  StateSpace s;
  s.A = RandomStableA(n, gen, normal);
  s.B.resize(n, m);
  s.C.resize(p, n);
  for (int i = 0; i < n * m; ++i) s.B.data()[i] = normal(gen);
  for (int i = 0; i < p * n; ++i) s.C.data()[i] = normal(gen);
  s.D = Eigen::MatrixXd::Zero(p, m);
  return s;
}

// n/2 modes with natural frequencies log-spaced over 0.1..100 rad/s and damping 0.001..0.05.
StateSpace Modal(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  StateSpace s;
  s.A = Eigen::MatrixXd::Zero(n, n);
  s.B = Eigen::MatrixXd::Zero(n, 1);
  s.C = Eigen::MatrixXd::Zero(1, n);
  s.D = Eigen::MatrixXd::Zero(1, 1);
  const int modes = n / 2;
  for (int k = 0; k < modes; ++k) {
    const double t = modes > 1 ? static_cast<double>(k) / (modes - 1) : 0.0;
    const double w = 0.1 * std::pow(1000.0, t), zeta = 0.001 * std::pow(50.0, 1.0 - t);
    const int i = 2 * k;
    s.A(i, i + 1) = 1.0;
    s.A(i + 1, i) = -w * w;
    s.A(i + 1, i + 1) = -2.0 * zeta * w;
    s.B(i + 1, 0) = u(gen) * w;
    s.C(0, i) = u(gen) * w / modes;
  }
  return s;
}

// An open loop with an integrator in front of a random stable plant: L = k P(s) / s, with k
// halved from 1/|P(0)| until the closed loop is stable, so that every analysis has work to do.
StateSpace IntegratingLoop(int n, unsigned seed) {
  const StateSpace p = RandomStable(n - 1, seed);
  StateSpace l;
  l.A = Eigen::MatrixXd::Zero(n, n);
  l.A.topLeftCorner(n - 1, n - 1) = p.A;
  l.A.block(0, n - 1, n - 1, 1) = p.B;  // the integrator state drives the plant
  l.B = Eigen::MatrixXd::Zero(n, 1);
  l.B(n - 1, 0) = 1.0;
  l.C = Eigen::MatrixXd::Zero(1, n);
  l.C.leftCols(n - 1) = p.C;
  l.D = Eigen::MatrixXd::Zero(1, 1);
  // Positive DC gain (negative feedback around a negative DC gain and an integrator is
  // unstable at every gain), then halve the gain until the closed loop is stable.
  const double dc = (p.C * p.A.partialPivLu().solve(-p.B))(0, 0);
  l.C /= std::abs(dc) > 1e-3 ? dc : 1e-3;
  for (int halvings = 0; halvings < 60 && !rb::CheckClosedLoopStability(l).stable; ++halvings)
    l.C *= 0.5;
  return l;
}

void BM_MarginReport(benchmark::State& state) {
  const StateSpace loop = IntegratingLoop(static_cast<int>(state.range(0)), 7);
  for (auto _ : state) benchmark::DoNotOptimize(rb::StabilityMargins(loop));
  const rb::MarginReport r = rb::StabilityMargins(loop);
  state.counters["gain_margins"] = static_cast<double>(r.gain_margins.size());
  state.counters["phase_margins"] = static_cast<double>(r.phase_margins.size());
  state.counters["closed_loop_stable"] = r.closed_loop_stable;
}
BENCHMARK(BM_MarginReport)->Arg(4)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_MarginReportModal(benchmark::State& state) {
  StateSpace loop = Modal(static_cast<int>(state.range(0)), 3);
  loop.C *= 4.0;
  for (auto _ : state) benchmark::DoNotOptimize(rb::StabilityMargins(loop));
}
BENCHMARK(BM_MarginReportModal)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_HinfNorm(benchmark::State& state) {
  const StateSpace g = RandomStable(static_cast<int>(state.range(0)), 42);
  rb::HinfNormResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = rb::HinfNorm(g));
  state.counters["level_set_steps"] = r.iterations;
  state.counters["converged"] = r.ok();
  state.SetLabel(std::string(rb::ToString(r.status)) + (r.message.empty() ? "" : ": " + r.message));
}
BENCHMARK(BM_HinfNorm)->Arg(10)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);

// Seeds 1..3 at each size, the same systems as scripts/ab13dd-side-by-side.m reads.
void BM_HinfNormMimo5x5(benchmark::State& state) {
  const StateSpace g = RandomStableMimo(static_cast<int>(state.range(0)), 5, 5,
                                        static_cast<unsigned>(state.range(1)));
  rb::HinfNormResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = rb::HinfNorm(g));
  state.counters["level_set_steps"] = r.iterations;
  state.counters["converged"] = r.ok();
  state.counters["norm"] = r.norm;
  state.SetLabel(r.method);
}
BENCHMARK(BM_HinfNormMimo5x5)
    ->ArgsProduct({{10, 50, 200}, {1, 2, 3}})
    ->Unit(benchmark::kMillisecond);

void BM_HinfNormModal(benchmark::State& state) {
  const StateSpace g = Modal(static_cast<int>(state.range(0)), 5);
  rb::HinfNormResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = rb::HinfNorm(g));
  state.counters["level_set_steps"] = r.iterations;
  state.counters["converged"] = r.ok();
  state.SetLabel(std::string(rb::ToString(r.status)) + (r.message.empty() ? "" : ": " + r.message));
}
BENCHMARK(BM_HinfNormModal)->Arg(10)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_FrequencyResponse2000(benchmark::State& state) {
  const StateSpace g = RandomStable(static_cast<int>(state.range(0)), 3);
  const std::vector<double> w = rb::LogSpace(1e-2, 1e3, 2000);
  for (auto _ : state) benchmark::DoNotOptimize(rb::FrequencyResponse(g, w));
}
BENCHMARK(BM_FrequencyResponse2000)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_DiskMargin(benchmark::State& state) {
  const StateSpace loop = IntegratingLoop(static_cast<int>(state.range(0)), 11);
  rb::DiskMarginResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = rb::DiskMargin(loop, 0.0));
  state.counters["converged"] = r.status == rb::AnalysisStatus::kConverged;
}
BENCHMARK(BM_DiskMargin)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_SensitivityPeaks(benchmark::State& state) {
  const StateSpace loop = IntegratingLoop(static_cast<int>(state.range(0)), 11);
  rb::SensitivityReport r;
  for (auto _ : state) benchmark::DoNotOptimize(r = rb::SensitivityPeaks(loop));
  state.counters["converged"] = r.status == rb::AnalysisStatus::kConverged;
}
BENCHMARK(BM_SensitivityPeaks)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_DesignRoutePeakSearch(benchmark::State& state) {
  const rb::PeakQuantity q = rb::PeakQuantity::SigmaMax(Modal(static_cast<int>(state.range(0)), 9));
  for (auto _ : state) benchmark::DoNotOptimize(galata::SearchPeak(q));
}
BENCHMARK(BM_DesignRoutePeakSearch)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond);

}  // namespace
