// galata analyse, the point pipeline from the command line, against the commands it replaces
// (modes --write-system, then margins and diskmargin on the written loop); the schema version
// on every JSON object the tools print.
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_support.hpp"

namespace {

using namespace galata::cli::testing;

double Relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(a), std::abs(b)); }

TEST(CliAnalyse, TheBankLoopIsWhatTheChainedCommandsFind) {
  const nlohmann::json point =
      RunJson(Galata() + " --omit-timing analyse --model " + Model() + " --loop bank:lateral:aileron_rad:phi_rad:0.5 --format json");
  ASSERT_EQ(point.at("status"), "analysed");
  const auto path = (WorkDir() / "analyse-bank.yaml").string();
  ASSERT_EQ(RunCommand(Galata() + " modes --model " + Model() + " --write-system " + path +
                       " --axis lateral --inputs aileron_rad --outputs phi_rad --gain 0.5")
                .code,
            0);
  const nlohmann::json margins = RunJson(Galata() + " margins --system " + path + " --format json");
  const nlohmann::json disk = RunJson(Galata() + " diskmargin --system " + path + " --format json");
  const nlohmann::json& loop = point.at("loops").at(0);
  // The system file carries 17 significant digits: the two routes agree to rounding.
  EXPECT_LT(Relative(loop.at("margins").at("phase_margin_deg"), margins.at("phase_margin_deg")), 1e-12);
  EXPECT_LT(Relative(loop.at("margins").at("delay_margin_s"), margins.at("delay_margin_s")), 1e-12);
  EXPECT_TRUE(loop.at("margins").at("gain_margin").is_null());
  EXPECT_TRUE(margins.at("gain_margin").is_null());
  EXPECT_LT(Relative(loop.at("disk_margins").at(0).at("alpha"), disk.at("alpha")), 1e-12);
  // The trim is the one galata-trim prints.
  const nlohmann::json trim = RunJson(GalataTrim() + " --omit-timing --model " + Model() + " --format json");
  EXPECT_EQ(point.at("trim").at("alpha_rad"), trim.at("alpha_rad"));
  EXPECT_EQ(point.at("modes").at("lateral").size(), 3u);
  EXPECT_EQ(point.at("modes").at("longitudinal").size(), 2u);
}

TEST(CliAnalyse, RefusesAMalformedLoopWithExitTwo) {
  ExpectUsageError(Galata() + " analyse --model " + Model() + " --loop bank:lateral:aileron_rad:phi_rad", "five or six fields");
  ExpectUsageError(Galata() + " analyse --model " + Model() + " --loop bank:sideways:aileron_rad:phi_rad:1", "unknown axis 'sideways'");
  ExpectUsageError(Galata() + " analyse --model " + Model() + " --loop bank:lateral:aileron_rad:phi_rad:nan", "not a finite number");
  ExpectUsageError(Galata() + " analyse --model " + Model() + " --loop bank:lateral:aileron_rad:phi_rad:1:sideways",
                   "neither negative nor positive");
  ExpectUsageError(Galata() + " analyse --model " + Model() + " --loop bank:lateral:elevator_rad:phi_rad:1",
                   "input 'elevator_rad' is not one of: aileron_rad, rudder_rad");
  ExpectUsageError(Galata() + " analyse --model " + Model() + " --loop bank:lateral:aileron_rad,:phi_rad:1", "an empty name");
  ExpectUsageError(Galata() + " analyse --model " + Model() + " --loop lat:lateral:aileron_rad,rudder_rad:phi_rad,beta_rad:1,2,3",
                   "3 gains for 2 inputs");
}

// One gain per input, and the sideslip output the lateral plant adds to its states.
TEST(CliAnalyse, ALoopTakesOneGainPerInputAndTheSideslipOutput) {
  const Output o = RunCommand(Galata() + " analyse --model " + Model() +
                              " --loop lat:lateral:aileron_rad,rudder_rad:phi_rad,beta_rad:0.5,2 --format json");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto loop = nlohmann::json::parse(o.out).at("loops").at(0);
  EXPECT_EQ(loop.at("outputs"), (std::vector<std::string>{"phi_rad", "beta_rad"}));
  EXPECT_EQ(loop.at("channel_gains"), (std::vector<double>{0.5, 2.0}));
  EXPECT_EQ(loop.at("disk_margins").size(), 2u);  // loop at a time
}

TEST(CliAnalyse, APointThatDoesNotTrimExitsOneWithTheReasonAndTheRecord) {
  const Output o = RunCommand(Galata() + " analyse --model " + Model() + " --airspeed-m-s 10 --format json");
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.err.find("not_trimmed"), std::string::npos) << o.err;
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j.at("status"), "not_trimmed");
  EXPECT_TRUE(j.at("linearization").is_null());
}

TEST(CliJson, EveryObjectDocumentCarriesTheSchemaVersion) {
  const std::string loop = WriteInput("schema-loop.yaml", "A: [[0, 1], [-1, -0.2]]\nB: [[0], [1]]\nC: [[1, 0]]\nD: [[0]]\n");
  const std::string care = WriteInput("schema-care.yaml", "type: continuous\nA: [[0, 1], [0, 0]]\nB: [[0], [1]]\nQ: [[1, 0], [0, 1]]\nR: [[1]]\n");
  for (const std::string& c :
       {GalataTrim() + " --model " + Model(), Galata() + " linearize --model " + Model(), Galata() + " modes --model " + Model(),
        Galata() + " analyse --model " + Model(), Galata() + " freqresp --system " + loop,
        Galata() + " margins --system " + loop, Galata() + " diskmargin --system " + loop,
        Galata() + " hinfnorm --system " + loop, Galata() + " sigma --system " + loop,
        Galata() + " sensitivity --system " + loop, Galata() + " riccati --problem " + care,
        Galata() + " lqr --problem " + care}) {
    const nlohmann::json j = RunJson(c + " --format json");
    EXPECT_EQ(j.value("schema_version", 0), 1) << c;
  }
}

}  // namespace
