#include "galata/robustness/hinf_norm.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "galata/robustness/frequency_evaluator.hpp"
#include "galata/robustness/frequency_grid.hpp"
#include "galata/robustness/frequency_response.hpp"
#include "galata/robustness/peak.hpp"
#include "galata/testing/matrix_compare.hpp"
#include "test_systems.hpp"

namespace galata::robustness {
namespace {

using galata::testing::RelativeError;
using testing::FromTransferFunction;
constexpr double kEps = std::numeric_limits<double>::epsilon();

TEST(HinfNorm, FirstOrderLagHasNormOneAtZeroFrequency) {
  const HinfNormResult r = HinfNorm(FromTransferFunction({1.0}, {1.0, 1.0}));
  ASSERT_EQ(r.status, AnalysisStatus::kConverged);
  EXPECT_TRUE(r.is_exact);
  EXPECT_DOUBLE_EQ(r.norm, 1.0);
  EXPECT_EQ(r.frequency_rad_s, 0.0);
  EXPECT_LE(r.upper_bound / r.lower_bound - 1.0, 1.01e-12);
}

TEST(HinfNorm, LightlyDampedResonanceMatchesItsClosedFormPeak) {
  for (double zeta : {0.3, 0.05, 1e-3, 1e-5}) {
    const double wn = 4.0;
    const HinfNormResult r =
        HinfNorm(FromTransferFunction({wn * wn}, {1.0, 2.0 * zeta * wn, wn * wn}));
    ASSERT_EQ(r.status, AnalysisStatus::kConverged);
    const double peak = 1.0 / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta));
    // Evaluating G at its resonance is conditioned like 1/zeta: that, not the tolerance of
    // the iteration, limits the agreement for the sharpest peaks.
    EXPECT_LE(RelativeError(r.norm, peak), std::max(2e-12, 16 * kEps / zeta)) << zeta;
    EXPECT_LE(RelativeError(r.frequency_rad_s, wn * std::sqrt(1.0 - 2.0 * zeta * zeta)), 1e-5)
        << zeta;
  }
}

TEST(HinfNorm, APeakAtInfinityIsTheFeedthrough) {
  // 1 - 1/(s + 2) = (s + 1)/(s + 2): |G| < 1 at every finite frequency, -> 1 as w -> inf.
  const HinfNormResult r = HinfNorm(FromTransferFunction({1.0, 1.0}, {1.0, 2.0}));
  ASSERT_EQ(r.status, AnalysisStatus::kConverged);
  EXPECT_DOUBLE_EQ(r.norm, 1.0);
  EXPECT_TRUE(std::isinf(r.frequency_rad_s));
  EXPECT_FALSE(r.message.empty());
}

TEST(HinfNorm, AnUnstableSystemHasNoFiniteNorm) {
  for (const StateSpace& g : {FromTransferFunction({1.0}, {1.0, -1.0}),
                              FromTransferFunction({1.0}, {1.0, 1.0, 0.0})}) {  // an integrator
    const HinfNormResult r = HinfNorm(g);
    EXPECT_EQ(r.status, AnalysisStatus::kUnstable) << r.message;
    EXPECT_TRUE(std::isinf(r.norm));
    EXPECT_FALSE(r.is_exact);
    EXPECT_FALSE(r.message.empty());
  }
}

