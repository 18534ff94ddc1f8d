// Loops at the edges of what the margins, norms and stability decisions must handle: gains
// that do not roll off, scales near the ends of double's range, poles within rounding of the
// boundary, discrete integrators, ill-posed channels and extreme skews. Each test was written
// against a wrong answer or a vague refusal and failed before its fix.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "galata/robustness/disk_margin.hpp"
#include "galata/robustness/frequency_evaluator.hpp"
#include "galata/robustness/frequency_response.hpp"
#include "galata/robustness/hinf_norm.hpp"
#include "galata/robustness/loop_transforms.hpp"
#include "galata/robustness/margins.hpp"
#include "galata/robustness/sensitivity.hpp"
#include "galata/robustness/stability.hpp"
#include "galata/testing/matrix_compare.hpp"
#include "test_systems.hpp"

namespace galata::robustness {
namespace {

using galata::testing::RelativeError;
using testing::Complex;
using testing::FromTransferFunction;
using testing::Multiply;
constexpr double kInf = std::numeric_limits<double>::infinity();

StateSpace Scalar(double a, double b, double c, double d) {
  StateSpace s;
  s.A = Eigen::MatrixXd::Constant(1, 1, a);
  s.B = Eigen::MatrixXd::Constant(1, 1, b);
  s.C = Eigen::MatrixXd::Constant(1, 1, c);
  s.D = Eigen::MatrixXd::Constant(1, 1, d);
  return s;
}

// A root of the delayed closed loop 1 + L(s) e^{-s tau} = 0 written as num(s) + den(s)... by
// complex Newton from s0, with L's numerator and denominator polynomials evaluated directly.
Complex DelayedRoot(const testing::Poly& num, const testing::Poly& den, double tau, Complex s0) {
  auto derivative = [](const testing::Poly& p, Complex s) {
    Complex v = 0.0;
    const int n = static_cast<int>(p.size()) - 1;
    for (int k = 0; k < n; ++k) v = v * s + p[static_cast<std::size_t>(k)] * double(n - k);
    return v;
  };
  Complex s = s0;
  for (int it = 0; it < 100; ++it) {
    // f(s) = den(s) + num(s) e^{-s tau}
    const Complex e = std::exp(-s * tau);
    const Complex f = testing::Horner(den, s) + testing::Horner(num, s) * e;
    const Complex df = derivative(den, s) + (derivative(num, s) - tau * testing::Horner(num, s)) * e;
    const Complex step = f / df;
    s -= step;
    if (std::abs(step) <= 1e-15 * std::abs(s)) break;
  }
  return s;
}

TEST(LoopsThatDoNotRollOff, AFeedthroughAboveOneLeavesNoDelayMargin) {
  // L = 2 + 1/(s + 1) = (2s + 3)/(s + 1): stable closed loop, |L(j inf)| = 2.
  const MarginReport r = StabilityMargins(Scalar(-1.0, 1.0, 1.0, 2.0));
  ASSERT_EQ(r.status, AnalysisStatus::kConverged);
  EXPECT_TRUE(r.closed_loop_stable);
  EXPECT_EQ(r.delay_margin_s, 0.0);
  EXPECT_TRUE(std::isinf(r.delay_margin_frequency_rad_s));
  EXPECT_TRUE(r.phase_margins.empty());  // |L| > 1 everywhere: no gain crossover
  // Any delay destabilises it: the delayed loop has a root near Re s = ln 2 / tau > 0.
  for (double tau : {1e-3, 0.1, 1.0, 10.0}) {
    const Complex s0(std::log(2.0) / tau, 21.0 * std::numbers::pi / tau);
    const Complex s = DelayedRoot({2.0, 3.0}, {1.0, 1.0}, tau, s0);
    EXPECT_GT(s.real(), 0.0) << "tau = " << tau;
    EXPECT_LE(std::abs(1.0 + (2.0 * s + 3.0) / (s + 1.0) * std::exp(-s * tau)), 1e-9);
  }
}

TEST(LoopsThatDoNotRollOff, AUnitFeedthroughIsAGainCrossoverAtInfiniteFrequency) {
  // L = (s + 0.5)/(s + 1): D = 1, |L| < 1 at every finite frequency, -> 1 as w -> inf.
  const MarginReport r = StabilityMargins(FromTransferFunction({1.0, 0.5}, {1.0, 1.0}));
  ASSERT_EQ(r.status, AnalysisStatus::kConverged);
  EXPECT_TRUE(r.closed_loop_stable);
  ASSERT_EQ(r.phase_margins.size(), 1u);
  EXPECT_TRUE(std::isinf(r.phase_margins[0].frequency_rad_s));
  EXPECT_EQ(r.phase_margins[0].value_deg, 180.0);
  EXPECT_EQ(r.delay_margin_s, 0.0);
  // With a delay, the roots of the delayed loop approach the imaginary axis: the delayed loop
  // is not exponentially stable for any tau > 0, however small.
  for (double tau : {1e-3, 0.1, 1.0}) {
    double nearest = -kInf;
    for (int k : {10, 100, 1000}) {
      const Complex s = DelayedRoot({1.0, 0.5}, {1.0, 1.0}, tau, {0.0, (2 * k + 1) * std::numbers::pi / tau});
      EXPECT_LT(s.real(), 0.0);
      nearest = std::max(nearest, s.real());
    }
    EXPECT_GT(nearest, -1e-3 / tau) << "tau = " << tau;
  }
}

TEST(LoopsThatDoNotRollOff, AUnitLoopHasPhaseMarginOneEightyAndDelayMarginZero) {
  // L = 1, as a static gain and with a state that cancels (C = 0): 1 + e^{-s tau} = 0 has its
  // roots s = j (2k + 1) pi / tau on the axis for every tau > 0.
  StateSpace unit;
  unit.A.resize(0, 0);
  unit.B.resize(0, 1);
  unit.C.resize(1, 0);
  unit.D = Eigen::MatrixXd::Constant(1, 1, 1.0);
  for (const StateSpace& loop : {unit, Scalar(-1.0, 1.0, 0.0, 1.0)}) {
    const MarginReport r = StabilityMargins(loop);
    ASSERT_EQ(r.status, AnalysisStatus::kConverged);
    EXPECT_TRUE(r.unit_gain_everywhere);
    EXPECT_EQ(r.phase_margin_deg, 180.0);
    EXPECT_EQ(r.delay_margin_s, 0.0);
    for (const std::string& note : r.notes)
      EXPECT_EQ(note.find("never crosses"), std::string::npos) << note;
  }
}

TEST(LoopsThatDoNotRollOff, AStaticTwoChannelLoopBreaksAtAChannelWithoutStates) {
  // Caught by UBSan: closing a loop without states solved for an empty right-hand side. With
  // the other channel closed, channel 0 sees d00 - d01 d10 / (1 + d11).
  StateSpace loop;
  loop.A.resize(0, 0);
  loop.B.resize(0, 2);
  loop.C.resize(2, 0);
  loop.D.resize(2, 2);
  loop.D << 0.5, 0.2, 0.1, 0.3;
  const StateSpace broken = BreakLoop(loop, 0);
  ASSERT_EQ(broken.A.rows(), 0);
  EXPECT_NEAR(broken.D(0, 0), 0.5 - 0.2 * 0.1 / 1.3, 1e-16);
  const ClosedLoopStability closed = CheckClosedLoopStability(loop);
  EXPECT_TRUE(closed.well_posed);
  EXPECT_TRUE(closed.stable);  // no poles: nothing can be unstable
  EXPECT_EQ(closed.poles.size(), 0);
}

TEST(LoopsThatDoNotRollOff, AnAllPassLoopHasPhaseMarginZeroWhereItReachesMinusOne) {
  // L = (s^2 - s + 1)/(s^2 + s + 1): |L| = 1 everywhere, L(j1) = -1 (closed-loop poles +-j).
  const MarginReport r = StabilityMargins(FromTransferFunction({1.0, -1.0, 1.0}, {1.0, 1.0, 1.0}));
  ASSERT_EQ(r.status, AnalysisStatus::kConverged);
  EXPECT_TRUE(r.unit_gain_everywhere);
  EXPECT_FALSE(r.closed_loop_stable);
  EXPECT_NEAR(r.phase_margin_deg, 0.0, 1e-12);
  EXPECT_LE(RelativeError(r.phase_margin_frequency_rad_s, 1.0), 1e-12);
  EXPECT_EQ(r.delay_margin_s, 0.0);
}

TEST(ExtremeScales, AStableLagAtScaleOneE155IsNotCalledUnstable) {
  // 2e155 / (s + 1e155): |L(0)| = 2, |L| = 1 at sqrt(3) 1e155, PM = 120 deg exactly.
  for (double scale : {1e155, 1e-155}) {
    const StateSpace loop = Scalar(-scale, 1.0, 2.0 * scale, 0.0);
    const MarginReport m = StabilityMargins(loop);
    ASSERT_EQ(m.status, AnalysisStatus::kConverged) << scale;
    EXPECT_TRUE(m.closed_loop_stable) << scale;
    ASSERT_EQ(m.phase_margins.size(), 1u) << scale;
    EXPECT_LE(RelativeError(m.phase_margins[0].frequency_rad_s, std::sqrt(3.0) * scale), 1e-14);
    EXPECT_NEAR(m.phase_margin_deg, 120.0, 1e-12);
    const HinfNormResult h = HinfNorm(loop);
    ASSERT_EQ(h.status, AnalysisStatus::kConverged) << h.message;
    EXPECT_LE(RelativeError(h.norm, 2.0), 1e-12);
    const SensitivityReport s = SensitivityPeaks(loop);
    ASSERT_EQ(s.status, AnalysisStatus::kConverged) << s.message;
    EXPECT_LE(RelativeError(s.mt, 2.0 / 3.0), 1e-12);  // T = 2 scale / (s + 3 scale)
    EXPECT_LE(RelativeError(s.ms, 1.0), 1e-12);        // S = (s + scale)/(s + 3 scale)
    const DiskMarginResult d = DiskMargin(loop);
    EXPECT_EQ(d.status, AnalysisStatus::kConverged) << d.message;
  }
}

TEST(ExtremeScales, PolesTwentyFourDecadesApartAreCertifiedStable) {
  // 1/(s + 1e-12) + 1/(s + 1e12): the slow pole sits far below 100 n eps ||A||, but it is a
  // diagonal entry the balancing isolates, so it is exact.
  StateSpace g;
  g.A = Eigen::Vector2d(-1e-12, -1e12).asDiagonal();
  g.B = Eigen::Vector2d(1.0, 1.0);
  g.C = Eigen::RowVector2d(1.0, 1.0);
  g.D = Eigen::MatrixXd::Zero(1, 1);
  const StabilityCertificate c = CertifyStability(g.A, TimeDomain::kContinuous);
  EXPECT_EQ(c.verdict, StabilityVerdict::kStable) << c.Describe();
  const HinfNormResult h = HinfNorm(g);
  ASSERT_EQ(h.status, AnalysisStatus::kConverged) << h.message;
  EXPECT_LE(RelativeError(h.norm, 1e12 + 1e-12), 1e-12);
  EXPECT_EQ(h.frequency_rad_s, 0.0);
}

TEST(ExtremeScales, APoleWithinItsErrorBoundOfTheAxisIsNotCertifiedEitherWay) {
  // Q diag(-1e-17, -1) Q^T with a rotation Q: the slow pole is below its error bound.
  const double c = std::cos(0.3), s = std::sin(0.3);
  Eigen::Matrix2d q;
  q << c, -s, s, c;
  const Eigen::MatrixXd a = q * Eigen::Vector2d(-1e-17, -1.0).asDiagonal() * q.transpose();
  const StabilityCertificate cert = CertifyStability(a, TimeDomain::kContinuous);
  EXPECT_EQ(cert.verdict, StabilityVerdict::kNotCertified);
  EXPECT_NE(cert.Describe().find("cannot be certified"), std::string::npos) << cert.Describe();
  StateSpace g;
  g.A = a;
  g.B = Eigen::Vector2d(1.0, 0.0);
  g.C = Eigen::RowVector2d(0.0, 1.0);
  g.D = Eigen::MatrixXd::Zero(1, 1);
  EXPECT_EQ(HinfNorm(g).status, AnalysisStatus::kNotCertified);
}

TEST(ExtremeScales, ClearlyUnstableAndExactlyMarginalPolesKeepTheirLabels) {
  EXPECT_EQ(CertifyStability(Eigen::MatrixXd::Constant(1, 1, 1e-300), TimeDomain::kContinuous).verdict,
            StabilityVerdict::kUnstable);
  EXPECT_EQ(CertifyStability(Eigen::MatrixXd::Constant(1, 1, 0.0), TimeDomain::kContinuous).verdict,
            StabilityVerdict::kOnBoundary);
  EXPECT_EQ(CertifyStability(Eigen::MatrixXd::Constant(1, 1, 1.0), TimeDomain::kDiscrete).verdict,
            StabilityVerdict::kOnBoundary);  // z = 1, exactly
  EXPECT_EQ(CertifyStability(Eigen::MatrixXd::Constant(1, 1, 1.0 - 1e-15), TimeDomain::kDiscrete).verdict,
            StabilityVerdict::kStable);
}

const double kNyquist = std::numbers::pi / 0.01;

// L(z) = K (z - a)^(m - 1) / (z - 1)^m at Ts = 0.01 s, for m = 1, 2, 3. The references are the
// crossovers of the loop with these double coefficients, found in 40-digit arithmetic by
// core/robustness/tests/tools/discrete_integrator_references.py.
StateSpace IntegratorLoop(int order, double k, double a) {
  testing::Poly num = {k}, den = {1.0};
  for (int i = 0; i + 1 < order; ++i) num = Multiply(num, {1.0, -a});
  for (int i = 0; i < order; ++i) den = Multiply(den, {1.0, -1.0});
  return FromTransferFunction(num, den, 0.01);
}

// The triple-integrator loop as three sampled integrators in series (A - I exactly nilpotent).
StateSpace IntegratorChainLoop(double k, double a) {
  const double t = 0.01, e = 1.0 - a;
  StateSpace s;
  s.sample_time_s = t;
  s.A.setIdentity(3, 3);
  s.A(0, 1) = s.A(1, 2) = t;
  s.B = Eigen::Vector3d(0.0, 0.0, 1.0);
  s.C = Eigen::RowVector3d(k * e * e / (t * t), 2.0 * k * e / t, k);
  s.D = Eigen::MatrixXd::Zero(1, 1);
  return s;
}

// A realisation in general coordinates: the chain rotated by a fixed orthogonal similarity,
// so that no entry of A - I is exactly zero and z = 1 is a pole only to within rounding.
StateSpace Rotated(const StateSpace& s) {
  Eigen::MatrixXd q = Eigen::MatrixXd::Identity(s.A.rows(), s.A.rows());
  for (int i = 0; i + 1 < q.rows(); ++i) {
    Eigen::MatrixXd g = Eigen::MatrixXd::Identity(q.rows(), q.rows());
    const double t = 0.1 + 0.3 * i;
    g(i, i) = g(i + 1, i + 1) = std::cos(t);
    g(i, i + 1) = -std::sin(t);
    g(i + 1, i) = std::sin(t);
    q = q * g;
  }
  StateSpace r = s;
  r.A = q.transpose() * s.A * q;
  r.B = q.transpose() * s.B;
  r.C = s.C * q;
  return r;
}

TEST(DiscreteIntegrators, InGeneralCoordinatesThePoleIsNotAPhaseCrossover) {
  // Before the pole exclusion this realisation reported a lower gain margin of 1.5e-16 at
  // 0 rad/s: G(z = 1) evaluated to a large finite value with Re G < 0.
  const MarginReport r = StabilityMargins(Rotated(IntegratorChainLoop(0.02, 0.992)));
  ASSERT_EQ(r.status, AnalysisStatus::kConverged);
  ASSERT_EQ(r.gain_margins.size(), 2u);
  EXPECT_LE(RelativeError(r.gain_margins[0].frequency_rad_s, 0.8064537982828046694721), 1e-13);
  EXPECT_LE(RelativeError(r.gain_margins[1].frequency_rad_s, kNyquist), 1e-14);
}

TEST(DiscreteIntegrators, ThePoleAtZEqualsOneIsNotAPhaseCrossover) {
  for (int order = 1; order <= 3; ++order) {
    const MarginReport r = StabilityMargins(IntegratorLoop(order, order == 1 ? 0.5 : 0.02,
                                                           order == 2 ? 0.99 : 0.992));
    ASSERT_EQ(r.status, AnalysisStatus::kConverged);
    EXPECT_TRUE(r.closed_loop_stable) << order;
    for (const GainMargin& g : r.gain_margins)
      EXPECT_GT(g.frequency_rad_s, 0.5) << "order " << order << ": a crossover at " << g.frequency_rad_s;
  }
}

struct IntegratorCase {
  StateSpace loop;
  std::vector<double> phase_w, gm;      // every phase crossover (rad/s) and its gain margin
  std::vector<double> gain_w, pm_deg;  // every gain crossover (rad/s) and its phase margin
};

void ExpectCrossovers(const IntegratorCase& c, double tolerance, const std::string& what) {
  const MarginReport r = StabilityMargins(c.loop);
  ASSERT_EQ(r.status, AnalysisStatus::kConverged) << what;
  ASSERT_EQ(r.gain_margins.size(), c.phase_w.size()) << what;
  for (std::size_t i = 0; i < c.phase_w.size(); ++i) {
    EXPECT_LE(RelativeError(r.gain_margins[i].frequency_rad_s, c.phase_w[i]), tolerance)
        << what << ": phase crossover " << i;
    EXPECT_LE(RelativeError(r.gain_margins[i].value, c.gm[i]), 2.0 * tolerance)
        << what << ": gain margin " << i;
  }
  ASSERT_EQ(r.phase_margins.size(), c.gain_w.size()) << what;
  for (std::size_t i = 0; i < c.gain_w.size(); ++i) {
    EXPECT_LE(RelativeError(r.phase_margins[i].frequency_rad_s, c.gain_w[i]), tolerance)
        << what << ": gain crossover " << i;
    EXPECT_NEAR(r.phase_margins[i].value_deg, c.pm_deg[i], 100.0 * tolerance) << what;
  }
}

TEST(DiscreteIntegrators, CrossoversNearZEqualsOneKeepTheirDigits) {
  // Realised as sampled integrators in series, every crossover to a few ulps; before the
  // delta form the lower phase crossover near 0.81 rad/s was off by 3e-8.
  ExpectCrossovers({IntegratorChainLoop(0.02, 0.992),
                    {0.8064537982828046694721, kNyquist},
                    {0.2040550338711768860363, 100.8048257286172789871},
                    {2.239315479892906013403},
                    {49.89552730522436304618}},
                   1e-14, "triple integrator chain");
}

TEST(DiscreteIntegrators, CompanionFormsOfOrderOneToThreeMeetTheirConditioning) {
  // The same loops in the controllable companion form of their z-polynomials. At the triple
  // pole the companion form's evaluation cancels about 4e5 between terms near the lower phase
  // crossover, so that crossover is known to about 1e-10 from these data in double; the rest
  // keep 1e-13.
  ExpectCrossovers({IntegratorLoop(1, 0.5, 0.0), {kNyquist}, {4.0}, {50.53605102841572964514},
                    {75.52248781407007612123}},
                   1e-13, "order 1");
  ExpectCrossovers({IntegratorLoop(2, 0.02, 0.99), {kNyquist}, {1.0 / 0.009950000000000000510703},
                    {2.189637431187672046047}, {64.718858938796574873}},
                   1e-12, "order 2");
  IntegratorCase third{IntegratorLoop(3, 0.02, 0.992),
                       {0.806453798282595158147, kNyquist},
                       {0.2040550338710700853493, 1.0 / 0.009920159999999999915488},
                       {2.239315479892992181735},
                       {49.89552730522778892061}};
  ExpectCrossovers(third, 1e-9, "order 3");
}

TEST(PoleHits, APoleOnTheUnitCircleEvaluatedWithinRoundingIsAHit) {
  // A rotation by pi/4: poles exp(+-j pi/4), evaluated exactly at w = pi / (4 Ts), where the
  // rounded solve is huge but finite.
  StateSpace g;
  g.sample_time_s = 0.1;
  const double c = std::cos(std::numbers::pi / 4), s = std::sin(std::numbers::pi / 4);
  g.A.resize(2, 2);
  g.A << c, -s, s, c;
  g.B = Eigen::Vector2d(1.0, 0.0);
  g.C = Eigen::RowVector2d(0.0, 1.0);
  g.D = Eigen::MatrixXd::Zero(1, 1);
  const double w = std::numbers::pi / 4 / 0.1;
  const FrequencyResponseResult r = FrequencyResponse(g, {0.5 * w, w, 1.5 * w});
  ASSERT_EQ(r.pole_hits.size(), 1u);
  EXPECT_EQ(r.pole_hits[0], 1);
  EXPECT_TRUE(std::isinf(r.channels[0].magnitude[1]));
  EXPECT_TRUE(std::isfinite(r.channels[0].magnitude[0]));
}

TEST(IllPosedChannels, ALoopAtATimeChannelThatCannotBeClosedIsAStatus) {
  // With D = diag(0, -1), closing channel 2 is not well posed (1 + D_22 = 0).
  StateSpace l;
  l.A = -Eigen::MatrixXd::Identity(2, 2);
  l.B = Eigen::MatrixXd::Identity(2, 2);
  l.C = Eigen::MatrixXd::Identity(2, 2);
  l.D = Eigen::Vector2d(0.0, -1.0).asDiagonal();
  std::vector<DiskMarginResult> r;
  ASSERT_NO_THROW(r = LoopAtATimeDiskMargins(l, 0.0));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].status, AnalysisStatus::kIllPosed);
  EXPECT_EQ(r[1].status, AnalysisStatus::kIllPosed);
  EXPECT_FALSE(r[0].message.empty());
}

