// galata study report (report.hpp): the envelope maps and the failures of a study folder.
#include "galata/study/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "galata/core/errors.hpp"
#include "galata/reporting/plot.hpp"
#include "galata/study/records.hpp"

namespace galata::study {

namespace {

namespace plot = reporting::plot;
using plot::Escape;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Entry {
  long index = 0;
  std::string id, status, message;
  std::vector<double> condition;  // by the order of the survey's keys; NaN where a record lacks one
  double alpha_rad = kNaN, elevator_rad = kNaN, disk_alpha = kNaN;
  int worst_loop = -1;
  bool analysed() const { return status == "analysed"; }
};

// What the first pass over the records learns: the condition keys and their ranges (each key's
// distinct values while there are few), the loops, the counts, and per point index whether it
// was recorded and analysed (two bits a point: a point recorded twice must agree).
struct Survey {
  struct Key {
    std::string name;
    double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
    std::set<double> distinct;  // up to the report's cells per axis, plus one
  };
  std::vector<Key> keys;
  std::vector<std::string> loops, files;
  long points = 0, analysed = 0;
  std::map<std::string, long> by_status;
  std::vector<bool> seen, seen_analysed;
};

int KeyIndex(Survey& s, const std::string& name) {
  for (std::size_t k = 0; k < s.keys.size(); ++k)
    if (s.keys[k].name == name) return static_cast<int>(k);
  s.keys.push_back({.name = name, .lo = std::numeric_limits<double>::infinity(), .hi = -std::numeric_limits<double>::infinity(), .distinct = {}});
  return static_cast<int>(s.keys.size()) - 1;
}

int LoopIndex(Survey& s, const std::string& name) {
  auto it = std::find(s.loops.begin(), s.loops.end(), name);
  if (it != s.loops.end()) return static_cast<int>(it - s.loops.begin());
  s.loops.push_back(name);
  return static_cast<int>(s.loops.size()) - 1;
}

double NumberAt(const nlohmann::json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : kNaN;
}

Entry Read(const nlohmann::json& r, Survey& s, const std::string& file) {
  Entry e;
  if (!r.contains("index") || !r["index"].is_number_unsigned() || !r.contains("status") || !r["status"].is_string())
    throw InputError(file, 0, r["point_id"].get<std::string>(), "is not a study record (no index or status)");
  e.index = r["index"].get<long>();
  e.id = r["point_id"].get<std::string>();
  e.status = r["status"].get<std::string>();
  if (r.contains("condition") && r["condition"].is_object())
    for (const auto& [key, value] : r["condition"].items()) {
      const std::size_t k = static_cast<std::size_t>(KeyIndex(s, key));
      if (e.condition.size() <= k) e.condition.resize(k + 1, kNaN);
      if (value.is_number()) e.condition[k] = value.get<double>();
    }
  e.condition.resize(s.keys.size(), kNaN);
  if (!e.analysed()) {
    e.message = r.value("message", "");
    return e;
  }
  const nlohmann::json& a = r["analysis"];
  if (a.contains("trim")) e.alpha_rad = NumberAt(a["trim"], "alpha_rad");
  if (r.contains("trim_z") && r["trim_z"].is_array() && r["trim_z"].size() > 6 && r["trim_z"][6].is_number())
    e.elevator_rad = r["trim_z"][6].get<double>();
  if (a.contains("loops") && a["loops"].is_array())
    for (const nlohmann::json& loop : a["loops"]) {
      const int l = LoopIndex(s, loop.value("name", ""));
      const std::optional<double> alpha = LeastDiskMarginAlpha(loop);
      if (alpha && std::isfinite(*alpha) && !(*alpha >= e.disk_alpha)) {
        e.disk_alpha = *alpha;
        e.worst_loop = l;
      }
    }
  return e;
}

// Every record of the folder, once per point, in file order; a point recorded twice is visited
// once (the survey knows it), and refused if its two records disagree on being analysed.
void VisitRecords(const std::vector<std::string>& files, Survey& s, const std::function<void(const Entry&)>& visit) {
  std::vector<bool> used;
  for (const std::string& f : files)
    ScanRecordFile(f, false, [&](const nlohmann::json& r, std::uint64_t, std::size_t) {
      const Entry e = Read(r, s, f);
      const auto i = static_cast<std::size_t>(e.index);
      if (used.size() <= i) used.resize(i + 1, false);
      if (used[i]) return;
      used[i] = true;
      visit(e);
    });
}

Survey SurveyOf(const std::string& folder, int max_cells) {
  Survey s;
  s.files = RecordFilesIn(folder);
  for (const std::string& f : s.files)
    ScanRecordFile(f, false, [&](const nlohmann::json& r, std::uint64_t, std::size_t) {
      const Entry e = Read(r, s, f);
      const auto i = static_cast<std::size_t>(e.index);
      if (s.seen.size() <= i) {
        s.seen.resize(i + 1, false);
        s.seen_analysed.resize(i + 1, false);
      }
      if (s.seen[i]) {
        if (s.seen_analysed[i] != e.analysed())
          throw InputError(f, 0, e.id, "is recorded twice with different results (two studies mixed?)");
        return;
      }
      s.seen[i] = true;
      s.seen_analysed[i] = e.analysed();
      ++s.points;
      if (e.analysed()) ++s.analysed;
      else ++s.by_status[e.status];
      for (std::size_t k = 0; k < e.condition.size(); ++k) {
        const double v = e.condition[k];
        if (!std::isfinite(v)) continue;
        Survey::Key& key = s.keys[k];
        key.lo = std::min(key.lo, v);
        key.hi = std::max(key.hi, v);
        if (static_cast<int>(key.distinct.size()) <= max_cells) key.distinct.insert(v);
      }
    });
  if (s.points == 0) throw InputError(folder, 0, "", "holds no study record (records*.jsonl)");
  return s;
}

// How a condition key is shown: angles in degrees, the rest as recorded (SI).
struct Display {
  std::string label;
  double scale = 1.0;
};
Display DisplayOf(const std::string& key) {
  static const std::map<std::string, Display> known = {
      {"altitude_m", {"altitude (m)", 1.0}},
      {"airspeed_m_s", {"airspeed (m/s)", 1.0}},
      {"mach", {"Mach", 1.0}},
      {"flight_path_angle_rad", {"flight-path angle (deg)", 180.0 / std::numbers::pi}},
      {"bank_rad", {"bank (deg)", 180.0 / std::numbers::pi}},
      {"mass_kg", {"mass (kg)", 1.0}},
      {"load_factor", {"load factor", 1.0}},
      {"center_of_mass_aft_mac", {"centre of mass aft of the reference (fraction of MAC)", 1.0}}};
  auto it = known.find(key);
  return it != known.end() ? it->second : Display{key, 1.0};
}

// The keys that vary over the records, without those that follow from another (the airspeed
// from Mach, the bank from the load factor); then the two mapped: speed across, altitude up.
std::vector<int> VaryingKeys(const Survey& c) {
  std::vector<int> varying;
  for (std::size_t k = 0; k < c.keys.size(); ++k)
    if (c.keys[k].lo < c.keys[k].hi) varying.push_back(static_cast<int>(k));
  auto has = [&](const char* key) {
    return std::any_of(varying.begin(), varying.end(), [&](int k) { return c.keys[static_cast<std::size_t>(k)].name == key; });
  };
  const bool mach = has("mach"), load = has("load_factor");
  std::erase_if(varying, [&](int k) {
    const std::string& key = c.keys[static_cast<std::size_t>(k)].name;
    return (mach && key == "airspeed_m_s") || (load && (key == "bank_rad" || key == "turn_rate_rad_s"));
  });
  auto rank = [&](int k) {
    const std::string& key = c.keys[static_cast<std::size_t>(k)].name;
    return key == "mach" ? 0 : key == "airspeed_m_s" ? 1 : key == "altitude_m" ? 3 : 2;
  };
  std::stable_sort(varying.begin(), varying.end(), [&](int a, int b) { return rank(a) < rank(b); });
  if (varying.size() > 2 && c.keys[static_cast<std::size_t>(varying.back())].name == "altitude_m")
    std::rotate(varying.begin() + 1, varying.end() - 1, varying.end());  // altitude is the map's y
  return varying;
}

// The cells of one axis: one per distinct value when there are few (a grid's values, edges at
// the midpoints), else equal bins.
struct Cells {
  std::vector<double> values;  // distinct values, when by value
  double lo = 0.0, hi = 1.0;
  int count = 1;
  bool by_value = true;
  int Of(double v) const {
    if (by_value) return static_cast<int>(std::lower_bound(values.begin(), values.end(), v) - values.begin());
    return std::clamp(static_cast<int>(std::floor((v - lo) / (hi - lo) * count)), 0, count - 1);
  }
  double Low(int i) const {
    if (!by_value) return lo + (hi - lo) * i / count;
    if (values.size() == 1) return values[0] - 0.5;
    return i == 0 ? values[0] - (values[1] - values[0]) / 2 : (values[static_cast<std::size_t>(i) - 1] + values[static_cast<std::size_t>(i)]) / 2;
  }
  double High(int i) const {
    if (!by_value) return lo + (hi - lo) * (i + 1) / count;
    const std::size_t n = values.size();
    if (n == 1) return values[0] + 0.5;
    return static_cast<std::size_t>(i) + 1 == n ? values[n - 1] + (values[n - 1] - values[n - 2]) / 2
                                                : (values[static_cast<std::size_t>(i)] + values[static_cast<std::size_t>(i) + 1]) / 2;
  }
};

Cells CellsOf(const Survey& c, int key, double scale, int max_cells) {
  Cells cells;
  if (key < 0) {
    cells.values = {0.0};
    return cells;
  }
  const Survey::Key& k = c.keys[static_cast<std::size_t>(key)];
  if (static_cast<int>(k.distinct.size()) <= max_cells) {
    for (double v : k.distinct) cells.values.push_back(v * scale);
    std::sort(cells.values.begin(), cells.values.end());  // a negative scale would reverse them
    cells.count = static_cast<int>(cells.values.size());
  } else {
    cells.by_value = false;
    cells.lo = std::min(k.lo * scale, k.hi * scale);
    cells.hi = std::max(k.lo * scale, k.hi * scale);
    cells.count = max_cells;
  }
  return cells;
}

struct Cell {
  long points = 0, failed = 0;
  double value = kNaN;
  int category = -1;
  long index = -1;  // the point shown: ties go to the smaller index, whatever the file order
};

// The viridis colour map's ends and three inner stops, interpolated in sRGB.
std::string Colour(double t) {
  static const double stops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  char b[8];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", static_cast<int>(std::lround(stops[i][0] + f * (stops[i + 1][0] - stops[i][0]))),
                static_cast<int>(std::lround(stops[i][1] + f * (stops[i + 1][1] - stops[i][1]))),
                static_cast<int>(std::lround(stops[i][2] + f * (stops[i + 1][2] - stops[i][2]))));
  return b;
}
const char* kCategories[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#17becf"};

enum class Aggregate { kMin, kMax, kLargestMagnitude };

struct MapSpec {
  std::string id, title, quantity;  // quantity: the value's name and unit
  double (*value)(const Entry&);
  Aggregate aggregate;
  bool categorical = false;  // the worst loop
  double clip_high = std::numeric_limits<double>::infinity();
};

std::string Short(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

struct Layout {
  int x_key = -1, y_key = -1;
  Display x_display, y_display;
  Cells x, y;
  std::vector<std::string> collapsed;  // varying keys not mapped: a cell shows the worst over them
};

// One map's cells, filled point by point in the second pass.
struct MapCells {
  const MapSpec* spec = nullptr;
  std::vector<Cell> cells;
  void Add(const Layout& l, const Entry& e) {
    const double xv = l.x_key < 0 ? 0.0 : e.condition[static_cast<std::size_t>(l.x_key)] * l.x_display.scale;
    const double yv = l.y_key < 0 ? 0.0 : e.condition[static_cast<std::size_t>(l.y_key)] * l.y_display.scale;
    if (!std::isfinite(xv) || !std::isfinite(yv)) return;
    Cell& cell = cells[static_cast<std::size_t>(l.y.Of(yv)) * static_cast<std::size_t>(l.x.count) + static_cast<std::size_t>(l.x.Of(xv))];
    ++cell.points;
    if (!e.analysed()) {
      ++cell.failed;
      return;
    }
    const double v = spec->value(e);
    if (!std::isfinite(v)) return;
    const double key = spec->aggregate == Aggregate::kMin ? -v : spec->aggregate == Aggregate::kMax ? v : std::abs(v);
    const double held = spec->aggregate == Aggregate::kMin ? -cell.value : spec->aggregate == Aggregate::kMax ? cell.value : std::abs(cell.value);
    if (std::isnan(cell.value) || key > held || (key == held && e.index < cell.index)) {
      cell.value = v;
      cell.category = e.worst_loop;
      cell.index = e.index;
    }
  }
};

std::string RenderMap(const Survey& c, const Layout& l, const MapSpec& spec, const std::vector<Cell>& cells) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Cell& cell : cells)
    if (std::isfinite(cell.value)) {
      lo = std::min(lo, cell.value);
      hi = std::max(hi, std::min(cell.value, spec.clip_high));
    }
  if (spec.aggregate == Aggregate::kMin && lo > 0.0 && !spec.categorical) lo = 0.0;  // a margin's scale starts at none
  if (!(lo < hi)) hi = lo + 1.0;
  plot::Figure f;
  f.css_class = "study-map";
  f.title = spec.title;
  f.data = {{"map", spec.id}};
  plot::Panel p;
  p.x = l.x_key < 0 ? plot::Axis{"(one value)", plot::Scale::kLinear, -0.5, 0.5} : plot::Axis{l.x_display.label, plot::Scale::kLinear, l.x.Low(0), l.x.High(l.x.count - 1)};
  p.y = l.y_key < 0 ? plot::Axis{"(one value)", plot::Scale::kLinear, -0.5, 0.5} : plot::Axis{l.y_display.label, plot::Scale::kLinear, l.y.Low(0), l.y.High(l.y.count - 1)};
  p.height_px = l.y_key < 0 ? 90.0 : 380.0;
  long failed_cells = 0, empty_cells = 0, clipped = 0;
  for (int j = 0; j < l.y.count; ++j)
    for (int i = 0; i < l.x.count; ++i) {
      const Cell& cell = cells[static_cast<std::size_t>(j) * static_cast<std::size_t>(l.x.count) + static_cast<std::size_t>(i)];
      if (cell.points == 0) {
        ++empty_cells;
        continue;
      }
      const double x0 = l.x_key < 0 ? -0.5 : l.x.Low(i), x1 = l.x_key < 0 ? 0.5 : l.x.High(i);
      const double y0 = l.y_key < 0 ? -0.5 : l.y.Low(j), y1 = l.y_key < 0 ? 0.5 : l.y.High(j);
      std::string fill = "#d0d0d0";
      if (std::isfinite(cell.value)) {
        if (spec.categorical) fill = cell.category >= 0 ? kCategories[cell.category % 8] : "#d0d0d0";
        else fill = Colour((std::min(cell.value, spec.clip_high) - lo) / (hi - lo));
        if (cell.value > spec.clip_high) ++clipped;
      }
      plot::Polygon cellp;
      cellp.css_class = "cell";
      cellp.x = {x0, x1, x1, x0};
      cellp.y = {y0, y0, y1, y1};
      cellp.fill = cellp.stroke = fill;
      cellp.fill_opacity = 1.0;
      cellp.data = {{"x", plot::DataNumber((x0 + x1) / 2)}, {"y", plot::DataNumber((y0 + y1) / 2)}, {"value", plot::DataNumber(cell.value)},
                    {"points", std::to_string(cell.points)}, {"failed", std::to_string(cell.failed)}};
      if (spec.categorical && cell.category >= 0) cellp.data.push_back({"loop", c.loops[static_cast<std::size_t>(cell.category)]});
      p.polygons.push_back(std::move(cellp));
      if (cell.failed > 0) {
        ++failed_cells;
        plot::Marker m;
        m.css_class = "failed";
        m.x = (x0 + x1) / 2;
        m.y = (y0 + y1) / 2;
        m.shape = plot::Shape::kCross;
        m.color = "#000000";
        m.data = {{"failed", std::to_string(cell.failed)}, {"points", std::to_string(cell.points)}};
        p.markers.push_back(std::move(m));
      }
    }
  f.panels.push_back(std::move(p));
  std::string legend;
  if (spec.categorical) {
    f.caption.push_back("colour: the loop with the smallest disk margin (the legend below)");
    legend = "<p class=\"legend\">";
    for (std::size_t k = 0; k < c.loops.size(); ++k)
      legend += std::string("<span class=\"swatch\" style=\"background:") + kCategories[k % 8] + "\"></span> " + Escape(c.loops[k]) + " ";
    legend += "</p>\n";
  } else {
    plot::Panel bar;  // the colour scale
    bar.x = plot::Axis{spec.quantity, plot::Scale::kLinear, lo, hi};
    bar.y = plot::Axis{"", plot::Scale::kLinear, 0.0, 1.0};
    bar.height_px = 22.0;
    bar.y_ticks = false;
    for (int k = 0; k < 64; ++k) {
      plot::Polygon s;
      s.css_class = "colour-scale";
      const double a = lo + (hi - lo) * k / 64.0, b = lo + (hi - lo) * (k + 1) / 64.0;
      s.x = {a, b, b, a};
      s.y = {0.0, 0.0, 1.0, 1.0};
      s.fill = s.stroke = Colour((k + 0.5) / 64.0);
      s.fill_opacity = 1.0;
      bar.polygons.push_back(std::move(s));
    }
    f.panels.push_back(std::move(bar));
    f.caption.push_back("colour: " + spec.quantity + " from " + Short(lo) + " (dark) to " + Short(hi) + " (yellow)" +
                        (clipped > 0 ? "; " + std::to_string(clipped) + (clipped == 1 ? " cell" : " cells") + " above " + Short(spec.clip_high) + " drawn at it" : ""));
  }
  auto cells_hold = [](long n) { return std::to_string(n) + (n == 1 ? " cell holds" : " cells hold"); };
  f.caption.push_back("grey: no analysed point; x: " + cells_hold(failed_cells) + " points not analysed (see the table)" +
                      (empty_cells > 0 ? "; " + cells_hold(empty_cells) + " no point" : ""));
  if (!l.collapsed.empty()) {
    std::string others;
    for (const std::string& k : l.collapsed) others += (others.empty() ? "" : ", ") + k;
    f.caption.push_back("each cell shows the " + std::string(spec.aggregate == Aggregate::kMin ? "smallest" : spec.aggregate == Aggregate::kMax ? "largest" : "largest in magnitude") +
                        " value over the points it holds (also varied: " + others + ")");
  } else if (!l.x.by_value || !l.y.by_value) {
    f.caption.push_back("binned: each cell shows the " + std::string(spec.aggregate == Aggregate::kMin ? "smallest" : "largest") + " value of the points it holds");
  }
  const std::string svg = plot::RenderSvg(f);
  return "<section class=\"map\" id=\"" + spec.id + "\">\n" + svg + legend + "</section>\n";
}

std::string ConditionText(const Survey& c, const Entry& e) {
  std::ostringstream o;
  for (std::size_t k = 0; k < c.keys.size(); ++k) {
    if (!std::isfinite(e.condition[k])) continue;
    const Display d = DisplayOf(c.keys[k].name);
    o << (o.tellp() > 0 ? ", " : "") << d.label << " " << plot::DataNumber(e.condition[k] * d.scale);
  }
  return o.str();
}

}  // namespace

