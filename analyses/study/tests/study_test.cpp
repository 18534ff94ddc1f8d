#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <set>

#include "galata/core/errors.hpp"
#include "galata/study/records.hpp"
#include "galata/study/study.hpp"
#include "galata/testing/matrix_compare.hpp"

namespace galata::study {
namespace {

const std::string kRoot = galata::testing::SourcePath("");

std::string StudyText(const std::string& sweep, const std::string& extra = "") {
  return "model: models/nt33a/nt33a-fc1.yaml\n"
         "sweep:\n" + sweep +
         "trim: {solver: newton}\n"
         "analyses:\n"
         "  per_loop: [margins, disk_margins]\n"
         "  loops:\n"
         "    - {name: bank, axis: lateral, inputs: [aileron_rad], outputs: [phi_rad], gain: 0.5}\n" + extra;
}

const std::string kGrid =
    "  design: grid\n"
    "  variables:\n"
    "    altitude_m: {from: 500, to: 3000, count: 3}\n"
    "    airspeed_m_s: {from: 70, to: 130, count: 4}\n";

void ExpectRefused(const std::string& text, const std::string& key, const std::string& problem) {
  try {
    (void)LoadStudyText(text, "study.yaml", kRoot);
    FAIL() << "accepted:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    EXPECT_GT(e.line(), 0) << e.what();
    EXPECT_EQ(e.file(), "study.yaml") << e.what();
  }
}

TEST(StudyFile, RefusesWhatIsNotAStudy) {
  ExpectRefused(StudyText(kGrid, "colour: blue\n"), "colour", "unknown key");
  ExpectRefused(StudyText("  design: grid\n  variables:\n    weight_kg: {from: 1, to: 2, count: 2}\n"), "sweep.variables.weight_kg",
                "unknown sweep variable");
  ExpectRefused(StudyText("  design: grid\n  variables:\n    altitude_m: {from: 5000, to: 1000, count: 3}\n"),
                "sweep.variables.altitude_m.to", "must exceed from");
  ExpectRefused(StudyText("  design: grid\n  variables:\n    altitude_m: {from: 1000, to: 2000, count: 1}\n"),
                "sweep.variables.altitude_m.count", "give from = to");
  ExpectRefused(StudyText("  design: grid\n  variables:\n    bank_deg: {from: 0, to: 90, count: 3}\n"), "sweep.variables.bank_deg.to",
                "(-85, 85) deg");
  ExpectRefused(StudyText("  design: grid\n  variables:\n    airspeed_m_s: {from: 100, to: 200, count: 2}\n"
                          "    mach: {from: 0.3, to: 0.5, count: 2}\n"),
                "sweep.variables.mach", "not both");
  ExpectRefused(StudyText("  design: grid\n  variables:\n    altitude_m: {from: .nan, to: 2000, count: 2}\n"),
                "sweep.variables.altitude_m.from", "finite");
  ExpectRefused(StudyText("  design: latin_hypercube\n  seed: 3\n  variables:\n    altitude_m: {from: 0, to: 1000}\n"), "sweep.samples",
                "missing");
  ExpectRefused(StudyText("  design: grid\n  variables:\n    altitude_m: {from: 0, to: 1000, count: 100000}\n"
                          "    airspeed_m_s: {from: 100, to: 200, count: 100000}\n"),
                "sweep.variables.airspeed_m_s.count", "10^9");
  ExpectRefused(StudyText(kGrid, "").replace(StudyText(kGrid, "").find("gain: 0.5"), 9, "gain: 0.5, colour: 1"),
                "analyses.loops[1].colour", "unknown key");
}

TEST(StudySweep, TheGridHasItsEndsExactlyAndItsFirstAxisVariesSlowest) {
  const Study s = LoadStudyText(StudyText(kGrid), "study.yaml", kRoot);
  ASSERT_EQ(PointCount(s), 12);
  const StudyPoint first = PointAt(s, 0), second = PointAt(s, 1), last = PointAt(s, 11);
  EXPECT_EQ(first.altitude_m, 500.0);
  EXPECT_EQ(first.airspeed_m_s, 70.0);
  EXPECT_EQ(second.altitude_m, 500.0);
  EXPECT_EQ(second.airspeed_m_s, 90.0);
  EXPECT_EQ(PointAt(s, 4).altitude_m, 1750.0);
  EXPECT_EQ(last.altitude_m, 3000.0);
  EXPECT_EQ(last.airspeed_m_s, 130.0);
  EXPECT_EQ(first.id, "p0000000000");
  EXPECT_EQ(last.id, "p0000000011");
  EXPECT_LT(PointId(9), PointId(10));  // ids sort as the indices do
  EXPECT_THROW(PointAt(s, 12), std::out_of_range);
}

// A Latin hypercube puts exactly one point in each of the N strata of every axis, and the same
// seed gives the same points.
TEST(StudySweep, TheLatinHypercubeFillsEveryStratumOnceOnEveryAxis) {
  const int n = 97;
  const std::string lhs = "  design: latin_hypercube\n  samples: 97\n  seed: 11\n  variables:\n"
                          "    altitude_m: {from: 1000, to: 8000}\n    flight_path_angle_deg: {from: -3, to: 3}\n";
  const Study s = LoadStudyText(StudyText(lhs), "study.yaml", kRoot);
  ASSERT_EQ(PointCount(s), n);
  std::set<int> h, g;
  for (long i = 0; i < n; ++i) {
    const StudyPoint p = PointAt(s, i);
    h.insert(static_cast<int>(std::floor((p.altitude_m - 1000.0) / 7000.0 * n)));
    g.insert(static_cast<int>(std::floor((p.flight_path_angle_rad * 180.0 / std::numbers::pi + 3.0) / 6.0 * n)));
    EXPECT_EQ(PointAt(s, i).altitude_m, p.altitude_m);
  }
  EXPECT_EQ(h.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(g.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(*h.begin(), 0);
  EXPECT_EQ(*h.rbegin(), n - 1);
  // Another seed, other points.
  const Study other = LoadStudyText(StudyText(lhs).replace(StudyText(lhs).find("seed: 11"), 8, "seed: 12"), "study.yaml", kRoot);
  EXPECT_NE(PointAt(other, 0).altitude_m, PointAt(s, 0).altitude_m);
}

// Model parameters are swept like the condition: a heavier aircraft at the same speed needs
// more lift, CL = W / (q S), so its trim alpha rises with the mass, by the lift slope.
TEST(StudySweep, ModelParametersAreSweptAndAppliedToEachPointsModel) {
  const std::string sweep = "  design: grid\n  variables:\n    mass_kg: {from: 4000, to: 6000, count: 3}\n"
                            "    scale_Cn_beta: {from: 0.5, to: 1.5, count: 2}\n";
  const Study s = LoadStudyText(StudyText(sweep), "study.yaml", kRoot);
  ASSERT_EQ(PointCount(s), 6);
  const StudyPoint p = PointAt(s, 5);
  EXPECT_EQ(*p.mass_kg, 6000.0);
  const AircraftModel m = ModelAt(s, p);
  EXPECT_EQ(m.mass.mass_kg, 6000.0);
  EXPECT_EQ(m.aero.Cn_beta, 1.5 * s.model.aero.Cn_beta);
  EXPECT_EQ(m.aero.Cm_alpha, s.model.aero.Cm_alpha);
  RunOptions o;
  o.include_timing = false;
  std::vector<nlohmann::json> records;
  RunStudy(s, o, [&](const nlohmann::json& r) { records.push_back(r); });
  records = MergeRecords(records, "mass");
  ASSERT_EQ(records.size(), 6u);
  EXPECT_EQ(records[5]["condition"]["scale_Cn_beta"], 1.5);
  double previous = -1.0;
  for (int k : {0, 2, 4}) {
    ASSERT_EQ(records[k]["status"], "analysed") << records[k]["message"];
    const double alpha = records[k]["analysis"]["trim"]["alpha_rad"].get<double>();
    EXPECT_GT(alpha, previous);
    previous = alpha;
  }
  ExpectRefused(StudyText("  design: grid\n  variables:\n    scale_Cx_warp: {from: 0, to: 1, count: 2}\n"),
                "sweep.variables.scale_Cx_warp", "scales no derivative");
  ExpectRefused(StudyText("  design: grid\n  variables:\n    mass_kg: {from: -1, to: 1, count: 2}\n"), "sweep.variables.mass_kg.from",
                "must be positive");
}

std::vector<nlohmann::json> RunAll(const Study& s, RunOptions o) {
  o.include_timing = false;
  std::vector<nlohmann::json> out;
  RunStudy(s, o, [&](const nlohmann::json& r) { out.push_back(r); });
  return MergeRecords(out, "test");
}

// A level turn at load factor n: the specific force is n g exactly when the turn rate is
// g sqrt(n^2 - 1) / V (centripetal acceleration horizontal, gravity vertical); the bank the trim
// finds is close to acos(1/n), the bank of a turn whose whole force lies along the lift, and
// differs from it by the side force and the thrust's tilt (here under 1 %).
TEST(StudySweep, ALoadFactorIsALevelTurnAtItsClosedFormRate) {
  // Within the thrust limit at sea level (2.5 g at 110 m/s, or 1.5 g at 140, needs more thrust
  // than the model has: Ipopt finds them infeasible).
  const std::string sweep = "  design: grid\n  variables:\n    load_factor: {from: 1, to: 2, count: 5}\n"
                            "    airspeed_m_s: {from: 100, to: 110, count: 2}\n";
  const Study s = LoadStudyText(StudyText(sweep), "study.yaml", kRoot);
  const std::vector<nlohmann::json> records = RunAll(s, RunOptions{});
  ASSERT_EQ(records.size(), 10u);
  const double g = s.model.gravity_m_s2;
  for (const auto& r : records) {
    ASSERT_EQ(r["status"], "analysed") << r["point_id"] << " " << r["message"];
    const double n = r["condition"]["load_factor"].get<double>(), v = r["condition"]["airspeed_m_s"].get<double>();
    const double omega = r["trim_z"][4].get<double>();
    EXPECT_NEAR(omega, g * std::sqrt(n * n - 1.0) / v, 1e-12);
    EXPECT_NEAR(std::hypot(v * omega, g) / g, n, 1e-12);  // the specific force, in g
    EXPECT_TRUE(r["condition"]["bank_rad"].is_null());
    EXPECT_NEAR(r["trim_z"][2].get<double>(), std::acos(1.0 / n), 0.01 * std::acos(1.0 / n) + 1e-12) << n;
  }
  ExpectRefused(StudyText("  design: grid\n  variables:\n    load_factor: {from: 0.5, to: 2, count: 2}\n"),
                "sweep.variables.load_factor.from", "[1, 10]");
  ExpectRefused(StudyText("  design: grid\n  variables:\n    load_factor: {from: 1, to: 2, count: 2}\n    bank_deg: {from: 0, to: 30, count: 2}\n"),
                "sweep.variables.load_factor", "not both");
  ExpectRefused(StudyText("  design: grid\n  variables:\n    load_factor: {from: 1, to: 2, count: 2}\n"
                          "    flight_path_angle_deg: {from: 0, to: 3, count: 2}\n"),
                "sweep.variables.load_factor", "level turn");
}

// The centre of mass moves aft: the model's transfer is applied (AircraftModel tests check the
// transfer itself), the trim elevator rises (the lift ahead of the centre of mass pitches the
// nose up), and the pitch stiffness lost shows in the modes: a slower short period while the
// aircraft is statically stable, and a real unstable root once the centre of mass is well aft of
// the stick-fixed neutral point (about 8 % of the chord aft of the reference point here:
// -Cm_alpha / (CL_alpha + CD) per chord at this trim).
TEST(StudySweep, TheCentreOfMassIsSweptInFractionsOfTheChord) {
  const std::string sweep = "  design: grid\n  variables:\n    center_of_mass_aft_mac: {from: -0.15, to: 0.25, count: 9}\n";
  const Study s = LoadStudyText(StudyText(sweep), "study.yaml", kRoot);
  const StudyPoint p = PointAt(s, 8);
  EXPECT_EQ(*p.center_of_mass_aft_mac, 0.25);
  EXPECT_DOUBLE_EQ(ModelAt(s, p).center_of_mass_aft_m, 0.25 * s.model.geometry.mean_aerodynamic_chord_m);
  const std::vector<nlohmann::json> records = RunAll(s, RunOptions{});
  ASSERT_EQ(records.size(), 9u);
  double elevator = -1.0, short_period = 1e9;
  for (const auto& r : records) {
    ASSERT_EQ(r["status"], "analysed") << r["message"];
    const double cm = r["condition"]["center_of_mass_aft_mac"].get<double>();
    const double e = r["trim_z"][6].get<double>();
    EXPECT_GT(e, elevator) << cm;
    elevator = e;
    bool unstable = false;
    double wn = 0.0;
    for (const auto& m : r["analysis"]["modes"]["longitudinal"]) {
      unstable = unstable || !m["stable"].get<bool>();
      if (m["label"] == "short_period" && m["oscillatory"].get<bool>()) wn = m["natural_frequency_rad_s"].get<double>();
    }
    if (cm <= 0.05) {
      EXPECT_FALSE(unstable) << cm;
      ASSERT_GT(wn, 0.0) << cm << " " << r["analysis"]["modes"].dump();
      EXPECT_LT(wn, short_period) << cm;
      short_period = wn;
    } else if (cm >= 0.15) {
      EXPECT_TRUE(unstable) << cm << " " << r["analysis"]["modes"].dump();
    }
  }
  ExpectRefused(StudyText("  design: grid\n  variables:\n    center_of_mass_aft_mac: {from: -2, to: 0, count: 2}\n"),
                "sweep.variables.center_of_mass_aft_mac.from", "[-1, 1]");
}

// A gain set is the same analysis as the loop declared with those gains: bit for bit.
TEST(StudySweep, GainSetsAnalyseEveryLoopUnderEverySet) {
  const std::string one = "  design: grid\n  variables:\n    airspeed_m_s: {from: 100, to: 120, count: 2}\n";
  const std::string sets = "  gain_sets:\n    - {name: soft, gains: {bank: 0.25}}\n    - {name: firm, gains: {bank: 1.0}}\n";
  const Study s = LoadStudyText(StudyText(one, sets), "study.yaml", kRoot);
  ASSERT_EQ(s.analyses.loops.size(), 2u);
  EXPECT_EQ(s.analyses.loops[0].loop.name, "bank@soft");
  EXPECT_EQ(s.analyses.loops[1].loop.gain, 1.0);
  std::string plain = StudyText(one);
  plain.replace(plain.find("gain: 0.5"), 9, "gain: 1.0");
  const std::vector<nlohmann::json> a = RunAll(s, RunOptions{}), b = RunAll(LoadStudyText(plain, "study.yaml", kRoot), RunOptions{});
  ASSERT_EQ(a.size(), 2u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    nlohmann::json firm = a[i]["analysis"]["loops"][1];
    const nlohmann::json direct = b[i]["analysis"]["loops"][0];
    EXPECT_EQ(firm["name"], "bank@firm");
    firm["name"] = "bank";
    EXPECT_EQ(firm.dump(), direct.dump());
    EXPECT_NE(a[i]["analysis"]["loops"][0]["margins"].dump(), firm["margins"].dump());
  }
  ExpectRefused(StudyText(one, "  gain_sets:\n    - {name: soft, gains: {pitch: 0.25}}\n"), "analyses.gain_sets[1].gains.pitch",
                "not a declared loop");
  ExpectRefused(StudyText(one, "  gain_sets:\n    - {name: soft, gains: {bank: [1, 2]}}\n"), "analyses.gain_sets[1].gains.bank", "");
  ExpectRefused(StudyText(one, sets + "    - {name: soft, gains: {bank: 2}}\n"), "analyses.gain_sets[3].name", "twice");
}

// A simulation from each point flies the point's model from the point's trim: with no command
// (a doublet of zero amplitude) it stays at the recorded trim alpha and altitude, for a mass and
// speed the scenario's own model does not have; with the doublet, alpha leaves the trim both ways.
TEST(StudySimulation, EachPointFliesItsOwnModelFromItsOwnTrim) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("galata-study-sim-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto scenario = [&](const std::string& name, double amplitude) {
    const std::filesystem::path p = dir / name;
    std::ofstream(p) << "name: " << name << "\nvehicle:\n  model: " << kRoot << "/models/nt33a/nt33a-fc1.yaml\n"
                     << "environment: {earth: flat, atmosphere: ussa1976}\n"
                     << "initial: {latitude_deg: 0, longitude_deg: 0, heading_deg: 0, trim: {altitude_msl_m: 1000.0}}\n"
                     << "commands:\n  - {input: elevator_rad, kind: doublet, start_s: 1.0, amplitude: " << amplitude << ", duration_s: 2.0}\n"
                     << "duration_s: 6.0\nintegrator: {method: rk4, step_s: 0.01}\n"
                     << "output: {rate_hz: 20.0, variables: [altitude_msl_m, alpha_deg, true_airspeed_m_s]}\n";
    return p.string();
  };
  const std::string sweep = "  design: grid\n  variables:\n    altitude_m: {from: 2000, to: 2000, count: 1}\n"
                            "    mass_kg: {from: 4500, to: 6000, count: 2}\n    airspeed_m_s: {from: 100, to: 125, count: 2}\n";
  auto study = [&](const std::string& path) {
    return LoadStudyText(StudyText(sweep) + "simulation:\n  scenario: " + path +
                             "\n  metrics: {alpha_deg: [max, min], altitude_msl_m: [final], true_airspeed_m_s: [max_abs]}\n",
                         "study.yaml", kRoot);
  };
  const std::vector<nlohmann::json> still = RunAll(study(scenario("still.yaml", 0.0)), RunOptions{});
  ASSERT_EQ(still.size(), 4u);
  for (const auto& r : still) {
    ASSERT_EQ(r["status"], "analysed") << r["message"];
    const nlohmann::json& sim = r["simulation"];
    ASSERT_EQ(sim["status"], "completed") << sim.dump();
    const double alpha_deg = r["analysis"]["trim"]["alpha_rad"].get<double>() * 180.0 / std::numbers::pi;
    EXPECT_NEAR(sim["metrics"]["max_alpha_deg"].get<double>(), alpha_deg, 1e-6) << r["condition"].dump();
    EXPECT_NEAR(sim["metrics"]["min_alpha_deg"].get<double>(), alpha_deg, 1e-6);
    EXPECT_NEAR(sim["metrics"]["final_altitude_msl_m"].get<double>(), 2000.0, 1e-3);
    EXPECT_NEAR(sim["metrics"]["max_abs_true_airspeed_m_s"].get<double>(), r["condition"]["airspeed_m_s"].get<double>(), 1e-6);
    EXPECT_EQ(sim["samples"], 121);
  }
  const std::vector<nlohmann::json> doublet = RunAll(study(scenario("doublet.yaml", 0.0174533)), RunOptions{});
  for (const auto& r : doublet) {
    const double alpha_deg = r["analysis"]["trim"]["alpha_rad"].get<double>() * 180.0 / std::numbers::pi;
    EXPECT_GT(r["simulation"]["metrics"]["max_alpha_deg"].get<double>(), alpha_deg + 0.1);
    EXPECT_LT(r["simulation"]["metrics"]["min_alpha_deg"].get<double>(), alpha_deg - 0.1);
  }
  // A scenario without a trimmed start, or a metric the scenario does not output, is refused.
  const std::filesystem::path free = dir / "free.yaml";
  std::ofstream(free) << "name: free\nvehicle:\n  model: " << kRoot << "/models/nt33a/nt33a-fc1.yaml\n"
                      << "environment: {earth: flat, atmosphere: ussa1976}\n"
                      << "initial: {latitude_deg: 0, longitude_deg: 0, altitude_msl_m: 1000, velocity_ned_m_s: [100, 0, 0],\n"
                      << "  euler_deg: {roll: 0, pitch: 0, yaw: 0}, body_rate_deg_s: [0, 0, 0], body_rate_wrt: earth}\n"
                      << "duration_s: 1.0\nintegrator: {method: rk4, step_s: 0.01}\noutput: {rate_hz: 10.0}\n";
  ExpectRefused(StudyText(sweep) + "simulation:\n  scenario: " + free.string() + "\n  metrics: {alpha_deg: [max]}\n", "simulation.scenario",
                "must start trimmed");
  ExpectRefused(StudyText(sweep) + "simulation:\n  scenario: " + scenario("s.yaml", 0.0) + "\n  metrics: {beta_deg: [max]}\n",
                "simulation.metrics.beta_deg", "not an output variable");
  ExpectRefused(StudyText(sweep) + "simulation:\n  scenario: " + scenario("s.yaml", 0.0) + "\n  metrics: {alpha_deg: [median]}\n",
                "simulation.metrics.alpha_deg", "unknown statistic");
  std::filesystem::remove_all(dir);
}

// The multiloop disk margin of a 2x2 loop cannot exceed any loop-at-a-time margin: the
// simultaneous perturbations include each single-channel one.
TEST(StudySweep, TheMultiloopDiskMarginIsWithinEveryLoopAtATimeOne) {
  const std::string one = "  design: grid\n  variables:\n    airspeed_m_s: {from: 100, to: 130, count: 2}\n";
  std::string text = "model: models/nt33a/nt33a-fc1.yaml\nsweep:\n" + one +
                     "trim: {solver: newton}\nanalyses:\n  per_loop: [disk_margins, multiloop_disk_margin]\n  loops:\n"
                     "    - {name: lateral, axis: lateral, inputs: [aileron_rad, rudder_rad], outputs: [phi_rad, r_rad_s], channel_gains: [0.5, -1.0]}\n"
                     "    - {name: bank, axis: lateral, inputs: [aileron_rad], outputs: [phi_rad], gain: 0.5}\n";
  const std::vector<nlohmann::json> records = RunAll(LoadStudyText(text, "study.yaml", kRoot), RunOptions{});
  ASSERT_EQ(records.size(), 2u);
  for (const auto& r : records) {
    ASSERT_EQ(r["status"], "analysed") << r["message"];
    const nlohmann::json& mimo = r["analysis"]["loops"][0];
    ASSERT_TRUE(mimo.contains("multiloop_disk_margin")) << mimo.dump();
    const nlohmann::json& m = mimo["multiloop_disk_margin"];
    ASSERT_EQ(m["status"], "converged") << m.dump();
    EXPECT_EQ(m["at"], "input");
    const double upper = m["alpha_upper"].get<double>(), lower = m["alpha_lower"].get<double>();
    EXPECT_LE(lower, upper * (1 + 1e-9));
    for (const auto& d : mimo["disk_margins"]) EXPECT_LE(upper, d["alpha"].get<double>() * (1 + 1e-9)) << d.dump();
    const nlohmann::json& siso = r["analysis"]["loops"][1];
    EXPECT_FALSE(siso.contains("multiloop_disk_margin"));
    EXPECT_NE(siso["notes"].dump().find("two channels or more"), std::string::npos);
  }
}

// The study's records do not depend on the number of threads or on the shard split.
TEST(StudyRun, RecordsAreTheSameWhateverTheThreadsAndTheShards) {
  const Study s = LoadStudyText(StudyText(kGrid), "study.yaml", kRoot);
  RunOptions one;
  one.threads = 1;
  const std::vector<nlohmann::json> a = RunAll(s, one);
  ASSERT_EQ(a.size(), 12u);
  for (const auto& r : a) {
    ASSERT_EQ(r["status"], "analysed") << r["point_id"] << " " << r["message"];
    EXPECT_FALSE(r.contains("seconds"));
    EXPECT_TRUE(r["analysis"]["loops"][0]["disk_margins"][0]["alpha"].is_number());
  }
  RunOptions two;
  two.threads = 2;
  const std::vector<nlohmann::json> b = RunAll(s, two);
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].dump(), b[i].dump()) << i;
  std::vector<nlohmann::json> shards;
  for (int k = 0; k < 3; ++k) {
    RunOptions o;
    o.threads = 2;
    o.shard_index = k;
    o.shard_count = 3;
    for (auto& r : RunAll(s, o)) shards.push_back(r);
  }
  const std::vector<nlohmann::json> c = MergeRecords(shards, "shards");
  ASSERT_EQ(c.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].dump(), c[i].dump()) << i;
}

