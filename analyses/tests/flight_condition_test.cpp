// The point pipeline against the steps chained by hand, and its refusals.
#include "galata/analyses/flight_condition.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "galata/models/model_file.hpp"
#include "galata/testing/matrix_compare.hpp"

namespace galata {
namespace {

const AircraftModel& Nt33a() {
  static const AircraftModel m = LoadAircraftModel(galata::testing::SourcePath("models/nt33a/nt33a-fc1.yaml"));
  return m;
}

TrimProblem Level() {
  const auto& fc = Nt33a().flight_condition;
  return TrimProblem::Make(Nt33a(), Manoeuvre::kStraight, fc.altitude_m, fc.airspeed_m_s, 0.0);
}

LoopDeclaration BankLoop() { return {{"bank", {"aileron_rad"}, {"phi_rad"}, 0.5, FeedbackSign::kNegative}, PlantAxis::kLateral}; }

// The air-data outputs against their closed forms at the trim's body velocity (u, v, w):
// alpha = atan2(w, u), beta = asin(v / V), differentiated by hand.
TEST(PointPipeline, LoopPlantsAppendTheLinearisedAirDataAngles) {
  const TrimResult t = Trim(Nt33a(), Level(), SolverId::kNewton);
  ASSERT_TRUE(t.ok());
  const Linearization lin = Linearize(Nt33a(), FlightStateAt(*t.point), FlightInputsAt(*t.point), LinearizationMethod::kAutodiff);
  const double u = lin.x0(0), v = lin.x0(1), w = lin.x0(2), V2 = u * u + v * v + w * w;
  const StateSpace lon = LoopPlant(lin, PlantAxis::kLongitudinal);
  ASSERT_EQ(lon.outputs.back(), "alpha_rad");
  EXPECT_DOUBLE_EQ(lon.C(4, 0), -w / (u * u + w * w));
  EXPECT_DOUBLE_EQ(lon.C(4, 1), u / (u * u + w * w));
  EXPECT_EQ(lon.C(4, 2), 0.0);
  const StateSpace lat = LoopPlant(lin, PlantAxis::kLateral);
  ASSERT_EQ(lat.outputs.back(), "beta_rad");
  EXPECT_NEAR(lat.C(4, 0), 1.0 / std::sqrt(V2), 1e-15 / std::sqrt(V2));  // wings level, no sideslip
  EXPECT_EQ(lat.C.rightCols(3).row(4).norm(), 0.0);
  EXPECT_EQ(lat.C.topRows(4), Eigen::MatrixXd::Identity(4, 4));  // the states, as before
  const StateSpace full = LoopPlant(lin, PlantAxis::kFull);
  ASSERT_EQ(full.num_outputs(), 14);
  EXPECT_EQ(full.outputs[12], "alpha_rad");
  EXPECT_EQ(full.outputs[13], "beta_rad");
  // d beta / du by a central difference of asin(v / V) in u.
  const double h = 1e-4 * std::abs(u);
  auto beta = [&](double uu) { return std::asin(v / std::sqrt(uu * uu + v * v + w * w)); };
  EXPECT_NEAR(full.C(13, 0), (beta(u + h) - beta(u - h)) / (2.0 * h), 1e-12);
}

TEST(PointPipeline, EveryStepEqualsTheStepChainedByHand) {
  PointAnalysisOptions o;
  o.loops = {BankLoop()};
  const FlightConditionAnalysis r = AnalyseFlightCondition(Nt33a(), Level(), o);
  ASSERT_TRUE(r.ok()) << r.message;

  const TrimResult t = Trim(Nt33a(), Level(), SolverId::kCeres);
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(r.trim.point->z, t.point->z);
  const Linearization lin = Linearize(Nt33a(), FlightStateAt(*t.point), FlightInputsAt(*t.point), LinearizationMethod::kAutodiff);
  EXPECT_EQ(r.linearization->A, lin.A);
  EXPECT_EQ(r.linearization->B, lin.B);
  const std::vector<Mode> lat = LateralModes(LateralSubsystem(lin));
  ASSERT_EQ(r.lateral_modes.size(), lat.size());
  for (std::size_t i = 0; i < lat.size(); ++i) {
    EXPECT_EQ(r.lateral_modes[i].label, lat[i].label);
    EXPECT_EQ(r.lateral_modes[i].eigenvalue, lat[i].eigenvalue);
  }

  // The hand-built loop of the bank-angle example: 0.5 x aileron column, the phi row.
  const StateSpace lateral = LateralSubsystem(lin);
  StateSpace loop;
  loop.A = lateral.A;
  loop.B = 0.5 * lateral.B.col(0);
  loop.C = lateral.C.row(3);
  loop.D = Eigen::MatrixXd::Zero(1, 1);
  ASSERT_EQ(r.loops.size(), 1u);
  const LoopAnalysis& a = r.loops[0];
  EXPECT_EQ(a.loop.B, loop.B);
  EXPECT_EQ(a.loop.C, loop.C);
  const robustness::MarginReport m = robustness::StabilityMargins(loop);
  ASSERT_TRUE(a.margins.has_value());
  EXPECT_EQ(a.margins->phase_margin_deg, m.phase_margin_deg);
  EXPECT_EQ(a.margins->gain_margin, m.gain_margin);
  ASSERT_EQ(a.disk_margins.size(), 1u);
  EXPECT_EQ(a.disk_margins[0].alpha, robustness::DiskMargin(loop).alpha);
  ASSERT_TRUE(a.sensitivity && a.hinf_norm);
  EXPECT_EQ(a.sensitivity->ms, robustness::SensitivityPeaks(loop).ms);
  EXPECT_EQ(a.hinf_norm->norm, robustness::HinfNorm(loop).norm);
  EXPECT_TRUE(a.notes.empty());
}

TEST(PointPipeline, TheBankLoopHasAnInfiniteGainMarginAndAFiniteDiskMargin) {
  PointAnalysisOptions o;
  o.loops = {BankLoop()};
  const FlightConditionAnalysis r = AnalyseFlightCondition(Nt33a(), Level(), o);
  ASSERT_TRUE(r.ok()) << r.message;
  const LoopAnalysis& a = r.loops[0];
  EXPECT_TRUE(a.margins->closed_loop_stable);
  EXPECT_TRUE(std::isinf(a.margins->gain_margin));
  EXPECT_TRUE(std::isfinite(a.disk_margins[0].alpha));
  EXPECT_LT(a.disk_margins[0].alpha, 2.0);
}

TEST(PointPipeline, ACrossCheckComparesTheTwoLinearisations) {
  PointAnalysisOptions o;
  o.cross_check = true;
  const FlightConditionAnalysis r = AnalyseFlightCondition(Nt33a(), Level(), o);
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r.cross_check.has_value());
  EXPECT_TRUE(r.cross_check->within_estimate) << r.cross_check->worst_entry;
  EXPECT_EQ(r.cross_check_linearization->method, "central_difference_richardson");
}

TEST(PointPipeline, AConditionThatDoesNotTrimStopsThereWithItsReason) {
  const auto& fc = Nt33a().flight_condition;
  // 10 m/s is far below the stall: no trim exists within the control limits.
  const TrimProblem slow = TrimProblem::Make(Nt33a(), Manoeuvre::kStraight, fc.altitude_m, 10.0, 0.0);
  PointAnalysisOptions o;
  o.loops = {BankLoop()};
  const FlightConditionAnalysis r = AnalyseFlightCondition(Nt33a(), slow, o);
  EXPECT_EQ(r.status, PointStatus::kNotTrimmed);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.message.find("did not trim with ceres"), std::string::npos) << r.message;
  EXPECT_FALSE(r.linearization.has_value());
  EXPECT_TRUE(r.loops.empty());
  EXPECT_TRUE(r.lateral_modes.empty());
}

