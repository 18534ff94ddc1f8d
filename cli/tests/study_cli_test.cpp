// galata study run | merge from the command line: the records do not depend on the threads or the
// shard split, a run killed with SIGKILL resumes to the uninterrupted run's records, and what is
// not a study is refused before any work.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "cli_test_support.hpp"
#include "galata/testing/matrix_compare.hpp"

namespace {

using namespace galata::cli::testing;
namespace fs = std::filesystem;

std::string StudyFile(const std::string& name, int altitudes, int airspeeds, const std::string& start = "cold") {
  return WriteInput(name, "model: " + galata::testing::SourcePath("models/nt33a/nt33a-fc1.yaml") +
                              "\nsweep:\n  design: grid\n  variables:\n"
                              "    altitude_m: {from: 0, to: 6000, count: " + std::to_string(altitudes) + "}\n"
                              "    airspeed_m_s: {from: 40, to: 160, count: " + std::to_string(airspeeds) + "}\n"
                              "trim: {solver: newton, start: " + start + "}\n"
                              "analyses:\n  per_loop: [margins, disk_margins]\n  loops:\n"
                              "    - {name: bank, axis: lateral, inputs: [aileron_rad], outputs: [phi_rad], gain: 0.5}\n");
}

// The sorted records of `folders`, through `study merge`.
std::string Merged(const std::vector<fs::path>& folders, const std::string& name) {
  const fs::path out = WorkDir() / name;
  fs::remove_all(out);
  std::string cmd = Galata() + " study merge";
  for (const auto& f : folders) cmd += " " + f.string();
  const Output o = RunCommand(cmd + " --output " + out.string());
  EXPECT_EQ(o.code, 0) << o.err;
  return ReadText(out / "records.jsonl");
}

fs::path Fresh(const std::string& name) {
  const fs::path p = WorkDir() / name;
  fs::remove_all(p);
  return p;
}

TEST(CliStudy, RecordsAreBitIdenticalWhateverTheThreadsAndTheShards) {
  const std::string study = StudyFile("threads-study.yaml", 6, 10);
  const fs::path one = Fresh("study-1"), two = Fresh("study-2"), a = Fresh("study-a"), b = Fresh("study-b");
  Output o = RunCommand(Galata() + " --omit-timing study run --study " + study + " --output " + one.string() + " --threads 1");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("60 points in this shard, 60 run now"), std::string::npos) << o.out;
  ASSERT_EQ(RunCommand(Galata() + " --omit-timing study run --study " + study + " --output " + two.string() + " --threads 2").code, 0);
  ASSERT_EQ(RunCommand(Galata() + " --omit-timing study run --study " + study + " --output " + a.string() + " --shard 1/2").code, 0);
  ASSERT_EQ(RunCommand(Galata() + " --omit-timing study run --study " + study + " --output " + b.string() + " --shard 2/2").code, 0);
  EXPECT_TRUE(fs::exists(a / "records-1-of-2.jsonl"));
  const std::string reference = Merged({one}, "merged-1");
  EXPECT_EQ(std::count(reference.begin(), reference.end(), '\n'), 60);
  EXPECT_EQ(Merged({two}, "merged-2"), reference);
  EXPECT_EQ(Merged({a, b}, "merged-ab"), reference);
  // The summary: a header and one row per point; a point that did not trim (160 m/s is beyond
  // what the NT-33A's thrust holds) has its status and no margin, an analysed one its margin.
  const auto csv = ParseCsv(ReadText(one / "summary.csv"));
  ASSERT_EQ(csv.size(), 61u);
  const std::size_t status = Column(csv[0], "status"), alpha = Column(csv[0], "bank.disk_margin_alpha");
  int analysed = 0, failed = 0;
  for (std::size_t i = 1; i < csv.size(); ++i) {
    const bool ok = csv[i][status] == "analysed";
    (ok ? analysed : failed) += 1;
    EXPECT_EQ(csv[i][alpha].empty(), !ok) << i;
  }
  EXPECT_GT(analysed, 30);
  EXPECT_GT(failed, 0);
  EXPECT_EQ(csv[10][status], "not_trimmed");
}

// kill -9 in the middle of a run loses at most the points in flight; --resume completes the study
// without recomputing a finished point, even after a half-written last line; under continuation
// too, where a resumed line starts from its last recorded trim.
class CliStudyKilled : public ::testing::TestWithParam<const char*> {};

