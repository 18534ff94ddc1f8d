// The sweep's points, one point through the pipeline, and the pool of threads that runs a study.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "galata/core/atmosphere.hpp"
#include "galata/core/errors.hpp"
#include "galata/reporting/json.hpp"
#include "galata/simulation/simulation.hpp"
#include "galata/simulation/vehicles.hpp"
#include "galata/study/records.hpp"
#include "galata/study/study.hpp"

namespace galata::study {

namespace {

// SplitMix64 (Steele, Lea & Flood 2014): a keyed hash with full avalanche, the source of every
// random choice of the Latin hypercube, so that a point is computed from its index alone.
std::uint64_t Mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t Key(std::uint64_t seed, std::uint64_t axis, std::uint64_t round) {
  return Mix(Mix(Mix(seed) ^ axis) ^ round);
}

// A keyed permutation of [0, n) without storing it: a four-round balanced Feistel network on
// 2b bits (4^b >= n), cycle-walked back into [0, n). Each axis has its own key.
std::uint64_t Permute(std::uint64_t i, std::uint64_t n, std::uint64_t seed, std::uint64_t axis) {
  int half = 1;
  while ((std::uint64_t{1} << (2 * half)) < n) ++half;
  const std::uint64_t mask = (std::uint64_t{1} << half) - 1;
  std::uint64_t x = i;
  do {
    std::uint64_t left = x >> half, right = x & mask;
    for (std::uint64_t round = 0; round < 4; ++round) {
      const std::uint64_t f = Mix(Key(seed, axis, round) ^ right) & mask;
      const std::uint64_t next = left ^ f;
      left = right;
      right = next;
    }
    x = (left << half) | right;
  } while (x >= n);
  return x;
}

double Unit(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }  // [0, 1)

// Every derivative a study may scale, by its name in the model file.
struct NamedDerivative {
  const char* name;
  double AerodynamicDerivatives::*field;
};
constexpr NamedDerivative kDerivatives[] = {
    {"CL_ref", &AerodynamicDerivatives::CL_ref},           {"CD_ref", &AerodynamicDerivatives::CD_ref},
    {"Cm_ref", &AerodynamicDerivatives::Cm_ref},           {"CL_alpha", &AerodynamicDerivatives::CL_alpha},
    {"CD_alpha", &AerodynamicDerivatives::CD_alpha},       {"Cm_alpha", &AerodynamicDerivatives::Cm_alpha},
    {"CL_q", &AerodynamicDerivatives::CL_q},               {"Cm_q", &AerodynamicDerivatives::Cm_q},
    {"CL_alpha_dot", &AerodynamicDerivatives::CL_alpha_dot}, {"Cm_alpha_dot", &AerodynamicDerivatives::Cm_alpha_dot},
    {"CL_elevator", &AerodynamicDerivatives::CL_elevator}, {"CD_elevator", &AerodynamicDerivatives::CD_elevator},
    {"Cm_elevator", &AerodynamicDerivatives::Cm_elevator}, {"CY_beta", &AerodynamicDerivatives::CY_beta},
    {"Cl_beta", &AerodynamicDerivatives::Cl_beta},         {"Cn_beta", &AerodynamicDerivatives::Cn_beta},
    {"CY_p", &AerodynamicDerivatives::CY_p},               {"Cl_p", &AerodynamicDerivatives::Cl_p},
    {"Cn_p", &AerodynamicDerivatives::Cn_p},               {"CY_r", &AerodynamicDerivatives::CY_r},
    {"Cl_r", &AerodynamicDerivatives::Cl_r},               {"Cn_r", &AerodynamicDerivatives::Cn_r},
    {"CY_aileron", &AerodynamicDerivatives::CY_aileron},   {"Cl_aileron", &AerodynamicDerivatives::Cl_aileron},
    {"Cn_aileron", &AerodynamicDerivatives::Cn_aileron},   {"CY_rudder", &AerodynamicDerivatives::CY_rudder},
    {"Cl_rudder", &AerodynamicDerivatives::Cl_rudder},     {"Cn_rudder", &AerodynamicDerivatives::Cn_rudder},
};

void Assign(StudyPoint& p, const SweepAxis& axis, double value) {
  switch (axis.variable) {
    case SweepVariable::kAltitude: p.altitude_m = value; return;
    case SweepVariable::kAirspeed: p.airspeed_m_s = value; return;
    case SweepVariable::kMach:
      p.mach = value;
      p.by_mach = true;
      return;
    case SweepVariable::kFlightPathAngle: p.flight_path_angle_rad = value; return;
    case SweepVariable::kBankAngle: p.bank_rad = value; return;
    case SweepVariable::kLoadFactor: p.load_factor = value; return;
    case SweepVariable::kMass: p.mass_kg = value; return;
    case SweepVariable::kInertiaScale: p.inertia_scale = value; return;
    case SweepVariable::kCenterOfMass: p.center_of_mass_aft_mac = value; return;
    case SweepVariable::kDerivativeScale: p.derivative_scales.emplace_back(axis.derivative, value); return;
  }
}

// The problem with its free trim variables starting at z (clamped into their bounds).
TrimProblem StartedFrom(TrimProblem problem, const TrimState& z) {
  for (int i = 0; i < kNumTrimVariables; ++i) {
    TrimVariableSpec& v = problem.variables[static_cast<std::size_t>(i)];
    if (v.free) v.value = std::clamp(z[static_cast<std::size_t>(i)], v.lower, v.upper);
  }
  return problem;
}

bool Sweeps(const Study& s, SweepVariable v) {
  return std::any_of(s.axes.begin(), s.axes.end(), [&](const SweepAxis& a) { return a.variable == v; });
}

nlohmann::json Condition(const StudyPoint& p) {
  nlohmann::json c = {{"altitude_m", p.altitude_m}, {"airspeed_m_s", p.airspeed_m_s},
                      {"flight_path_angle_rad", p.flight_path_angle_rad}, {"bank_rad", p.bank_rad}};
  if (p.by_mach) c["mach"] = p.mach;
  if (p.mass_kg) c["mass_kg"] = *p.mass_kg;
  if (p.inertia_scale) c["inertia_scale"] = *p.inertia_scale;
  if (p.load_factor) {
    c["load_factor"] = *p.load_factor;
    c["turn_rate_rad_s"] = *p.turn_rate_rad_s;
    c["bank_rad"] = nullptr;  // the trim's outcome (trim_z)
  }
  if (p.center_of_mass_aft_mac) c["center_of_mass_aft_mac"] = *p.center_of_mass_aft_mac;
  for (const auto& [name, scale] : p.derivative_scales) c["scale_" + name] = scale;
  return c;
}

nlohmann::json SimulatePoint(const PointSimulation& sim, const AircraftModel& model, const std::string& source, const TrimProblem& start,
                             bool include_timing) {
  simulation::Scenario sc = sim.scenario;
  sc.vehicle = simulation::MakeAircraftVehicle(model, source);
  sc.initial.trim = start;
  sc.initial.altitude_msl_m = start.altitude_m;
  const auto t0 = std::chrono::steady_clock::now();
  const simulation::SimulationResult r = simulation::Simulate(sc);
  nlohmann::json j = {{"scenario", sc.name}, {"status", simulation::ToString(r.status)}, {"message", r.message},
                      {"end_time_s", r.end_time_s}, {"steps", r.iterations}, {"method", r.method}};
  j["events"] = nlohmann::json::array();
  for (const simulation::SimulationEvent& e : r.events)
    j["events"].push_back({{"kind", e.kind}, {"time_s", e.time_s}, {"expected", e.expected}, {"message", e.message}});
  nlohmann::json metrics = nlohmann::json::object();
  for (const SimulationMetric& m : sim.metrics) {
    const int c = r.Column(m.variable);
    const std::string key = std::string(ToString(m.statistic)) + "_" + m.variable;
    if (c < 0 || r.rows.empty()) {
      metrics[key] = nullptr;
      continue;
    }
    double v = m.statistic == MetricStatistic::kFinal ? r.rows.back()[static_cast<std::size_t>(c)] : r.rows.front()[static_cast<std::size_t>(c)];
    for (const std::vector<double>& row : r.rows) {
      const double x = row[static_cast<std::size_t>(c)];
      if (m.statistic == MetricStatistic::kMax) v = std::max(v, x);
      else if (m.statistic == MetricStatistic::kMin) v = std::min(v, x);
      else if (m.statistic == MetricStatistic::kMaxAbs) v = std::max(std::abs(v), std::abs(x));
    }
    metrics[key] = reporting::JsonNumber(v);
  }
  j["metrics"] = std::move(metrics);
  j["samples"] = r.rows.size();
  if (include_timing) j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return j;
}

}  // namespace

const char* ToString(MetricStatistic statistic) {
  switch (statistic) {
    case MetricStatistic::kMax: return "max";
    case MetricStatistic::kMin: return "min";
    case MetricStatistic::kMaxAbs: return "max_abs";
    case MetricStatistic::kFinal: return "final";
  }
  return "unknown";
}

std::vector<std::string> ScalableDerivatives() {
  std::vector<std::string> out;
  for (const NamedDerivative& d : kDerivatives) out.emplace_back(d.name);
  return out;
}

AircraftModel ModelAt(const Study& study, const StudyPoint& point) {
  AircraftModel m = study.model;
  if (point.mass_kg) m.mass.mass_kg = *point.mass_kg;
  if (point.inertia_scale) m.mass.inertia_kg_m2 *= *point.inertia_scale;
  if (point.center_of_mass_aft_mac) m.center_of_mass_aft_m = *point.center_of_mass_aft_mac * m.geometry.mean_aerodynamic_chord_m;
  for (const auto& [name, scale] : point.derivative_scales)
    for (const NamedDerivative& d : kDerivatives)
      if (name == d.name) m.aero.*d.field *= scale;
  m.Validate();
  return m;
}

std::string Fingerprint(const Study& study) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  std::vector<std::string> files = {study.path, study.model_path};
  if (study.simulation) files.push_back(study.simulation->scenario_path);
  for (const std::string& path : files) {
    std::ifstream in(path, std::ios::binary);
    char c;
    while (in.get(c)) {
      h ^= static_cast<unsigned char>(c);
      h *= 0x100000001B3ULL;
    }
  }
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string PointId(long index) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "p%010ld", index);
  return buf;
}

