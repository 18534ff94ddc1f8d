#include "galata/models/model_file.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include "galata/core/units.hpp"
#include "galata/testing/matrix_compare.hpp"

namespace galata {
namespace {

using galata::testing::SourcePath;

std::string Nt33aPath() { return SourcePath("models/nt33a/nt33a-fc1.yaml"); }

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Writes `text` to a fresh file and returns its path.
std::string WriteTemp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("galata-model-tests-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

// The NT-33A file with one textual substitution applied.
std::string Variant(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = ReadFile(Nt33aPath());
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  return WriteTemp(name, text);
}

// Expects an InputError whose message is `file:line: key: ...` with the given key and problem.
void ExpectRefused(const std::string& path, const std::string& key, const std::string& problem) {
  try {
    LoadAircraftModel(path);
    FAIL() << "accepted " << path;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_GT(e.line(), 0) << m;
    EXPECT_EQ(e.key(), key) << m;
    EXPECT_NE(m.find(problem), std::string::npos) << m;
    EXPECT_EQ(m.rfind(path + ":" + std::to_string(e.line()) + ": " + key + ": ", 0), 0u) << m;
  }
}

TEST(ModelFile, LoadsTheNt33aInSiConvertedExactly) {
  const AircraftModel m = LoadAircraftModel(Nt33aPath());
  EXPECT_DOUBLE_EQ(m.geometry.wing_area_m2, 234.8 * units::kSquareMetresPerSquareFoot);
  EXPECT_EQ(m.geometry.wing_span_m, units::FeetToMetres(37.54));
  EXPECT_EQ(m.mass.mass_kg, 11800.0 * units::kKilogramsPerPound);
  EXPECT_NEAR(m.mass.inertia_kg_m2(0, 0), 12700.0 * units::kKilogramSquareMetresPerSlugSquareFoot, 1e-10);
  EXPECT_NEAR(m.mass.inertia_kg_m2(0, 2), -480.0 * units::kKilogramSquareMetresPerSlugSquareFoot, 1e-11);
  EXPECT_EQ(m.flight_condition.airspeed_m_s, units::FeetToMetres(228.0));
  EXPECT_EQ(m.aero.lateral_axes, DerivativeAxes::kStability);
  EXPECT_EQ(m.aero.Cn_beta, 0.049);
}

TEST(ModelFile, RefusesAnUnknownKey) {
  ExpectRefused(Variant("unknown.yaml", "  CD_alpha: 0.54", "  CD_alpha: 0.54\n    CD_mach: 0.1"),
                "aerodynamics.longitudinal.CD_mach", "unknown key");
}

TEST(ModelFile, RefusesAMissingKey) {
  ExpectRefused(Variant("missing.yaml", "    Cm_q: -10.0\n", ""), "aerodynamics.longitudinal.Cm_q",
                "missing required key");
}

TEST(ModelFile, RefusesAWrongType) {
  ExpectRefused(Variant("type.yaml", "Cl_p: -0.57", "Cl_p: minus point five"), "aerodynamics.lateral.Cl_p",
                "expected a number");
  ExpectRefused(Variant("type2.yaml", "Cl_p: -0.57", "Cl_p: [1, 2]"), "aerodynamics.lateral.Cl_p",
                "expected a number");
}

TEST(ModelFile, RefusesAQuotedNumber) {
  ExpectRefused(Variant("quoted.yaml", "Cl_p: -0.57", "Cl_p: \"-0.57\""), "aerodynamics.lateral.Cl_p",
                "quoted string");
}

TEST(ModelFile, RefusesNaNAndInfinity) {
  ExpectRefused(Variant("nan.yaml", "Cn_r: -0.16", "Cn_r: .nan"), "aerodynamics.lateral.Cn_r", "must be finite");
  ExpectRefused(Variant("nan2.yaml", "Cn_r: -0.16", "Cn_r: nan"), "aerodynamics.lateral.Cn_r", "must be finite");
  ExpectRefused(Variant("inf.yaml", "Cn_r: -0.16", "Cn_r: -inf"), "aerodynamics.lateral.Cn_r", "must be finite");
}

TEST(ModelFile, ReadsTheCentreOfMassAndRefusesOneOffTheWing) {
  EXPECT_EQ(LoadAircraftModel(Nt33aPath()).center_of_mass_aft_m, 0.0);
  const std::string aft = Variant("cm.yaml", "  ixz_kg_m2: 650.7926151990721", "  ixz_kg_m2: 650.7926151990721\n  center_of_mass_aft_of_reference_m: 0.25");
  EXPECT_EQ(LoadAircraftModel(aft).center_of_mass_aft_m, 0.25);
  ExpectRefused(Variant("cm-far.yaml", "  ixz_kg_m2: 650.7926151990721", "  ixz_kg_m2: 650.7926151990721\n  center_of_mass_aft_of_reference_m: 9.0"),
                "mass.center_of_mass_aft_of_reference_m", "within one mean aerodynamic chord");
}

TEST(ModelFile, RefusesANegativeMass) {
  ExpectRefused(Variant("mass.yaml", "mass_kg: 5352.389966000001", "mass_kg: -5352.4"), "mass.mass_kg",
                "must be positive");
}

TEST(ModelFile, RefusesAnIndefiniteOrNonPhysicalInertia) {
  ExpectRefused(Variant("indef.yaml", "iyy_kg_m2: 28065.43153045998", "iyy_kg_m2: -28065.4"), "mass",
                "positive definite");
  ExpectRefused(Variant("triangle.yaml", "izz_kg_m2: 43387.53016455314", "izz_kg_m2: 90000.0"), "mass",
                "triangle inequality");
}

TEST(ModelFile, RefusesUndeclaredOrInvalidLateralAxes) {
  ExpectRefused(Variant("axes.yaml", "    axes: stability", ""), "aerodynamics.lateral.axes", "missing required key");
  ExpectRefused(Variant("axes2.yaml", "axes: stability", "axes: wind"), "aerodynamics.lateral.axes",
                "must be one of {stability, body}");
}

TEST(ModelFile, RefusesADuplicateKey) {
  ExpectRefused(Variant("dup.yaml", "  Cl_p: -0.57", "  Cl_p: -0.57\n    Cl_p: -0.58"), "aerodynamics.lateral.Cl_p",
                "duplicate key");
}

TEST(ModelFile, RefusesInvertedLimits) {
  ExpectRefused(Variant("limits.yaml", "aileron_min_rad: -0.3490658503988659", "aileron_min_rad: 0.5"),
                "limits.aileron_min_rad", "exceeds aileron_max_rad");
}

TEST(ModelFile, ReportsASyntaxErrorWithItsLine) {
  const std::string path = WriteTemp("syntax.yaml", "name: x\ngeometry: {wing_area_m2: [1, 2\n");
  try {
    LoadAircraftModel(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_GT(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos) << e.what();
  }
}

TEST(ModelFile, ReportsAMissingFile) {
  EXPECT_THROW(LoadAircraftModel("/nonexistent/galata.yaml"), InputError);
}

// ----- system files
constexpr const char* kSystem = R"(states: [x1, x2]
inputs: [u]
outputs: [y]
A:
  - [0, 1]
  - [-2, -3]
B:
  - [0]
  - [1]
C:
  - [1, 0]
D:
  - [0]
)";

TEST(SystemFile, LoadsAValidSystem) {
  const StateSpace s = LoadSystemFile(WriteTemp("sys.yaml", kSystem));
  EXPECT_EQ(s.num_states(), 2);
  EXPECT_EQ(s.A(1, 0), -2.0);
  EXPECT_FALSE(s.is_discrete());
  EXPECT_EQ(s.states[1], "x2");
}

void ExpectSystemRefused(const std::string& text, const std::string& key, const std::string& problem) {
  const std::string path = WriteTemp("bad-sys.yaml", text);
  try {
    LoadSystemFile(path);
    FAIL() << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    EXPECT_GT(e.line(), 0) << e.what();
  }
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(SystemFile, RefusesWrongMatrixSizes) {
  ExpectSystemRefused(Replace(kSystem, "  - [1, 0]", "  - [1, 0, 5]"), "C", "expected 2 columns");
  ExpectSystemRefused(Replace(kSystem, "  - [0]\n  - [1]", "  - [0]"), "B", "expected 2 rows");
  ExpectSystemRefused(Replace(kSystem, "  - [-2, -3]", "  - [-2]"), "A", "row 2 has 1 entries");
}

TEST(SystemFile, RefusesNaNUnknownKeysAndBadNames) {
  ExpectSystemRefused(Replace(kSystem, "[-2, -3]", "[-2, .nan]"), "A[2][2]", "must be finite");
  ExpectSystemRefused(std::string(kSystem) + "E: [[1]]\n", "E", "unknown key");
  ExpectSystemRefused(Replace(kSystem, "states: [x1, x2]", "states: [x1]"), "states", "lists 1 names for 2");
  ExpectSystemRefused(std::string(kSystem) + "sample_time_s: -0.1\n", "sample_time_s", "must be positive");
}

// A static gain (a controller K = [1 -2; 0 1], say) has no states: D alone, and the writer
// writes it back that way.
TEST(SystemFile, AStaticGainIsDAloneAndRoundTrips) {
  const StateSpace k = LoadSystemText("inputs: [y1, y2]\nD:\n  - [1, -2]\n  - [0, 1]\n  - [3, 4]\n", "gain.yaml");
  EXPECT_EQ(k.num_states(), 0);
  EXPECT_EQ(k.B.rows(), 0);
  EXPECT_EQ(k.B.cols(), 2);
  EXPECT_EQ(k.C.rows(), 3);
  EXPECT_EQ(k.C.cols(), 0);
  EXPECT_EQ(k.D(0, 1), -2.0);
  EXPECT_EQ(k.D(2, 0), 3.0);
  const std::string text = SystemFileText(k, "a static gain");
  EXPECT_EQ(text.find("A:"), std::string::npos) << text;
  const StateSpace r = LoadSystemText(text, "written.yaml");
  EXPECT_EQ(r.num_states(), 0);
  EXPECT_TRUE((r.D.array() == k.D.array()).all());
  EXPECT_EQ(r.inputs, k.inputs);
  // Part of a state-space triple is refused, naming the missing key.
  ExpectSystemRefused("A: [[-1]]\nB: [[1]]\nD: [[0]]\n", "C", "A, B and C are given together");
  ExpectSystemRefused("B: [[1]]\nD: [[0]]\n", "A", "A, B and C are given together");
  // And a static gain still needs its D, finite.
  ExpectSystemRefused("inputs: [u]\n", "D", "missing required key");
  ExpectSystemRefused("D: [[.inf]]\n", "D[1][1]", "must be finite");
  // Its names are checked against D's sizes.
  ExpectSystemRefused("inputs: [a, b, c]\nD: [[1, 2]]\n", "inputs", "lists 3 names for 2");
}

TEST(SystemFile, WriteThenReadIsBitExact) {
  StateSpace s;
  s.A = Eigen::MatrixXd::Random(3, 3);
  s.B = Eigen::MatrixXd::Random(3, 2);
  s.C = Eigen::MatrixXd::Random(1, 3);
  s.D = Eigen::MatrixXd::Random(1, 2);
  s.A(0, 0) = 1.0 / 3.0;
  s.sample_time_s = 0.01;
  s.states = {"a", "b", "c"};
  const std::string path = WriteTemp("roundtrip.yaml", "");
  WriteSystemFile(s, path, "round trip\nsecond line");
  const StateSpace r = LoadSystemFile(path);
  EXPECT_EQ(std::memcmp(r.A.data(), s.A.data(), sizeof(double) * 9), 0);
  EXPECT_EQ(std::memcmp(r.D.data(), s.D.data(), sizeof(double) * 2), 0);
  EXPECT_EQ(r.sample_time_s, 0.01);
  EXPECT_EQ(r.states, s.states);
}

// galata_fuzz_system's round trip: names that YAML would split or read as null, and a comment
// holding control characters, a bare CR or bytes that are not UTF-8, came back refused or changed.
TEST(SystemFile, WriteThenReadKeepsNamesThatNeedQuotesInYaml) {
  StateSpace s;
  s.A = Eigen::MatrixXd::Identity(12, 12);
  s.B = Eigen::MatrixXd::Ones(12, 1);
  s.C = Eigen::MatrixXd::Ones(1, 12);
  s.D = Eigen::MatrixXd::Zero(1, 1);
  s.states = {"beta (rad)", "p: roll rate", "r, yaw rate", "[phi]", "~", "null", "", "-", "tab\there",
              "say \"hi\"\\", "φ", "c1\u0085x"};
  s.inputs = {"#aileron"};
  s.outputs = {"phi_rad"};
  const StateSpace r = LoadSystemText(SystemFileText(s, "names"), "written.yaml");
  EXPECT_EQ(r.states, s.states);
  EXPECT_EQ(r.inputs, s.inputs);
  EXPECT_EQ(r.outputs, s.outputs);
  EXPECT_NE(SystemFileText(s, "").find("outputs: [phi_rad]"), std::string::npos) << "plain names stay plain";
}

TEST(SystemFile, WriteThenReadKeepsTheSystemWhateverTheComment) {
  StateSpace s;
  s.A = Eigen::MatrixXd::Constant(1, 1, -1.0);
  s.B = s.C = s.D = Eigen::MatrixXd::Ones(1, 1);
  const std::string comment = std::string("model \x07 bell\r\nsecond\rline\ttab\n\xff\xfe not UTF-8 \xe2\x82") + '\0' + "end";
  const std::string text = SystemFileText(s, comment);
  const StateSpace r = LoadSystemText(text, "written.yaml");
  EXPECT_EQ(r.A(0, 0), -1.0) << text;
}

TEST(SystemFile, WriterRefusesANameThatIsNotUtf8) {
  StateSpace s;
  s.A = s.B = s.C = s.D = Eigen::MatrixXd::Ones(1, 1);
  s.states = {"caf\xe9"};
  EXPECT_THROW(SystemFileText(s, ""), std::invalid_argument);
}

// ----- Riccati problem files
constexpr const char* kCare = R"(type: continuous
A: [[0, 1], [0, 0]]
B: [[0], [1]]
Q: [[1, 0], [0, 1]]
R: [[1]]
)";

void ExpectRiccatiRefused(const std::string& text, const std::string& key, const std::string& problem) {
  const std::string path = WriteTemp("bad-care.yaml", text);
  try {
    LoadRiccatiProblemFile(path);
    FAIL() << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
  }
}

TEST(RiccatiProblemFile, LoadsAValidProblem) {
  const RiccatiProblemFile p = LoadRiccatiProblemFile(WriteTemp("care.yaml", kCare));
  EXPECT_EQ(p.domain, TimeDomain::kContinuous);
  EXPECT_EQ(p.A(0, 1), 1.0);
  EXPECT_EQ(p.S.size(), 0);
}

TEST(RiccatiProblemFile, RefusesBadProblems) {
  ExpectRiccatiRefused(Replace(kCare, "type: continuous", "type: hybrid"), "type", "must be one of");
  ExpectRiccatiRefused(Replace(kCare, "Q: [[1, 0], [0, 1]]", "Q: [[1, 2], [0, 1]]"), "Q", "must be symmetric");
  ExpectRiccatiRefused(Replace(kCare, "R: [[1]]", "R: [[1, 0]]"), "R", "expected 1 columns");
  ExpectRiccatiRefused(std::string(kCare) + "S: [[0], [0], [0]]\n", "S", "expected 2 rows");
  ExpectRiccatiRefused(std::string(kCare) + "G: [[0]]\n", "G", "unknown key");
  ExpectRiccatiRefused(Replace(kCare, "B: [[0], [1]]", "B: [[0], [.inf]]"), "B[2][1]", "must be finite");
}

}  // namespace
}  // namespace galata
