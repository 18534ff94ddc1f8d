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
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_NEAR((*r.solution)(2, 2), -9.9, 1e-12);
  EXPECT_NEAR((*r.solution)(0, 0), 1e5, 1e-9);
  EXPECT_NEAR((*r.solution)(1, 1), 1e3, 1e-11);
}

TEST(DarexValidation, Example25MarginIsSqrtFiveOverTau) {
  // Measured where the pencil QZ resolves it; the expectation for tau = 1e10 (margin 2.2e-10,
  // below the sqrt(eps) spread of the pencil's eigenvalue pair at z = 1) rests on it.
  for (double tau : {1e4, 1e6, 1e8}) {
    const BenchmarkRun run = RunBenchmarkExample(MakeDarex(2, 5, {{tau, 1.0, 1.0, 0.25}, 0}));
    ASSERT_TRUE(run.result.solved()) << tau;
    EXPECT_NEAR(run.result.stability_margin * tau / std::sqrt(5.0), 1.0, 1e-3) << tau;
  }
  // The doubling never separates that pair, and its closed loop (verified by the solver's
  // residual and eigenvalues) has the margin of the closed form at every tau, 1e10 included.
  RiccatiOptions doubling;
  doubling.method = RiccatiMethod::kDoubling;
  for (double tau : {1e4, 1e8, 1e10}) {
    const BenchmarkRun run =
        RunBenchmarkExample(MakeDarex(2, 5, {{tau, 1.0, 1.0, 0.25}, 0}), doubling);
    ASSERT_TRUE(run.result.solved()) << tau << ": " << run.result.message;
    EXPECT_LE(run.result.normalized_residual, 1e-13) << tau;
    EXPECT_NEAR(run.result.stability_margin * tau / std::sqrt(5.0), 1.0, 1e-3) << tau;
  }
}

}  // namespace
}  // namespace galata::riccati
