// The study file (study.hpp): strict like every galata loader, with the sweep's units converted
// here, at the file boundary.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>

#include "galata/core/atmosphere.hpp"
#include "galata/core/errors.hpp"
#include "galata/models/model_file.hpp"
#include "galata/simulation/scenario_file.hpp"
#include "galata/simulation/simulation.hpp"
#include "galata/study/study.hpp"
#include "yaml_reader.hpp"

namespace galata::study {

namespace {

constexpr double kRad = std::numbers::pi / 180.0;
constexpr long kMaxPoints = 1'000'000'000;

std::string Resolve(const std::string& base_dir, const std::string& path) {
  const std::filesystem::path p(path);
  return p.is_absolute() ? path : (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

const SweepVariable kVariables[] = {SweepVariable::kAltitude,        SweepVariable::kAirspeed,  SweepVariable::kMach,
                                    SweepVariable::kFlightPathAngle, SweepVariable::kBankAngle, SweepVariable::kLoadFactor,
                                    SweepVariable::kMass,            SweepVariable::kInertiaScale, SweepVariable::kCenterOfMass};

std::string VariableChoices() {
  std::string s;
  for (SweepVariable v : kVariables) s += std::string(s.empty() ? "" : ", ") + FileKey(v);
  return s + ", or scale_<derivative> (scale_Cm_alpha, ...)";
}

// The physical range of each variable, in the file's units; a value outside is refused.
void CheckPhysical(yaml::MapReader& r, const std::string& key, SweepVariable v, double value) {
  auto refuse = [&](const std::string& what) { r.Fail(key, what); };
  switch (v) {
    case SweepVariable::kAltitude:
      if (!(value >= ussa1976::kMinimumGeometricAltitude_m && value <= ussa1976::kMaximumGeometricAltitude_m))
        refuse("must lie within the standard atmosphere [" + std::to_string(ussa1976::kMinimumGeometricAltitude_m) + ", " +
               std::to_string(ussa1976::kMaximumGeometricAltitude_m) + "] m");
      break;
    case SweepVariable::kAirspeed:
    case SweepVariable::kMach:
      if (!(value > 0.0)) refuse("must be positive");
      break;
    case SweepVariable::kFlightPathAngle:
      if (!(std::abs(value) < 90.0)) refuse("must lie within (-90, 90) deg");
      break;
    case SweepVariable::kBankAngle:
      if (!(std::abs(value) < 85.0)) refuse("must lie within (-85, 85) deg");
      break;
    case SweepVariable::kLoadFactor:
      if (!(value >= 1.0 && value <= 10.0)) refuse("must lie within [1, 10] (a steady turn; 1 is wings level)");
      break;
    case SweepVariable::kMass:
    case SweepVariable::kInertiaScale:
      if (!(value > 0.0)) refuse("must be positive");
      break;
    case SweepVariable::kCenterOfMass:
      if (!(std::abs(value) <= 1.0)) refuse("must lie within [-1, 1] mean aerodynamic chords of the reference point");
      break;
    case SweepVariable::kDerivativeScale:
      break;  // a scale may be negative or zero (a derivative switched off or reversed)
  }
}

double ToSi(SweepVariable v, double value) {
  return v == SweepVariable::kFlightPathAngle || v == SweepVariable::kBankAngle ? value * kRad : value;
}

void ReadSweep(yaml::MapReader sweep, Study& s) {
  const std::string design = sweep.Choice("design", {"grid", "latin_hypercube"});
  s.design = design == "grid" ? SweepDesign::kGrid : SweepDesign::kLatinHypercube;
  if (s.design == SweepDesign::kLatinHypercube) {
    s.samples = sweep.PositiveInteger("samples", kMaxPoints);
    s.seed = static_cast<std::uint64_t>(sweep.PositiveInteger("seed", 4'000'000'000L));
  }
  yaml::MapReader vars = sweep.Map("variables");
  const std::vector<std::string> keys = vars.Keys();
  if (keys.empty()) sweep.Fail("variables", "lists no variable; choose among " + VariableChoices());
  long points = 1;
  for (const std::string& key : keys) {
    SweepAxis axis;
    bool known = false;
    for (SweepVariable v : kVariables)
      if (key == FileKey(v)) {
        axis.variable = v;
        known = true;
      }
    if (!known && key.rfind("scale_", 0) == 0) {
      const std::string name = key.substr(6);
      const std::vector<std::string> all = ScalableDerivatives();
      if (std::find(all.begin(), all.end(), name) == all.end()) {
        std::string list;
        for (const std::string& d : all) list += (list.empty() ? "" : ", ") + d;
        vars.Fail(key, "scales no derivative of the model; the derivatives are " + list);
      }
      axis.variable = SweepVariable::kDerivativeScale;
      axis.derivative = name;
      known = true;
    }
    if (!known) vars.Fail(key, "unknown sweep variable; choose among " + VariableChoices());
    yaml::MapReader range = vars.Map(key);
    const double from = range.Number("from"), to = range.Number("to");
    CheckPhysical(range, "from", axis.variable, from);
    CheckPhysical(range, "to", axis.variable, to);
    if (s.design == SweepDesign::kGrid) {
      axis.count = static_cast<int>(range.PositiveInteger("count", 1'000'000));
      if (axis.count == 1 && from != to) range.Fail("count", "is 1: give from = to for a single value");
      if (axis.count > 1 && !(from < to)) range.Fail("to", "must exceed from for " + std::to_string(axis.count) + " values");
      if (points > kMaxPoints / axis.count) range.Fail("count", "makes the grid more than 10^9 points");
      points *= axis.count;
    } else if (!(from < to)) {
      range.Fail("to", "must exceed from");
    }
    range.Finish();
    axis.from = ToSi(axis.variable, from);
    axis.to = ToSi(axis.variable, to);
    s.axes.push_back(axis);
  }
  bool airspeed = false, mach = false, bank = false, load = false;
  for (const SweepAxis& a : s.axes) {
    airspeed = airspeed || a.variable == SweepVariable::kAirspeed;
    mach = mach || a.variable == SweepVariable::kMach;
    bank = bank || a.variable == SweepVariable::kBankAngle;
    load = load || a.variable == SweepVariable::kLoadFactor;
  }
  if (airspeed && mach) vars.Fail("mach", "sweeps the speed a second time: give airspeed_m_s or mach, not both");
  if (bank && load) vars.Fail("load_factor", "sets the bank a second time: give bank_deg or load_factor, not both");
  if (s.design == SweepDesign::kGrid) s.samples = points;
  sweep.Finish();
}

LoopDeclaration ReadLoop(yaml::MapReader l) {
  LoopDeclaration d;
  d.loop.name = l.String("name");
  if (d.loop.name.empty()) l.Fail("name", "is empty");
  const std::string axis = l.Choice("axis", {"longitudinal", "lateral", "full"});
  d.axis = ParsePlantAxis(axis);
  d.loop.inputs = l.StringList("inputs");
  d.loop.outputs = l.StringList("outputs");
  if (d.loop.inputs.empty()) l.Fail("inputs", "lists no input");
  if (d.loop.outputs.empty()) l.Fail("outputs", "lists no output");
  d.loop.gain = l.Has("gain") ? l.Number("gain") : 1.0;
  if (l.Has("channel_gains")) {  // one per input, applied with gain (LoopSpec)
    const Eigen::VectorXd g = l.Vector("channel_gains", static_cast<int>(d.loop.inputs.size()));
    d.loop.channel_gains.assign(g.data(), g.data() + g.size());
  }
  if (l.Has("feedback"))
    d.loop.feedback = l.Choice("feedback", {"negative", "positive"}) == "positive" ? FeedbackSign::kPositive : FeedbackSign::kNegative;
  l.Finish();
  return d;
}

// Every loop under every gain set: "bank@soft" is the loop bank with the set soft's gains. A
// set gives a loop a number (its gain) or a list (its channel gains, one per input); a loop the
// set does not name keeps its own gains.
std::vector<LoopDeclaration> ReadGainSets(std::vector<yaml::MapReader> sets, const std::vector<LoopDeclaration>& loops) {
  std::vector<LoopDeclaration> out;
  std::set<std::string> names;
  for (yaml::MapReader& set : sets) {
    const std::string name = set.String("name");
    if (name.empty() || name.find('@') != std::string::npos) set.Fail("name", "must be a non-empty name without '@'");
    if (!names.insert(name).second) set.Fail("name", "names the gain set " + name + " twice");
    std::vector<LoopDeclaration> expanded = loops;
    yaml::MapReader gains = set.Map("gains");
    for (const std::string& loop : gains.Keys()) {
      auto it = std::find_if(expanded.begin(), expanded.end(), [&](const LoopDeclaration& d) { return d.loop.name == loop; });
      if (it == expanded.end()) gains.Fail(loop, "is not a declared loop");
      if (gains.IsSequence(loop)) {
        const Eigen::VectorXd g = gains.Vector(loop, static_cast<int>(it->loop.inputs.size()));
        it->loop.channel_gains.assign(g.data(), g.data() + g.size());
      } else {
        it->loop.gain = gains.Number(loop);
      }
    }
    gains.Finish();
    set.Finish();
    for (LoopDeclaration& d : expanded) {
      d.loop.name += "@" + name;
      out.push_back(std::move(d));
    }
  }
  return out;
}

void ReadAnalyses(yaml::MapReader a, Study& s) {
  PointAnalysisOptions& o = s.analyses;
  o.linearization = a.Has("linearization") && a.Choice("linearization", {"autodiff", "fd"}) == "fd"
                        ? LinearizationMethod::kCentralDifference
                        : LinearizationMethod::kAutodiff;
  if (a.Has("per_loop")) {
    o.margins = o.disk_margins = o.sensitivity = o.hinf_norm = o.multiloop_disk_margin = false;
    std::set<std::string> seen;
    for (const std::string& name : a.StringList("per_loop")) {
      if (!seen.insert(name).second) a.Fail("per_loop", "lists " + name + " twice");
      if (name == "margins") o.margins = true;
      else if (name == "disk_margins") o.disk_margins = true;
      else if (name == "sensitivity") o.sensitivity = true;
      else if (name == "hinf_norm") o.hinf_norm = true;
      else if (name == "multiloop_disk_margin") o.multiloop_disk_margin = true;
      else a.Fail("per_loop", "unknown analysis " + name + "; choose among margins, disk_margins, multiloop_disk_margin, sensitivity, hinf_norm");
    }
  }
  if (a.Has("loops")) {
    std::set<std::string> names;
    for (yaml::MapReader& l : a.MapList("loops")) {
      o.loops.push_back(ReadLoop(l));
      if (!names.insert(o.loops.back().loop.name).second) a.Fail("loops", "names the loop " + o.loops.back().loop.name + " twice");
    }
  }
  if (a.Has("gain_sets")) {
    if (o.loops.empty()) a.Fail("gain_sets", "has no loop to set the gains of (declare loops)");
    o.loops = ReadGainSets(a.MapList("gain_sets"), o.loops);
  }
  a.Finish();
}

// simulation: {scenario: FILE, metrics: {variable: [max, min, max_abs, final], ...}}. The
// scenario must start trimmed (each point's condition and trim replace its start).
PointSimulation ReadSimulation(yaml::MapReader sim, const std::string& base_dir) {
  PointSimulation p;
  p.scenario_path = Resolve(base_dir, sim.String("scenario"));
  if (!std::filesystem::exists(p.scenario_path)) sim.Fail("scenario", "no such file: " + p.scenario_path);
  p.scenario = simulation::LoadScenario(p.scenario_path);
  if (!p.scenario.initial.trim)
    sim.Fail("scenario", "must start trimmed (initial.trim): each point's condition and trim replace the scenario's start");
  std::vector<std::string> outputs = p.scenario.output_variables;
  if (outputs.empty()) outputs = simulation::OutputVariableNames();
  yaml::MapReader metrics = sim.Map("metrics");
  const std::vector<std::string> variables = metrics.Keys();
  if (variables.empty()) sim.Fail("metrics", "names no output variable to keep");
  for (const std::string& v : variables) {
    if (std::find(outputs.begin(), outputs.end(), v) == outputs.end())
      metrics.Fail(v, "is not an output variable of the scenario (its output.variables)");
    std::set<std::string> seen;
    for (const std::string& stat : metrics.StringList(v)) {
      if (!seen.insert(stat).second) metrics.Fail(v, "lists " + stat + " twice");
      const MetricStatistic all[] = {MetricStatistic::kMax, MetricStatistic::kMin, MetricStatistic::kMaxAbs, MetricStatistic::kFinal};
      const auto* it = std::find_if(std::begin(all), std::end(all), [&](MetricStatistic m) { return stat == ToString(m); });
      if (it == std::end(all)) metrics.Fail(v, "unknown statistic " + stat + "; choose among max, min, max_abs, final");
      p.metrics.push_back({.variable = v, .statistic = *it});
    }
    if (seen.empty()) metrics.Fail(v, "lists no statistic");
  }
  metrics.Finish();
  sim.Finish();
  return p;
}

Study Read(const YAML::Node& node, const std::string& path, const std::string& base_dir) {
  yaml::MapReader root(node, path, "");
  Study s;
  s.path = path;
  if (root.Has("description")) (void)root.String("description");
  s.model_path = Resolve(base_dir, root.String("model"));
  if (!std::filesystem::exists(s.model_path)) root.Fail("model", "no such file: " + s.model_path);
  ReadSweep(root.Map("sweep"), s);
  yaml::MapReader trim = root.Map("trim");
  const std::string solver = trim.Choice("solver", {"newton", "ceres", "ipopt"});
  s.analyses.solver = ParseSolverId(solver);
  if (trim.Has("tolerance")) s.trim_tolerance = trim.PositiveNumber("tolerance");
  if (trim.Has("start")) {
    s.trim_start = trim.Choice("start", {"cold", "continuation"}) == "continuation" ? TrimStart::kContinuation : TrimStart::kCold;
    if (s.trim_start == TrimStart::kContinuation && s.design != SweepDesign::kGrid)
      trim.Fail("start", "continuation follows a grid's lines; a Latin hypercube has none (use cold)");
  }
  trim.Finish();
  if (root.Has("analyses")) ReadAnalyses(root.Map("analyses"), s);
  if (root.Has("simulation")) s.simulation = ReadSimulation(root.Map("simulation"), base_dir);
  root.Finish();
  s.model = LoadAircraftModel(s.model_path);
  for (const SweepAxis& a : s.axes)
    if (a.variable == SweepVariable::kLoadFactor &&
        (s.model.flight_condition.flight_path_angle_rad != 0.0 ||
         std::any_of(s.axes.begin(), s.axes.end(), [](const SweepAxis& b) { return b.variable == SweepVariable::kFlightPathAngle; })))
      root.FailAt(node["sweep"]["variables"]["load_factor"], "sweep.variables.load_factor",
                  "defines a level turn (its rate g sqrt(n^2 - 1) / V); for a climbing or descending turn sweep bank_deg");
  return s;
}

}  // namespace

const char* ToString(SweepDesign design) { return design == SweepDesign::kGrid ? "grid" : "latin_hypercube"; }

const char* FileKey(SweepVariable variable) {
  switch (variable) {
    case SweepVariable::kAltitude:
      return "altitude_m";
    case SweepVariable::kAirspeed:
      return "airspeed_m_s";
    case SweepVariable::kMach:
      return "mach";
    case SweepVariable::kFlightPathAngle:
      return "flight_path_angle_deg";
    case SweepVariable::kBankAngle:
      return "bank_deg";
    case SweepVariable::kLoadFactor:
      return "load_factor";
    case SweepVariable::kCenterOfMass:
      return "center_of_mass_aft_mac";
    case SweepVariable::kMass:
      return "mass_kg";
    case SweepVariable::kInertiaScale:
      return "inertia_scale";
    case SweepVariable::kDerivativeScale:
      return "scale_<derivative>";
  }
  return "unknown";
}

Study LoadStudyFile(const std::string& path) {
  return Read(yaml::LoadFile(path), path, std::filesystem::path(path).parent_path().string());
}

Study LoadStudyText(const std::string& text, const std::string& display_name, const std::string& base_dir) {
  return Read(yaml::LoadText(text, display_name), display_name, base_dir);
}

}  // namespace galata::study