long PointCount(const Study& study) { return study.samples; }

StudyPoint PointAt(const Study& study, long index) {
  if (index < 0 || index >= study.samples)
    throw std::out_of_range("PointAt: index " + std::to_string(index) + " outside the study's " + std::to_string(study.samples) + " points");
  StudyPoint p;
  p.index = index;
  p.id = PointId(index);
  const auto& fc = study.model.flight_condition;
  p.altitude_m = fc.altitude_m;
  p.airspeed_m_s = fc.airspeed_m_s;
  p.flight_path_angle_rad = fc.flight_path_angle_rad;
  if (study.design == SweepDesign::kGrid) {
    long rest = index;
    for (auto a = study.axes.rbegin(); a != study.axes.rend(); ++a) {
      const long digit = rest % a->count;
      rest /= a->count;
      const double t = a->count > 1 ? static_cast<double>(digit) / (a->count - 1) : 0.0;
      // The ends exactly: from at t = 0, to at t = 1.
      Assign(p, *a, digit == a->count - 1 ? a->to : a->from + (a->to - a->from) * t);
    }
  } else {
    const auto n = static_cast<std::uint64_t>(study.samples);
    for (std::size_t k = 0; k < study.axes.size(); ++k) {
      const SweepAxis& a = study.axes[k];
      const std::uint64_t stratum = Permute(static_cast<std::uint64_t>(index), n, study.seed, k);
      const double offset = Unit(Mix(Key(study.seed, k, 1000) ^ static_cast<std::uint64_t>(index)));
      Assign(p, a, a.from + (a.to - a.from) * ((static_cast<double>(stratum) + offset) / static_cast<double>(n)));
    }
  }
  if (p.by_mach) p.airspeed_m_s = p.mach * ussa1976::At(p.altitude_m).speed_of_sound_m_s;
  // A level turn at load factor n turns at g sqrt(n^2 - 1) / V: the specific force is then
  // exactly n g (the centripetal V omega is horizontal, gravity vertical); the bank is the trim's
  // outcome (the study file refuses a load factor with a flight-path angle other than zero).
  if (p.load_factor) p.turn_rate_rad_s = study.model.gravity_m_s2 * std::sqrt(*p.load_factor * *p.load_factor - 1.0) / p.airspeed_m_s;
  return p;
}

