// Trim and linearisation benchmarks (Google Benchmark). Speed targets live here, not in tests.
//   BM_Trim/<solver>               one trim of the NT-33A from the default start
//   BM_TrimRobustness/<solver>     1000 seeded random starts over five flight conditions:
//                                  counters success_rate, mean_iterations, us_per_trim
//   BM_Linearize/<method>          cost of a 12x16 Jacobian; counter max_abs_error vs autodiff
//   BM_TrimIpoptJacobian/<case>/<exact>  Ipopt on every trim catalogue case with Richardson
//                                  differences (0) or the program's exact Jacobian (1):
//                                  counters solver_iterations, evaluations, trimmed
//   BM_TrimIpoptKkt/<case>/<mumps> Ipopt's KKT systems by galata's dense LDL' through the MA27
//                                  hook (0) or by MUMPS (1), ADR 0009
#include <benchmark/benchmark.h>


#include <random>

#include "galata/core/jacobian.hpp"
#include "galata/core/units.hpp"
#include "galata/models/model_file.hpp"
#include "galata/analyses/linearize.hpp"
#include "galata/analyses/trim.hpp"
#include "galata/problems/trim_catalogue.hpp"

namespace galata {
namespace {

const AircraftModel& Nt33a() {
  static const AircraftModel m = LoadAircraftModel(GALATA_NT33A_MODEL);
  return m;
}


void BM_Trim(benchmark::State& state) {
  const SolverId solver = EquationSolvers()[state.range(0)];
  const auto& m = Nt33a();
  const TrimProblem p = TrimProblem::Make(m, Manoeuvre::kStraight, 0.0, m.flight_condition.airspeed_m_s, 0.0);
  int iterations = 0;
  for (auto _ : state) {
    const TrimResult t = Trim(m, p, solver);
    if (!t.ok()) state.SkipWithError("did not trim");
    iterations = t.solve.iterations;
    benchmark::DoNotOptimize(t);
  }
  state.SetLabel(ToString(solver));
  state.counters["solver_iterations"] = iterations;
}
BENCHMARK(BM_Trim)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

// Five flight conditions, 200 random starts each, from a fixed seed.
std::vector<TrimProblem> RandomStarts() {
  using units::DegreesToRadians;
  const auto& m = Nt33a();
  const double v = m.flight_condition.airspeed_m_s;
  const std::vector<TrimProblem> conditions = {
      TrimProblem::Make(m, Manoeuvre::kStraight, 0.0, v, 0.0),
      TrimProblem::Make(m, Manoeuvre::kStraight, 0.0, 1.3 * v, 0.0),
      TrimProblem::Make(m, Manoeuvre::kStraight, 3000.0, 1.15 * v, 0.0),
      TrimProblem::Make(m, Manoeuvre::kStraight, 0.0, v, DegreesToRadians(3.0)),
      TrimProblem::Make(m, Manoeuvre::kTurnByBank, 0.0, v, 0.0, DegreesToRadians(30.0)),
  };
  const double trim_thrust = 8685.5;  // level trim at the model's flight condition
  std::mt19937_64 rng(20261214);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  std::vector<TrimProblem> out;
  for (const auto& c : conditions) {
    for (int k = 0; k < 200; ++k) {
      TrimProblem p = c;
      auto set = [&](TrimVariable var, double value) {
        auto& s = p[var];
        if (s.free) s.value = std::clamp(value, s.lower, s.upper);
      };
      set(TrimVariable::kAlpha, DegreesToRadians(uniform(-10.0, 20.0)));
      set(TrimVariable::kBeta, DegreesToRadians(uniform(-10.0, 10.0)));
      set(TrimVariable::kRoll, DegreesToRadians(uniform(-30.0, 30.0)));
      set(TrimVariable::kPitch, DegreesToRadians(uniform(-10.0, 20.0)));
      set(TrimVariable::kTurnRate, uniform(0.0, 0.2));
      set(TrimVariable::kElevator, uniform(m.limits.elevator_min_rad, m.limits.elevator_max_rad));
      set(TrimVariable::kAileron, uniform(m.limits.aileron_min_rad, m.limits.aileron_max_rad));
      set(TrimVariable::kRudder, uniform(m.limits.rudder_min_rad, m.limits.rudder_max_rad));
      set(TrimVariable::kThrust, uniform(0.0, 2.0 * trim_thrust));
      out.push_back(p);
    }
  }
  return out;
}

void BM_TrimRobustness(benchmark::State& state) {
  const SolverId solver = EquationSolvers()[state.range(0)];
  const std::vector<TrimProblem> starts = RandomStarts();
  int successes = 0;
  long iterations = 0;
  double seconds = 0.0;
  for (auto _ : state) {
    successes = 0;
    iterations = 0;
    seconds = 0.0;
    for (const auto& p : starts) {
      const TrimResult t = Trim(Nt33a(), p, solver);
      successes += t.ok();
      iterations += t.solve.iterations;
      seconds += t.solve.wall_time_s;
    }
  }
  const double n = static_cast<double>(starts.size());
  state.SetLabel(std::string(ToString(solver)) + ", " + std::to_string(starts.size()) + " starts");
  state.counters["success_rate"] = successes / n;
  state.counters["mean_iterations"] = static_cast<double>(iterations) / n;
  state.counters["us_per_trim"] = 1e6 * seconds / n;
}
BENCHMARK(BM_TrimRobustness)->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kMillisecond);

struct Point {
  Eigen::VectorXd x, u;
};
const Point& TrimmedPoint() {
  static const Point p = [] {
    const auto& m = Nt33a();
    const TrimResult t = Trim(m, TrimProblem::Make(m, Manoeuvre::kStraight, 0.0, m.flight_condition.airspeed_m_s, 0.0), SolverId::kNewton);
    return Point{FlightStateAt(*t.point), FlightInputsAt(*t.point)};
  }();
  return p;
}

// 0: central difference at h = 6e-6 relative, 1: Richardson (h, h/2) at 1e-3, 2: autodiff.
void BM_Linearize(benchmark::State& state) {
  const int method = static_cast<int>(state.range(0));
  const Point& p = TrimmedPoint();
  const Linearization ad = Linearize(Nt33a(), p.x, p.u, LinearizationMethod::kAutodiff);
  const FlightDynamics f(Nt33a());
  Eigen::VectorXd xu(kNumFlightStates + kNumFlightInputs);
  xu << p.x, p.u;
  const VectorFunction g = [&f](const Eigen::VectorXd& z, Eigen::VectorXd& y) {
    y.resize(kNumFlightStates);
    return f(z.data(), z.data() + kNumFlightStates, y.data());
  };
  CentralDifferenceOptions o;
  o.scale = Eigen::VectorXd::Ones(xu.size());
  o.scale.head<3>().setConstant(p.x.head<3>().norm());
  o.scale.segment<3>(9).setConstant(1000.0);
  o.scale(kNumFlightStates + 3) = 1000.0;
  if (method == 0) {
    o.richardson = false;
    o.relative_step = 6e-6;
  }
  Eigen::MatrixXd jac;
  for (auto _ : state) {
    if (method == 2) {
      const Linearization l = Linearize(Nt33a(), p.x, p.u, LinearizationMethod::kAutodiff);
      jac.resize(kNumFlightStates, kNumFlightStates + kNumFlightInputs);
      jac << l.A, l.B;
    } else {
      jac = CentralDifferenceJacobian(g, xu, o).jacobian;
    }
    benchmark::DoNotOptimize(jac);
  }
  Eigen::MatrixXd reference(kNumFlightStates, kNumFlightStates + kNumFlightInputs);
  reference << ad.A, ad.B;
  state.SetLabel(method == 0 ? "central difference" : method == 1 ? "central difference + Richardson" : "autodiff (dual numbers)");
  state.counters["max_abs_error_vs_autodiff"] = (jac - reference).cwiseAbs().maxCoeff();
}
BENCHMARK(BM_Linearize)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_TrimIpoptJacobian(benchmark::State& state) {
  static const std::vector<TrimCase> cases = TrimCatalogue(Nt33a());
  const TrimCase& c = cases.at(static_cast<std::size_t>(state.range(0)));
  SolverOptions o;
  o.ipopt_exact_jacobian = state.range(1) == 1;
  TrimResult t;
  for (auto _ : state) {
    t = Trim(Nt33a(), c.problem, SolverId::kIpopt, o);
    benchmark::DoNotOptimize(t);
  }
  state.SetLabel(c.name + (o.ipopt_exact_jacobian ? ", exact Jacobian" : ", Richardson differences"));
  state.counters["solver_iterations"] = t.solve.iterations;
  state.counters["evaluations"] = t.solve.evaluations;
  state.counters["trimmed"] = t.ok();
}
void BM_TrimIpoptKkt(benchmark::State& state) {
  static const std::vector<TrimCase> cases = TrimCatalogue(Nt33a());
  const TrimCase& c = cases.at(static_cast<std::size_t>(state.range(0)));
  SolverOptions o;
  if (state.range(1) == 1) o.ipopt_options = {{"linear_solver", std::string("mumps")}};
  TrimResult t;
  for (auto _ : state) {
    t = Trim(Nt33a(), c.problem, SolverId::kIpopt, o);
    benchmark::DoNotOptimize(t);
  }
  state.SetLabel(c.name + (state.range(1) == 1 ? ", MUMPS" : ", dense LDL' (MA27 hook)"));
  state.counters["solver_iterations"] = t.solve.iterations;
  state.counters["trimmed"] = t.ok();
}
BENCHMARK(BM_TrimIpoptKkt)->ArgsProduct({{0, 5, 10, 11}, {0, 1}})->Unit(benchmark::kMicrosecond);

BENCHMARK(BM_TrimIpoptJacobian)
    ->ArgsProduct({benchmark::CreateDenseRange(0, static_cast<int>(TrimCatalogue(Nt33a()).size()) - 1, 1), {0, 1}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace galata
