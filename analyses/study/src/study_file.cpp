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
                                    SweepVariable::kFlightPathAngle, SweepVariable::kBankAngle, SweepVariable::kMass,
                                    SweepVariable::kInertiaScale};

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
    case SweepVariable::kMass:
    case SweepVariable::kInertiaScale:
      if (!(value > 0.0)) refuse("must be positive");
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
  bool airspeed = false, mach = false;
  for (const SweepAxis& a : s.axes) {
    airspeed = airspeed || a.variable == SweepVariable::kAirspeed;
    mach = mach || a.variable == SweepVariable::kMach;
  }
  if (airspeed && mach) vars.Fail("mach", "sweeps the speed a second time: give airspeed_m_s or mach, not both");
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
  if (l.Has("feedback"))
    d.loop.feedback = l.Choice("feedback", {"negative", "positive"}) == "positive" ? FeedbackSign::kPositive : FeedbackSign::kNegative;
  l.Finish();
  return d;
}

void ReadAnalyses(yaml::MapReader a, Study& s) {
  PointAnalysisOptions& o = s.analyses;
  o.linearization = a.Has("linearization") && a.Choice("linearization", {"autodiff", "fd"}) == "fd"
                        ? LinearizationMethod::kCentralDifference
                        : LinearizationMethod::kAutodiff;
  if (a.Has("per_loop")) {
    o.margins = o.disk_margins = o.sensitivity = o.hinf_norm = false;
    std::set<std::string> seen;
    for (const std::string& name : a.StringList("per_loop")) {
      if (!seen.insert(name).second) a.Fail("per_loop", "lists " + name + " twice");
      if (name == "margins") o.margins = true;
      else if (name == "disk_margins") o.disk_margins = true;
      else if (name == "sensitivity") o.sensitivity = true;
      else if (name == "hinf_norm") o.hinf_norm = true;
      else a.Fail("per_loop", "unknown analysis " + name + "; choose among margins, disk_margins, sensitivity, hinf_norm");
    }
  }
  if (a.Has("loops")) {
    std::set<std::string> names;
    for (yaml::MapReader& l : a.MapList("loops")) {
      o.loops.push_back(ReadLoop(l));
      if (!names.insert(o.loops.back().loop.name).second) a.Fail("loops", "names the loop " + o.loops.back().loop.name + " twice");
    }
  }
  a.Finish();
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
  root.Finish();
  s.model = LoadAircraftModel(s.model_path);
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