const char* ToString(TrimStart start) { return start == TrimStart::kCold ? "cold" : "continuation"; }

long PointsPerLine(const Study& study) {
  return study.design == SweepDesign::kGrid && !study.axes.empty() ? study.axes.back().count : 1;
}

long LineOf(const Study& study, long index) { return index / PointsPerLine(study); }

std::optional<TrimState> RecordedTrim(const nlohmann::json& record) {
  if (!record.contains("trim_z") || !record["trim_z"].is_array() || record["trim_z"].size() != kNumTrimVariables) return std::nullopt;
  TrimState z{};
  for (int i = 0; i < kNumTrimVariables; ++i) {
    const nlohmann::json& v = record["trim_z"][static_cast<std::size_t>(i)];
    if (!v.is_number()) return std::nullopt;
    z[static_cast<std::size_t>(i)] = v.get<double>();
  }
  return z;
}

nlohmann::json EvaluatePoint(const Study& study, const StudyPoint& point, bool include_timing, const TrimState* warm_start) {
  const auto start = std::chrono::steady_clock::now();
  nlohmann::json record = {{"point_id", point.id}, {"index", point.index}, {"condition", Condition(point)}};
  try {
    const bool turn = Sweeps(study, SweepVariable::kBankAngle);
    const AircraftModel model = ModelAt(study, point);
    TrimProblem problem = point.turn_rate_rad_s
                              ? TrimProblem::Make(model, Manoeuvre::kTurnByRate, point.altitude_m, point.airspeed_m_s,
                                                  point.flight_path_angle_rad, *point.turn_rate_rad_s)
                              : TrimProblem::Make(model, turn ? Manoeuvre::kTurnByBank : Manoeuvre::kStraight, point.altitude_m,
                                                  point.airspeed_m_s, point.flight_path_angle_rad, turn ? point.bank_rad : 0.0);
    problem.tolerance = study.trim_tolerance;
    problem.Validate();
    FlightConditionAnalysis r;
    std::string started = "cold";
    if (warm_start != nullptr) {
      r = AnalyseFlightCondition(model, StartedFrom(problem, *warm_start), study.analyses);
      started = "continuation";
      if (r.status == PointStatus::kNotTrimmed) {  // the neighbour's trim led nowhere: the default start
        r = AnalyseFlightCondition(model, problem, study.analyses);
        started = "continuation_then_cold";
      }
    } else {
      r = AnalyseFlightCondition(model, problem, study.analyses);
    }
    record["trim_start"] = started;
    if (r.trim.point) record["trim_z"] = r.trim.point->z;
    nlohmann::json analysis = reporting::ToJson(r, {include_timing});
    analysis.erase("schema_version");
    if (analysis.contains("linearization") && analysis["linearization"].is_object()) {
      analysis["linearization"].erase("A");  // the matrices are the bulk of a record; the
      analysis["linearization"].erase("B");  // modes and loops carry what a study asks of them
    }
    record["status"] = ToString(r.status);
    record["message"] = r.message;
    record["analysis"] = std::move(analysis);
    if (study.simulation && r.ok()) {
      // The point's own trim starts the scenario's.
      record["simulation"] = SimulatePoint(*study.simulation, model, study.model_path, StartedFrom(problem, r.trim.point->z), include_timing);
    }
  } catch (const std::invalid_argument& e) {  // the point is not a valid flight condition or loop
    record["status"] = "refused";
    record["message"] = e.what();
  } catch (const std::exception& e) {
    record["status"] = "error";
    record["message"] = e.what();
  }
  if (include_timing) record["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return record;
}

void RunOptions::Validate() const {
  if (threads < 0) throw std::invalid_argument("RunOptions: threads must be 0 (one per core) or positive");
  if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count)
    throw std::invalid_argument("RunOptions: the shard must be k/N with 1 <= k <= N");
}

