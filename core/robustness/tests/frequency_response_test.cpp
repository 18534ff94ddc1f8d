#include "galata/robustness/frequency_response.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "galata/robustness/frequency_evaluator.hpp"
#include "galata/testing/matrix_compare.hpp"
#include "test_systems.hpp"

namespace galata::robustness {
namespace {

using testing::Complex;
using testing::FromTransferFunction;
using testing::Horner;
using testing::Multiply;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kDeg = 180.0 / std::numbers::pi;

TEST(FrequencyResponse, FirstOrderLagMatchesItsClosedForm) {
  const double k = 3.0, tau = 0.25;  // k / (tau s + 1)
  const StateSpace g = FromTransferFunction({k}, {tau, 1.0});
  const std::vector<double> w = LogSpace(1e-3, 1e4, 141);
  const FrequencyResponseResult r = FrequencyResponse(g, w);
  ASSERT_EQ(r.channels.size(), 1u);
  for (std::size_t i = 0; i < w.size(); ++i) {
    const Complex expected = k / Complex(1.0, w[i] * tau);
    EXPECT_LE(std::abs(r.response[i](0, 0) - expected), 4 * kEps * std::abs(expected)) << w[i];
    EXPECT_NEAR(r.channels[0].magnitude[i], std::abs(expected), 4 * kEps * std::abs(expected));
    EXPECT_NEAR(r.channels[0].phase_deg[i], -std::atan(w[i] * tau) * kDeg, 1e-12);
  }
}

TEST(FrequencyResponse, SecondOrderResonantPeakMatchesItsClosedForm) {
  const double wn = 7.0, zeta = 0.02;
  const StateSpace g = FromTransferFunction({wn * wn}, {1.0, 2 * zeta * wn, wn * wn});
  // The resonant peak 1/(2 zeta sqrt(1 - zeta^2)) sits at wn sqrt(1 - 2 zeta^2).
  const double w_peak = wn * std::sqrt(1.0 - 2.0 * zeta * zeta);
  const FrequencyResponseResult r = FrequencyResponse(g, {w_peak, wn});
  const double peak = 1.0 / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta));
  EXPECT_NEAR(r.channels[0].magnitude[0], peak, 1e-13 * peak);
  EXPECT_NEAR(r.channels[0].magnitude_db[0], 20.0 * std::log10(peak), 1e-12);
  // At w_n the response is exactly -j / (2 zeta): phase -90 deg.
  EXPECT_NEAR(r.channels[0].phase_deg[1], -90.0, 1e-11);
  EXPECT_NEAR(r.channels[0].magnitude[1], 1.0 / (2.0 * zeta), 1e-13 / zeta);
}

TEST(FrequencyResponse, RationalTransferFunctionWithZerosMatchesItsRatio) {
  // (s^2 - 3 s + 2)(s + 5) / ((s + 1)(s^2 + 0.4 s + 4)(s + 10)): zeros in both half planes.
  const testing::Poly num = Multiply({1.0, -3.0, 2.0}, {1.0, 5.0});
  const testing::Poly den = Multiply(Multiply({1.0, 1.0}, {1.0, 0.4, 4.0}), {1.0, 10.0});
  const StateSpace g = FromTransferFunction(num, den);
  const std::vector<double> w = LogSpace(1e-2, 1e3, 101);
  const FrequencyResponseResult r = FrequencyResponse(g, w);
  for (std::size_t i = 0; i < w.size(); ++i) {
    const Complex s(0.0, w[i]);
    const Complex expected = Horner(num, s) / Horner(den, s);
    EXPECT_LE(std::abs(r.response[i](0, 0) - expected), 1e-12 * std::abs(expected)) << w[i];
  }
}

TEST(FrequencyResponse, PhaseIsUnwrappedAcrossTheHalfTurnBoundary) {
  // 1/(s + 1)^4 has phase -4 atan(w): it passes -180 deg at w = 1 and tends to -360 deg.
  const StateSpace g = FromTransferFunction({1.0}, {1.0, 4.0, 6.0, 4.0, 1.0});
  const std::vector<double> w = LogSpace(1e-2, 1e3, 201);
  const FrequencyResponseResult r = FrequencyResponse(g, w);
  for (std::size_t i = 0; i < w.size(); ++i)
    EXPECT_NEAR(r.channels[0].phase_deg[i], -4.0 * std::atan(w[i]) * kDeg, 1e-9) << w[i];
  EXPECT_LT(r.channels[0].phase_deg.back(), -350.0);
}

