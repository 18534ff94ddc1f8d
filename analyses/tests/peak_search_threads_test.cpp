// The design-route peak search on one PeakQuantity shared by several threads gives the serial
// bits (docs/adr/0006-thread-safety.md): every search builds its own nlopt::opt, and the
// quantity's evaluators keep no per-call state.
#include <gtest/gtest.h>

#include <cstring>
#include <latch>
#include <thread>
#include <vector>

#include "galata/robustness/peak_quantity.hpp"
#include "galata/analyses/peak_search.hpp"

namespace galata {
namespace {

constexpr int kThreads = 8;

// Three lightly damped modes, so that each search refines several seeds.
StateSpace ThreeModes() {
  StateSpace s;
  const double wn[] = {0.7, 3.0, 11.0}, zeta[] = {0.02, 0.005, 0.03};
  s.A = Eigen::MatrixXd::Zero(6, 6);
  s.B = Eigen::MatrixXd::Zero(6, 1);
  s.C = Eigen::MatrixXd::Zero(1, 6);
  s.D = Eigen::MatrixXd::Zero(1, 1);
  for (int k = 0; k < 3; ++k) {
    const int i = 2 * k;
    s.A(i, i + 1) = 1.0;
    s.A(i + 1, i) = -wn[k] * wn[k];
    s.A(i + 1, i + 1) = -2.0 * zeta[k] * wn[k];
    s.B(i + 1, 0) = 1.0;
    s.C(0, i) = wn[k] * wn[k] * (1.0 + 0.3 * k);
  }
  return s;
}

std::vector<double> Bits(const PeakSearchResult& r) {
  std::vector<double> out = {r.grid.value,  r.grid.frequency_rad_s, r.refined.value,
                             r.refined.frequency_rad_s, r.exact.norm, r.exact.frequency_rad_s,
                             r.peak.value, r.peak.frequency_rad_s};
  for (const LocalRefinement& l : r.refinements)
    out.insert(out.end(), {l.frequency_rad_s, l.value, static_cast<double>(l.solve.evaluations)});
  return out;
}

TEST(PeakSearchThreads, EightThreadsSearchingOneSharedQuantityGetTheSerialBits) {
  const StateSpace loop = ThreeModes();
  // Fresh quantities for each run, so that the threads race to certify the poles.
  const std::vector<double> serial = Bits(SearchPeak(robustness::PeakQuantity::Sensitivity(loop)));
  ASSERT_GE(serial.size(), 11u);
  const robustness::PeakQuantity shared = robustness::PeakQuantity::Sensitivity(loop);
  std::vector<std::vector<double>> parallel(kThreads);
  std::latch start(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      start.arrive_and_wait();
      parallel[static_cast<std::size_t>(t)] = Bits(SearchPeak(shared));
    });
  for (std::thread& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t) {
    const std::vector<double>& bits = parallel[static_cast<std::size_t>(t)];
    EXPECT_TRUE(bits.size() == serial.size() &&
                std::memcmp(bits.data(), serial.data(), bits.size() * sizeof(double)) == 0)
        << "thread " << t;
  }
}

}  // namespace
}  // namespace galata
