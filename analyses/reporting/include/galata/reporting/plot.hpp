#pragma once
// The project's own SVG plot writer: a figure is a value (panels of curves, markers, circles and
// polygons in data coordinates), rendered to deterministic text. Every element that carries a
// result has a class and its values as data-* attributes, so tests and scripts read the numbers
// back from the file. Nothing is rescaled silently: a curve with points outside its panel's
// range says how many (data-clipped-points) and the figure's caption says so (ADR 0012).
#include <string>
#include <utility>
#include <vector>

namespace galata::reporting::plot {

// A data-* attribute: name without the prefix ("frequency-rad-s"), value as text.
using Data = std::vector<std::pair<std::string, std::string>>;
// A number for an attribute: 12 significant digits, "inf", "-inf" or "nan".
std::string DataNumber(double v);
// Text made safe for SVG, XML and HTML, in content and in quoted attributes (& < > ").
std::string Escape(const std::string& text);

enum class Scale { kLinear, kLog10 };

struct Axis {
  std::string label;  // with its unit: "frequency (rad/s)"
  Scale scale = Scale::kLinear;
  double min = 0.0;  // the range drawn; min < max (and > 0 on a log axis)
  double max = 1.0;
};

enum class LineStyle { kSolid, kDashed, kDotted };

// A polyline; a non-finite point breaks it.
struct Curve {
  std::string label;      // in the legend; empty: not listed
  std::string css_class;  // "magnitude", "nyquist-positive", ...
  std::vector<double> x, y;
  std::string color = "#1f77b4";
  LineStyle style = LineStyle::kSolid;
  double width_px = 1.6;
  Data data;
};

enum class Shape { kCircle, kCross, kDiamond, kSquare };

struct Marker {
  std::string css_class;  // "gain-crossover", "critical-point", "peak", ...
  double x = 0.0, y = 0.0;
  std::string label;  // drawn beside it; empty: none
  Shape shape = Shape::kCircle;
  std::string color = "#d62728";
  Data data;
};

// A circle in data coordinates: only on a panel with equal_aspect (both axes linear).
struct Circle {
  std::string css_class;
  double cx = 0.0, cy = 0.0, r = 1.0;
  std::string stroke = "#7f7f7f";
  std::string fill = "none";
  double fill_opacity = 0.0;
  LineStyle style = LineStyle::kSolid;
  Data data;
};

struct Polygon {
  std::string css_class;
  std::vector<double> x, y;
  std::string stroke = "#ff7f0e";
  std::string fill = "#ff7f0e";
  double fill_opacity = 0.15;
  Data data;
};

// An arrowhead at (x, y) pointing along (dx, dy) in data coordinates.
struct Arrow {
  std::string css_class;
  double x = 0.0, y = 0.0, dx = 1.0, dy = 0.0;
  std::string color = "#1f77b4";
};

struct Panel {
  Axis x, y;
  bool equal_aspect = false;  // one data unit is as long on both axes (the ranges grow to fit)
  double height_px = 320.0;   // of the plotting area
  bool x_label = true;        // false: the x axis' label is left to a panel below (the ticks stay)
  bool y_ticks = true;        // false: no y ticks or grid (a colour scale's strip)
  std::vector<Curve> curves;
  std::vector<Polygon> polygons;  // drawn first, under the curves
  std::vector<Circle> circles;
  std::vector<Marker> markers;
  std::vector<Arrow> arrows;
};

struct Figure {
  std::string css_class;  // of the root element: "bode", "nyquist", ...
  std::string title;      // names the system and the analysis
  std::vector<Panel> panels;  // stacked top to bottom
  std::vector<std::string> caption;  // lines under the panels
  double width_px = 760.0;
  Data data;  // on the root element
};

// Throws std::invalid_argument for an axis range that cannot be drawn (min >= max, a log
// axis that is not positive, a non-finite bound) or a circle on a panel without equal aspect.
std::string RenderSvg(const Figure& figure);

// Tick positions: "nice" steps (1, 2, 5 x 10^k) on a linear axis, decades on a log axis (with
// 2 and 5 when the range spans less than two decades).
std::vector<double> Ticks(const Axis& axis);
// A tick label: the shortest of %g at up to 6 digits that is not ambiguous.
std::string TickLabel(double v);
// The smallest "nice" range containing [lo, hi] (lo == hi widened), for a linear axis.
Axis NiceLinearAxis(std::string label, double lo, double hi);
// Whole decades containing [lo, hi] (both > 0).
Axis DecadeAxis(std::string label, double lo, double hi);

}  // namespace galata::reporting::plot
