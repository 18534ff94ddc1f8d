#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "galata/robustness/frequency_evaluator.hpp"
#include "galata/robustness/frequency_grid.hpp"
#include "galata/robustness/frequency_response.hpp"
#include "galata/robustness/hinf_norm.hpp"
#include "galata/robustness/level_set.hpp"
#include "galata/robustness/margins.hpp"
#include "galata/robustness/peak.hpp"
#include "galata/testing/matrix_compare.hpp"
#include "test_systems.hpp"

// Properties over catalogues of loops and seeded random systems: the eigenvalue routes must
// agree with each other and must never be beaten by a dense scan.
namespace galata::robustness {
namespace {

using galata::testing::RelativeError;
using testing::Complex;
using testing::LoopCatalogue;
using testing::RandomSystems;

// The eigenvalue methods must find every crossover a dense scan brackets by a sign change.
TEST(Margins, ADenseScanFindsNoCrossoverTheReportMisses) {
  for (const StateSpace& loop : LoopCatalogue()) {
    const MarginReport r = StabilityMargins(loop);
    const FrequencyEvaluator l(loop);
    const std::vector<double> w = LogSpace(1e-3, 1e3, 20001);
    auto matched = [](double lo, double hi, const std::vector<double>& found) {
      for (double f : found)
        if (f >= lo * (1 - 1e-9) && f <= hi * (1 + 1e-9)) return true;
      return false;
    };
    std::vector<double> gain_w, phase_w;
    for (const PhaseMargin& pm : r.phase_margins) gain_w.push_back(pm.frequency_rad_s);
    for (const GainMargin& gm : r.gain_margins) phase_w.push_back(gm.frequency_rad_s);
    Complex prev = l.Evaluate(w[0])(0, 0);
    for (std::size_t i = 1; i < w.size(); ++i) {
      const Complex v = l.Evaluate(w[i])(0, 0);
      if ((std::abs(v) > 1.0) != (std::abs(prev) > 1.0)) {
        EXPECT_TRUE(matched(w[i - 1], w[i], gain_w)) << "gain crossover in " << w[i - 1];
      }
      if ((v.imag() > 0.0) != (prev.imag() > 0.0) && v.real() < 0.0 && prev.real() < 0.0) {
        EXPECT_TRUE(matched(w[i - 1], w[i], phase_w)) << "phase crossover in " << w[i - 1];
      }
      prev = v;
    }
  }
}

TEST(Margins, SquaredAndPencilRoutesFindTheSameCrossovers) {
  for (const StateSpace& loop : LoopCatalogue()) {
    const MarginReport a = StabilityMargins(loop, {LevelSetMethod::kSquaredSiso});
    const MarginReport b = StabilityMargins(loop, {LevelSetMethod::kPencil});
    ASSERT_EQ(a.gain_margins.size(), b.gain_margins.size());
    ASSERT_EQ(a.phase_margins.size(), b.phase_margins.size());
    for (std::size_t i = 0; i < a.gain_margins.size(); ++i)
      if (std::isfinite(a.gain_margins[i].frequency_rad_s)) {
        EXPECT_NEAR(a.gain_margins[i].frequency_rad_s, b.gain_margins[i].frequency_rad_s,
                    1e-12 * std::max(1.0, a.gain_margins[i].frequency_rad_s));
      } else {
        EXPECT_TRUE(std::isinf(b.gain_margins[i].frequency_rad_s));
      }
    for (std::size_t i = 0; i < a.phase_margins.size(); ++i)
      EXPECT_LE(
          RelativeError(a.phase_margins[i].frequency_rad_s, b.phase_margins[i].frequency_rad_s),
          1e-12);
  }
}

TEST(HinfNorm, NoGridPointExceedsTheNormAndTheNormIsAttained) {
  for (const StateSpace& g : RandomSystems()) {
    const HinfNormResult r = HinfNorm(g);
    ASSERT_EQ(r.status, AnalysisStatus::kConverged);
    const PeakQuantity q = PeakQuantity::SigmaMax(g);
    const FrequencyGrid grid = MakeFrequencyGrid(g);
    const Peak coarse = GridPeak(q, grid);
    EXPECT_LE(coarse.value, r.upper_bound);
    for (double w : LogSpace(1e-3, 1e3, 4001)) EXPECT_LE(q.Evaluate(w), r.upper_bound) << w;
    EXPECT_DOUBLE_EQ(q.Evaluate(r.frequency_rad_s), r.norm);  // a value actually taken
    EXPECT_LE(r.upper_bound / r.lower_bound - 1.0, 1.01e-12);
  }
}

TEST(HinfNorm, SquaredAndPencilRoutesAgreeForSiso) {
  for (const StateSpace& g : RandomSystems()) {
    if (g.num_inputs() != 1 || g.num_outputs() != 1) continue;
    HinfNormOptions squared, pencil;
    squared.method = LevelSetMethod::kSquaredSiso;
    pencil.method = LevelSetMethod::kPencil;
    const HinfNormResult a = HinfNorm(g, squared), b = HinfNorm(g, pencil);
    EXPECT_LE(RelativeError(a.norm, b.norm), 2e-12);
  }
}

TEST(HinfNorm, HamiltonianMatrixAndPencilRoutesAgreeForMimo) {
  int mimo = 0;
  for (StateSpace g : RandomSystems()) {
    if (g.num_inputs() == 1 && g.num_outputs() == 1) continue;
    ++mimo;
    for (double d : {0.0, 0.05}) {
      g.D.setConstant(d);
      HinfNormOptions pencil;
      pencil.method = LevelSetMethod::kPencil;
      const HinfNormResult a = HinfNorm(g), b = HinfNorm(g, pencil);
      ASSERT_TRUE(a.ok() && b.ok());
      EXPECT_EQ(a.method, "level_set/hamiltonian_matrix_eig");
      EXPECT_EQ(b.method, "level_set/hamiltonian_pencil_qz");
      EXPECT_LE(RelativeError(a.norm, b.norm), 2e-12);
    }
  }
  EXPECT_GE(mimo, 3);
}

TEST(LevelSet, TheSquaredAndPencilRoutesFindTheSameCrossings) {
  for (double ts : {0.0, 0.02}) {
    for (unsigned seed = 11; seed <= 15; ++seed) {
      StateSpace g = testing::RandomStable(9, seed);
      if (ts > 0.0) {
        g.A = Eigen::MatrixXd::Identity(9, 9) + ts * g.A;
        g.sample_time_s = ts;
      }
      const FrequencyEvaluator e(g);
      const double gamma = 0.3 * std::abs(e.Evaluate(0.0)(0, 0));
      CrossingOptions squared, pencil;
      squared.method = LevelSetMethod::kSquaredSiso;
      pencil.method = LevelSetMethod::kPencil;
      const Crossings a = SingularValueCrossings(e, gamma, squared);
      const Crossings b = SingularValueCrossings(e, gamma, pencil);
      ASSERT_EQ(a.frequency_rad_s.size(), b.frequency_rad_s.size()) << seed;
      for (std::size_t i = 0; i < a.frequency_rad_s.size(); ++i)
        EXPECT_LE(RelativeError(a.frequency_rad_s[i], b.frequency_rad_s[i]), 1e-12);
      const Crossings pa = RealAxisCrossings(e, squared), pb = RealAxisCrossings(e, pencil);
      ASSERT_EQ(pa.frequency_rad_s.size(), pb.frequency_rad_s.size()) << seed;
      for (std::size_t i = 0; i < pa.frequency_rad_s.size(); ++i)
        EXPECT_NEAR(pa.frequency_rad_s[i], pb.frequency_rad_s[i],
                    1e-12 * std::max(1.0, pa.frequency_rad_s[i]));
    }
  }
}

}  // namespace
}  // namespace galata::robustness
