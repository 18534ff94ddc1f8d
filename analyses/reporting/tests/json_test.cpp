// The JSON writers: the document envelope, numbers JSON cannot hold, and the point pipeline's
// record against the result it describes.
#include "galata/reporting/json.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "galata/models/model_file.hpp"
#include "galata/testing/matrix_compare.hpp"

namespace galata::reporting {
namespace {

TEST(Json, EveryDocumentCarriesTheSchemaVersion) {
  const nlohmann::json j = nlohmann::json::parse(Document({{"status", "converged"}}));
  EXPECT_EQ(j.at("schema_version"), kJsonSchemaVersion);
  EXPECT_EQ(j.at("status"), "converged");
}

TEST(Json, NumbersJsonCannotHoldAreNull) {
  EXPECT_TRUE(JsonNumber(std::numeric_limits<double>::infinity()).is_null());
  EXPECT_TRUE(JsonNumber(-std::numeric_limits<double>::infinity()).is_null());
  EXPECT_TRUE(JsonNumber(std::nan("")).is_null());
  EXPECT_EQ(JsonNumber(-0.5), -0.5);
  const Eigen::MatrixXd m = (Eigen::MatrixXd(2, 3) << 1, 2, 3, 4, std::nan(""), 6).finished();
  const nlohmann::json mj = MatrixJson(m);
  ASSERT_EQ(mj.size(), 2u);
  ASSERT_EQ(mj[0].size(), 3u);
  EXPECT_EQ(mj[0][2], 3.0);
  EXPECT_TRUE(mj[1][1].is_null());
}

TEST(Json, ThePointRecordSaysWhatTheResultHolds) {
  const AircraftModel model = LoadAircraftModel(galata::testing::SourcePath("models/nt33a/nt33a-fc1.yaml"));
  const auto& fc = model.flight_condition;
  PointAnalysisOptions o;
  o.loops = {{{"bank", {"aileron_rad"}, {"phi_rad"}, 0.5, FeedbackSign::kNegative}, PlantAxis::kLateral}};
  const FlightConditionAnalysis r =
      AnalyseFlightCondition(model, TrimProblem::Make(model, Manoeuvre::kStraight, fc.altitude_m, fc.airspeed_m_s, 0.0), o);
  ASSERT_TRUE(r.ok());
  const nlohmann::json j = ToJson(r, {.include_timing = false});
  EXPECT_EQ(j.at("status"), "analysed");
  EXPECT_EQ(j.at("trim").at("alpha_rad"), r.trim.point->alpha_rad());
  EXPECT_FALSE(j.at("trim").contains("wall_time_s"));
  EXPECT_EQ(j.at("linearization").at("A")[0][0], r.linearization->A(0, 0));
  EXPECT_EQ(j.at("modes").at("lateral").size(), r.lateral_modes.size());
  const nlohmann::json& loop = j.at("loops").at(0);
  EXPECT_EQ(loop.at("name"), "bank");
  EXPECT_EQ(loop.at("feedback"), "negative");
  EXPECT_EQ(loop.at("margins").at("phase_margin_deg"), r.loops[0].margins->phase_margin_deg);
  EXPECT_TRUE(loop.at("margins").at("gain_margin").is_null());  // infinite
  EXPECT_EQ(loop.at("disk_margins").at(0).at("alpha"), r.loops[0].disk_margins[0].alpha);
  EXPECT_EQ(loop.at("hinf_norm").at("norm"), r.loops[0].hinf_norm->norm);
}

TEST(Json, APointThatDidNotTrimHasNothingDownstreamAndItsLastIterateIsLabelled) {
  const AircraftModel model = LoadAircraftModel(galata::testing::SourcePath("models/nt33a/nt33a-fc1.yaml"));
  const FlightConditionAnalysis r = AnalyseFlightCondition(
      model, TrimProblem::Make(model, Manoeuvre::kStraight, model.flight_condition.altitude_m, 10.0, 0.0));
  ASSERT_EQ(r.status, PointStatus::kNotTrimmed);
  const nlohmann::json j = ToJson(r);
  EXPECT_EQ(j.at("status"), "not_trimmed");
  EXPECT_TRUE(j.at("linearization").is_null());
  EXPECT_TRUE(j.at("trim").at("alpha_rad").is_null());
  EXPECT_TRUE(j.at("trim").contains("last_iterate_not_a_trim"));
  EXPECT_TRUE(j.at("loops").empty());
}

}  // namespace
}  // namespace galata::reporting
