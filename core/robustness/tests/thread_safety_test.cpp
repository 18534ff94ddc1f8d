// Shared analysis objects called from several threads at once give the bits a serial run gives
// (docs/adr/0006-thread-safety.md). Each thread starts at a different frequency, so that
// different evaluations overlap; a shared scratch buffer or an unguarded lazy cache shows up
// as a differing bit (and as a data race under -fsanitize=thread).
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <latch>
#include <thread>
#include <vector>

#include "galata/robustness/disk_margin.hpp"
#include "galata/robustness/frequency_evaluator.hpp"
#include "galata/robustness/frequency_response.hpp"
#include "galata/robustness/hinf_norm.hpp"
#include "galata/robustness/margins.hpp"
#include "galata/robustness/peak.hpp"
#include "galata/robustness/peak_quantity.hpp"
#include "galata/robustness/sensitivity.hpp"
#include "test_systems.hpp"

namespace galata::robustness {
namespace {

constexpr int kThreads = 8;
using Bits = std::vector<double>;

bool BitIdentical(const Bits& a, const Bits& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void Append(Bits& out, const Eigen::MatrixXcd& g) {
  for (Eigen::Index i = 0; i < g.size(); ++i) out.insert(out.end(), {g(i).real(), g(i).imag()});
}

// Runs work(t) in kThreads threads released together; returns what each returned.
std::vector<Bits> InThreads(const std::function<Bits(int)>& work) {
  std::vector<Bits> out(kThreads);
  std::latch start(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      start.arrive_and_wait();
      out[static_cast<std::size_t>(t)] = work(t);
    });
  for (std::thread& thread : threads) thread.join();
  return out;
}

// work(object, t) in every thread on one object from make() gives the bits it gives run
// serially on another, fresh one: a lazy cache is raced for, not found filled by the serial run.
template <typename Make, typename Work>
void ExpectSerialBits(Make make, Work work) {
  const auto serial_object = make();
  std::vector<Bits> serial;
  for (int t = 0; t < kThreads; ++t) serial.push_back(work(serial_object, t));
  const auto shared = make();
  const std::vector<Bits> parallel = InThreads([&](int t) { return work(shared, t); });
  for (int t = 0; t < kThreads; ++t) {
    ASSERT_FALSE(serial[static_cast<std::size_t>(t)].empty());
    EXPECT_TRUE(BitIdentical(serial[static_cast<std::size_t>(t)], parallel[static_cast<std::size_t>(t)]))
        << "thread " << t;
  }
}

std::vector<double> Frequencies() { return LogSpace(1e-3, 1e3, 240); }

// The evaluator's outputs along the grid, starting at the thread's own offset.
Bits Sweep(const FrequencyEvaluator& g, int thread) {
  const std::vector<double> w = Frequencies();
  Bits out;
  for (std::size_t k = 0; k < w.size(); ++k) {
    const double f = w[(k + 31 * static_cast<std::size_t>(thread)) % w.size()];
    Append(out, g.Evaluate(f));
    Append(out, g.Derivative(f));
    Append(out, g.EvaluateAt({0.1 * f, f}));
    out.push_back(g.NearPole(f) ? 1.0 : 0.0);
  }
  return out;
}

TEST(FrequencyEvaluatorThreads, EightThreadsEvaluatingOneEvaluatorGetTheSerialBits) {
  // SISO, a tall MIMO system (evaluated through its transpose) and a discrete one.
  StateSpace discrete = testing::RandomStable(9, 4, 2, 2);
  discrete.A = Eigen::MatrixXd::Identity(9, 9) + 0.05 * discrete.A;
  discrete.sample_time_s = 0.05;
  for (const StateSpace& s : {testing::RandomStable(12, 3), testing::RandomStable(10, 8, 2, 3), discrete}) {
    ExpectSerialBits([&] { return FrequencyEvaluator(s); }, Sweep);
  }
}

TEST(FrequencyEvaluatorThreads, EightThreadsAskingAFreshEvaluatorForItsPolesShareOneCertificate) {
  const StateSpace s = testing::RandomStable(24, 6);
  const FrequencyEvaluator reference(s);
  Bits serial;
  Append(serial, reference.Poles());
  serial.push_back(reference.Stability().decisive_distance);
  for (int round = 0; round < 20; ++round) {
    const FrequencyEvaluator fresh(s);  // nothing certified yet: every thread races to be first
    std::vector<const StabilityCertificate*> seen(kThreads);
    const std::vector<Bits> parallel = InThreads([&](int t) {
      seen[static_cast<std::size_t>(t)] = &fresh.Stability();
      Bits out;
      Append(out, fresh.Poles());
      out.push_back(fresh.Stability().decisive_distance);
      return out;
    });
    for (int t = 0; t < kThreads; ++t) {
      EXPECT_EQ(seen[static_cast<std::size_t>(t)], seen[0]) << "round " << round << ", thread " << t;
      EXPECT_TRUE(BitIdentical(serial, parallel[static_cast<std::size_t>(t)]))
          << "round " << round << ", thread " << t;
    }
  }
}

// The four kinds, on a square 2 x 2 loop.
StateSpace SquareLoop() { return testing::RandomStable(10, 5, 2, 2); }
PeakQuantity Quantity(PeakKind kind) {
  switch (kind) {
    case PeakKind::kSigmaMax:
      return PeakQuantity::SigmaMax(SquareLoop());
    case PeakKind::kSensitivity:
      return PeakQuantity::Sensitivity(SquareLoop());
    case PeakKind::kComplementarySensitivity:
      return PeakQuantity::ComplementarySensitivity(SquareLoop());
    case PeakKind::kDiskMargin:
      break;
  }
  return PeakQuantity::DiskMargin(SquareLoop(), 0.4);
}
constexpr PeakKind kKinds[] = {PeakKind::kSigmaMax, PeakKind::kSensitivity,
                               PeakKind::kComplementarySensitivity, PeakKind::kDiskMargin};

TEST(PeakQuantityThreads, CopiesSharingOneEvaluatorGiveTheSerialBitsInEightThreads) {
  for (PeakKind kind : kKinds) {
    ExpectSerialBits([&] { return Quantity(kind); }, [](const PeakQuantity& q, int t) {
      const PeakQuantity copy = q;  // a copy in each thread, sharing q's evaluators
      EXPECT_EQ(&copy.source(), &q.source());
      EXPECT_EQ(&copy.realization(), &q.realization());
      const std::vector<double> w = Frequencies();
      Bits out;
      for (std::size_t k = 0; k < w.size(); ++k)
        out.push_back(copy.Evaluate(w[(k + 31 * static_cast<std::size_t>(t)) % w.size()]));
      out.push_back(copy.ValueAtInfinity());
      return out;
    });
  }
}

TEST(PeakQuantityThreads, EightThreadsSearchingOneQuantityForItsPeakGetTheSerialBits) {
  const FrequencyGrid grid = MakeFrequencyGrid(SquareLoop());
  for (PeakKind kind : kKinds) {
    ExpectSerialBits([&] { return Quantity(kind); }, [&](const PeakQuantity& q, int) {
      std::vector<double> values;
      const Peak grid_peak = GridPeak(q, grid, &values);
      const HinfNormResult exact = ExactPeak(q);  // certifies the realisation's poles
      Bits out = values;
      out.insert(out.end(), {grid_peak.value, grid_peak.frequency_rad_s, exact.norm,
                             exact.frequency_rad_s, exact.lower_bound, exact.upper_bound,
                             static_cast<double>(exact.iterations)});
      return out;
    });
  }
}

// Every number the loop analyses report, as RobustnessDeterminism's fingerprint takes them.
Bits LoopAnalyses(const StateSpace& loop) {
  Bits out;
  const MarginReport m = StabilityMargins(loop);
  for (const GainMargin& g : m.gain_margins) out.insert(out.end(), {g.value, g.frequency_rad_s});
  for (const PhaseMargin& p : m.phase_margins)
    out.insert(out.end(), {p.value_deg, p.frequency_rad_s, p.delay_margin_s});
  const DiskMarginResult d = DiskMargin(loop, 0.3);
  out.insert(out.end(), {d.alpha, d.frequency_rad_s, d.f0.real(), d.f0.imag(), d.peak});
  const SensitivityReport s = SensitivityPeaks(loop);
  out.insert(out.end(), {s.ms, s.ms_frequency_rad_s, s.mt, s.mt_frequency_rad_s});
  const HinfNormResult h = HinfNorm(loop);
  out.insert(out.end(), {h.norm, h.frequency_rad_s});
  for (const auto& g : FrequencyResponse(loop, LogSpace(1e-2, 1e2, 50)).response) Append(out, g);
  return out;
}

TEST(LoopAnalysisThreads, MarginsDiskMarginsAndNormsOfOneSharedLoopGetTheSerialBitsInEightThreads) {
  // Every thread analyses every loop of one shared catalogue, each from its own first loop.
  ExpectSerialBits(testing::LoopCatalogue, [](const std::vector<StateSpace>& loops, int t) {
    Bits out;
    for (std::size_t k = 0; k < loops.size(); ++k) {
      const Bits one = LoopAnalyses(loops[(k + static_cast<std::size_t>(t)) % loops.size()]);
      out.insert(out.end(), one.begin(), one.end());
    }
    return out;
  });
}

}  // namespace
}  // namespace galata::robustness