TEST(FrequencyResponse, UnwrappingKeepsEveryStepWithinAHalfTurn) {
  const std::vector<double> principal = {170.0, -175.0, 179.0, -180.0, 10.0, 180.0};
  const std::vector<double> unwrapped = UnwrapPhaseDeg(principal);
  EXPECT_DOUBLE_EQ(unwrapped[0], 170.0);
  for (std::size_t i = 1; i < unwrapped.size(); ++i) {
    const double step = unwrapped[i] - unwrapped[i - 1];
    EXPECT_GT(step, -180.0);
    EXPECT_LE(step, 180.0);
    EXPECT_NEAR(std::remainder(unwrapped[i] - principal[i], 360.0), 0.0, 1e-12);
  }
}

TEST(FrequencyResponse, DiscreteTimeIsEvaluatedOnTheUnitCircle) {
  const double ts = 0.1;
  const testing::Poly num = {1.0, -0.5}, den = {1.0, -1.2, 0.5};
  const StateSpace g = FromTransferFunction(num, den, ts);
  const std::vector<double> w = LogSpace(1e-2, std::numbers::pi / ts, 60);
  const FrequencyResponseResult r = FrequencyResponse(g, w);
  for (std::size_t i = 0; i < w.size(); ++i) {
    const Complex z = std::exp(Complex(0.0, w[i] * ts));
    const Complex expected = Horner(num, z) / Horner(den, z);
    EXPECT_LE(std::abs(r.response[i](0, 0) - expected), 1e-13 * std::abs(expected)) << w[i];
  }
}

TEST(FrequencyResponse, TallAndWideSystemsAreReportedPerChannel) {
  for (const auto& [outputs, inputs] : {std::pair{3, 2}, std::pair{2, 3}}) {
    const StateSpace g = testing::RandomStable(6, 11, inputs, outputs);
    const std::vector<double> w = {0.0, 0.3, 2.0, 40.0};
    const FrequencyResponseResult r = FrequencyResponse(g, w);
    ASSERT_EQ(r.channels.size(), static_cast<std::size_t>(outputs * inputs));
    for (std::size_t i = 0; i < w.size(); ++i) {
      const Eigen::MatrixXcd expected = testing::DirectResponse(g, Complex(0.0, w[i]));
      EXPECT_TRUE(galata::testing::MatrixNear(r.response[i], expected, 0.0, 1e-13));
      for (const ChannelResponse& ch : r.channels)
        EXPECT_NEAR(ch.magnitude[i], std::abs(expected(ch.output, ch.input)),
                    1e-13 * expected.norm());
    }
  }
}

TEST(FrequencyResponse, APoleOnTheAxisIsReportedNotHidden) {
  const StateSpace g = FromTransferFunction({1.0}, {1.0, 1.0, 0.0});  // 1/(s(s + 1))
  const FrequencyResponseResult r = FrequencyResponse(g, {0.0, 1.0});
  ASSERT_EQ(r.pole_hits, std::vector<int>{0});
  EXPECT_TRUE(std::isinf(r.channels[0].magnitude[0]));
  EXPECT_NEAR(r.channels[0].magnitude[1], 1.0 / std::sqrt(2.0), 1e-15);
}

TEST(FrequencyResponse, RejectsNegativeAndNonFiniteFrequencies) {
  const StateSpace g = FromTransferFunction({1.0}, {1.0, 1.0});
  for (double bad :
       {-1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    try {
      FrequencyResponse(g, {1.0, bad});
      ADD_FAILURE() << "accepted " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("FrequencyResponse: frequency_rad_s[1]"),
                std::string::npos)
          << e.what();
    }
  }
  StateSpace broken = g;
  broken.B = Eigen::MatrixXd::Zero(2, 1);
  EXPECT_THROW(FrequencyResponse(broken, {1.0}), std::invalid_argument);
}

