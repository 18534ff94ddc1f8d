// Determinism across builds (tier 2, ADR 0002): the same inputs through two LAPACK/BLAS
// providers, and through a GCC and a Clang build, agree within stated bounds. Tier 1 (the same
// binary gives the same bits) is CliDeterminism.TwoProcessesPrintIdenticalBytes.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_test_support.hpp"

namespace {

using namespace galata::cli::testing;

// The bounds (ADR 0002 gives the measured figures): a result may differ by this much relative
// between builds or providers; a rounding-level figure (below 1e-10: residuals, errors) by this
// much absolutely. `bench riccati` is left out: its table prints quantities that are themselves
// at rounding level relative to their neighbours (a nilpotent closed loop's spectral radius,
// eps^(1/n)), which the providers round differently; each build validates it on its own.
constexpr double kResultBound = 1e-12;
constexpr double kRoundingBound = 1e-14;

std::vector<std::string> ProbeCommands(const std::string& galata, const std::string& galata_trim) {
  const std::string loop = WriteInput("t2-loop.yaml", "A: [[0, 1, 0], [0, 0, 1], [0, -2, -3]]\nB: [[0], [0], [1]]\nC: [[1, 0, 0]]\nD: [[0]]\n");
  const std::string mimo = WriteInput("t2-sat.yaml", "A: [[0, 10], [-10, 0]]\nB: [[1, 0], [0, 1]]\nC: [[1, 10], [-10, 1]]\nD: [[0, 0], [0, 0]]\n");
  const std::string res = WriteInput("t2-res.yaml", "A: [[0, 1], [-1, -0.2]]\nB: [[0], [1]]\nC: [[1, 0]]\nD: [[0]]\n");
  const std::string disc = WriteInput("t2-disc.yaml",
                                      "sample_time_s: 0.01\nA: [[1, 0.01, 0], [0, 1, 0.01], [0, 0, 1]]\nB: [[0], [0], [1]]\n"
                                      "C: [[0.0128, 0.032, 0.02]]\nD: [[0]]\n");
  const std::string care = WriteInput("t2-care.yaml", "type: continuous\nA: [[0, 1], [0, 0]]\nB: [[0], [1]]\nQ: [[1, 0], [0, 1]]\nR: [[1]]\n");
  const std::string dare = WriteInput("t2-dare.yaml", "type: discrete\nA: [[2]]\nB: [[1]]\nQ: [[1]]\nR: [[1]]\n");
  const std::string g = galata + " --omit-timing ";
  return {galata_trim + " --omit-timing --model " + Model() + " --solver newton --format json",
          galata_trim + " --omit-timing --model " + Model() + " --solver ceres --bank-deg 20 --format json",
          galata_trim + " --omit-timing --model " + Model() + " --solver ipopt --load-factor 2 --format json",
          g + "linearize --model " + Model() + " --method both --format json",
          g + "modes --model " + Model() + " --format json",
          g + "atmosphere --altitude-m -5000 0 1234.5 11000 80000 --format csv",
          g + "freqresp --system " + res + " --format json",
          g + "margins --system " + loop + " --format json",
          g + "margins --system " + disc + " --format json",
          g + "diskmargin --system " + mimo + " --format json",
          g + "hinfnorm --system " + res + " --format json",
          g + "sigma --system " + res + " --format json",
          g + "sensitivity --system " + loop + " --format json",
          g + "riccati --problem " + care + " --format json",
          g + "lqr --problem " + dare + " --format json"};
}

// The example programs of a build (examples/), each run on the NT-33A model.
std::vector<std::string> ExampleCommands(const std::string& examples_dir) {
  std::vector<std::string> out;
  for (const char* name : {"nt33a_trim_and_linearise", "nt33a_bank_loop_margins", "nt33a_lateral_mimo"})
    out.push_back(examples_dir + "/" + name + " " + Model());
  return out;
}

// Runs each pair of commands (a[i] under prefix_a, b[i] under prefix_b) and checks the bounds;
// prints the figures.
void ExpectAgreement(const std::string& what, const std::vector<std::string>& a, const std::string& prefix_a,
                     const std::vector<std::string>& b, const std::string& prefix_b) {
  ASSERT_EQ(a.size(), b.size());
  double worst_relative = 0.0, worst_small = 0.0;
  int figures = 0, differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Output oa = RunCommand(prefix_a + a[i]), ob = RunCommand(prefix_b + b[i]);
    ASSERT_EQ(oa.code, 0) << a[i] << "\n" << oa.err;
    ASSERT_EQ(ob.code, 0) << prefix_b << b[i] << "\n" << ob.err;
    const OutputComparison c = CompareFigures(oa.out, ob.out);
    EXPECT_TRUE(c.same_text) << what << ": " << a[i] << ": the text differs: " << c.first_text_difference;
    EXPECT_LE(c.max_relative, kResultBound) << what << ": " << a[i] << ": " << c.max_relative_where;
    EXPECT_LE(c.max_absolute_small, kRoundingBound) << what << ": " << a[i];
    worst_relative = std::max(worst_relative, c.max_relative);
    worst_small = std::max(worst_small, c.max_absolute_small);
    figures += c.figures;
    differing += c.differing;
  }
  EXPECT_GT(figures, 0) << what << ": nothing was compared";
  std::cout << "tier 2, " << what << ": " << figures << " figures, " << differing << " differ; worst relative "
            << worst_relative << " (bound " << kResultBound << "), worst rounding-level absolute " << worst_small
            << " (bound " << kRoundingBound << ")\n";
  ::testing::Test::RecordProperty("figures", figures);
  ::testing::Test::RecordProperty("differing", differing);
  ::testing::Test::RecordProperty("worst_relative", std::to_string(worst_relative));
}