ResumeState ReadResumeState(const Study& study, const std::vector<std::string>& files) {
  ResumeState out;
  const long n = PointCount(study);
  out.finished.assign(static_cast<std::size_t>(n), false);
  auto index_of = [&](const std::string& file, const nlohmann::json& r) {
    const nlohmann::json& index = r.contains("index") ? r["index"] : nlohmann::json();
    if (!index.is_number_unsigned() || index.get<long>() >= n || r["point_id"] != PointId(index.get<long>()))
      throw InputError(file, 0, r["point_id"].get<std::string>(), "is not a point of this study");
    return index.get<long>();
  };
  for (const std::string& f : files)
    ScanRecordFile(f, false, [&](const nlohmann::json& r, std::uint64_t, std::size_t) {
      out.finished[static_cast<std::size_t>(index_of(f, r))] = true;
      ++out.records;
    });
  if (study.trim_start != TrimStart::kContinuation) return out;
  const long per_line = PointsPerLine(study);
  for (const std::string& f : files)
    ScanRecordFile(f, false, [&](const nlohmann::json& r, std::uint64_t, std::size_t) {
      const long i = index_of(f, r);
      if ((i + 1) % per_line == 0 || out.finished[static_cast<std::size_t>(i + 1)]) return;
      if (const std::optional<TrimState> z = RecordedTrim(r)) out.recorded_trim[i] = *z;
    });
  return out;
}

