#include "galata/robustness/level_set.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "galata/robustness/frequency_evaluator.hpp"
#include "galata/testing/matrix_compare.hpp"
#include "test_systems.hpp"

namespace galata::robustness {
namespace {

using galata::testing::RelativeError;

TEST(LevelSet, EverySisoCrossingLiesOnTheLevel) {
  for (double ts : {0.0, 0.02}) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      StateSpace g = testing::RandomStable(9, seed);
      if (ts > 0.0) {  // a stable discrete system with the same structure
        g.A = Eigen::MatrixXd::Identity(9, 9) + ts * g.A;
        g.sample_time_s = ts;
      }
      const FrequencyEvaluator e(g);
      const double gamma = 0.5 * std::abs(e.Evaluate(0.0)(0, 0)) + 0.1;
      const Crossings c = SingularValueCrossings(e, gamma);
      ASSERT_EQ(c.status, AnalysisStatus::kConverged);
      for (double w : c.frequency_rad_s)
        EXPECT_LE(RelativeError(std::abs(e.Evaluate(w)(0, 0)), gamma), 1e-12) << w;
      const Crossings p = RealAxisCrossings(e);
      for (double w : p.frequency_rad_s) {
        const auto v = e.Evaluate(w)(0, 0);
        EXPECT_LE(std::abs(v.imag()), 1e-12 * std::abs(v)) << w;
      }
    }
  }
}

TEST(LevelSet, EveryMimoCrossingHasASingularValueOnTheLevel) {
  const StateSpace g = testing::RandomStable(8, 4, 2, 3);
  const FrequencyEvaluator e(g);
  const Eigen::VectorXd s0 = testing::SingularValues(e.Evaluate(0.0));
  const double gamma = 0.5 * s0(0);
  const Crossings c = SingularValueCrossings(e, gamma);
  ASSERT_FALSE(c.frequency_rad_s.empty());
  EXPECT_NE(c.method.find("hamiltonian"), std::string::npos);
  for (double w : c.frequency_rad_s) {
    const Eigen::VectorXd s = testing::SingularValues(e.Evaluate(w));
    EXPECT_LE((s.array() - gamma).abs().minCoeff(), 1e-8 * gamma) << w;
  }
}

TEST(LevelSet, RejectsALevelThatIsNotPositiveAndTheSquaredRouteForMimo) {
  const FrequencyEvaluator siso(testing::RandomStable(4, 1));
  EXPECT_THROW(SingularValueCrossings(siso, 0.0), std::invalid_argument);
  EXPECT_THROW(SingularValueCrossings(siso, std::nan("")), std::invalid_argument);
  const FrequencyEvaluator mimo(testing::RandomStable(4, 1, 2, 2));
  CrossingOptions squared;
  squared.method = LevelSetMethod::kSquaredSiso;
  EXPECT_THROW(SingularValueCrossings(mimo, 1.0, squared), std::invalid_argument);
  EXPECT_THROW(RealAxisCrossings(mimo), std::invalid_argument);
}

}  // namespace
}  // namespace galata::robustness
