#pragma once
// Design studies: one question asked of many flight conditions. A study file declares the
// aircraft model, the sweep (a full-factorial grid or a seeded Latin hypercube) and the point
// pipeline's analyses; RunStudy evaluates the points through AnalyseFlightCondition on a pool of
// threads and hands each finished point's record to a callback, one at a time. A record is a JSON
// object keyed by a deterministic point_id (the sweep index), so records from any number of
// threads, shards or interrupted runs sort into the same list.
#include <array>
#include <atomic>
#include <map>
#include <cstdint>
#include <functional>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "galata/analyses/flight_condition.hpp"
#include "galata/models/aircraft_model.hpp"
#include "galata/simulation/scenario.hpp"

namespace galata::study {

enum class SweepDesign { kGrid, kLatinHypercube };
const char* ToString(SweepDesign design);  // "grid", "latin_hypercube"

// A swept variable; values are SI inside (the file's degrees are converted when it is read).
// The flight condition, or a model parameter: the mass, a scale of the inertia tensor, or a scale
// of one aerodynamic derivative (`derivative` names it).
// kLoadFactor: a level coordinated turn at load factor n, i.e. at the turn rate g sqrt(n^2 - 1) / V
// (the bank that gives it is the trim's outcome).
// kCenterOfMass: the centre of mass aft of the derivatives' reference point, in fractions of the
// mean aerodynamic chord (AircraftModel::center_of_mass_aft_m).
enum class SweepVariable {
  kAltitude, kAirspeed, kMach, kFlightPathAngle, kBankAngle, kLoadFactor, kMass, kInertiaScale, kCenterOfMass, kDerivativeScale
};
// The file's key: altitude_m, airspeed_m_s, mach, flight_path_angle_deg, bank_deg, load_factor,
// mass_kg, inertia_scale, center_of_mass_aft_mac, and scale_<derivative> (scale_Cm_alpha, ...).
const char* FileKey(SweepVariable variable);
// The aerodynamic derivatives a study may scale, by name (CL_alpha, Cm_q, Cn_beta, ...).
std::vector<std::string> ScalableDerivatives();

struct SweepAxis {
  SweepVariable variable = SweepVariable::kAltitude;
  std::string derivative;  // kDerivativeScale: which one
  double from = 0.0, to = 0.0;  // SI (rad for the angles); from <= to
  int count = 1;                // grid: the number of values, ends included
};

// Where each point's trim starts. kContinuation (grids only): the points of a line (all the
// axes but the last fixed) are trimmed in order, each from the previous point's trim when that
// one trimmed, and from the model's default start again if that fails; a line is one task, so
// the records stay the same for any threads, shards (shards then split by line) or resumes.
enum class TrimStart { kCold, kContinuation };
const char* ToString(TrimStart start);  // "cold", "continuation"

// The ten trim variables of a trimmed point (TrimPoint::z), the start a neighbour warm-starts from.
using TrimState = std::array<double, kNumTrimVariables>;

// A simulation flown from each analysed point: the scenario's vehicle becomes the point's model
// and its trimmed start the point's condition (started from the point's own trim); the record
// keeps the statistics asked for, over the scenario's output samples.
enum class MetricStatistic { kMax, kMin, kMaxAbs, kFinal };
const char* ToString(MetricStatistic statistic);  // "max", "min", "max_abs", "final"
struct SimulationMetric {
  std::string variable;  // an output variable of the scenario
  MetricStatistic statistic = MetricStatistic::kMax;
};
struct PointSimulation {
  std::string scenario_path;  // resolved against the study file's folder
  simulation::Scenario scenario;
  std::vector<SimulationMetric> metrics;
};

struct Study {
  std::string path;        // the study file, as given
  std::string model_path;  // resolved against the study file's folder
  AircraftModel model;
  SweepDesign design = SweepDesign::kGrid;
  std::vector<SweepAxis> axes;  // in file order; the grid's first axis varies slowest
  long samples = 0;             // Latin hypercube: the number of points
  std::uint64_t seed = 1;       // Latin hypercube
  double trim_tolerance = 1e-9;
  TrimStart trim_start = TrimStart::kCold;
  PointAnalysisOptions analyses;
  std::optional<PointSimulation> simulation;
};

// Strict, like every loader: unknown keys, wrong types, NaN/Inf, empty or inverted ranges, a
// variable twice, airspeed with Mach, a point count beyond 10^9 and non-physical values are
// refused as file:line: key: problem. The model file is loaded and its errors keep its own line.
Study LoadStudyFile(const std::string& path);
Study LoadStudyText(const std::string& text, const std::string& display_name, const std::string& base_dir);

// One point of the sweep: the flight condition it asks for, SI.
struct StudyPoint {
  long index = 0;
  std::string id;  // "p" and the index in ten digits: sorts as the index does
  double altitude_m = 0.0, airspeed_m_s = 0.0, mach = 0.0, flight_path_angle_rad = 0.0, bank_rad = 0.0;
  bool by_mach = false;  // the airspeed follows from Mach at this altitude
  std::optional<double> load_factor;      // a level turn at this load factor...
  std::optional<double> turn_rate_rad_s;  // ...turns at g sqrt(n^2 - 1) / V; the bank is the trim's
  // Model parameters of this point (the model's own where not swept).
  std::optional<double> mass_kg, inertia_scale, center_of_mass_aft_mac;
  std::vector<std::pair<std::string, double>> derivative_scales;
};
// The study's model with the point's parameters applied; throws std::invalid_argument when the
// result is not a physical model (AircraftModel::Validate).
AircraftModel ModelAt(const Study& study, const StudyPoint& point);
long PointCount(const Study& study);
// Deterministic in (study, index): the grid's mixed-radix digits, or the Latin hypercube's
// strata from a seeded permutation per axis (the same for every thread and every shard).
StudyPoint PointAt(const Study& study, long index);
std::string PointId(long index);

// The point through the pipeline, as the record written for it: point_id, index, the condition
// (SI), status ("analysed" or why not), the analysis (reporting::ToJson of the point, without
// the linearisation's matrices), trim_start (cold, continuation, or continuation_then_cold when
// the warm start failed) and trim_z (the trim variables, when it trimmed). A point that fails is
// a record with its status and reason; only a programming error escapes as an exception.
nlohmann::json EvaluatePoint(const Study& study, const StudyPoint& point, bool include_timing,
                             const TrimState* warm_start = nullptr);
// The trim variables a record holds (trim_z), when it trimmed.
std::optional<TrimState> RecordedTrim(const nlohmann::json& record);

// Continuation's lines: the points that share every axis but the last (a grid's rows).
long PointsPerLine(const Study& study);
long LineOf(const Study& study, long index);

// FNV-1a over the bytes of the study file, the model file and the scenario file if any, in hex: what a folder's
// manifest (study.json) records, so that --resume never completes one study's records with
// another's.
std::string Fingerprint(const Study& study);

// The folder manifest (study.json): the study, its model, their fingerprint, the points, the
// design, the shard ("k/N") and the ranks. IsManifestOf: the file at `path` is a manifest of this
// study (same fingerprint).
nlohmann::json Manifest(const Study& study, const std::string& shard, int ranks = 1);
bool IsManifestOf(const std::string& path, const Study& study);

// "k/N" (1 <= k <= N) as a 0-based index and a count; throws std::invalid_argument naming --shard.
struct Shard {
  int index = 0, count = 1;
};
Shard ParseShard(const std::string& text);

// Work units: single points, or under continuation whole lines, whose points run in order.
long PointsPerUnit(const Study& study);
// The units of a shard that hold an unfinished point; counts the shard's points into `planned`
// and the finished ones into `skipped`.
std::vector<long> OpenUnits(const Study& study, const std::vector<bool>& finished, int shard_index, int shard_count,
                            long& planned, long& skipped);
// Runs the unfinished points of `unit` in order, each record handed to `deliver`; under
// continuation each point starts from its predecessor's trim (recorded_trim when the predecessor
// was finished before). Stops before a point when `stop` is set or `deliver` returns false.
void RunUnit(const Study& study, long unit, const std::vector<bool>& finished, const std::map<long, TrimState>& recorded_trim,
             bool include_timing, const std::atomic<bool>* stop, const std::function<bool(const nlohmann::json&)>& deliver);

struct RunOptions {
  int threads = 0;                         // 0: one per core
  // This run takes the points with index % count == shard_index; under continuation, the lines.
  int shard_index = 0, shard_count = 1;
  std::vector<bool> finished;              // by point index, already recorded (resume): not recomputed
  // Continuation and resume: the recorded trim of each finished point whose successor in its
  // line is not finished (RecordedTrim of its record), the start that successor takes.
  std::map<long, TrimState> recorded_trim;
  bool include_timing = true;
  const std::atomic<bool>* stop = nullptr;  // when set: finish the points in flight, start no more
  void Validate() const;
};

// What a resumed run needs from the records already written: the finished points and, under
// continuation, the recorded trim of each finished point whose successor in its line is not.
// Reads `files` twice; throws InputError for a record that is not a point of this study.
struct ResumeState {
  std::vector<bool> finished;
  std::map<long, TrimState> recorded_trim;
  long records = 0;
};
ResumeState ReadResumeState(const Study& study, const std::vector<std::string>& record_files);

struct RunSummary {
  long planned = 0;   // points of this shard
  long skipped = 0;   // already finished
  long done = 0;      // evaluated now
  long failed = 0;    // of those, not analysed
  bool interrupted = false;
  double seconds = 0.0;
};

// Evaluates the points of the shard not yet finished. `on_point` is called once per point as it
// finishes, never concurrently; `on_progress` (optional) after each, with the summary so far.
RunSummary RunStudy(const Study& study, const RunOptions& options,
                    const std::function<void(const nlohmann::json&)>& on_point,
                    const std::function<void(const RunSummary&)>& on_progress = {});

}  // namespace galata::study