TEST(FrequencyEvaluator, DerivativeMatchesACentralDifference) {
  for (const double ts : {0.0, 0.05}) {
    const StateSpace g = testing::RandomStable(8, 5, 2, 2);
    StateSpace gd = g;
    gd.sample_time_s = ts;
    if (ts > 0.0) {  // a stable discrete system: spectral radius 0.5
      const Eigen::VectorXcd e = testing::Eigenvalues(g.A);
      gd.A = 0.5 * g.A / e.cwiseAbs().maxCoeff();
    }
    const FrequencyEvaluator e(gd);
    for (double w : {0.2, 1.0, 7.0}) {
      const double h = 1e-5 * w;
      const Eigen::MatrixXcd fd = (e.Evaluate(w + h) - e.Evaluate(w - h)) / (2.0 * h);
      const Eigen::MatrixXcd d = e.Derivative(w);
      // Central differences err by O(h^2) from truncation and O(eps/h) from rounding.
      EXPECT_TRUE(galata::testing::MatrixNear(d, fd, 0.0, 1e-7)) << "w " << w << " ts " << ts;
    }
  }
}

TEST(FrequencyEvaluator, StaticGainEvaluatesToItsFeedthrough) {
  StateSpace g;
  g.A.resize(0, 0);
  g.B.resize(0, 2);
  g.C.resize(2, 0);
  g.D.resize(2, 2);
  g.D << 1.0, 1.0, 0.0, 1.0;
  const FrequencyEvaluator e(g);
  EXPECT_TRUE(galata::testing::MatrixNear(e.Evaluate(3.0), g.D.cast<Complex>(), 0.0));
  EXPECT_EQ(e.Poles().size(), 0);
}

// Laub's reduction against a general LU on (jwI - A) itself, near a resonance so sharp that
// (jwI - A) reaches a condition number above 1e6. Both are backward stable, so they may
// differ by the problem's conditioning times eps, and by no more.
TEST(FrequencyResponse, HessenbergSolveAgreesWithAGeneralLuOnTheUnreducedMatrix) {
  StateSpace g = testing::ModalSystem({0.5, 3.0, 20.0}, {1e-7, 0.05, 0.3}, 3);
  // Mix the modal coordinates so that A is dense.
  const Eigen::MatrixXd t = testing::RandomStable(6, 9).A + 4.0 * Eigen::MatrixXd::Identity(6, 6);
  g.A = t * g.A * t.inverse();
  g.B = t * g.B;
  g.C = g.C * t.inverse();
  std::vector<double> w = LogSpace(1e-2, 1e2, 81);
  for (double d : {1e-9, 1e-8, 1e-7, 1e-6}) w.push_back(0.5 * (1.0 + d));
  const FrequencyResponseResult r = FrequencyResponse(g, w);
  double worst_kappa = 0.0, worst_ratio = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const Complex s(0.0, w[i]);
    const Eigen::MatrixXcd m = s * Eigen::MatrixXcd::Identity(6, 6) - g.A.cast<Complex>();
    const Eigen::VectorXd sv = testing::SingularValues(m);
    const double kappa = sv(0) / sv(sv.size() - 1);
    const Eigen::VectorXcd x = testing::LuSolve(m, g.B.cast<Complex>());
    const Complex reference = (g.C.cast<Complex>() * x)(0, 0);
    // Scale by |C| |x|: cancellation in C x is not the solver's error.
    const double scale = g.C.norm() * x.norm();
    const double ratio = std::abs(r.response[i](0, 0) - reference) / (scale * kappa * kEps);
    worst_kappa = std::max(worst_kappa, kappa);
    worst_ratio = std::max(worst_ratio, ratio);
    EXPECT_LE(ratio, 6.0) << "w = " << w[i] << ", kappa = " << kappa;
  }
  EXPECT_GT(worst_kappa, 1e6);
  RecordProperty("worst_kappa", std::to_string(worst_kappa));
  RecordProperty("worst_error_over_kappa_eps", std::to_string(worst_ratio));
}

}  // namespace
}  // namespace galata::robustness