nlohmann::json Manifest(const Study& study, const std::string& shard, int ranks) {
  return {{"study", study.path},         {"model", study.model_path},         {"fingerprint", Fingerprint(study)},
          {"points", PointCount(study)}, {"design", ToString(study.design)}, {"shard", shard},
          {"ranks", ranks}};
}

bool IsManifestOf(const std::string& path, const Study& study) {
  std::ifstream in(path);
  const nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
  return !m.is_discarded() && m.is_object() && m.value("fingerprint", "") == Fingerprint(study);
}

Shard ParseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  Shard s;
  try {
    std::size_t used = 0;
    if (slash == std::string::npos) throw std::invalid_argument("");
    const int k = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("");
    const int n = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1 || k < 1 || n < 1 || k > n) throw std::invalid_argument("");
    s.index = k - 1;
    s.count = n;
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard '" + text + "': expected k/N with 1 <= k <= N (a Slurm array task: k = task + 1)");
  }
  return s;
}

namespace {
bool IsFinished(const std::vector<bool>& finished, long i) {
  return i < static_cast<long>(finished.size()) && finished[static_cast<std::size_t>(i)];
}
}  // namespace

long PointsPerUnit(const Study& study) { return study.trim_start == TrimStart::kContinuation ? PointsPerLine(study) : 1; }

std::vector<long> OpenUnits(const Study& study, const std::vector<bool>& finished, int shard_index, int shard_count,
                            long& planned, long& skipped) {
  const long per_unit = PointsPerUnit(study);
  std::vector<long> open_units;
  for (long u = shard_index; u < PointCount(study) / per_unit; u += shard_count) {
    bool open = false;
    for (long i = u * per_unit; i < (u + 1) * per_unit; ++i) {
      ++planned;
      if (IsFinished(finished, i)) ++skipped;
      else open = true;
    }
    if (open) open_units.push_back(u);
  }
  return open_units;
}

void RunUnit(const Study& study, long unit, const std::vector<bool>& finished, const std::map<long, TrimState>& recorded_trim,
             bool include_timing, const std::atomic<bool>* stop, const std::function<bool(const nlohmann::json&)>& deliver) {
  const bool continuation = study.trim_start == TrimStart::kContinuation;
  const long per_unit = PointsPerUnit(study);
  std::optional<TrimState> previous;
  for (long i = unit * per_unit; i < (unit + 1) * per_unit; ++i) {
    if (IsFinished(finished, i)) {
      const auto recorded = recorded_trim.find(i);
      previous = recorded != recorded_trim.end() ? std::optional<TrimState>(recorded->second) : std::nullopt;
      continue;
    }
    if (i > unit * per_unit && stop && stop->load()) return;
    const nlohmann::json record = EvaluatePoint(study, PointAt(study, i), include_timing, continuation && previous ? &*previous : nullptr);
    previous = RecordedTrim(record);
    if (!deliver(record)) return;
  }
}

RunSummary RunStudy(const Study& study, const RunOptions& options, const std::function<void(const nlohmann::json&)>& on_point,
                    const std::function<void(const RunSummary&)>& on_progress) {
  options.Validate();
  const auto start = std::chrono::steady_clock::now();
  RunSummary summary;
  const std::vector<long> todo =
      OpenUnits(study, options.finished, options.shard_index, options.shard_count, summary.planned, summary.skipped);
  const int available = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  const int workers = static_cast<int>(std::clamp<long>(std::max(available, 1), 1, std::max<long>(static_cast<long>(todo.size()), 1)));
  std::atomic<std::size_t> next{0};
  std::mutex deliver;
  std::exception_ptr callback_error;
  std::atomic<bool> failed_callback{false};
  auto deliver_record = [&](const nlohmann::json& record) {
    const std::lock_guard<std::mutex> lock(deliver);
    if (callback_error) return false;
    try {
      on_point(record);
      ++summary.done;
      if (record["status"] != "analysed") ++summary.failed;
      summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (on_progress) on_progress(summary);
      return true;
    } catch (...) {
      callback_error = std::current_exception();  // e.g. the disk is full: stop, lose nothing written
      failed_callback = true;
      return false;
    }
  };
  auto work = [&] {
    for (;;) {
      if ((options.stop && options.stop->load()) || failed_callback) return;
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      RunUnit(study, todo[k], options.finished, options.recorded_trim, options.include_timing, options.stop, deliver_record);
    }
  };
  {
    std::vector<std::jthread> pool;
    for (int t = 1; t < workers; ++t) pool.emplace_back(work);
    work();
  }
  if (callback_error) std::rethrow_exception(callback_error);
  summary.interrupted = summary.skipped + summary.done < summary.planned;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace galata::study