// Stopped after three points, then resumed: nothing finished is recomputed and the union is
// the uninterrupted run. A point that does not trim is a record, not a crash.
TEST(StudyRun, AStoppedRunResumesWithoutRecomputingAndAFailedPointIsARecord) {
  const std::string slow = "  design: grid\n  variables:\n    airspeed_m_s: {from: 30, to: 130, count: 6}\n";
  const Study s = LoadStudyText(StudyText(slow), "study.yaml", kRoot);
  std::atomic<bool> stop{false};
  std::vector<nlohmann::json> first;
  RunOptions o;
  o.threads = 1;
  o.include_timing = false;
  o.stop = &stop;
  const RunSummary part = RunStudy(s, o, [&](const nlohmann::json& r) {
    first.push_back(r);
    if (first.size() == 3) stop = true;
  });
  EXPECT_TRUE(part.interrupted);
  EXPECT_EQ(part.done, 3);
  RunOptions resume;
  resume.threads = 2;
  resume.include_timing = false;
  resume.finished.assign(static_cast<std::size_t>(PointCount(s)), false);
  for (const auto& r : first) resume.finished[r["index"].get<std::size_t>()] = true;
  std::vector<nlohmann::json> rest;
  const RunSummary done = RunStudy(s, resume, [&](const nlohmann::json& r) { rest.push_back(r); });
  EXPECT_EQ(done.skipped, 3);
  EXPECT_EQ(done.done, 3);
  EXPECT_FALSE(done.interrupted);
  for (const auto& r : rest) EXPECT_FALSE(resume.finished[r["index"].get<std::size_t>()]);
  std::vector<nlohmann::json> both = first;
  both.insert(both.end(), rest.begin(), rest.end());
  const std::vector<nlohmann::json> merged = MergeRecords(both, "resumed"), full = RunAll(s, RunOptions{});
  ASSERT_EQ(merged.size(), full.size());
  for (std::size_t i = 0; i < full.size(); ++i) EXPECT_EQ(merged[i].dump(), full[i].dump());
  // 30 m/s is far below the NT-33A's stall speed: its record says it did not trim.
  EXPECT_NE(full[0]["status"], "analysed");
  EXPECT_FALSE(full[0]["message"].get<std::string>().empty());
  EXPECT_EQ(full[5]["status"], "analysed");
}