TEST_P(CliStudyKilled, AKilledRunResumesToTheUninterruptedRecords) {
  const std::string start = GetParam();
  const std::string study = StudyFile("kill-study-" + start + ".yaml", 20, 100, start);
  const fs::path full = Fresh("study-full-" + start), killed = Fresh("study-killed-" + start);
  ASSERT_EQ(RunCommand(Galata() + " --omit-timing study run --study " + study + " --output " + full.string()).code, 0);
  (void)RunCommand("timeout -s KILL 0.4 " + Galata() + " --omit-timing study run --study " + study + " --output " + killed.string());
  const std::string partial = ReadText(killed / "records.jsonl");
  std::ofstream(killed / "records.jsonl", std::ios::app | std::ios::binary) << "{\"point_id\": \"p00";  // as if cut mid-write
  const Output again = RunCommand(Galata() + " --omit-timing study run --study " + study + " --output " + killed.string());
  EXPECT_EQ(again.code, 2) << "existing records need --resume";
  const Output resumed =
      RunCommand(Galata() + " --omit-timing study run --study " + study + " --output " + killed.string() + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("discarded the half-written last line"), std::string::npos) << resumed.err;
  const long before = std::count(partial.begin(), partial.end(), '\n');
  EXPECT_NE(resumed.out.find(std::to_string(before) + " already recorded"), std::string::npos) << resumed.out;
  EXPECT_EQ(Merged({killed}, "merged-killed-" + start), Merged({full}, "merged-full-" + start));
  // Another study's records are not completed.
  const std::string other = StudyFile("other-study.yaml", 20, 99);
  ExpectUsageError(Galata() + " study run --study " + other + " --output " + killed.string() + " --resume", "not of this study");
}

INSTANTIATE_TEST_SUITE_P(Starts, CliStudyKilled, ::testing::Values("cold", "continuation"));

TEST(CliStudy, RefusesWhatIsNotAStudyBeforeAnyWork) {
  const std::string bad = WriteInput("bad-study.yaml", "model: nowhere.yaml\n");
  ExpectUsageError(Galata() + " study run --study " + bad + " --output " + Fresh("study-bad").string(), "bad-study.yaml:1: model");
  EXPECT_FALSE(fs::exists(WorkDir() / "study-bad"));
  const std::string study = StudyFile("shard-study.yaml", 2, 2);
  ExpectUsageError(Galata() + " study run --study " + study + " --output " + Fresh("study-s").string() + " --shard 3/2", "--shard");
  ExpectUsageError(Galata() + " study merge " + Fresh("nothing-here").string() + " --output " + Fresh("m").string(), "not a folder");
}

// The shipped envelope study (10,000 points, trimmed by continuation) runs; one shard of it here.
TEST(CliStudy, TheShippedEnvelopeStudyRuns) {
  const fs::path out = Fresh("envelope");
  const Output o = RunCommand(Galata() + " study run --study " + galata::testing::SourcePath("examples/studies/nt33a-envelope-study.yaml") +
                              " --output " + out.string() + " --shard 7/40");
  ASSERT_EQ(o.code, 0) << o.err;
  // Under continuation a shard takes whole lines: lines 6, 46 and 86 of the 100, 300 points.
  EXPECT_NE(o.out.find("300 points in this shard"), std::string::npos) << o.out;
}

// The shipped centre-of-mass study: gain sets, the multiloop disk margin and a simulation per
// point, and its report.
TEST(CliStudy, TheShippedCentreOfMassStudyRunsAndReports) {
  const fs::path out = Fresh("centre-of-mass");
  const Output o = RunCommand(Galata() + " --omit-timing study run --study " +
                              galata::testing::SourcePath("examples/studies/nt33a-centre-of-mass-study.yaml") + " --output " + out.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("81 points in this shard, 81 run now"), std::string::npos) << o.out;
  const auto csv = ParseCsv(ReadText(out / "summary.csv"));
  ASSERT_EQ(csv.size(), 82u);
  const std::size_t cm = Column(csv[0], "center_of_mass_aft_mac"), status = Column(csv[0], "simulation.status"),
                    alpha = Column(csv[0], "simulation.max_alpha_deg");
  (void)Column(csv[0], "bank@firm.disk_margin_alpha");
  (void)Column(csv[0], "lateral@soft.disk_margin_alpha");
  long flown = 0;
  for (std::size_t r = 1; r < csv.size(); ++r) {
    EXPECT_FALSE(csv[r][cm].empty());
    if (csv[r][status] == "completed") {
      ++flown;
      EXPECT_FALSE(csv[r][alpha].empty());
    }
  }
  EXPECT_GT(flown, 40);
  std::ifstream in(out / "records.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const nlohmann::json first = nlohmann::json::parse(line);
  ASSERT_EQ(first["status"], "analysed") << first["message"];
  EXPECT_EQ(first["analysis"]["loops"][3]["name"], "lateral@firm");
  EXPECT_EQ(first["analysis"]["loops"][3]["multiloop_disk_margin"]["status"], "converged");
  const Output report = RunCommand(Galata() + " study report " + out.string());
  ASSERT_EQ(report.code, 0) << report.err;
  EXPECT_NE(report.out.find("over airspeed_m_s x center_of_mass_aft_mac"), std::string::npos) << report.out;
}

}  // namespace
