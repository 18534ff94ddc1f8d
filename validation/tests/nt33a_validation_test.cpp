// NT-33A flight condition 1 against NASA CR-2144: the trim-and-linearise chain and the
// hand-assembled route. Tolerances come from the source's printed precision.
#include <cmath>

#include <gtest/gtest.h>

#include "galata/core/units.hpp"
#include "galata/analyses/aircraft_modes.hpp"
#include "galata/validation/measurements.hpp"

namespace galata::validation {
namespace {

void ExpectAllPass(const std::vector<Comparison>& comparisons, std::size_t expected_count) {
  EXPECT_EQ(comparisons.size(), expected_count);
  for (const auto& c : comparisons)
    EXPECT_TRUE(c.passes()) << c.symbol << ": " << c.computed << " vs published " << c.published << " ("
                            << c.table << "), " << 100 * c.relative_error << "% > " << 100 * c.gate << "%";
}

TEST(Nt33aChain, TrimResidualIsAtMachinePrecision) {
  const auto& r = Nt33aChain();
  ASSERT_TRUE(r.trim.ok()) << r.trim.solve.message;
  EXPECT_LE(r.trim.solve.residual, 1e-12);
}

TEST(Nt33aChain, TrimSatisfiesTheClosedFormForceBalance) {
  const auto& r = Nt33aChain();
  EXPECT_LT(r.force_balance_lift_error, 1e-12);
  EXPECT_LT(r.force_balance_thrust_error, 1e-12);
}

TEST(Nt33aChain, DynamicPressureAndMachMatchThePublishedFlightCondition) {
  ExpectAllPass(Nt33aTrimComparisons(), 2);
}

TEST(Nt33aChain, TrimAlphaDiffersFromThePublishedValueByTheDragInclinationTerm) {
  const auto& r = Nt33aChain();
  // The trimmed alpha is NOT the printed 2.2 deg...
  EXPECT_GT(std::abs(r.alpha_deg - 2.2), 0.04);
  // ...and the shift from the reference point is exactly the sum of the three terms of the
  // linear lift model, of which the drag inclination that C_L = W/(qS) neglects dominates.
  EXPECT_NEAR(r.alpha_shift_rad, r.drag_inclination_rad + r.weight_term_rad + r.elevator_term_rad, 1e-12);
  EXPECT_LT(r.drag_inclination_rad, 0.0);
  EXPECT_GT(std::abs(r.drag_inclination_rad), 5.0 * (std::abs(r.weight_term_rad) + std::abs(r.elevator_term_rad)));
  // The conventional relation would have given the reference alpha back to within the two
  // small terms: it is the drag inclination that moves alpha off the printed value.
  EXPECT_NEAR(units::RadiansToDegrees(r.drag_inclination_rad), -0.0554, 5e-4);
}

TEST(Nt33aChain, LateralDerivativesMatchTableII7) { ExpectAllPass(Nt33aLateralDerivatives(), 13); }

TEST(Nt33aChain, LongitudinalDerivativesMatchTableII3) {
  ExpectAllPass(Nt33aLongitudinalDerivatives(), 11);
  // Z_w_dot and Z_q are printed as zeros: the model has no alpha-dot or pitch-rate lift.
  const auto& m = Nt33aChain().model;
  EXPECT_EQ(m.aero.CL_alpha_dot, 0.0);
  EXPECT_EQ(m.aero.CL_q, 0.0);
}

TEST(Nt33aChain, AllFiveModesMatchTablesII4AndII8) { ExpectAllPass(Nt33aChainModes(), 9); }

TEST(Nt33aChain, ModesAreIdentifiedByParticipation) {
  const auto& r = Nt33aChain();
  for (const char* label : {"phugoid", "short_period"}) {
    const Mode* m = FindMode(r.longitudinal_modes, label);
    ASSERT_NE(m, nullptr) << label;
    EXPECT_GT(m->label_score, 0.7) << label;
    EXPECT_TRUE(m->oscillatory) << label;
  }
  for (const char* label : {"dutch_roll", "roll_subsidence", "spiral"}) {
    const Mode* m = FindMode(r.lateral_modes, label);
    ASSERT_NE(m, nullptr) << label;
    EXPECT_GT(m->label_score, 0.7) << label;
  }
  EXPECT_TRUE(FindMode(r.lateral_modes, "dutch_roll")->oscillatory);
  EXPECT_FALSE(FindMode(r.lateral_modes, "spiral")->oscillatory);
}

TEST(Nt33aHandAssembled, LateralModesLieWithinTheSourcesOwnRounding) {
  int checked = 0;
  for (const auto& b : Nt33aHandAssembledModes()) {
    if (b.symbol.rfind("spiral", 0) != 0 && b.symbol.rfind("roll", 0) != 0 && b.symbol.rfind("dutch", 0) != 0) continue;
    EXPECT_TRUE(b.within()) << b.symbol << ": " << b.computed << " vs " << b.published << ", |d| " << b.deviation()
                            << " > band " << b.band();
    EXPECT_GT(b.input_band, 0.0) << b.symbol;
    ++checked;
  }
  EXPECT_EQ(checked, 5);
}

TEST(Nt33aHandAssembled, LongitudinalModesOtherThanPhugoidDampingLieWithinTheSourcesOwnRounding) {
  int checked = 0;
  for (const auto& b : Nt33aHandAssembledModes()) {
    if (b.symbol != "phugoid_natural_frequency" && b.symbol.rfind("short_period", 0) != 0) continue;
    EXPECT_TRUE(b.within()) << b.symbol << ": " << b.computed << " vs " << b.published << ", |d| " << b.deviation()
                            << " > band " << b.band();
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

BandComparison PhugoidDamping(bool drop) {
  for (const auto& b : Nt33aHandAssembledModes(drop))
    if (b.symbol == "phugoid_damping_ratio") return b;
  throw std::runtime_error("no phugoid damping");
}

// REGRESSION LOCK (not a validation): holds the known discrepancy at its measured size, so it
// cannot grow unnoticed, and fails if it shrinks (which would mean the assembly changed).
TEST(Nt33aHandAssembled, PhugoidDampingDiscrepancyRegressionLock) {
  const BandComparison b = PhugoidDamping(false);
  EXPECT_FALSE(b.within());
  EXPECT_NEAR(b.computed, 0.09286964, 2e-7);  // measured 2026-12-14, galata 0.3.0
  EXPECT_NEAR((b.computed - b.published) / b.published, -0.0200, 0.0015);
}

TEST(Nt33aHandAssembled, RemovingTheWdotGravityCouplingRecoversThePublishedDamping) {
  const BandComparison literal = PhugoidDamping(false), corrected = PhugoidDamping(true);
  EXPECT_TRUE(corrected.within()) << corrected.computed << " vs " << corrected.published << " band " << corrected.band();
  // That one entry is essentially the whole gap.
  EXPECT_GT(std::abs(corrected.computed - literal.computed), 0.9 * literal.deviation());
  EXPECT_NE(Nt33aHandAssembledLongitudinal(false)(2, 3), 0.0);
  // ... and the nonlinear model has no such entry.
  const auto& chain = Nt33aChain();
  EXPECT_LT(std::abs(chain.linearization.A(4, 7)), 1e-12);
}

}  // namespace
}  // namespace galata::validation
