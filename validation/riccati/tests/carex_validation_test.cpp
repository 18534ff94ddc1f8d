// CAREX (Abels & Benner, SLICOT Working Note 1999-14): every example, at its default and extreme
// parameters and several sizes, through every route; then the measured facts the expectations
// of the hard examples rest on.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "galata/riccati/care.hpp"
#include "galata/riccati/residual.hpp"
#include "galata/riccati_collections/benchmark_report.hpp"
#include "galata/riccati_collections/carex.hpp"
#include "validation_support.hpp"

namespace galata::riccati {
namespace {

using testing::Instance;

class CarexValidation : public ::testing::TestWithParam<Instance> {};

TEST_P(CarexValidation, SolvesOrRefusesAsTheMathematicsRequires) { testing::CheckInstance(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Carex, CarexValidation,
                         ::testing::ValuesIn(testing::Instances(Collection::kCarex)),
                         testing::InstanceName);

TEST(CarexValidationRoutes, HamiltonianSchurAndPencilQzAgreeWithinTheirForwardErrors) {
  for (const BenchmarkExample& e : CarexValidationSet()) {
    if (e.n() > 200) continue;  // 4.4 is compared in the parameterised suite's error checks
    testing::CheckRoutesAgree(e, RiccatiMethod::kHamiltonianSchur, RiccatiMethod::kExtendedPencil);
  }
}

TEST(CarexValidationRoutes, DoublingAndHamiltonianSchurAgreeWithinTheirForwardErrors) {
  for (const BenchmarkExample& e : CarexValidationSet()) {
    if (e.n() > 200) continue;  // as above
    testing::CheckRoutesAgree(e, RiccatiMethod::kDoubling, RiccatiMethod::kHamiltonianSchur);
  }
}

TEST(CarexValidation, Example22ResidualIsAtTheFloorOfDoublePrecision) {
  // R = [1+e 1; 1 1] with e = 1e-8 has condition 4e8. Evaluated in double the residual of any
  // X near the solution is rounding (about 1e-9); in long double it is resolved. Moving X by
  // half a unit in the last place in random directions shows what the best double-precision
  // X can reach: our X is no worse than the median of such neighbours.
  const BenchmarkExample e = MakeCarex(2, 2);
  const RiccatiResult r = SolveCare(e.A, e.B, e.Q, e.R);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.residual_precision, ResidualPrecision::kExtended);
  const Eigen::MatrixXd& X = *r.solution;
  std::mt19937 gen(2202);
  std::uniform_int_distribution<int> sign(0, 1);
  std::vector<double> neighbours;
  for (int trial = 0; trial < 64; ++trial) {
    Eigen::MatrixXd Y = X;
    for (int j = 0; j < 2; ++j)
      for (int i = j; i < 2; ++i) {
        const double step = (sign(gen) ? 1.0 : -1.0) * 1.1102230246251565e-16 * std::abs(X(i, j));
        Y(i, j) = Y(j, i) = X(i, j) + step;
      }
    neighbours.push_back(
        CareResidual(e.A, e.B, e.Q, e.R, e.S, Eigen::MatrixXd(), Y, ResidualPrecision::kExtended)
            .normalized);
  }
  std::sort(neighbours.begin(), neighbours.end());
  EXPECT_LE(r.residual, neighbours[neighbours.size() / 2]);
  EXPECT_GT(neighbours.front(), 1e-14);  // the floor: no neighbour reaches 1e-14
  // The double-precision evaluation cannot see this residual at all.
  EXPECT_GT(r.normalized_residual_double, 100.0 * r.residual);
}

TEST(CarexValidation, Example28MarginIsHalfEpsilonSquared) {
  // Measured where it is resolvable; the expectation for epsilon = 1e-8 (margin 5e-17, below
  // the rounding of eigenvalues of modulus 1) rests on it.
  for (double eps : {1e-2, 1e-3, 1e-4, 1e-5}) {
    const BenchmarkRun run = RunBenchmarkExample(MakeCarex(2, 8, {{eps}, 0}));
    ASSERT_TRUE(run.result.ok()) << eps;
    EXPECT_NEAR(run.result.stability_margin / (eps * eps / 2.0), 1.0, 1e-3) << eps;
  }
}

TEST(CarexValidation, Example41ConditionGrowsGeometricallyWithTheChainLength) {
  // The expectation for n >= 30 (beyond double precision; the validation set holds n = 60)
  // rests on this growth: the condition estimate multiplies by more than 3 per added
  // integrator, and at the measured rate it is within a factor of 4 of 1/eps at n = 30 and
  // beyond 1/eps from n = 31.
  std::vector<double> kappa;
  const std::vector<int> sizes = {13, 17, 21, 25, 28};
  for (int n : sizes) {
    const BenchmarkRun run = RunBenchmarkExample(MakeCarex(4, 1, {{}, n}));
    ASSERT_TRUE(run.result.ok()) << n;
    kappa.push_back(run.result.condition_estimate);
  }
  for (std::size_t i = 1; i < kappa.size(); ++i)
    EXPECT_GT(std::pow(kappa[i] / kappa[i - 1], 1.0 / (sizes[i] - sizes[i - 1])), 3.0) << sizes[i];
  const double growth = std::pow(kappa.back() / kappa.front(), 1.0 / (sizes.back() - sizes.front()));
  const double inverse_eps = 1.0 / 2.220446049250313e-16;
  EXPECT_GT(kappa.back() * std::pow(growth, 30 - 28), inverse_eps / 4.0);
  EXPECT_GT(kappa.back() * std::pow(growth, 31 - 28), inverse_eps);
}

}  // namespace
}  // namespace galata::riccati
