// Validation against the worked example of P. Seiler, A. Packard and P. Gahinet, "An
// Introduction to Disk Margins", IEEE CSM 40(5), 2020 (validation/reference/
// seiler2020_disk_margin.csv). A computed value agrees when it rounds to the printed one:
// the tolerance is half a unit in the source's last printed place, not a chosen number.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

#include "galata/robustness/disk_margin.hpp"
#include "galata/robustness/frequency_evaluator.hpp"
#include "galata/robustness/loop_transforms.hpp"
#include "galata/robustness/margins.hpp"
#include "galata/testing/matrix_compare.hpp"
#include "reference_table.hpp"
#include "test_systems.hpp"

namespace galata::robustness {
namespace {

using galata::testing::RelativeError;
using testing::Complex;
using testing::ReferenceValue;

class DiskMarginSeiler2020 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    table_ = new std::map<std::string, ReferenceValue>(testing::ReadReferenceTable(
        galata::testing::SourcePath("validation/reference/seiler2020_disk_margin.csv")));
  }
  static void TearDownTestSuite() {
    delete table_;
    table_ = nullptr;
  }
  static const ReferenceValue& Ref(const std::string& key) { return table_->at(key); }
  static StateSpace Loop() {
    return testing::FromTransferFunction({25.0}, {1.0, 10.0, 10.0, 10.0});
  }
  // Rounds to the printed value.
  static ::testing::AssertionResult Reproduces(double computed, const std::string& key) {
    const ReferenceValue& r = Ref(key);
    if (std::abs(computed - r.value) <= r.half_unit) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << key << ": computed " << computed << " does not round to the printed " << r.printed
           << " (" << testing::LastPlaceUnits(computed, r) << " units in the last place, at "
           << r.location << ")";
  }
  // delta(w) = 1 / (S(jw) - 1/2) and the loop gain f it maps to, at any frequency.
  static Complex DeltaAt(double w) {
    const Complex s = FrequencyEvaluator(SensitivitySystem(Loop())).Evaluate(w)(0, 0);
    return 1.0 / (s - 0.5);
  }
  static Complex FAt(double w) {
    const Complex d = DeltaAt(w);
    return (1.0 + 0.5 * d) / (1.0 - 0.5 * d);
  }
  static bool PerturbationPrintedAt(double w) {
    const Complex d = DeltaAt(w), f = FAt(w);
    return std::abs(d.real() - Ref("delta0_real").value) <= Ref("delta0_real").half_unit &&
           std::abs(d.imag() - Ref("delta0_imag").value) <= Ref("delta0_imag").half_unit &&
           std::abs(f.real() - Ref("f0_real").value) <= Ref("f0_real").half_unit &&
           std::abs(f.imag() - Ref("f0_imag").value) <= Ref("f0_imag").half_unit;
  }

  static std::map<std::string, ReferenceValue>* table_;
};

std::map<std::string, ReferenceValue>* DiskMarginSeiler2020::table_ = nullptr;

TEST_F(DiskMarginSeiler2020, ClassicalMarginsMatchThePublishedValuesAndTheClosedForm) {
  const MarginReport m = StabilityMargins(Loop());
  ASSERT_EQ(m.gain_margins.size(), 1u);
  ASSERT_EQ(m.phase_margins.size(), 1u);
  EXPECT_TRUE(Reproduces(m.gain_margin, "classical_gain_margin"));
  EXPECT_TRUE(Reproduces(m.phase_margin_deg, "classical_phase_margin"));
  // Closed form: Im L = 0 at w = sqrt(10), where L = -25/90.
  EXPECT_LE(RelativeError(m.gain_margin, 90.0 / 25.0), 1e-14);
}

TEST_F(DiskMarginSeiler2020, SymmetricDiskMarginMatchesThePublishedValues) {
  const DiskMarginResult d = DiskMargin(Loop(), 0.0);
  ASSERT_EQ(d.status, AnalysisStatus::kConverged);
  EXPECT_TRUE(d.norm.is_exact);
  EXPECT_TRUE(Reproduces(d.peak, "peak_of_s_minus_half"));
  EXPECT_TRUE(Reproduces(d.alpha, "disk_margin_alpha"));
  EXPECT_TRUE(Reproduces(d.gain_min, "gain_range_min"));
  EXPECT_TRUE(Reproduces(d.gain_max, "gain_range_max"));
}

