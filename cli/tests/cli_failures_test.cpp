// How the tools fail: every exit 1 says why on stderr, CSV keeps its status and evidence,
// write failures are errors, no NaN reaches the output, and messages name what the user wrote.
// Each test was written against a defect of the hostile-input probe and failed before its fix.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_test_support.hpp"

namespace {

using namespace galata::cli::testing;

// L = 10/(s + 1)^3: the closed loop is unstable (phase crossover at sqrt 3, |L| = 1.25 there).
const char* kUnstableLoop = R"(A: [[-1, 0, 0], [1, -1, 0], [0, 1, -1]]
B: [[10], [0], [0]]
C: [[0, 0, 1]]
D: [[0]]
)";
// 1 + D = 0: not well posed.
const char* kIllPosedLoop = "A: [[-1]]\nB: [[1]]\nC: [[1]]\nD: [[-1]]\n";
// G = 2/(s - 1): unstable, so its H-infinity norm is infinite.
const char* kUnstablePlant = "A: [[1]]\nB: [[1]]\nC: [[2]]\nD: [[0]]\n";
const char* kLag = "A: [[-1]]\nB: [[1]]\nC: [[1]]\nD: [[0]]\n";
// The spinning satellite (Doyle): loop at a time, alpha = 2 with the peak at w -> inf.
const char* kSatellite = R"(A: [[0, 10], [-10, 0]]
B: [[1, 0], [0, 1]]
C: [[1, 10], [-10, 1]]
D: [[0, 0], [0, 0]]
)";

TEST(CliFailures, MarginsCsvOfAnUnstableClosedLoopSaysSo) {
  const Output o = RunCommand(Galata() + " margins --system " + WriteInput("unstable.yaml", kUnstableLoop) + " --format csv");
  ASSERT_EQ(o.code, 0) << o.err;
  const auto rows = ParseCsv(o.out);
  ASSERT_GE(rows.size(), 2u);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][Column(rows[0], "closed_loop_stability")], "unstable");
    EXPECT_NE(rows[i][Column(rows[0], "notes")].find("unstable"), std::string::npos);
  }
}

TEST(CliFailures, EveryExitOneSaysWhyOnStderrWhateverTheFormat) {
  const std::string ill = WriteInput("ill.yaml", kIllPosedLoop), unstable = WriteInput("plant.yaml", kUnstablePlant);
  for (const std::string format : {"table", "json", "csv"}) {
    SCOPED_TRACE(format);
    for (const std::string command :
         {Galata() + " margins --system " + ill, Galata() + " diskmargin --system " + ill,
          Galata() + " sensitivity --system " + ill, Galata() + " hinfnorm --system " + unstable,
          Galata() + " sigma --system " + unstable}) {
      const Output o = RunCommand(command + " --format " + format);
      EXPECT_EQ(o.code, 1) << command << "\n" << o.err;
      EXPECT_GT(o.err.size(), 20u) << command << ": no reason on stderr";
      EXPECT_EQ(o.err.find("no reason was recorded"), std::string::npos) << o.err;
    }
  }
  // The ill-posed CSV is more than a header: one row with the status.
  const auto rows = ParseCsv(RunCommand(Galata() + " margins --system " + ill + " --format csv").out);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][Column(rows[0], "status")], "ill_posed");
}

