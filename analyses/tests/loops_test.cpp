// Loop building: which columns and rows a loop takes, its gain and its feedback sign.
#include "galata/analyses/loops.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace galata {
namespace {

StateSpace TwoByTwoPlant() {
  StateSpace p;
  p.A = (Eigen::MatrixXd(2, 2) << -1.0, 2.0, 0.0, -3.0).finished();
  p.B = (Eigen::MatrixXd(2, 2) << 1.0, 4.0, 5.0, 6.0).finished();
  p.C = (Eigen::MatrixXd(2, 2) << 7.0, 8.0, 9.0, 10.0).finished();
  p.D = (Eigen::MatrixXd(2, 2) << 0.5, 0.25, 0.125, 2.0).finished();
  p.states = {"x1", "x2"};
  p.inputs = {"u1", "u2"};
  p.outputs = {"y1", "y2"};
  return p;
}

TEST(Loops, ALoopTakesTheNamedColumnsAndRowsTimesItsGain) {
  const StateSpace l = BuildLoop(TwoByTwoPlant(), {"yaw", {"u2"}, {"y1"}, 3.0, FeedbackSign::kNegative});
  ASSERT_EQ(l.num_inputs(), 1);
  ASSERT_EQ(l.num_outputs(), 1);
  EXPECT_EQ(l.B(0, 0), 12.0);
  EXPECT_EQ(l.B(1, 0), 18.0);
  EXPECT_EQ(l.C(0, 0), 7.0);
  EXPECT_EQ(l.C(0, 1), 8.0);
  EXPECT_EQ(l.D(0, 0), 0.75);
  EXPECT_EQ(l.inputs, std::vector<std::string>{"u2"});
  EXPECT_EQ(l.outputs, std::vector<std::string>{"y1"});
  EXPECT_EQ(l.A, TwoByTwoPlant().A);
}

TEST(Loops, ChannelsComeInTheLoopsOrderNotThePlants) {
  const StateSpace l = BuildLoop(TwoByTwoPlant(), {"", {"u2", "u1"}, {"y2", "y1"}, 1.0, FeedbackSign::kNegative});
  EXPECT_EQ(l.B(0, 0), 4.0);
  EXPECT_EQ(l.B(0, 1), 1.0);
  EXPECT_EQ(l.C(0, 0), 9.0);
  EXPECT_EQ(l.D(0, 0), 2.0);  // y2 <- u2
  EXPECT_EQ(l.D(1, 1), 0.5);  // y1 <- u1
}

TEST(Loops, PositiveFeedbackAroundLIsNegativeFeedbackAroundMinusL) {
  const StateSpace n = BuildLoop(TwoByTwoPlant(), {"", {"u1"}, {"y1"}, 2.0, FeedbackSign::kNegative});
  const StateSpace p = BuildLoop(TwoByTwoPlant(), {"", {"u1"}, {"y1"}, 2.0, FeedbackSign::kPositive});
  EXPECT_EQ(p.B, -n.B);
  EXPECT_EQ(p.D, -n.D);
  EXPECT_EQ(p.C, n.C);
}

TEST(Loops, ChannelGainsScaleEachInputColumnWithTheLoopGain) {
  LoopSpec spec{"", {"u2", "u1"}, {"y1", "y2"}, 2.0, FeedbackSign::kNegative};
  spec.channel_gains = {3.0, -0.5};
  const StateSpace l = BuildLoop(TwoByTwoPlant(), spec);
  EXPECT_EQ(l.B(0, 0), 2.0 * 3.0 * 4.0);    // u2's column times 2 x 3
  EXPECT_EQ(l.B(1, 1), 2.0 * -0.5 * 5.0);   // u1's column times 2 x -0.5
  EXPECT_EQ(l.D(0, 0), 2.0 * 3.0 * 0.25);   // y1 <- u2
  EXPECT_EQ(l.D(1, 1), 2.0 * -0.5 * 0.125); // y2 <- u1
  EXPECT_EQ(l.C, TwoByTwoPlant().C);        // outputs are not scaled
  spec.channel_gains = {1.0};
  EXPECT_THROW(BuildLoop(TwoByTwoPlant(), spec), std::invalid_argument);  // one gain, two inputs
  spec.channel_gains = {1.0, std::nan("")};
  EXPECT_THROW(BuildLoop(TwoByTwoPlant(), spec), std::invalid_argument);
}

TEST(Loops, EmptyChannelListsMeanEveryChannel) {
  const StateSpace l = BuildLoop(TwoByTwoPlant(), {});
  EXPECT_EQ(l.B, TwoByTwoPlant().B);
  EXPECT_EQ(l.D, TwoByTwoPlant().D);
  EXPECT_EQ(l.inputs, TwoByTwoPlant().inputs);
}

TEST(Loops, AnUnknownChannelIsRefusedWithTheChoices) {
  try {
    BuildLoop(TwoByTwoPlant(), {"", {"u1"}, {"y3"}, 1.0, FeedbackSign::kNegative});
    FAIL() << "an unknown output was accepted";
  } catch (const UnknownChannel& e) {
    EXPECT_FALSE(e.is_input());
    EXPECT_EQ(e.name(), "y3");
    EXPECT_EQ(e.choices(), "y1, y2");
    EXPECT_STREQ(e.what(), "output 'y3' is not one of: y1, y2");
  }
  EXPECT_THROW(BuildLoop(TwoByTwoPlant(), {"", {"rudder"}, {}, 1.0, FeedbackSign::kNegative}), UnknownChannel);
}

TEST(Loops, ANonFiniteGainIsRefused) {
  EXPECT_THROW(BuildLoop(TwoByTwoPlant(), {"", {}, {}, std::nan(""), FeedbackSign::kNegative}), std::invalid_argument);
}

}  // namespace
}  // namespace galata