TEST_F(DiskMarginSeiler2020, AgreesWithTheVendorsPublishedOutputIncludingThePhaseMargin) {
  const DiskMarginResult d = DiskMargin(Loop(), 0.0);
  EXPECT_EQ(Ref("vendor_phase_margin").origin, "vendor");
  EXPECT_TRUE(Reproduces(d.alpha, "vendor_disk_margin"));
  EXPECT_TRUE(Reproduces(d.gain_min, "vendor_gain_min"));
  EXPECT_TRUE(Reproduces(d.gain_max, "vendor_gain_max"));
  EXPECT_TRUE(Reproduces(d.phase_margin_deg, "vendor_phase_margin"));
}

TEST_F(DiskMarginSeiler2020, TheConstructedPerturbationActuallyDestabilisesTheLoop) {
  const StateSpace loop = Loop();
  const DiskMarginResult d = DiskMargin(loop, 0.0);
  auto poles = [&](Complex f) {
    const Eigen::MatrixXcd a =
        loop.A.cast<Complex>() - f * loop.B.cast<Complex>() * loop.C.cast<Complex>();
    return testing::Eigenvalues(a);
  };
  // galata's f0 puts a closed-loop pole on the imaginary axis at omega_0 ...
  const Eigen::VectorXcd p = poles(d.f0);
  double nearest = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < p.size(); ++i)
    nearest = std::min(nearest, std::abs(p(i) - Complex(0.0, d.frequency_rad_s)));
  EXPECT_LE(nearest, 1e-10);
  // ... and the paper's printed f0, within its own rounding, straddles the axis: some corner
  // of its rounding box is stable and some is not.
  const ReferenceValue &re = Ref("f0_real"), &im = Ref("f0_imag");
  int stable = 0, unstable = 0;
  for (double dr : {-1.0, 1.0})
    for (double di : {-1.0, 1.0}) {
      const Complex f(re.value + dr * re.half_unit, im.value + di * im.half_unit);
      (poles(f).real().maxCoeff() < 0.0 ? stable : unstable) += 1;
    }
  EXPECT_GT(stable, 0);
  EXPECT_GT(unstable, 0);
}

TEST_F(DiskMarginSeiler2020, PublishedPerturbationIsReproducedNearTheComputedPeak) {
  // The printed delta_0 and f_0 are all reproduced at some frequency within the printed
  // precision of galata's omega_0 (half a unit of a 3-figure frequency, 0.005 rad/s) ...
  const DiskMarginResult d = DiskMargin(Loop(), 0.0);
  const double w0 = d.frequency_rad_s, half = Ref("critical_frequency").half_unit;
  bool reproduced_near_w0 = false;
  for (int k = -500; k <= 500 && !reproduced_near_w0; ++k)
    reproduced_near_w0 = PerturbationPrintedAt(w0 + half * k / 500.0);
  EXPECT_TRUE(reproduced_near_w0) << "omega_0 = " << w0;
  // ... and at no frequency that rounds to the printed omega_0 = 1.94.
  const double printed = Ref("critical_frequency").value;
  for (int k = -500; k <= 500; ++k)
    EXPECT_FALSE(PerturbationPrintedAt(printed + half * k / 500.0)) << k;
}

// The inconsistency is the source's, and is asserted so that a future resolution of it (a
// corrected reading of the paper) fails loudly instead of passing quietly.
TEST_F(DiskMarginSeiler2020, PublishedCriticalFrequencyDisagreesWithItsOwnPublishedPerturbation) {
  const double printed = Ref("critical_frequency").value;
  const double at_printed = DeltaAt(printed).real();
  EXPECT_GT(testing::LastPlaceUnits(at_printed, Ref("delta0_real")), 10.0)
      << "Re delta_0 at the printed omega_0 = " << at_printed;
  const DiskMarginResult d = DiskMargin(Loop(), 0.0);
  EXPECT_GT(std::abs(d.frequency_rad_s - printed), Ref("critical_frequency").half_unit);
  // The peak is flat there: the printed omega_0 costs almost nothing in the margin itself.
  EXPECT_TRUE(Reproduces(1.0 / std::abs(DeltaAt(printed)), "peak_of_s_minus_half"));
}

}  // namespace
}  // namespace galata::robustness
