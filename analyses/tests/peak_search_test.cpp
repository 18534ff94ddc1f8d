#include "galata/analyses/peak_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "galata/robustness/disk_margin.hpp"
#include "galata/robustness/peak_quantity.hpp"
#include "galata/testing/matrix_compare.hpp"

namespace galata {
namespace {

using galata::testing::RelativeError;
using robustness::AnalysisStatus;
using robustness::PeakQuantity;

// k / (s^2 + 2 zeta w s + w^2) times w^2, in companion form.
StateSpace Resonance(double wn, double zeta) {
  StateSpace s;
  s.A.resize(2, 2);
  s.A << 0.0, 1.0, -wn * wn, -2.0 * zeta * wn;
  s.B = Eigen::MatrixXd::Zero(2, 1);
  s.B(1, 0) = 1.0;
  s.C = Eigen::MatrixXd::Zero(1, 2);
  s.C(0, 0) = wn * wn;
  s.D = Eigen::MatrixXd::Zero(1, 1);
  return s;
}

StateSpace Lag(double num0, double num1, double den0) {  // (num1 s + num0)/(s + den0)
  StateSpace s;
  s.A = Eigen::MatrixXd::Constant(1, 1, -den0);
  s.B = Eigen::MatrixXd::Ones(1, 1);
  s.C = Eigen::MatrixXd::Constant(1, 1, num0 - num1 * den0);
  s.D = Eigen::MatrixXd::Constant(1, 1, num1);
  return s;
}

StateSpace TutorialLoop() {  // 25 / (s^3 + 10 s^2 + 10 s + 10)
  StateSpace s;
  s.A.resize(3, 3);
  s.A << 0, 1, 0, 0, 0, 1, -10, -10, -10;
  s.B = Eigen::MatrixXd::Zero(3, 1);
  s.B(2, 0) = 1.0;
  s.C = Eigen::MatrixXd::Zero(1, 3);
  s.C(0, 0) = 25.0;
  s.D = Eigen::MatrixXd::Zero(1, 1);
  return s;
}

TEST(PeakSearch, GridNeverExceedsRefinedNeverExceedsExact) {
  const StateSpace loop = TutorialLoop();
  for (const PeakQuantity& q :
       {PeakQuantity::SigmaMax(Resonance(3.0, 0.02)), PeakQuantity::Sensitivity(loop),
        PeakQuantity::ComplementarySensitivity(loop), PeakQuantity::DiskMargin(loop, 0.0),
        PeakQuantity::DiskMargin(loop, 0.7)}) {
    const PeakSearchResult r = SearchPeak(q);
    ASSERT_EQ(r.exact.status, AnalysisStatus::kConverged) << ToString(q.kind());
    EXPECT_LE(r.grid.value, r.refined.value) << ToString(q.kind());
    EXPECT_LE(r.refined.value, r.exact.upper_bound) << ToString(q.kind());
    EXPECT_LE(r.refined.value, r.peak.value * (1.0 + 1e-12));
    EXPECT_FALSE(r.grid.is_exact());
    EXPECT_FALSE(r.refined.is_exact());
    EXPECT_EQ(r.refined.bound, robustness::PeakBound::kLowerBound);
    EXPECT_TRUE(r.peak.is_exact());
    EXPECT_EQ(r.peak.bound, robustness::PeakBound::kExact);
    EXPECT_GT(r.grid.evaluations, 0);
    EXPECT_GT(r.refined.evaluations, r.grid.evaluations);
  }
}

TEST(PeakSearch, FindsAPeakBetweenGridPoints) {
  // A coarse grid without points packed around the mode steps over a 2 % wide resonance; the
  // local search, seeded from the best grid point, climbs it.
  const StateSpace g = Resonance(5.3, 0.01);
  PeakSearchOptions o;
  o.grid.points_per_decade = 8;
  o.grid.points_per_mode = 0;
  o.grid.low_rad_s = 0.1;  // an explicit band, so that no grid point lands on w_n
  o.grid.high_rad_s = 100.0;
  const PeakSearchResult r = SearchPeak(PeakQuantity::SigmaMax(g), o);
  const double peak = 1.0 / (2.0 * 0.01 * std::sqrt(1.0 - 1e-4));
  EXPECT_LT(r.grid.value, 0.5 * peak);
  EXPECT_LE(RelativeError(r.refined.value, peak), 1e-8);
  EXPECT_LE(RelativeError(r.peak.value, peak), 1e-12);
}

TEST(PeakSearch, AFirstOrderLagReachesItsNormOnlyThroughTheExactCheck) {
  const PeakSearchResult r = SearchPeak(PeakQuantity::SigmaMax(Lag(1.0, 0.0, 1.0)));
  EXPECT_LT(r.grid.value, 1.0);
  EXPECT_LT(r.refined.value, 1.0);  // the band searched stops above w = 0
  EXPECT_GT(r.refined.frequency_rad_s, 0.0);
  EXPECT_EQ(r.peak.value, 1.0);
  EXPECT_EQ(r.peak.frequency_rad_s, 0.0);
  EXPECT_TRUE(r.peak.is_exact());
}

TEST(PeakSearch, APeakAtInfinityIsCertifiedAsTheFeedthrough) {
  const PeakSearchResult r = SearchPeak(PeakQuantity::SigmaMax(Lag(1.0, 1.0, 2.0)));
  EXPECT_LT(r.refined.value, 1.0);
  EXPECT_EQ(r.peak.value, 1.0);
  EXPECT_TRUE(std::isinf(r.peak.frequency_rad_s));
}

TEST(PeakSearch, AnUnstableSystemHasNoFinitePeakWhateverTheGridSays) {
  const PeakSearchResult r = SearchPeak(PeakQuantity::SigmaMax(Lag(1.0, 0.0, -1.0)));
  EXPECT_TRUE(std::isfinite(r.grid.value));  // the grid sees a finite L-infinity gain ...
  EXPECT_EQ(r.peak.status, AnalysisStatus::kUnstable);  // ... which is not the H-inf norm
  EXPECT_TRUE(std::isinf(r.peak.value));
}

TEST(PeakSearch, DisagreesWithTheDiskMarginByNoMoreThanTheTolerance) {
  const StateSpace loop = TutorialLoop();
  for (double skew : {-1.0, 0.0, 1.0}) {
    const PeakSearchResult r = SearchPeak(PeakQuantity::DiskMargin(loop, skew));
    const robustness::DiskMarginResult d = robustness::DiskMargin(loop, skew);
    EXPECT_LE(RelativeError(1.0 / r.peak.value, d.alpha), 1e-12) << skew;
  }
}

TEST(PeakSearch, WorksOnTheUnitCircle) {
  StateSpace g = Resonance(3.0, 0.05);
  // A crude but stable discretisation: x+ = (I + Ts A) x + Ts B u.
  const double ts = 0.01;
  g.A = Eigen::MatrixXd::Identity(2, 2) + ts * g.A;
  g.B *= ts;
  g.sample_time_s = ts;
  const PeakSearchResult r = SearchPeak(PeakQuantity::SigmaMax(g));
  ASSERT_EQ(r.exact.status, AnalysisStatus::kConverged);
  EXPECT_LE(r.grid.value, r.refined.value);
  EXPECT_LE(r.refined.value, r.exact.upper_bound);
  EXPECT_LE(r.peak.frequency_rad_s, std::numbers::pi / ts);
  EXPECT_NE(r.exact.method.find("delta"), std::string::npos);
}

}  // namespace
}  // namespace galata