TEST(PointPipeline, AMimoLoopSaysWhichAnalysesNeedOneChannel) {
  PointAnalysisOptions o;
  o.loops = {{{"lateral", {"aileron_rad", "rudder_rad"}, {"phi_rad", "r_rad_s"}, 1.0, FeedbackSign::kNegative},
              PlantAxis::kLateral}};
  const FlightConditionAnalysis r = AnalyseFlightCondition(Nt33a(), Level(), o);
  ASSERT_TRUE(r.ok());
  const LoopAnalysis& a = r.loops[0];
  EXPECT_FALSE(a.margins.has_value());
  ASSERT_EQ(a.notes.size(), 1u);
  EXPECT_NE(a.notes[0].find("need a SISO loop, this one is 2x2"), std::string::npos) << a.notes[0];
  EXPECT_EQ(a.disk_margins.size(), 2u);  // loop at a time
  EXPECT_TRUE(a.sensitivity.has_value());
}

TEST(PointPipeline, ALoopNamingAChannelThePlantLacksIsRefused) {
  PointAnalysisOptions o;
  o.loops = {{{"pitch", {"elevator_rad"}, {"theta_rad"}, 1.0, FeedbackSign::kNegative}, PlantAxis::kLateral}};
  EXPECT_THROW(AnalyseFlightCondition(Nt33a(), Level(), o), UnknownChannel);
}

TEST(PointPipeline, AxesAreParsedByNameOnly) {
  EXPECT_EQ(ParsePlantAxis("longitudinal"), PlantAxis::kLongitudinal);
  EXPECT_EQ(ParsePlantAxis("full"), PlantAxis::kFull);
  EXPECT_THROW(ParsePlantAxis("Lateral"), std::invalid_argument);
}

}  // namespace
}  // namespace galata
