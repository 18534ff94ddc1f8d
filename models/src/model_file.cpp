#include "galata/models/model_file.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string_view>

#include "galata/core/errors.hpp"
#include "yaml_document.hpp"
#include "yaml_reader.hpp"

namespace galata {

namespace {

// Wraps a model-level validation failure with the file it came from.
[[noreturn]] void Rethrow(const std::string& file, const YAML::Node& node, const std::string& key,
                          const std::exception& e) {
  yaml::ThrowInputError(file, yaml::LineOf(node), key, e.what());
}

}  // namespace

namespace {
AircraftModel ReadAircraftModel(const YAML::Node& root_node, const std::string& path);
}  // namespace

AircraftModel LoadAircraftModel(const std::string& path) {
  return ReadAircraftModel(yaml::LoadFile(path), path);
}

AircraftModel LoadAircraftModelText(const std::string& text, const std::string& display_name) {
  return ReadAircraftModel(yaml::LoadText(text, display_name), display_name);
}

namespace {
AircraftModel ReadAircraftModel(const YAML::Node& root_node, const std::string& path) {
  yaml::MapReader root(root_node, path, "");
  AircraftModel m;
  m.name = root.String("name");
  m.source = root.String("source");

  {
    yaml::MapReader g = root.Map("geometry");
    m.geometry.wing_area_m2 = g.PositiveNumber("wing_area_m2");
    m.geometry.wing_span_m = g.PositiveNumber("wing_span_m");
    m.geometry.mean_aerodynamic_chord_m = g.PositiveNumber("mean_aerodynamic_chord_m");
    g.Finish();
  }
  {
    yaml::MapReader mr = root.Map("mass");
    const double mass_kg = mr.PositiveNumber("mass_kg");
    const std::string axes = mr.Choice("inertia_axes", {"body"});
    (void)axes;
    const double ixx = mr.Number("ixx_kg_m2"), iyy = mr.Number("iyy_kg_m2");
    const double izz = mr.Number("izz_kg_m2"), ixz = mr.Number("ixz_kg_m2");
    if (mr.Has("center_of_mass_aft_of_reference_m")) {
      m.center_of_mass_aft_m = mr.Number("center_of_mass_aft_of_reference_m");
      if (!(std::abs(m.center_of_mass_aft_m) <= m.geometry.mean_aerodynamic_chord_m))
        mr.Fail("center_of_mass_aft_of_reference_m", "must lie within one mean aerodynamic chord of the derivatives' reference point");
    }
    mr.Finish();
    m.mass = MassProperties::FromAircraftMoments(mass_kg, ixx, iyy, izz, ixz);
    try {
      m.mass.Validate();
    } catch (const std::invalid_argument& e) {
      Rethrow(path, root_node["mass"], "mass", e);
    }
  }
  {
    yaml::MapReader t = root.Map("thrust");
    m.thrust.incidence_rad = t.Number("incidence_rad");
    m.thrust.min_thrust_N = t.Number("min_thrust_N");
    m.thrust.max_thrust_N = t.PositiveNumber("max_thrust_N");
    if (m.thrust.min_thrust_N < 0.0) t.Fail("min_thrust_N", "must not be negative");
    if (m.thrust.min_thrust_N > m.thrust.max_thrust_N) t.Fail("min_thrust_N", "exceeds max_thrust_N");
    t.Finish();
  }
  {
    yaml::MapReader a = root.Map("aerodynamics");
    auto& d = m.aero;
    {
      yaml::MapReader r = a.Map("reference");
      d.reference_alpha_rad = r.Number("alpha_rad");
      d.reference_elevator_rad = r.Number("elevator_rad");
      d.CL_ref = r.Number("CL");
      d.CD_ref = r.Number("CD");
      d.Cm_ref = r.Number("Cm");
      r.Finish();
    }
    {
      yaml::MapReader l = a.Map("longitudinal");
      d.CL_alpha = l.Number("CL_alpha");
      d.CD_alpha = l.Number("CD_alpha");
      d.Cm_alpha = l.Number("Cm_alpha");
      d.CL_q = l.Number("CL_q");
      d.Cm_q = l.Number("Cm_q");
      d.CL_alpha_dot = l.Number("CL_alpha_dot");
      d.Cm_alpha_dot = l.Number("Cm_alpha_dot");
      d.CL_elevator = l.Number("CL_elevator");
      d.CD_elevator = l.Number("CD_elevator");
      d.Cm_elevator = l.Number("Cm_elevator");
      l.Finish();
    }
    {
      yaml::MapReader l = a.Map("lateral");
      d.lateral_axes = l.Choice("axes", {"stability", "body"}) == "stability"
                           ? DerivativeAxes::kStability
                           : DerivativeAxes::kBody;
      d.CY_beta = l.Number("CY_beta");
      d.Cl_beta = l.Number("Cl_beta");
      d.Cn_beta = l.Number("Cn_beta");
      d.CY_p = l.Number("CY_p");
      d.Cl_p = l.Number("Cl_p");
      d.Cn_p = l.Number("Cn_p");
      d.CY_r = l.Number("CY_r");
      d.Cl_r = l.Number("Cl_r");
      d.Cn_r = l.Number("Cn_r");
      d.CY_aileron = l.Number("CY_aileron");
      d.Cl_aileron = l.Number("Cl_aileron");
      d.Cn_aileron = l.Number("Cn_aileron");
      d.CY_rudder = l.Number("CY_rudder");
      d.Cl_rudder = l.Number("Cl_rudder");
      d.Cn_rudder = l.Number("Cn_rudder");
      l.Finish();
    }
    a.Finish();
  }
  {
    yaml::MapReader l = root.Map("limits");
    m.limits.elevator_min_rad = l.Number("elevator_min_rad");
    m.limits.elevator_max_rad = l.Number("elevator_max_rad");
    m.limits.aileron_min_rad = l.Number("aileron_min_rad");
    m.limits.aileron_max_rad = l.Number("aileron_max_rad");
    m.limits.rudder_min_rad = l.Number("rudder_min_rad");
    m.limits.rudder_max_rad = l.Number("rudder_max_rad");
    if (m.limits.elevator_min_rad > m.limits.elevator_max_rad) l.Fail("elevator_min_rad", "exceeds elevator_max_rad");
    if (m.limits.aileron_min_rad > m.limits.aileron_max_rad) l.Fail("aileron_min_rad", "exceeds aileron_max_rad");
    if (m.limits.rudder_min_rad > m.limits.rudder_max_rad) l.Fail("rudder_min_rad", "exceeds rudder_max_rad");
    l.Finish();
  }
  {
    yaml::MapReader f = root.Map("flight_condition");
    m.flight_condition.altitude_m = f.Number("altitude_m");
    if (!(m.flight_condition.altitude_m >= ussa1976::kMinimumGeometricAltitude_m &&
          m.flight_condition.altitude_m <= ussa1976::kMaximumGeometricAltitude_m))
      f.Fail("altitude_m", "outside the standard atmosphere's envelope [-5000, 86000] m");
    m.flight_condition.airspeed_m_s = f.PositiveNumber("airspeed_m_s");
    m.flight_condition.flight_path_angle_rad = f.Number("flight_path_angle_rad");
    if (std::abs(m.flight_condition.flight_path_angle_rad) >= 1.5707963267948966)
      f.Fail("flight_path_angle_rad", "must lie strictly between -pi/2 and pi/2");
    f.Finish();
  }
  root.Finish();
  try {
    m.Validate();
  } catch (const std::invalid_argument& e) {
    Rethrow(path, root_node, "", e);
  }
  return m;
}
}  // namespace

namespace {
StateSpace ReadSystem(const YAML::Node& root_node, const std::string& path) {
  yaml::MapReader root(root_node, path, "");
  // A sparse file (sparse_system_file.hpp) is refused by name, not as a malformed dense one.
  for (const char* key : {"A", "B", "C", "D"})
    if (root.IsMapping(key))
      root.FailAt(root_node[key], key,
                  "is a sparse matrix: this command reads dense systems (freqresp, sigma and hinfnorm read sparse "
                  "system files)");
  if (root.Has("E"))
    root.FailAt(YAML::Node(), "E",  // a null node: the message takes the key's line
                "unknown key for this command, which reads dense systems (a descriptor E is read by freqresp, sigma "
                "and hinfnorm)");
  StateSpace s;
  // A static gain (no states) is D alone: A, B and C are given together or not at all.
  const bool has_a = root.Has("A"), has_b = root.Has("B"), has_c = root.Has("C");
  int n = 0;
  if (!has_a && !has_b && !has_c) {
    s.D = root.Matrix("D");
    s.A = Eigen::MatrixXd::Zero(0, 0);
    s.B = Eigen::MatrixXd::Zero(0, s.D.cols());
    s.C = Eigen::MatrixXd::Zero(s.D.rows(), 0);
  } else {
    if (has_a) {
      s.A = root.Matrix("A");
      if (s.A.rows() != s.A.cols())
        root.FailAt(root_node["A"], "A", "must be square, is " + std::to_string(s.A.rows()) + "x" + std::to_string(s.A.cols()));
    }
    for (const char* key : {"A", "B", "C"})
      if (!root.Has(key))
        root.Fail(key, "missing required key (A, B and C are given together, or all three left out for a static gain D)");
    n = static_cast<int>(s.A.rows());
    s.B = root.Matrix("B", n, -1);
    s.C = root.Matrix("C", -1, n);
    s.D = root.Matrix("D", static_cast<int>(s.C.rows()), static_cast<int>(s.B.cols()));
  }
  if (root.Has("states")) s.states = root.StringList("states");
  if (root.Has("inputs")) s.inputs = root.StringList("inputs");
  if (root.Has("outputs")) s.outputs = root.StringList("outputs");
  // A positive sample time is at least the smallest normal double (subnormal numbers are
  // refused), so the Nyquist frequency pi/Ts <= 1.4e308 is finite (issue 17, item 2).
  if (root.Has("sample_time_s")) s.sample_time_s = root.PositiveNumber("sample_time_s");
  if (root.Has("description")) (void)root.String("description");
  root.Finish();
  auto check = [&](const std::vector<std::string>& v, long expected, const char* key) {
    if (!v.empty() && static_cast<long>(v.size()) != expected)
      root.FailAt(root_node[key], key, "lists " + std::to_string(v.size()) + " names for " + std::to_string(expected) + " entries");
  };
  check(s.states, n, "states");
  check(s.inputs, s.B.cols(), "inputs");
  check(s.outputs, s.C.rows(), "outputs");
  try {
    s.Validate();
  } catch (const std::invalid_argument& e) {
    Rethrow(path, root_node, "", e);
  }
  return s;
}
}  // namespace

StateSpace LoadSystemFile(const std::string& path) { return ReadSystem(yaml::LoadFile(path), path); }

StateSpace LoadSystemText(const std::string& text, const std::string& display_name) {
  return ReadSystem(yaml::LoadText(text, display_name), display_name);
}

namespace {
// A name as the system-file loader reads it back unchanged: plain when it is made of letters,
// digits and _.+/- (not first '-') and is not a word YAML reads as null; otherwise double-quoted,
// with '"' and '\\' escaped and control characters written \xNN (YAML's escape for U+00NN).
std::string YamlName(const std::string& name) {
  constexpr std::string_view kPlain = "_.+/-";
  bool plain = !name.empty() && name[0] != '-' && name != "null" && name != "Null" && name != "NULL";
  for (char c : name) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || kPlain.find(c) != std::string_view::npos);
  if (plain) return name;
  char hex[8];
  std::string out = "\"";
  for (std::size_t i = 0; i < name.size();) {
    const auto c = static_cast<unsigned char>(name[i]);
    const std::size_t length = yaml::Utf8Length(std::string_view(name).substr(i));
    if (length == 0) throw std::invalid_argument("WriteSystemFile: the name \"" + yaml::Printable(name) + "\" is not UTF-8 text");
    const bool c1 = c == 0xC2 && static_cast<unsigned char>(name[i + 1]) <= 0x9F;
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7F || c1) {
      std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned>(c1 ? static_cast<unsigned char>(name[i + 1]) : c));
      out += hex;
    } else {
      out.append(name, i, length);
    }
    i += length;
  }
  return out + "\"";
}
}  // namespace

