#include "galata/robustness/disk_margin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "galata/robustness/frequency_evaluator.hpp"
#include "galata/robustness/loop_transforms.hpp"
#include "galata/testing/matrix_compare.hpp"
#include "test_systems.hpp"

namespace galata::robustness {
namespace {

using galata::testing::RelativeError;
using testing::Complex;
using testing::FromTransferFunction;

// Poles of the loop closed around a constant (possibly complex) gain f: A - B f (1 + f D)^-1 C.
Eigen::VectorXcd PolesWithGain(const StateSpace& loop, Complex f) {
  const Complex k = f / (1.0 + f * loop.D(0, 0));
  const Eigen::MatrixXcd a =
      loop.A.cast<Complex>() - k * loop.B.cast<Complex>() * loop.C.cast<Complex>();
  return testing::Eigenvalues(a);
}

// |delta| needed to reach the complex gain f, from f = (1 + a delta)/(1 - b delta).
double DeltaFor(Complex f, double skew) {
  const double a = 0.5 * (1.0 - skew), b = 0.5 * (1.0 + skew);
  return std::abs((f - 1.0) / (a + b * f));
}

std::vector<StateSpace> Loops() {
  return {FromTransferFunction({25.0}, {1.0, 10.0, 10.0, 10.0}),
          FromTransferFunction({1.0}, {1.0, 3.0, 2.0, 0.0}),
          FromTransferFunction({2.0, 1.0}, {1.0, 2.0, 2.0, 0.0}),
          testing::ModalSystem({1.0, 6.0}, {0.2, 0.05}, 7)};
}

const double kSkews[] = {-2.0, -1.0, -0.5, 0.0, 0.5, 1.0, 2.0};

TEST(DiskMargin, ConstructedPerturbationDestabilisesWhateverTheSkew) {
  for (const StateSpace& loop : Loops()) {
    for (double skew : kSkews) {
      const DiskMarginResult d = DiskMargin(loop, skew);
      ASSERT_EQ(d.status, AnalysisStatus::kConverged) << skew;
      ASSERT_TRUE(std::isfinite(d.frequency_rad_s));
      const Eigen::VectorXcd poles = PolesWithGain(loop, d.f0);
      double nearest = std::numeric_limits<double>::infinity();
      for (Eigen::Index i = 0; i < poles.size(); ++i)
        nearest = std::min(nearest, std::abs(poles(i) - Complex(0.0, d.frequency_rad_s)));
      EXPECT_LE(nearest, 1e-9 * std::max(1.0, d.frequency_rad_s)) << "skew " << skew;
    }
  }
}

TEST(DiskMargin, ThePerturbationLiesOnTheBoundaryOfTheDisk) {
  for (const StateSpace& loop : Loops()) {
    for (double skew : kSkews) {
      const DiskMarginResult d = DiskMargin(loop, skew);
      EXPECT_LE(RelativeError(std::abs(d.delta0), d.alpha), 1e-13);
      EXPECT_LE(RelativeError(DeltaFor(d.f0, skew), d.alpha), 1e-12);
      // 1 + f0 L(j w0) = 0, multiplied through by S = 1/(1 + L) so that it also holds where
      // L has a pole (an integrator at w0 = 0): S + f0 (1 - S) = 0.
      const Complex s =
          FrequencyEvaluator(SensitivitySystem(loop)).Evaluate(d.frequency_rad_s)(0, 0);
      EXPECT_LE(std::abs(s + d.f0 * (1.0 - s)), 1e-12) << "skew " << skew;
    }
  }
}

TEST(DiskMargin, NoGainInsideTheDiskDestabilises) {
  for (const StateSpace& loop : Loops()) {
    for (double skew : {-1.0, 0.0, 1.0}) {
      const DiskMarginResult d = DiskMargin(loop, skew);
      const double a = 0.5 * (1.0 - skew), b = 0.5 * (1.0 + skew);
      for (int k = 0; k < 64; ++k) {
        const Complex delta = 0.999 * d.alpha * std::polar(1.0, 2.0 * std::numbers::pi * k / 64);
        const Complex f = (1.0 + a * delta) / (1.0 - b * delta);
        const Eigen::VectorXcd poles = PolesWithGain(loop, f);
        EXPECT_LT(poles.real().maxCoeff(), 0.0) << "skew " << skew << " point " << k;
      }
    }
  }
}

TEST(DiskMargin, GainRangeIsWhereTheDiskMeetsTheRealAxis) {
  for (double skew : kSkews) {
    for (double alpha : {0.1, 0.45, 0.9}) {
      const DiskGainRange r = DiskGainRangeFromAlpha(alpha, skew);
      if (r.min > 0.0) {
        EXPECT_LE(RelativeError(DeltaFor(r.min, skew), alpha), 1e-13) << skew;
      }
      if (std::isfinite(r.max)) {
        EXPECT_LE(RelativeError(DeltaFor(r.max, skew), alpha), 1e-13) << skew;
      }
      EXPECT_LT(DeltaFor(0.5 * (r.min + 1.0), skew), alpha);  // the interval is inside
    }
  }
}

TEST(DiskMargin, PhaseMarginIsWhereTheUnitCircleLeavesTheDisk) {
  for (double skew : kSkews) {
    for (double alpha : {0.1, 0.45, 0.9}) {
      const double phi = DiskPhaseMarginDeg(alpha, skew) * std::numbers::pi / 180.0;
      if (phi < std::numbers::pi) {
        EXPECT_LE(RelativeError(DeltaFor(std::polar(1.0, phi), skew), alpha), 1e-12) << skew;
        EXPECT_GT(DeltaFor(std::polar(1.0, phi * 1.001), skew), alpha);
      } else {
        EXPECT_LE(DeltaFor(-1.0, skew), alpha);
      }
    }
  }
  // The symmetric disk: phi_m = 2 atan(alpha / 2).
  EXPECT_NEAR(DiskPhaseMarginDeg(0.5, 0.0), 2.0 * std::atan(0.25) * 180.0 / std::numbers::pi,
              1e-13);
}

TEST(DiskMargin, NamedSkewsHaveClosedFormGainRanges) {
  // sigma = 1 (the S disk, f = 1/(1 - delta)) and sigma = -1 (the T disk, f = 1 + delta).
  const double alpha = 0.4;
  const DiskGainRange s = DiskGainRangeFromAlpha(alpha, 1.0);
  EXPECT_DOUBLE_EQ(s.min, 1.0 / (1.0 + alpha));
  EXPECT_DOUBLE_EQ(s.max, 1.0 / (1.0 - alpha));
  const DiskGainRange t = DiskGainRangeFromAlpha(alpha, -1.0);
  EXPECT_DOUBLE_EQ(t.min, 1.0 - alpha);
  EXPECT_DOUBLE_EQ(t.max, 1.0 + alpha);
  EXPECT_TRUE(std::isinf(DiskGainRangeFromAlpha(1.0, 1.0).max));
}

TEST(DiskMargin, AnUnstableLoopHasZeroMargin) {
  const DiskMarginResult d = DiskMargin(FromTransferFunction({10.0}, {1.0, 3.0, 2.0, 0.0}));
  EXPECT_EQ(d.status, AnalysisStatus::kUnstable);
  EXPECT_EQ(d.alpha, 0.0);
  EXPECT_EQ(d.gain_min, 1.0);
  EXPECT_EQ(d.gain_max, 1.0);
  EXPECT_FALSE(d.closed_loop_stable);
}

// A 2x2 loop with coupling; breaking channel k and closing the broken loop must give back
// the poles of the whole closed loop, which is what "the others closed" means.
StateSpace CoupledLoop() {
  StateSpace l = testing::RandomStable(6, 21, 2, 2);
  l.C *= 0.8;
  return l;
}

TEST(DiskMargin, LoopAtATimeBreaksOneChannelWithTheOthersClosed) {
  const StateSpace loop = CoupledLoop();
  auto sorted = [](Eigen::VectorXcd v) {
    std::sort(v.data(), v.data() + v.size(), [](Complex a, Complex b) {
      return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
    });
    return v;
  };
  const Eigen::VectorXcd full = sorted(CheckClosedLoopStability(loop).poles);
  for (int k = 0; k < 2; ++k) {
    const StateSpace broken = BreakLoop(loop, k);
    EXPECT_EQ(broken.num_inputs(), 1);
    const Eigen::VectorXcd closed = sorted(CheckClosedLoopStability(broken).poles);
    EXPECT_TRUE(galata::testing::MatrixNear(closed, full, 1e-10, 1e-10)) << "channel " << k;
  }
  const std::vector<DiskMarginResult> margins = LoopAtATimeDiskMargins(loop, 0.0);
  ASSERT_EQ(margins.size(), 2u);
  for (const DiskMarginResult& d : margins) EXPECT_EQ(d.status, AnalysisStatus::kConverged);
}

TEST(DiskMargin, AMimoLoopIsRefusedAndPointedToLoopAtATime) {
  try {
    DiskMargin(CoupledLoop());
    ADD_FAILURE() << "a 2x2 loop was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("LoopAtATimeDiskMargins"), std::string::npos);
  }
  EXPECT_THROW(DiskMargin(Loops()[0], std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  EXPECT_THROW(BreakLoop(CoupledLoop(), 2), std::invalid_argument);
}

}  // namespace
}  // namespace galata::robustness
