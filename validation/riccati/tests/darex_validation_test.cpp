// DAREX (Abels & Benner, SLICOT Working Note 1999-16): every example, at its default and extreme
// parameters and several sizes, through every route; the corrected DAREX 1.4; and the measured
// facts behind the expectations of the hard examples.
#include <cmath>

#include <gtest/gtest.h>

#include "galata/riccati/dare.hpp"
#include "galata/riccati_collections/benchmark_report.hpp"
#include "galata/riccati_collections/darex.hpp"
#include "validation_support.hpp"

namespace galata::riccati {
namespace {

using testing::Instance;

class DarexValidation : public ::testing::TestWithParam<Instance> {};

TEST_P(DarexValidation, SolvesOrRefusesAsTheMathematicsRequires) { testing::CheckInstance(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Darex, DarexValidation,
                         ::testing::ValuesIn(testing::Instances(Collection::kDarex)),
                         testing::InstanceName);

TEST(DarexValidationRoutes, CayleySchurAndPencilQzAgreeWithinTheirForwardErrors) {
  for (const BenchmarkExample& e : DarexValidationSet())
    testing::CheckRoutesAgree(e, RiccatiMethod::kCayleySchur, RiccatiMethod::kExtendedPencil);
}

TEST(DarexValidationRoutes, DoublingAndPencilQzAgreeWithinTheirForwardErrors) {
  for (const BenchmarkExample& e : DarexValidationSet())
    testing::CheckRoutesAgree(e, RiccatiMethod::kDoubling, RiccatiMethod::kExtendedPencil);
}

TEST(DarexValidation, Example14IsSolvedWithTheCorrectedEntry) {
  // R singular, Q indefinite: the stabilising X has X(3,3) = -9.9 (BB02AD states 0).
  const BenchmarkExample e = MakeDarex(1, 4);
  const RiccatiResult r = SolveDare(e.A, e.B, e.Q, e.R);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR((*r.solution)(2, 2), -9.9, 1e-12);
  EXPECT_NEAR((*r.solution)(0, 0), 1e5, 1e-9);
  EXPECT_NEAR((*r.solution)(1, 1), 1e3, 1e-11);
}

// DAREX 2.5 with D = K = 1, r = 1/4: G(z) = beta / ((z - alpha) z^3), alpha = 1 - 1/tau,
// beta = 1/tau, and the closed-loop poles other than 0 are the stable roots of the return
// difference r + G(1/z) G(z) = 0, i.e. z + 1/z = 2 + 5 / (tau (tau - 1)). The margin d = 1 - z
// solves d^2 / (1 - d) = c with c = 5 / (tau (tau - 1)): d = 2c / (c + sqrt(c^2 + 4c)), which is
// sqrt(5)/tau (1 - (sqrt(5) - 1) / (2 tau) + O(1/tau^2)).
double Example25Margin(double tau) {
  const double c = 5.0 / (tau * (tau - 1.0));
  return 2.0 * c / (c + std::sqrt(c * c + 4.0 * c));
}

TEST(DarexValidation, Example25MarginIsSqrtFiveOverTau) {
  for (double tau : {1e4, 1e6, 1e8, 1e10})
    EXPECT_NEAR(Example25Margin(tau) * tau / std::sqrt(5.0), 1.0, 0.62 / tau) << tau;
  // Where the pencil QZ resolves it (tau <= 1e8; at tau >= 1e9 the margin is below the sqrt(eps)
  // spread of the pencil's nearly defective pair at z = 1 and the example expects a refusal).
  // The tolerances are 5 times the largest error measured (docs/adr/0003-riccati-routes.md).
  for (double tau : {1e4, 1e6, 1e8}) {
    const BenchmarkRun run = RunBenchmarkExample(MakeDarex(2, 5, {{tau, 1.0, 1.0, 0.25}, 0}));
    ASSERT_TRUE(run.result.ok()) << tau;
    EXPECT_NEAR(run.result.stability_margin / Example25Margin(tau), 1.0, 1e-9) << tau;
  }
  // The doubling never separates that pair, and its closed loop (verified by the solver's
  // residual and eigenvalues) has the margin of the closed form at every tau, 1e10 included.
  RiccatiOptions doubling;
  doubling.method = RiccatiMethod::kDoubling;
  for (double tau : {1e4, 1e8, 1e10}) {
    const BenchmarkRun run =
        RunBenchmarkExample(MakeDarex(2, 5, {{tau, 1.0, 1.0, 0.25}, 0}), doubling);
    ASSERT_TRUE(run.result.ok()) << tau << ": " << run.result.message;
    EXPECT_LE(run.result.residual, 1e-13) << tau;
    EXPECT_NEAR(run.result.stability_margin / Example25Margin(tau), 1.0, 5e-8) << tau;
  }
}

}  // namespace
}  // namespace galata::riccati