// Continuation trims each line's points in order from the previous point's trim. It falls back
// to the default start, so every point that trims cold trims warm too, at the same root; the
// records do not depend on threads, line shards or an interruption and resume.
TEST(StudyRun, ContinuationTrimsEveryColdPointAtTheSameRootAndIsDeterministic) {
  const std::string sweep = "  design: grid\n  variables:\n    altitude_m: {from: 0, to: 6000, count: 4}\n"
                            "    airspeed_m_s: {from: 40, to: 160, count: 13}\n";
  const Study cold = LoadStudyText(StudyText(sweep), "study.yaml", kRoot);
  const std::string warm_text = StudyText(sweep).replace(StudyText(sweep).find("trim: {solver: newton}"), 22,
                                                         "trim: {solver: newton, start: continuation}");
  const Study warm = LoadStudyText(warm_text, "study.yaml", kRoot);
  ASSERT_EQ(warm.trim_start, TrimStart::kContinuation);
  EXPECT_EQ(PointsPerLine(warm), 13);
  EXPECT_EQ(LineOf(warm, 25), 1);
  RunOptions one;
  one.threads = 1;
  const std::vector<nlohmann::json> c = RunAll(cold, one), w = RunAll(warm, one);
  ASSERT_EQ(c.size(), 52u);
  ASSERT_EQ(w.size(), 52u);
  int cold_ok = 0, warm_ok = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(c[i]["trim_start"], "cold");
    if (i % 13 == 0) EXPECT_EQ(w[i]["trim_start"], "cold") << i;  // the first point of a line
    cold_ok += c[i]["status"] == "analysed";
    warm_ok += w[i]["status"] == "analysed";
    if (c[i]["status"] != "analysed") continue;
    ASSERT_EQ(w[i]["status"], "analysed") << i;
    EXPECT_NEAR(w[i]["analysis"]["trim"]["alpha_rad"].get<double>(), c[i]["analysis"]["trim"]["alpha_rad"].get<double>(), 1e-9) << i;
  }
  EXPECT_GE(warm_ok, cold_ok);
  int warm_started = 0;
  for (const auto& r : w) warm_started += r["trim_start"] != "cold";
  EXPECT_GT(warm_started, 30);
  // Threads and line shards.
  RunOptions two;
  two.threads = 2;
  const std::vector<nlohmann::json> w2 = RunAll(warm, two);
  std::vector<nlohmann::json> shards;
  for (int k = 0; k < 3; ++k) {
    RunOptions o;
    o.shard_index = k;
    o.shard_count = 3;
    for (auto& r : RunAll(warm, o)) shards.push_back(r);
  }
  const std::vector<nlohmann::json> w3 = MergeRecords(shards, "shards");
  ASSERT_EQ(w2.size(), w.size());
  ASSERT_EQ(w3.size(), w.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    EXPECT_EQ(w2[i].dump(), w[i].dump()) << i;
    EXPECT_EQ(w3[i].dump(), w[i].dump()) << i;
  }
  // Stopped mid-line, written to a file, resumed from it: the uninterrupted records.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "galata-study-continuation";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "records.jsonl").string();
  std::filesystem::remove(file);
  std::atomic<bool> stop{false};
  RunOptions part = one;
  part.include_timing = false;
  part.stop = &stop;
  {
    std::ofstream out(file, std::ios::binary);
    int n = 0;
    RunStudy(warm, part, [&](const nlohmann::json& r) {
      out << RecordLine(r);
      if (++n == 20) stop = true;  // the eighth point of the second line
    });
  }
  const ResumeState state = ReadResumeState(warm, {file});
  EXPECT_EQ(state.records, 20);
  EXPECT_EQ(state.recorded_trim.count(19), 1u);  // the trim the twenty-first point starts from
  RunOptions resume = two;
  resume.include_timing = false;
  resume.finished = state.finished;
  resume.recorded_trim = state.recorded_trim;
  std::vector<nlohmann::json> all = ReadRecordFile(file, false).records;
  RunStudy(warm, resume, [&](const nlohmann::json& r) { all.push_back(r); });
  const std::vector<nlohmann::json> resumed = MergeRecords(all, "resumed");
  ASSERT_EQ(resumed.size(), w.size());
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_EQ(resumed[i].dump(), w[i].dump()) << i;
  std::filesystem::remove_all(dir);
  // A Latin hypercube has no lines to follow.
  std::string lhs = StudyText("  design: latin_hypercube\n  samples: 5\n  seed: 1\n  variables:\n    altitude_m: {from: 0, to: 10}\n");
  lhs.replace(lhs.find("trim: {solver: newton}"), 22, "trim: {solver: newton, start: continuation}");
  ExpectRefused(lhs, "trim.start", "a Latin hypercube has none");
}

