// One program solved from several threads at once gives the serial solve's bits
// (docs/adr/0006-thread-safety.md). Ipopt solves are serialised inside the adaptor, so these
// check that the lock covers the whole solve, the MUMPS path included, and that nothing the
// adaptor keeps per thread changes an answer.
#include <gtest/gtest.h>

#include <cstring>
#include <latch>
#include <string>
#include <thread>
#include <vector>

#include "galata/dispatch/dispatch.hpp"
#include "coupled_problem.hpp"

namespace galata {
namespace {

constexpr int kThreads = 8;
constexpr int kSolvesPerThread = 3;

using testing::CoupledEquations;
using testing::CoupledObjective;

// A square system for Newton: x0^2 + x1^2 = 4, x0 x1 = 1.
struct CircleAndHyperbola {
  int num_inputs() const { return 2; }
  int num_outputs() const { return 2; }
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] * x[0] + x[1] * x[1] - T(4.0);
    r[1] = x[0] * x[1] - T(1.0);
    return true;
  }
};

Program CoupledProgram() {
  Program p;
  p.name = "coupled";
  p.variables = {{"x0", 0.6, -2.0, 2.0}, {"x1", -0.4, -2.0, 2.0}, {"x2", 0.3, -2.0, 2.0}};
  p.equation_names = {"c0", "c1"};
  p.objective = MakeProgramFunction(CoupledObjective{});
  p.equations = MakeProgramFunction(CoupledEquations{});
  return p;
}

Program SquareProgram() {
  Program p;
  p.name = "circle and hyperbola";
  p.variables = {{"x0", 2.0}, {"x1", 0.3}};
  p.equation_names = {"circle", "hyperbola"};
  p.equations = MakeProgramFunction(CircleAndHyperbola{});
  return p;
}

// Everything a solve reports except its wall time, as bits.
std::vector<double> Bits(const SolveResult& r) {
  std::vector<double> out(r.last_iterate.data(), r.last_iterate.data() + r.last_iterate.size());
  if (r.solution) out.insert(out.end(), r.solution->data(), r.solution->data() + r.solution->size());
  out.insert(out.end(), {r.residual, r.constraint_violation, r.objective,
                         static_cast<double>(r.iterations), static_cast<double>(r.evaluations)});
  return out;
}

std::string Words(const SolveResult& r) {
  return std::string(ToString(r.status)) + " | " + r.native_status + " | " + r.message + " | " + r.method;
}

// kSolvesPerThread solves of one shared program in each of kThreads threads released
// together; every one must equal the serial solve bit for bit.
void ExpectSerialBits(const Program& program, SolverId solver, const SolverOptions& options) {
  const SolveResult serial = Solve(program, solver, options);
  ASSERT_TRUE(serial.ok()) << Words(serial);
  const std::vector<double> serial_bits = Bits(serial);
  std::vector<std::vector<SolveResult>> results(kThreads);
  std::latch start(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      start.arrive_and_wait();
      for (int k = 0; k < kSolvesPerThread; ++k)
        results[static_cast<std::size_t>(t)].push_back(Solve(program, solver, options));
    });
  for (std::thread& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t)
    for (const SolveResult& r : results[static_cast<std::size_t>(t)]) {
      const std::vector<double> bits = Bits(r);
      EXPECT_EQ(Words(r), Words(serial)) << "thread " << t;
      EXPECT_TRUE(bits.size() == serial_bits.size() &&
                  std::memcmp(bits.data(), serial_bits.data(), bits.size() * sizeof(double)) == 0)
          << "thread " << t;
    }
}

TEST(IpoptThreads, EightThreadsSolvingOneProgramWithTheDenseKktSolverGetTheSerialBits) {
  ExpectSerialBits(CoupledProgram(), SolverId::kIpopt, {});
}

TEST(IpoptThreads, EightThreadsSolvingOneProgramThroughMumpsGetTheSerialBits) {
  SolverOptions mumps;
  mumps.ipopt_options = {{"linear_solver", "mumps"}};
  const SolveResult probe = Solve(CoupledProgram(), SolverId::kIpopt, mumps);
  ASSERT_NE(probe.method.find("mumps"), std::string::npos) << probe.method;
  ExpectSerialBits(CoupledProgram(), SolverId::kIpopt, mumps);
}

TEST(NewtonThreads, EightThreadsSolvingOneProgramGetTheSerialBits) {
  ExpectSerialBits(SquareProgram(), SolverId::kNewton, {});
}

}  // namespace
}  // namespace galata