TEST(HinfNorm, AnUndampedPairWithinRoundingOfTheAxisIsNotCertifiedEitherWay) {
  // 1/(s^2 + 4): the computed poles are +-2j, but their error bound is not zero, so floating
  // point cannot say on which side of the axis the realisation's poles are.
  const HinfNormResult r = HinfNorm(FromTransferFunction({1.0}, {1.0, 0.0, 4.0}));
  EXPECT_EQ(r.status, AnalysisStatus::kNotCertified) << r.message;
  EXPECT_FALSE(r.is_exact);
  EXPECT_NE(r.message.find("cannot be certified"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("error bound"), std::string::npos) << r.message;
}

TEST(HinfNorm, DiscreteFirstOrderPeaksAtTheEndsOfTheUnitCircle) {
  const double ts = 0.01;
  // 1/(z - a): the peak 1/(1 - |a|) is at z = 1 for a > 0 and at z = -1 (Nyquist) for a < 0.
  const HinfNormResult low = HinfNorm(FromTransferFunction({1.0}, {1.0, -0.5}, ts));
  EXPECT_DOUBLE_EQ(low.norm, 2.0);
  EXPECT_EQ(low.frequency_rad_s, 0.0);
  const HinfNormResult high = HinfNorm(FromTransferFunction({1.0}, {1.0, 0.5}, ts));
  EXPECT_NEAR(high.norm, 2.0, 1e-15);
  EXPECT_NEAR(high.frequency_rad_s, std::numbers::pi / ts, 1e-10);
  EXPECT_EQ(HinfNorm(FromTransferFunction({1.0}, {1.0, -1.0}, ts)).status,
            AnalysisStatus::kUnstable);
}

TEST(HinfNorm, DiscreteResonanceMatchesItsContinuousCounterpartThroughTheBilinearMap) {
  // Tustin's map preserves the H-infinity norm exactly (the unit circle maps onto the axis).
  const double ts = 0.05, a = ts / 2.0, wn = 3.0, zeta = 0.01;
  const StateSpace c = FromTransferFunction({wn * wn}, {1.0, 2.0 * zeta * wn, wn * wn});
  const Eigen::MatrixXd m = Eigen::MatrixXd::Identity(2, 2) - a * c.A;
  StateSpace d;
  d.sample_time_s = ts;
  d.A = m.partialPivLu().solve(Eigen::MatrixXd::Identity(2, 2) + a * c.A);
  d.B = std::sqrt(2.0 * a) * m.partialPivLu().solve(c.B);
  d.C = std::sqrt(2.0 * a) * m.transpose().partialPivLu().solve(c.C.transpose()).transpose();
  d.D = c.D + a * c.C * m.partialPivLu().solve(c.B);
  for (LevelSetMethod method : {LevelSetMethod::kSquaredSiso, LevelSetMethod::kPencil}) {
    HinfNormOptions o;
    o.method = method;
    const HinfNormResult rc = HinfNorm(c, o), rd = HinfNorm(d, o);
    ASSERT_EQ(rd.status, AnalysisStatus::kConverged) << ToString(method);
    EXPECT_LE(RelativeError(rd.norm, rc.norm), 1e-11) << ToString(method);
    EXPECT_LE(RelativeError(rd.frequency_rad_s, 2.0 / ts * std::atan(rc.frequency_rad_s * a)),
              1e-6);
    EXPECT_NE(rd.method.find(method == LevelSetMethod::kPencil ? "symplectic" : "delta"),
              std::string::npos)
        << rd.method;
  }
}

TEST(HinfNorm, AStaticMimoGainHasTheGoldenRatioNorm) {
  StateSpace g;
  g.A.resize(0, 0);
  g.B.resize(0, 2);
  g.C.resize(2, 0);
  g.D.resize(2, 2);
  g.D << 1.0, 1.0, 0.0, 1.0;
  const HinfNormResult r = HinfNorm(g);
  ASSERT_EQ(r.status, AnalysisStatus::kConverged);
  EXPECT_NEAR(r.norm, (1.0 + std::sqrt(5.0)) / 2.0, 1e-15);
}

TEST(HinfNorm, ANonConvergedIterationReportsOnlyItsLowerBound) {
  // Find a seeded system that needs two level-set steps, then allow only one.
  bool found = false;
  for (unsigned seed = 1; seed <= 200 && !found; ++seed) {
    const StateSpace g = testing::RandomStable(12, seed);
    const HinfNormResult full = HinfNorm(g);
    if (full.iterations < 2) continue;
    found = true;
    HinfNormOptions o;
    o.max_iterations = full.iterations - 1;
    const HinfNormResult cut = HinfNorm(g, o);
    EXPECT_EQ(cut.status, AnalysisStatus::kMaxIterations);
    EXPECT_TRUE(std::isnan(cut.norm));
    EXPECT_FALSE(cut.is_exact);
    EXPECT_TRUE(std::isinf(cut.upper_bound));
    EXPECT_LE(cut.lower_bound, full.upper_bound);
  }
  EXPECT_TRUE(found) << "no seeded system needed a second level-set step";
}

TEST(HinfNorm, RejectsToleranceOutsideWhatDoublesCanMeet) {
  const StateSpace g = FromTransferFunction({1.0}, {1.0, 1.0});
  HinfNormOptions o;
  o.relative_tolerance = 0.0;
  EXPECT_THROW(HinfNorm(g, o), std::invalid_argument);
  o.relative_tolerance = 1e-17;
  EXPECT_THROW(HinfNorm(g, o), std::invalid_argument);
  o.relative_tolerance = 1e-9;
  o.max_iterations = 0;
  EXPECT_THROW(HinfNorm(g, o), std::invalid_argument);
}

TEST(HinfNorm, ALooseToleranceIsRefusedRatherThanCalledExact) {
  // At 0.9 the bracket [5.03, 9.55] was reported as exact.
  HinfNormOptions o;
  o.relative_tolerance = 0.9;
  try {
    o.Validate();
    ADD_FAILURE() << "0.9 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("0.001"), std::string::npos) << e.what();
  }
  o.relative_tolerance = kMaxRelativeTolerance;
  const HinfNormResult r = HinfNorm(FromTransferFunction({10.0}, {1.0, 3.0, 3.0, 1.0}), o);
  ASSERT_TRUE(r.is_exact);
  EXPECT_LE(r.upper_bound - r.lower_bound, kMaxRelativeTolerance * r.lower_bound * (1 + 1e-15));
}

TEST(GridPeak, IsALowerBoundThatNoLogarithmicGridLiftsToTheNormOfALag) {
  // 1/(s + 1) attains its norm only at w = 0, which no logarithmic grid contains.
  const StateSpace g = FromTransferFunction({1.0}, {1.0, 1.0});
  const PeakQuantity q = PeakQuantity::SigmaMax(g);
  double previous = 0.0;
  for (double low : {1e-1, 1e-2, 1e-3, 1e-4}) {
    FrequencyGridOptions o;
    o.low_rad_s = low;
    o.high_rad_s = 1e2;
    const Peak p = GridPeak(q, MakeFrequencyGrid(g, o));
    EXPECT_FALSE(p.is_exact());
    EXPECT_EQ(p.bound, PeakBound::kLowerBound);
    EXPECT_LT(p.value, 1.0);
    EXPECT_GT(p.value, previous);  // climbs towards the norm from below
    previous = p.value;
  }
  const Peak exact = PeakFromExact(HinfNorm(g));
  EXPECT_TRUE(exact.is_exact());
  EXPECT_EQ(exact.bound, PeakBound::kExact);
  EXPECT_EQ(exact.value, 1.0);
}

TEST(FrequencyGrid, PacksPointsAroundALightlyDampedMode) {
  const StateSpace g = testing::ModalSystem({1.0, 50.0}, {0.5, 1e-4}, 2);
  const FrequencyGrid grid = MakeFrequencyGrid(g);
  EXPECT_EQ(grid.lightly_damped_modes, 1);
  int within = 0;
  for (double w : grid.frequency_rad_s)
    if (std::abs(w / 50.0 - 1.0) <= 4e-4) ++within;
  EXPECT_GE(within, 10);  // a log grid of 40 points per decade would put none there
  EXPECT_LE(grid.band_low_rad_s, 0.1);
  EXPECT_GE(grid.band_high_rad_s, 500.0);
  EXPECT_TRUE(std::is_sorted(grid.frequency_rad_s.begin(), grid.frequency_rad_s.end()));
}

}  // namespace
}  // namespace galata::robustness
