#include "galata/analyses/aircraft_modes.hpp"

#include <cmath>

#include <Eigen/LU>
#include <gtest/gtest.h>

namespace galata {
namespace {

StateSpace Longitudinal(const Eigen::Matrix4d& a) {
  StateSpace s;
  s.A = a;
  s.B = Eigen::MatrixXd::Zero(4, 1);
  s.C = Eigen::MatrixXd::Identity(4, 4);
  s.D = Eigen::MatrixXd::Zero(4, 1);
  s.states = {"u_m_s", "w_m_s", "q_rad_s", "theta_rad"};
  return s;
}

// Two weakly coupled second-order blocks: (u, theta) oscillating at w1, (w, q) at w2.
Eigen::Matrix4d TwoBlocks(double w1, double z1, double w2, double z2) {
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  // u_dot = -2 z1 w1 u - w1^2 theta ; theta_dot = u  (block on states 0 and 3)
  a(0, 0) = -2 * z1 * w1;
  a(0, 3) = -w1 * w1;
  a(3, 0) = 1.0;
  // w_dot = -2 z2 w2 w + q ; q_dot = -w2^2 w (block on states 1 and 2)
  a(1, 1) = -2 * z2 * w2;
  a(1, 2) = 1.0;
  a(2, 1) = -w2 * w2;
  // weak coupling so that the participation is not trivially 0/1
  a(0, 1) = 0.01;
  a(2, 0) = 0.001;
  return a;
}

TEST(Modes, ClassifiesLongitudinalModesByParticipationNotByFrequency) {
  // The speed/attitude block is deliberately FASTER (3 rad/s) than the incidence/pitch-rate
  // block (0.5 rad/s): a frequency rule would call the slow one the phugoid.
  const auto modes = LongitudinalModes(Longitudinal(TwoBlocks(3.0, 0.1, 0.5, 0.6)));
  const Mode* phugoid = FindMode(modes, "phugoid");
  const Mode* short_period = FindMode(modes, "short_period");
  ASSERT_NE(phugoid, nullptr);
  ASSERT_NE(short_period, nullptr);
  EXPECT_NEAR(phugoid->natural_frequency_rad_s, 3.0, 0.01);
  EXPECT_NEAR(short_period->natural_frequency_rad_s, 0.5, 0.01);
  EXPECT_GT(phugoid->natural_frequency_rad_s, short_period->natural_frequency_rad_s);
  EXPECT_GT(phugoid->label_score, 0.9);
}

TEST(Modes, ConventionalOrderingIsLabelledTheSameWay) {
  const auto modes = LongitudinalModes(Longitudinal(TwoBlocks(0.15, 0.08, 2.0, 0.6)));
  EXPECT_NEAR(FindMode(modes, "phugoid")->natural_frequency_rad_s, 0.15, 0.01);
  EXPECT_NEAR(FindMode(modes, "short_period")->natural_frequency_rad_s, 2.0, 0.01);
}

TEST(Modes, ModalMetricsFollowFromTheEigenvalue) {
  Eigen::MatrixXd a(2, 2);
  a << 0, 1, -4, -0.8;  // wn = 2, zeta = 0.2
  const auto modes = ModalAnalysis(a);
  ASSERT_EQ(modes.size(), 1u);
  const Mode& m = modes[0];
  EXPECT_TRUE(m.oscillatory);
  EXPECT_TRUE(m.stable);
  EXPECT_NEAR(m.natural_frequency_rad_s, 2.0, 1e-14);
  EXPECT_NEAR(m.damping_ratio, 0.2, 1e-14);
  EXPECT_NEAR(m.period_s, 2 * M_PI / (2.0 * std::sqrt(1 - 0.04)), 1e-13);
  EXPECT_NEAR(m.time_to_half_or_double_s, std::log(2.0) / 0.4, 1e-13);
  EXPECT_NEAR(m.participation.sum(), 1.0, 1e-14);
}

TEST(Modes, ParticipationIsInvariantUnderStateScaling) {
  Eigen::Matrix3d a;
  a << -1, 2, 0, -0.5, -0.3, 1, 0.2, 0, -2;
  Eigen::Matrix3d s = Eigen::Vector3d(10.0, 0.01, 3.0).asDiagonal();
  const auto m1 = ModalAnalysis(a);
  const auto m2 = ModalAnalysis(s * a * s.inverse());
  ASSERT_EQ(m1.size(), m2.size());
  for (std::size_t k = 0; k < m1.size(); ++k)
    EXPECT_LT((m1[k].participation - m2[k].participation).norm(), 1e-10);
}

TEST(Modes, RealModesReportTimeToDoubleWhenUnstable) {
  Eigen::MatrixXd a(1, 1);
  a << 0.1;
  const auto modes = ModalAnalysis(a);
  EXPECT_FALSE(modes[0].stable);
  EXPECT_NEAR(modes[0].time_to_half_or_double_s, std::log(2.0) / 0.1, 1e-13);
}

}  // namespace
}  // namespace galata