TEST(CliFailures, ASingularFeedthroughIsOneOutcomeOnEveryCommand) {
  // margins, diskmargin and sensitivity: status ill_posed, exit 1; MIMO names the loop as printed.
  const std::string ill = WriteInput("ill.yaml", kIllPosedLoop);
  for (const char* command : {"margins", "diskmargin", "sensitivity"}) {
    const Output o = RunCommand(Galata() + " " + command + " --system " + ill + " --format json");
    EXPECT_EQ(o.code, 1) << command << "\n" << o.err;
    EXPECT_NE(o.out.find("ill_posed"), std::string::npos) << command << "\n" << o.out;
  }
  const std::string mimo = WriteInput("mimo-ill.yaml", R"(inputs: [aileron, rudder]
outputs: [phi, beta]
A: [[-1, 0], [0, -1]]
B: [[1, 0], [0, 1]]
C: [[1, 0], [0, 1]]
D: [[0, 0], [0, -1]]
)");
  const Output o = RunCommand(Galata() + " diskmargin --system " + mimo);
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_NE(o.err.find("loop aileron"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("channel 0"), std::string::npos) << o.err;
}

TEST(CliFailures, SigmaOfAnUnstableSystemFailsWithoutPrintingNan) {
  const Output o = RunCommand(Galata() + " sigma --system " + WriteInput("plant.yaml", kUnstablePlant));
  EXPECT_EQ(o.code, 1);
  EXPECT_EQ(o.out.find("nan"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("not certified"), std::string::npos) << o.out;
  EXPECT_NE(o.err.find("infinite"), std::string::npos) << o.err;
}

TEST(CliFailures, NoNanReachesTheOutputOfTheDiskMargin) {
  for (const std::string format : {"table", "json", "csv"}) {
    const Output o = RunCommand(Galata() + " diskmargin --system " + WriteInput("sat.yaml", kSatellite) + " --format " + format);
    EXPECT_EQ(o.code, 0) << o.err;
    EXPECT_EQ(o.out.find("nan"), std::string::npos) << format << "\n" << o.out;
  }
  ExpectUsageError(Galata() + " diskmargin --system " + WriteInput("lag.yaml", kLag) + " --skew 1e300", "[-1000, 1000]");
}

TEST(CliFailures, WriteFailuresAreErrors) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  for (const std::string command : {Galata() + " atmosphere --altitude-m 0",
                                    Galata() + " margins --system " + WriteInput("lag.yaml", kLag) + " --format json"}) {
    const Output full = RunCommand(command + " > /dev/full");
    EXPECT_EQ(full.code, 1) << command;
    EXPECT_NE(full.err.find("could not write"), std::string::npos) << full.err;
    const Output closed = RunCommand(command + " >&-");
    EXPECT_EQ(closed.code, 1) << command;
  }
}

TEST(CliFailures, HinfnormToleranceIsBoundedAndNamesTheOption) {
  const std::string lag = WriteInput("lag.yaml", kLag);
  ExpectUsageError(Galata() + " hinfnorm --system " + lag + " --tolerance 0.9", "--tolerance");
  ExpectUsageError(Galata() + " hinfnorm --system " + lag + " --tolerance 0", "--tolerance");
  const Output o = RunCommand(Galata() + " hinfnorm --system " + lag + " --tolerance 0.9");
  EXPECT_EQ(o.err.find("HinfNormOptions"), std::string::npos) << o.err;
}

TEST(CliFailures, FreqrespMarksAPoleOnTheUnitCircle) {
  // A rotation by pi/4 at Ts = 0.1: poles exp(+-j pi/4), hit exactly at w = 2.5 pi rad/s,
  // where the rounded solve was huge but finite and no hit was reported.
  const std::string sys = WriteInput("rot.yaml", R"(sample_time_s: 0.1
A: [[0.70710678118654757, -0.70710678118654746], [0.70710678118654746, 0.70710678118654757]]
B: [[1], [0]]
C: [[0, 1]]
D: [[0]]
)");
  const Output o = RunCommand(Galata() + " freqresp --system " + sys +
                              " --from-rad-s 3.9269908169872414 --to-rad-s 7.853981633974483 --points 2 --format json");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("\"pole_hits\": [\n    1\n  ]"), std::string::npos) << o.out;
}

TEST(CliFailures, MessagesNameTheOptionTheUserWrote) {
  ExpectUsageError(GalataTrim() + " --model " + Model() + " --mach 0", "--mach");
  ExpectUsageError(GalataTrim() + " --model " + Model() + " --altitude-m 1e6", "--altitude-m");
  const Output alt = RunCommand(GalataTrim() + " --model " + Model() + " --altitude-m 1e6");
  EXPECT_EQ(alt.err.find("TrimProblem"), std::string::npos) << alt.err;
  const std::string lag = WriteInput("lag.yaml", kLag);
  const Output points = RunCommand(Galata() + " freqresp --system " + lag + " --points 1e3 --format csv");
  EXPECT_EQ(points.code, 0) << points.err;
  EXPECT_EQ(ParseCsv(points.out).size(), 1001u);
  ExpectUsageError(Galata() + " freqresp --system " + lag + " --points 2.5", "--points");
}

TEST(CliFailures, ModesNeverOverwritesItsModelAndRefusesOptionsItWouldIgnore) {
  // Work on a copy: the test must not be able to damage the source tree's model.
  const std::string model = (WorkDir() / "model-copy.yaml").string();
  std::filesystem::copy_file(Model(), model, std::filesystem::copy_options::overwrite_existing);
  std::ifstream before_in(model);
  const std::string before((std::istreambuf_iterator<char>(before_in)), std::istreambuf_iterator<char>());
  ExpectUsageError(Galata() + " modes --model " + model + " --write-system " + model, "--write-system");
  std::ifstream after_in(model);
  const std::string after((std::istreambuf_iterator<char>(after_in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(before, after);
  for (const char* option : {"--inputs aileron_rad", "--outputs phi_rad", "--gain 2", "--axis longitudinal"})
    ExpectUsageError(Galata() + " modes --model " + model + " " + option, "--write-system");
  ExpectUsageError(Galata() + " modes --model " + model + " --write-system /nonexistent-dir/x.yaml", "--write-system");
}

TEST(CliFailures, LqrRefusesADescriptorAtItsLine) {
  const std::string p = WriteInput("lqr-e.yaml", "type: continuous\nA: [[1]]\nB: [[1]]\nQ: [[1]]\nR: [[1]]\nE: [[2]]\n");
  ExpectUsageError(Galata() + " lqr --problem " + p, p + ":6: E:");
}

TEST(CliFailures, TrimFailuresPrintTheirTolerancesWithSignificantDigits) {
  // A tolerance no solver can meet: the message must show 1e-300, not 0.000000.
  const Output o = RunCommand(GalataTrim() + " --model " + Model() + " --solver newton --tolerance 1e-300");
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_EQ(o.err.find("0.000000"), std::string::npos) << o.err;
  EXPECT_EQ(o.out.find("0.000000"), std::string::npos) << o.out;
}

}  // namespace
