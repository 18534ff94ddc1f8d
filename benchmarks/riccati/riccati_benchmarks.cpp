// Riccati benchmarks (Google Benchmark). Speed targets live here, not in tests.
// Target (issue 5): no slower than SLICOT's SB02OD for n >= 20. The measured times, galata's
// and SB02OD's, are recorded in docs/adr/0003-riccati-routes.md.
//   BM_CarexHeatFlow/<n>/<v>  CAREX 4.2 (heat flow in a thin rod) at n = 20, 50, 100
//   BM_CarexSprings/<l>       CAREX 4.3 (coupled springs, dashpots and masses, n = 2l) at n = 20, 100
//   BM_DareRandom/<n>/<v>     a dense DARE: A with spectral radius 1.2, m = n / 10, Q = I, R = I
//   BM_DarexShift/<n>         DAREX 4.1 (shift structure) at n = 100
//   BM_WeaklyControllableCare/<n>/<w>  issue 17's large CAREs (MakeWeaklyControllableCare,
//                             m = 5): w = 0 the default epsilon = 3e-6 (||X|| about 1e13; n = 150
//                             solved, n = 300 refused at the double floor), w = 1 epsilon = 3e-7
//                             (||X|| about 1e15: a candidate that does not stabilise, refused
//                             without refinement); the label carries the status
//   BM_HamiltonianSchur/<n>   for comparison, the 2n-order Schur step alone: DGEES (Schur
//                             vectors, no ordering) on the Hamiltonian of the same matrices
// Counters: normalized_residual (the answer's evidence), refinement_steps, condition_estimate
// (NaN when not estimated), and the method in the label (the automatic route, chosen as
// docs/adr/0003-riccati-routes.md records). Each solve includes the verification (residual,
// closed-loop eigenvalues) and the condition estimate, as a user's call does.
#include <benchmark/benchmark.h>


#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "galata/lapack/lapack.hpp"
#include "galata/riccati/care.hpp"
#include "galata/riccati/dare.hpp"
#include "galata/riccati/options.hpp"
#include "galata/riccati_collections/carex.hpp"
#include "galata/riccati_collections/darex.hpp"
#include "galata/riccati_collections/weakly_controllable.hpp"

namespace galata::riccati {
namespace {

void Report(benchmark::State& state, const RiccatiResult& r) {
  if (!r.ok()) state.SkipWithError(r.message.c_str());
  state.counters["normalized_residual"] = r.residual;
  state.counters["refinement_steps"] = r.iterations;
  state.counters["condition_estimate"] = r.condition_estimate;
  state.SetLabel(r.method);
}

void RunCare(benchmark::State& state, const BenchmarkExample& e, const RiccatiOptions& options = {}) {
  RiccatiResult r;
  for (auto _ : state) {
    r = SolveCare(e.A, e.B, e.Q, e.R, options);
    benchmark::DoNotOptimize(r);
  }
  Report(state, r);
}

void BM_CarexHeatFlow(benchmark::State& state) {
  RiccatiOptions options;
  if (state.range(1) == 2) options.estimate_condition = false;
  RunCare(state, MakeCarex(4, 2, {{}, static_cast<int>(state.range(0))}), options);
}
// Second argument: 0 the default, 2 without the condition estimate.
BENCHMARK(BM_CarexHeatFlow)->ArgsProduct({{20, 50, 100}, {0, 2}})->Unit(benchmark::kMillisecond);

void BM_CarexSprings(benchmark::State& state) {
  RunCare(state, MakeCarex(4, 3, {{}, static_cast<int>(state.range(0))}));
}
BENCHMARK(BM_CarexSprings)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond);

void BM_DareRandom(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = std::max(1, n / 10);
  std::mt19937 gen(20261216);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd a(n, n), b(n, m);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) a(i, j) = normal(gen);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) b(i, j) = normal(gen);
  a *= 1.2 / a.eigenvalues().cwiseAbs().maxCoeff();
  const Eigen::MatrixXd q = Eigen::MatrixXd::Identity(n, n), r = Eigen::MatrixXd::Identity(m, m);
  RiccatiOptions options;
  if (state.range(1) == 1) options.method = RiccatiMethod::kExtendedPencil;
  if (state.range(1) == 2) options.estimate_condition = false;
  RiccatiResult res;
  for (auto _ : state) {
    res = SolveDare(a, b, q, r, options);
    benchmark::DoNotOptimize(res);
  }
  Report(state, res);
}
// Second argument: 0 the default (automatic route: the doubling), 1 the pencil QZ (what the
// automatic route falls back to), 2 the default without the condition estimate.
BENCHMARK(BM_DareRandom)->ArgsProduct({{20, 50, 100}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

void BM_DarexShift(benchmark::State& state) {
  const BenchmarkExample e = MakeDarex(4, 1, {{}, static_cast<int>(state.range(0))});
  RiccatiResult r;
  for (auto _ : state) {
    r = SolveDare(e.A, e.B, e.Q, e.R, e.S);
    benchmark::DoNotOptimize(r);
  }
  Report(state, r);
}
BENCHMARK(BM_DarexShift)->Arg(100)->Unit(benchmark::kMillisecond);

WeaklyControllableCare LargeCare(benchmark::State& state) {
  WeaklyControllableOptions o;
  o.states = static_cast<int>(state.range(0));
  if (state.range(1) == 1) o.weak_gain = 3e-7;
  return MakeWeaklyControllableCare(o);
}

void BM_WeaklyControllableCare(benchmark::State& state) {
  const WeaklyControllableCare g = LargeCare(state);
  RiccatiResult r;
  for (auto _ : state) {
    r = SolveCare(g.A, g.B, g.Q, g.R);
    benchmark::DoNotOptimize(r);
  }
  // A refusal is this benchmark's expected outcome at n = 300: report it, do not skip.
  state.counters["normalized_residual"] = r.residual;
  state.counters["refinement_steps"] = r.iterations;
  state.counters["condition_estimate"] = r.condition_estimate;
  state.counters["solved"] = r.ok() ? 1.0 : 0.0;
  state.SetLabel(std::string(ToString(r.status)) + "; " + r.method);
}
BENCHMARK(BM_WeaklyControllableCare)
    ->Args({150, 0})->Args({300, 0})->Args({150, 1})->Args({300, 1})
    ->Unit(benchmark::kMillisecond);

void BM_HamiltonianSchur(benchmark::State& state) {
  const WeaklyControllableCare g = LargeCare(state);
  const Eigen::Index n = g.A.rows();
  Eigen::MatrixXd H(2 * n, 2 * n);
  H << g.A, -(g.B * g.B.transpose()), -g.Q, -g.A.transpose();  // R = I
  int info = 0;
  for (auto _ : state) {
    const lapack::RealSchur form = lapack::ComputeRealSchur(H, true);  // the route's own step
    info = form.info;
    benchmark::DoNotOptimize(form.T.data());
  }
  if (info != 0) state.SkipWithError("DGEES failed");
}
BENCHMARK(BM_HamiltonianSchur)->Args({150, 0})->Args({300, 0})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace galata::riccati
