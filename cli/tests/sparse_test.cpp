// Sparse system files through freqresp, sigma and hinfnorm: the route is chosen and reported,
// values agree with the closed forms, a lower bound is never passed off as the norm, and bad
// combinations of options are refused before any work.
#include <gtest/gtest.h>

#include <cmath>

#include "cli_test_support.hpp"
#include "galata/testing/matrix_compare.hpp"
#include "galata/analyses/sparse_cases.hpp"
#include "galata/models/sparse_system_file.hpp"

namespace {

using namespace galata::cli::testing;

// The heat equation with two collocated point inputs, A in a Matrix Market file.
std::string HeatFile(int n, int a, int b) {
  const galata::SparseStateSpace s = galata::sparse_cases::HeatEquation(n, {a, b});
  const std::string tag = "heat" + std::to_string(n);
  WriteInput(tag + "_A.mtx", galata::MatrixMarketText(s.A, "1-D heat equation, n = " + std::to_string(n)));
  return WriteInput(tag + ".yaml", "A: {matrix_market: " + tag + "_A.mtx}\n" +
                                       "B: {rows: " + std::to_string(n) + ", cols: 2, entries: [[" + std::to_string(a) +
                                       ", 1, 1], [" + std::to_string(b) + ", 2, 1]]}\n" + "C: {rows: 2, cols: " +
                                       std::to_string(n) + ", entries: [[1, " + std::to_string(a) + ", 1], [2, " +
                                       std::to_string(b) + ", 1]]}\n" + "D: [[0, 0], [0, 0]]\ninputs: [q1, q2]\noutputs: [T1, T2]\n");
}

double LargerEigenvalue(const Eigen::MatrixXd& g) {
  return 0.5 * (g(0, 0) + g(1, 1)) + std::hypot(0.5 * (g(0, 0) - g(1, 1)), g(0, 1));
}

TEST(CliSparse, HinfnormOfALargeSystemIsALabelledLowerBoundUnlessAccepted) {
  const int n = 3000;
  const std::string file = HeatFile(n, 700, 2100);
  const double exact = LargerEigenvalue(galata::sparse_cases::HeatEquationStaticGain(n, {700, 2100}));
  const Output refused = RunCommand(Galata() + " hinfnorm --system " + file);
  EXPECT_EQ(refused.code, 1) << refused.err;
  EXPECT_NE(refused.err.find("a lower bound only"), std::string::npos) << refused.err;
  EXPECT_NE(refused.out.find("(lower bound)"), std::string::npos) << refused.out;
  const nlohmann::json j = RunJson(Galata() + " --omit-timing hinfnorm --system " + file + " --accept-lower-bound --format json");
  EXPECT_EQ(j["route"]["route"], "sparse");
  EXPECT_TRUE(j["route"]["automatic"].get<bool>());
  EXPECT_EQ(j["reported"]["bound"], "lower_bound");
  EXPECT_EQ(j["stability"], "stable_symmetric_negative_definite");
  EXPECT_NEAR(j["reported"]["value"].get<double>(), exact, 1e-11 * exact);
  EXPECT_EQ(j["exact"]["status"], "not_run");
  EXPECT_FALSE(j.contains("wall_time_s"));
}

TEST(CliSparse, ASmallSparseFileIsCertifiedAndAgreesWithTheDenseRoute) {
  const int n = 200;  // within the exact certificate's reach
  const std::string file = HeatFile(n, 50, 120);
  const nlohmann::json sparse = RunJson(Galata() + " hinfnorm --system " + file + " --route sparse --format json");
  EXPECT_EQ(sparse["reported"]["bound"], "exact");
  const nlohmann::json dense = RunJson(Galata() + " hinfnorm --system " + file + " --route dense --format json");
  EXPECT_TRUE(dense["is_exact"].get<bool>());
  const double exact = LargerEigenvalue(galata::sparse_cases::HeatEquationStaticGain(n, {50, 120}));
  EXPECT_NEAR(sparse["reported"]["value"].get<double>(), exact, 1e-10 * exact);
  EXPECT_NEAR(dense["norm"].get<double>(), exact, 1e-10 * exact);
}

TEST(CliSparse, FreqrespAndSigmaFollowTheClosedForm) {
  const int n = 1000;
  const std::string file = HeatFile(n, 300, 600);
  const nlohmann::json fr = RunJson(Galata() + " freqresp --system " + file + " --from-rad-s 1 --to-rad-s 1e6 --points 7 --format json");
  EXPECT_EQ(fr["method"], "sparse_lu/klu");
  EXPECT_EQ(fr["channels"][0]["output"], "T1");
  const auto& w = fr["frequency_rad_s"];
  for (std::size_t k = 0; k < w.size(); ++k) {
    const Eigen::MatrixXcd g = galata::sparse_cases::HeatEquationResponse(n, {300, 600}, {0.0, w[k].get<double>()});
    // The diagonal channel: the coupling between the sites decays like exp(-distance sqrt(w)), below
    // the closed form's own rounding (a sum of n terms) at high frequency.
    EXPECT_NEAR(fr["channels"][0]["magnitude"][k].get<double>(), std::abs(g(0, 0)), 1e-9 * std::abs(g(0, 0)));
  }
  const nlohmann::json sv = RunJson(Galata() + " sigma --system " + file + " --points 5 --accept-lower-bound --format json");
  EXPECT_EQ(sv["route"]["route"], "sparse");
  EXPECT_EQ(sv["singular_values"].size(), 5u);
  EXPECT_EQ(sv["peak"]["reported"]["bound"], "lower_bound");
}

TEST(CliSparse, TheShippedHeatExampleIsTheHeatEquationAndHasItsClosedFormNorm) {
  const std::string file = galata::testing::SourcePath("examples/systems/heat_1000.yaml");
  const galata::SparseStateSpace shipped = galata::LoadSparseSystemFile(file);
  const galata::SparseStateSpace formula = galata::sparse_cases::HeatEquation(1000, {200, 700});
  EXPECT_EQ((galata::SparseMatrixd(shipped.A - formula.A)).norm(), 0.0);
  EXPECT_EQ((galata::SparseMatrixd(shipped.B - formula.B)).norm(), 0.0);
  const nlohmann::json j = RunJson(Galata() + " hinfnorm --system " + file + " --accept-lower-bound --format json");
  const double exact = LargerEigenvalue(galata::sparse_cases::HeatEquationStaticGain(1000, {200, 700}));
  EXPECT_NEAR(j["reported"]["value"].get<double>(), exact, 1e-12 * exact);
}

TEST(CliSparse, RefusesWhatTheSparseRouteCannotDoBeforeAnyWork) {
  const std::string file = HeatFile(400, 100, 300);
  ExpectUsageError(Galata() + " freqresp --system " + file + " --plot " + (WorkDir() / "x.svg").string(), "--route dense");
  ExpectUsageError(Galata() + " hinfnorm --system " + file + " --route dense --accept-lower-bound", "belong to the sparse route");
  ExpectUsageError(Galata() + " hinfnorm --system " + file + " --from-rad-s 1", "give both");
  ExpectUsageError(Galata() + " freqresp --system " + file + " --route diagonal", "--route");
  // A dense-only command names the sparse form.
  ExpectUsageError(Galata() + " margins --system " + file, "A: is a sparse matrix");
  EXPECT_FALSE(std::filesystem::exists(WorkDir() / "x.svg"));
}

// A static gain (a system file with D alone) takes the dense route, where its norm is exact:
// sigma_max([1 -2; 0 1]) = 1 + sqrt(2); it has no sparse route to take.
TEST(CliSparse, AStaticGainTakesTheDenseRouteAndItsNormIsSigmaMaxOfD) {
  const std::string file = WriteInput("static-gain.yaml", "D:\n  - [1, -2]\n  - [0, 1]\n");
  const nlohmann::json j = RunJson(Galata() + " hinfnorm --system " + file + " --format json");
  EXPECT_TRUE(j["is_exact"].get<bool>());
  EXPECT_LE(std::abs(j["norm"].get<double>() - (1.0 + std::sqrt(2.0))), 1e-15 * (1.0 + std::sqrt(2.0)));
  ExpectUsageError(Galata() + " hinfnorm --system " + file + " --route sparse", "a static gain (no states) has no sparse route");
}

}  // namespace
