// diskmargin --plant --controller --at input|output|both: the loop is built from the plant and
// the controller and broken where asked; the margin at both is at most the margin at either.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "cli_test_support.hpp"

namespace {

using namespace galata::cli::testing;

const char* kPlant =
    "A: [[-1, 0], [0, -2]]\nB: [[1, 0.3], [0, 1]]\nC: [[2, 0], [0.5, 1.5]]\nD: [[0, 0], [0, 0]]\n"
    "inputs: [aileron, rudder]\noutputs: [roll, yaw]\n";
const char* kController = "A: [[-0.5]]\nB: [[1, 0]]\nC: [[0.4], [0]]\nD: [[1, -0.2], [0.1, 0.8]]\n";

TEST(CliDiskmarginAt, BreaksTheLoopWhereAskedAndBothIsTheTightest) {
  const std::string p = WriteInput("at-plant.yaml", kPlant), k = WriteInput("at-controller.yaml", kController);
  double alpha[3] = {0, 0, 0};
  const char* where[3] = {"input", "output", "both"};
  for (int i = 0; i < 3; ++i) {
    const nlohmann::json j = RunJson(Galata() + " diskmargin --plant " + p + " --controller " + k + " --at " + where[i] +
                                     " --multiloop --format json");
    EXPECT_EQ(j["broken_at"], where[i]);
    alpha[i] = j["alpha_lower"].get<double>();
  }
  EXPECT_LE(alpha[2], std::min(alpha[0], alpha[1]));
  // --plot draws the multiloop margin over frequency, and the JSON repeats its marker.
  const std::string svg = (WorkDir() / "multiloop.svg").string();
  const nlohmann::json plotted = RunJson(Galata() + " diskmargin --plant " + p + " --controller " + k +
                                         " --at both --multiloop --format json --plot " + svg);
  std::ifstream in(svg);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("<svg ", 0), 0u);
  EXPECT_NE(text.find("multiloop-disk-margin-plot"), std::string::npos);
  EXPECT_TRUE(plotted.contains("plot"));
  // The channels are named from the plant: its inputs at the input, inputs and outputs at both.
  const nlohmann::json lat = RunJson(Galata() + " diskmargin --plant " + p + " --controller " + k + " --at both --format json");
  ASSERT_EQ(lat["loop_at_a_time"].size(), 4u);
  EXPECT_EQ(lat["loop_at_a_time"][0]["loop"], "aileron");
  EXPECT_EQ(lat["loop_at_a_time"][3]["loop"], "yaw");
}

// The spinning satellite of MathWorks' diskmargin page, P = C (sI - A)^-1 with A = [0 10; -10 0],
// C = [1 10; -10 1], and its static controller K = [1 -2; 0 1] given as a system file with no
// states (D alone), broken at the plant outputs: the page bounds the multiloop margin within
// [0.3754, 0.3762].
TEST(CliDiskmarginAt, AStaticGainControllerFileOnTheMathWorksSatellite) {
  const std::string p = WriteInput("satellite.yaml",
                                   "A: [[0, 10], [-10, 0]]\nB: [[1, 0], [0, 1]]\nC: [[1, 10], [-10, 1]]\nD: [[0, 0], [0, 0]]\n");
  const std::string k = WriteInput("static-k.yaml", "D:\n  - [1, -2]\n  - [0, 1]\n");
  const nlohmann::json j = RunJson(Galata() + " diskmargin --plant " + p + " --controller " + k + " --at output --multiloop --format json");
  EXPECT_EQ(j["broken_at"], "output");
  const double lower = j["alpha_lower"].get<double>(), upper = j["alpha_upper"].get<double>();
  EXPECT_GE(lower, 0.3754 - 5e-5);
  EXPECT_LE(upper, 0.3762 + 5e-5);
  EXPECT_LE(upper - lower, 1e-6 * upper);  // two blocks: mu's bounds meet
}

TEST(CliDiskmarginAt, RefusesIncompleteOrConflictingLoops) {
  const std::string p = WriteInput("at-plant.yaml", kPlant), k = WriteInput("at-controller.yaml", kController);
  ExpectUsageError(Galata() + " diskmargin --plant " + p + " --at input", "--plant, --controller and --at");
  ExpectUsageError(Galata() + " diskmargin --plant " + p + " --controller " + k, "--plant, --controller and --at");
  ExpectUsageError(Galata() + " diskmargin --system " + p + " --plant " + p + " --controller " + k + " --at both", "not both");
  const std::string narrow = WriteInput("at-narrow.yaml", "A: [[-1]]\nB: [[1, 0]]\nC: [[1]]\nD: [[0, 0]]\n");  // one output
  ExpectUsageError(Galata() + " diskmargin --plant " + p + " --controller " + narrow + " --at input", "the controller must take");
  ExpectUsageError(Galata() + " diskmargin --plant " + p + " --controller " + k + " --at middle", "--at");
}

}  // namespace