TEST(DiskMarginSkew, ASkewBeyondTheStatedLimitIsRefusedWithTheLimit) {
  const StateSpace loop = FromTransferFunction({1.0}, {1.0, 1.0});
  for (double skew : {1e300, -1e4, std::numeric_limits<double>::quiet_NaN()}) {
    try {
      (void)DiskMargin(loop, skew);
      ADD_FAILURE() << "accepted skew " << skew;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("1000"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW((void)DiskMargin(loop, kMaxAbsSkew));
}

TEST(DiskMarginSkew, AnInfiniteDestabilisingGainCarriesNoNan) {
  // The spinning satellite, loop at a time: alpha = 2 with the peak at w -> inf, where the
  // balanced disk is the half-plane Re f > 0 and the destabilising gain is infinite.
  StateSpace l;
  l.A.resize(2, 2);
  l.A << 0.0, 10.0, -10.0, 0.0;
  l.B = Eigen::MatrixXd::Identity(2, 2);
  l.C.resize(2, 2);
  l.C << 1.0, 10.0, -10.0, 1.0;
  l.D = Eigen::MatrixXd::Zero(2, 2);
  for (const DiskMarginResult& d : LoopAtATimeDiskMargins(l, 0.0)) {
    ASSERT_EQ(d.status, AnalysisStatus::kConverged) << d.message;
    EXPECT_NEAR(d.alpha, 2.0, 1e-12);
    EXPECT_TRUE(std::isinf(d.f0.real()));
    EXPECT_EQ(d.f0.imag(), 0.0);
    EXPECT_NE(d.message.find("infinite"), std::string::npos) << d.message;
  }
}

}  // namespace
}  // namespace galata::robustness