TEST(DeterminismTier2, TheReferenceLapackAgreesWithTheDefaultProviderWithinTheBounds) {
  // Debian's reference LAPACK and BLAS (liblapack3, libblas3), put ahead of the default by
  // LD_PRELOAD: `galata --version` shows which provider answered.
  const std::string dir = "/usr/lib/x86_64-linux-gnu/";
  const std::string lapack = dir + "lapack/liblapack.so.3", blas = dir + "blas/libblas.so.3";
  ASSERT_TRUE(std::filesystem::exists(lapack) && std::filesystem::exists(blas))
      << "the reference LAPACK and BLAS are installed by scripts/install-deps.sh";
  const std::string preload = "LD_PRELOAD=" + lapack + ":" + blas + " ";
  const Output v = RunCommand(preload + Galata() + " --version");
  ASSERT_NE(v.out.find("LAPACK: " + dir + "lapack/"), std::string::npos) << v.out;
  ASSERT_NE(v.out.find("BLAS: " + dir + "blas/"), std::string::npos) << v.out;
  ASSERT_NE(v.out.find("LAPACK and BLAS: reference LAPACK 3."), std::string::npos) << v.out;
  // The default is the pinned provider (ADR 0007): the one the committed documents were made on.
  const Output d = RunCommand(Galata() + " --version");
  ASSERT_NE(d.out.find("LAPACK and BLAS: ATLAS 3."), std::string::npos)
      << "the default provider is not ATLAS: run scripts/install-deps.sh (ADR 0007)\n" << d.out;
  ::testing::Test::RecordProperty("default_provider", "ATLAS");
  ::testing::Test::RecordProperty("second_provider", "reference LAPACK");
  ExpectAgreement("ATLAS (the pinned default) vs reference LAPACK", ProbeCommands(Galata(), GalataTrim()), "",
                  ProbeCommands(Galata(), GalataTrim()), preload);
}

TEST(DeterminismTier2, AnotherCompilersBuildAgreesWithThisOneWithinTheBounds) {
  // GALATA_TIER2_OTHER_BUILD is the build folder of the other compiler: CI sets it to the Clang
  // (sanitizer) build when it runs this GCC build's test afterwards. Its example programs are
  // compared always; its command-line tools too when it has them (the asan preset builds the
  // examples only: ADR 0005).
  const char* other = std::getenv("GALATA_TIER2_OTHER_BUILD");
  if (!other || !*other) GTEST_SKIP() << "GALATA_TIER2_OTHER_BUILD is not set (CI sets it to the Clang build)";
  const std::string dir = other;
  ASSERT_TRUE(std::filesystem::exists(dir + "/examples/nt33a_lateral_mimo")) << dir << " has no example programs";
  ExpectAgreement("examples, this build vs " + dir, ExampleCommands(GALATA_EXAMPLES_DIR), "",
                  ExampleCommands(dir + "/examples"), "");
  const std::string galata = dir + "/cli/galata", trim = dir + "/cli/galata-trim";
  if (std::filesystem::exists(galata) && std::filesystem::exists(trim))
    ExpectAgreement("commands, this build vs " + dir, ProbeCommands(Galata(), GalataTrim()), "",
                    ProbeCommands(galata, trim), "");
}

}  // namespace