std::string SystemFileText(const StateSpace& s, const std::string& comment) {
  s.Validate();
  std::ostringstream os;
  os << std::setprecision(17);
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    os << "# " << yaml::Printable(line) << "\n";  // the loader refuses control characters, even in comments
  }
  auto names = [&](const char* key, const std::vector<std::string>& v) {
    if (v.empty()) return;
    os << key << ": [";
    for (std::size_t i = 0; i < v.size(); ++i) os << (i ? ", " : "") << YamlName(v[i]);
    os << "]\n";
  };
  auto matrix = [&](const char* key, const Eigen::MatrixXd& m) {
    os << key << ":\n";
    for (int i = 0; i < m.rows(); ++i) {
      os << "  - [";
      for (int j = 0; j < m.cols(); ++j) os << (j ? ", " : "") << m(i, j);
      os << "]\n";
    }
  };
  names("states", s.states);
  names("inputs", s.inputs);
  names("outputs", s.outputs);
  if (s.is_discrete()) os << "sample_time_s: " << s.sample_time_s << "\n";
  if (s.num_states() > 0) {  // a static gain is D alone
    matrix("A", s.A);
    matrix("B", s.B);
    matrix("C", s.C);
  }
  matrix("D", s.D);
  return os.str();
}

void WriteSystemFile(const StateSpace& s, const std::string& path, const std::string& comment) {
  const std::string text = SystemFileText(s, comment);
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << text;
  if (!out) throw std::runtime_error("failed writing " + path);
}

}  // namespace galata

