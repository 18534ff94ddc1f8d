// The generators against the definitions they transcribe: the dimensions of BB01AD's and
// BB02AD's tables, the closed-form solutions substituted into their equations, and the
// parameters the definitions exclude.
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "galata/riccati/residual.hpp"
#include "galata/riccati_collections/carex.hpp"
#include "galata/riccati_collections/darex.hpp"

namespace galata::riccati {
namespace {

RiccatiResidual ExtendedResidual(const BenchmarkExample& e, const Eigen::MatrixXd& X) {
  return e.collection == Collection::kCarex
             ? CareResidual(e.A, e.B, e.Q, e.R, e.S, Eigen::MatrixXd(), X,
                            ResidualPrecision::kExtended)
             : DareResidual(e.A, e.B, e.Q, e.R, e.S, Eigen::MatrixXd(), X,
                            ResidualPrecision::kExtended);
}

TEST(CarexDefinition, ExamplesHaveTheDimensionsOfBb01ad) {
  // BB01AD: NDEF and MDEF (default sizes; 3.1: n = 2l - 1, m = l; 4.3: n = 2l; 4.4: n = 2l - 1).
  const int n[] = {2, 2, 4, 8, 9, 30, 2, 2, 2, 2, 2, 3, 4, 4, 55, 39, 64, 21, 100, 60, 421};
  const int m[] = {1, 1, 2, 2, 3, 3, 1, 2, 1, 2, 1, 3, 1, 1, 2, 20, 64, 1, 1, 2, 211};
  const std::vector<BenchmarkExample> all = CarexDefaults();
  ASSERT_EQ(all.size(), 21u);
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i].n(), n[i]) << all[i].label;
    EXPECT_EQ(all[i].m(), m[i]) << all[i].label;
    EXPECT_EQ(all[i].Q.rows(), n[i]) << all[i].label;
    EXPECT_EQ(all[i].R.rows(), m[i]) << all[i].label;
    EXPECT_TRUE(all[i].default_parameters) << all[i].label;
  }
}

TEST(DarexDefinition, ExamplesHaveTheDimensionsOfBb02ad) {
  const int n[] = {2, 2, 2, 3, 4, 4, 4, 5, 6, 9, 11, 13, 26, 2, 2, 2, 3, 4, 100};
  const int m[] = {1, 2, 1, 2, 2, 2, 4, 2, 2, 3, 2, 2, 6, 1, 2, 1, 3, 1, 1};
  const std::vector<BenchmarkExample> all = DarexDefaults();
  ASSERT_EQ(all.size(), 19u);
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i].n(), n[i]) << all[i].label;
    EXPECT_EQ(all[i].m(), m[i]) << all[i].label;
  }
}

TEST(CarexDefinition, ClosedFormSolutionsSatisfyTheirEquations) {
  int checked = 0;
  for (const BenchmarkExample& e : CarexValidationSet()) {
    if (!e.exact_solution) continue;
    ++checked;
    EXPECT_LE(ExtendedResidual(e, *e.exact_solution).normalized, 1e-15) << e.label;
  }
  EXPECT_GE(checked, 16);  // 1.1, 1.2, 2.1, 2.3-2.6, 3.2 at their defaults and extremes
}

TEST(DarexDefinition, ClosedFormSolutionsSatisfyTheirEquations) {
  int checked = 0;
  for (const BenchmarkExample& e : DarexValidationSet()) {
    if (!e.exact_solution) continue;
    ++checked;
    EXPECT_LE(ExtendedResidual(e, *e.exact_solution).normalized, 1e-15) << e.label;
  }
  EXPECT_GE(checked, 18);
}

TEST(DarexDefinition, Example14SlicotSolutionLeavesAResidualOfMinusNinePointNine) {
  // BB02AD's X = diag(1e5, 1e3, 0): the (3,3) entry of the residual is 0.01^2 * 1e3 - 0 - 10.
  const BenchmarkExample e = MakeDarex(1, 4);
  Eigen::MatrixXd slicot = *e.exact_solution;
  slicot(2, 2) = 0.0;
  const RiccatiResidual wrong = DareResidual(e.A, e.B, e.Q, e.R, e.S, Eigen::MatrixXd(), slicot);
  EXPECT_NEAR(wrong.residual(2, 2), -9.9, 1e-12);
  EXPECT_NEAR(wrong.residual.norm(), 9.9, 1e-12);
  const RiccatiResidual right =
      DareResidual(e.A, e.B, e.Q, e.R, e.S, Eigen::MatrixXd(), *e.exact_solution);
  EXPECT_LT(right.residual.norm(), 1e-12);
  EXPECT_DOUBLE_EQ((*e.exact_solution)(2, 2), -9.9);
}

TEST(CarexDefinition, HeatFlowLoadAndObservationIntegrateTheHatFunctions) {
  // The hat functions sum to one on [1/(n+1), n/(n+1)], so over [0.2, 0.3] their integrals
  // sum to 0.1; C holds them directly (times c = 1), B after the mass matrix.
  for (int n : {20, 50, 100}) {
    const BenchmarkExample e = MakeCarex(4, 2, {{}, n});
    EXPECT_NEAR(e.C.sum(), 0.1, 1e-14) << n;
    EXPECT_GT(e.B.cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(CarexDefinition, InvalidParametersAreRejected) {
  EXPECT_THROW(MakeCarex(5, 1), std::invalid_argument);
  EXPECT_THROW(MakeCarex(1, 7), std::invalid_argument);
  EXPECT_THROW(MakeCarex(1, 1, {{1.0}, 0}), std::invalid_argument);
  EXPECT_THROW(MakeCarex(2, 3, {{0.0}, 0}), std::invalid_argument);  // BB01AD: division by zero
  EXPECT_THROW(MakeCarex(2, 6, {{1.0, 2.0}, 0}), std::invalid_argument);
  EXPECT_THROW(MakeCarex(2, 1, {{std::nan("")}, 0}), std::invalid_argument);
  EXPECT_THROW(MakeCarex(3, 2, {{}, 2}), std::invalid_argument);
  EXPECT_THROW(MakeCarex(4, 4, {{}, 100}), std::invalid_argument);
  EXPECT_THROW(MakeCarex(2, 9, {{}, 3}), std::invalid_argument);
}

TEST(DarexDefinition, InvalidParametersAreRejected) {
  EXPECT_THROW(MakeDarex(3, 1), std::invalid_argument);
  EXPECT_THROW(MakeDarex(1, 14), std::invalid_argument);
  EXPECT_THROW(MakeDarex(2, 2, {{0.0}, 0}), std::invalid_argument);
  EXPECT_THROW(MakeDarex(2, 5, {{1e8}, 0}), std::invalid_argument);
  EXPECT_THROW(MakeDarex(4, 1, {{}, 1}), std::invalid_argument);
}

TEST(RiccatiCollections, ValidationSetIdentifiersAreUnique) {
  std::set<std::string> seen;
  for (const auto& set : {CarexValidationSet(), DarexValidationSet()})
    for (const BenchmarkExample& e : set) EXPECT_TRUE(seen.insert(e.Identifier()).second) << e.label;
  EXPECT_EQ(MakeCarex(2, 1).Identifier(), "CAREX_2_1_epsilon_1e_06_default");
}

}  // namespace
}  // namespace galata::riccati
