#include "galata/robustness/level_set.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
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

// The Hamiltonian matrix (u eliminated) and the extended pencil are two realisations of the
// same condition det(gamma^2 I - G(jw)^H G(jw)) = 0: they must find the same crossings. The
// feedthrough is scaled to sigma_max(D) / gamma = 0, 0.3, 0.6 (matrix) and 0.9 (beyond the
// matrix route's bound of 1/sqrt(2): the pencil is kept).
TEST(LevelSet, TheHamiltonianMatrixAndPencilFindTheSameMimoCrossings) {
  for (unsigned seed = 21; seed <= 25; ++seed) {
    for (double ratio : {0.0, 0.3, 0.6, 0.9}) {
      StateSpace g = testing::RandomStable(12, seed, 3, 4);
      const double gamma = 0.5 * testing::SingularValues(FrequencyEvaluator(g).Evaluate(0.0))(0);
      if (ratio > 0.0) {
        std::mt19937 gen(seed);
        std::normal_distribution<double> normal(0.0, 1.0);
        for (int i = 0; i < g.D.size(); ++i) g.D.data()[i] = normal(gen);
        g.D *= ratio * gamma / testing::SingularValues(g.D.cast<std::complex<double>>())(0);
      }
      const FrequencyEvaluator e(g);
      CrossingOptions pencil;
      pencil.method = LevelSetMethod::kPencil;
      const Crossings a = SingularValueCrossings(e, gamma), b = SingularValueCrossings(e, gamma, pencil);
      ASSERT_EQ(a.status, AnalysisStatus::kConverged);
      ASSERT_EQ(b.status, AnalysisStatus::kConverged);
      EXPECT_EQ(a.method, ratio < 0.8 ? "hamiltonian_matrix_eig" : "hamiltonian_pencil_qz");
      if (ratio < 0.8) EXPECT_EQ(a.eigenproblem_size, 24);  // 2n, against the pencil's 2n + m
      EXPECT_GT(b.eigenproblem_size, 24);
      EXPECT_EQ(b.method, "hamiltonian_pencil_qz");
      ASSERT_EQ(a.frequency_rad_s.size(), b.frequency_rad_s.size()) << seed << " " << ratio;
      ASSERT_FALSE(a.frequency_rad_s.empty());
      for (std::size_t i = 0; i < a.frequency_rad_s.size(); ++i) {
        EXPECT_LE(RelativeError(a.frequency_rad_s[i], b.frequency_rad_s[i]), 1e-9) << seed;
        const Eigen::VectorXd s = testing::SingularValues(e.Evaluate(a.frequency_rad_s[i]));
        EXPECT_LE((s.array() - gamma).abs().minCoeff(), 1e-8 * gamma) << seed << " " << ratio;
      }
    }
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