TEST(StudyRecords, AHalfWrittenLastLineIsDiscardedAndRepairedAndOtherDamageIsRefused) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "galata-study-records";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "records.jsonl").string();
  const std::string whole = RecordLine({{"point_id", "p0000000000"}, {"x", 1}}) + RecordLine({{"point_id", "p0000000001"}, {"x", 2}});
  std::ofstream(path, std::ios::binary) << whole << "{\"point_id\": \"p00000";
  const RecordFile r = ReadRecordFile(path, true);
  EXPECT_EQ(r.records.size(), 2u);
  EXPECT_TRUE(r.discarded_partial_line);
  EXPECT_EQ(std::filesystem::file_size(path), whole.size());
  EXPECT_FALSE(ReadRecordFile(path, true).discarded_partial_line);
  std::ofstream(path, std::ios::binary) << RecordLine({{"point_id", "p0000000000"}}) << "garbage\n" << RecordLine({{"point_id", "p1"}});
  try {
    (void)ReadRecordFile(path, true);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2) << e.what();
  }
  EXPECT_THROW(MergeRecords({{{"point_id", "a"}, {"x", 1}}, {{"point_id", "a"}, {"x", 2}}}, "two"), InputError);
  // The streaming merge: sorted, each point once, a conflicting duplicate refused.
  const std::string f1 = (dir / "a.jsonl").string(), f2 = (dir / "b.jsonl").string(), merged = (dir / "m.jsonl").string();
  std::ofstream(f1, std::ios::binary) << RecordLine({{"point_id", "p2"}, {"x", 2}}) << RecordLine({{"point_id", "p0"}, {"x", 0}});
  std::ofstream(f2, std::ios::binary) << RecordLine({{"point_id", "p1"}, {"x", 1}}) << RecordLine({{"point_id", "p2"}, {"x", 2}});
  EXPECT_EQ(WriteSorted({f1, f2}, merged, (dir / "m.csv").string()), 3);
  std::ifstream m(merged);
  const std::string text((std::istreambuf_iterator<char>(m)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, RecordLine({{"point_id", "p0"}, {"x", 0}}) + RecordLine({{"point_id", "p1"}, {"x", 1}}) + RecordLine({{"point_id", "p2"}, {"x", 2}}));
  std::ofstream(f2, std::ios::binary) << RecordLine({{"point_id", "p2"}, {"x", 3}});
  EXPECT_THROW(WriteSorted({f1, f2}, merged, (dir / "m.csv").string()), InputError);
  EXPECT_EQ(MergeRecords({{{"point_id", "b"}}, {{"point_id", "a"}}, {{"point_id", "b"}}}, "dup").size(), 2u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace galata::study