ReportSummary WriteStudyReport(const std::string& folder, const std::string& html_path, const ReportOptions& options) {
  if (options.max_cells_per_axis < 2 || options.max_failure_rows < 0) throw std::invalid_argument("ReportOptions: out of range");
  Survey c = SurveyOf(folder, options.max_cells_per_axis);
  ReportSummary summary;
  summary.points = c.points;
  summary.analysed = c.analysed;
  summary.failed = summary.points - summary.analysed;

  Layout l;
  const std::vector<int> varying = VaryingKeys(c);
  if (!varying.empty()) l.x_key = varying[0];
  if (varying.size() > 1) l.y_key = varying[1];
  for (std::size_t k = 2; k < varying.size(); ++k) l.collapsed.push_back(c.keys[static_cast<std::size_t>(varying[k])].name);
  if (l.x_key >= 0) l.x_display = DisplayOf(c.keys[static_cast<std::size_t>(l.x_key)].name);
  if (l.y_key >= 0) l.y_display = DisplayOf(c.keys[static_cast<std::size_t>(l.y_key)].name);
  l.x = CellsOf(c, l.x_key, l.x_display.scale, options.max_cells_per_axis);
  l.y = CellsOf(c, l.y_key, l.y_display.scale, options.max_cells_per_axis);
  for (int k : {l.x_key, l.y_key})
    if (k >= 0) summary.axes.push_back(c.keys[static_cast<std::size_t>(k)].name);

  constexpr double kDeg = 180.0 / std::numbers::pi;
  std::vector<MapSpec> maps;
  auto spec = [](std::string id, std::string map_title, std::string quantity, double (*value)(const Entry&), Aggregate aggregate,
                 bool categorical, double clip_high) {
    return MapSpec{.id = std::move(id), .title = std::move(map_title), .quantity = std::move(quantity), .value = value,
                   .aggregate = aggregate, .categorical = categorical, .clip_high = clip_high};
  };
  constexpr double kNoClip = std::numeric_limits<double>::infinity();
  if (!c.loops.empty()) {
    // A disk margin alpha of 2 is an infinite gain margin (skew 0): the scale stops there.
    maps.push_back(spec("map-disk-margin", "Disk margin alpha of the worst loop", "disk margin alpha",
                        [](const Entry& e) { return e.disk_alpha; }, Aggregate::kMin, false, 2.0));
    maps.push_back(spec("map-worst-loop", "The loop with the smallest disk margin", "loop", [](const Entry& e) { return e.disk_alpha; },
                        Aggregate::kMin, true, kNoClip));
  }
  maps.push_back(spec("map-trim-alpha", "Trim angle of attack", "alpha (deg)", [](const Entry& e) { return e.alpha_rad * kDeg; },
                      Aggregate::kMax, false, kNoClip));
  maps.push_back(spec("map-trim-elevator", "Trim elevator", "elevator (deg)", [](const Entry& e) { return e.elevator_rad * kDeg; },
                      Aggregate::kLargestMagnitude, false, kNoClip));

  // The second pass: every map's cells, and the first failures by index, point by point.
  std::vector<MapCells> cells;
  for (const MapSpec& m : maps)
    cells.push_back({.spec = &m, .cells = std::vector<Cell>(static_cast<std::size_t>(l.x.count) * static_cast<std::size_t>(l.y.count))});
  struct FailureRow {
    std::string id, condition, status, message;
  };
  std::map<long, FailureRow> failures;
  VisitRecords(c.files, c, [&](const Entry& e) {
    for (MapCells& m : cells) m.Add(l, e);
    if (e.analysed() || options.max_failure_rows == 0) return;
    if (static_cast<long>(failures.size()) == options.max_failure_rows) {
      if (e.index > failures.rbegin()->first) return;
      failures.erase(std::prev(failures.end()));
    }
    failures[e.index] = {e.id, ConditionText(c, e), e.status, e.message};
  });

  std::string title = options.title.empty() ? std::filesystem::path(folder).lexically_normal().filename().string() : options.title;
  if (title.empty()) title = folder;
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>galata study report: " << Escape(title)
       << "</title>\n<style>\nbody{font-family:sans-serif;margin:1.5em;color:#222}\ntable{border-collapse:collapse;margin:0.5em 0}\n"
          "td,th{border:1px solid #bbb;padding:2px 6px;font-size:13px;text-align:left}\nsection.map{margin:1em 0}\n.swatch{display:inline-block;width:1.2em;height:0.9em;margin-left:1em;vertical-align:middle}\n</style>\n</head>\n"
       << "<body data-points=\"" << summary.points << "\" data-analysed=\"" << summary.analysed << "\" data-failed=\"" << summary.failed << "\">\n"
       << "<h1>Study report: " << Escape(title) << "</h1>\n<table id=\"summary\">\n";
  std::ifstream manifest_in(std::filesystem::path(folder) / "study.json");
  const nlohmann::json manifest = manifest_in ? nlohmann::json::parse(manifest_in, nullptr, false) : nlohmann::json();
  if (manifest.is_object() && manifest.contains("study")) {
    html << "<tr><th>study</th><td>" << Escape(manifest.value("study", "")) << "</td></tr>\n<tr><th>model</th><td>"
         << Escape(manifest.value("model", "")) << "</td></tr>\n";
    if (manifest.contains("points") && manifest["points"].is_number())
      html << "<tr><th>points in the study</th><td>" << manifest["points"].get<long>() << "</td></tr>\n";
  }
  html << "<tr><th>points recorded</th><td class=\"points\">" << summary.points << "</td></tr>\n<tr><th>analysed</th><td class=\"analysed\">"
       << summary.analysed << "</td></tr>\n";
  for (const auto& [status, n] : c.by_status) html << "<tr><th>" << Escape(status) << "</th><td class=\"failed\">" << n << "</td></tr>\n";
  html << "<tr><th>record files</th><td>" << c.files.size() << "</td></tr>\n</table>\n";
  for (const MapCells& m : cells) {
    html << RenderMap(c, l, *m.spec, m.cells);
    summary.maps.push_back(m.spec->id);
  }
  html << "<section id=\"failures\">\n<h2>Points not analysed (" << summary.failed << ")</h2>\n";
  if (summary.failed == 0) {
    html << "<p>Every recorded point was analysed.</p>\n";
  } else {
    html << "<table class=\"failures\">\n<tr><th>point</th><th>condition</th><th>status</th><th>reason</th></tr>\n";
    for (const auto& [index, row] : failures)
      html << "<tr class=\"failure\" data-point-id=\"" << Escape(row.id) << "\"><td>" << Escape(row.id) << "</td><td>" << Escape(row.condition)
           << "</td><td>" << Escape(row.status) << "</td><td>" << Escape(row.message) << "</td></tr>\n";
    html << "</table>\n";
    if (summary.failed > options.max_failure_rows)
      html << "<p class=\"more\">The table lists the first " << options.max_failure_rows << " by point_id; " << summary.failed - options.max_failure_rows
           << " more are in the records.</p>\n";
  }
  html << "</section>\n</body>\n</html>\n";

  const std::filesystem::path out(html_path), tmp = out.string() + ".partial";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << html.str();
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, out);
  return summary;
}

}  // namespace galata::study