namespace galata {

namespace {
RiccatiProblemFile ReadRiccatiProblem(const YAML::Node& root_node, const std::string& path) {
  yaml::MapReader root(root_node, path, "");
  RiccatiProblemFile p;
  p.domain = root.Choice("type", {"continuous", "discrete"}) == "discrete" ? TimeDomain::kDiscrete
                                                                           : TimeDomain::kContinuous;
  p.A = root.Matrix("A");
  const int n = static_cast<int>(p.A.rows());
  if (p.A.cols() != n) root.FailAt(root_node["A"], "A", "must be square, is " + std::to_string(n) + "x" + std::to_string(p.A.cols()));
  p.B = root.Matrix("B", n, -1);
  const int m = static_cast<int>(p.B.cols());
  p.Q = root.Matrix("Q", n, n);
  p.R = root.Matrix("R", m, m);
  if (root.Has("S")) p.S = root.Matrix("S", n, m);
  if (root.Has("E")) {
    p.E = root.Matrix("E", n, n);
    for (const auto& kv : root_node)
      if (kv.first.Scalar() == "E") p.e_line = yaml::LineOf(kv.first);
  }
  if (root.Has("description")) p.description = root.String("description");
  root.Finish();
  auto symmetric = [&](const Eigen::MatrixXd& x, const char* key) {
    const double scale = std::max(1.0, x.cwiseAbs().maxCoeff());
    if ((x - x.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) root.FailAt(root_node[key], key, "must be symmetric");
  };
  symmetric(p.Q, "Q");
  symmetric(p.R, "R");
  return p;
}
}  // namespace

RiccatiProblemFile LoadRiccatiProblemFile(const std::string& path) {
  return ReadRiccatiProblem(yaml::LoadFile(path), path);
}

RiccatiProblemFile LoadRiccatiProblemText(const std::string& text, const std::string& display_name) {
  return ReadRiccatiProblem(yaml::LoadText(text, display_name), display_name);
}

}  // namespace galata
