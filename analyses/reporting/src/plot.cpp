#include "galata/reporting/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace galata::reporting::plot {

std::string Escape(const std::string& text) {
  std::string o;
  for (char c : text) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

namespace {

constexpr double kLeftPx = 78.0;    // room for the y tick labels and the axis label
constexpr double kRightPx = 24.0;
constexpr double kTitlePx = 44.0;
constexpr double kBelowPanelPx = 54.0;  // x tick labels and the axis label
constexpr double kCaptionLinePx = 17.0;

std::string Px(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  std::string s = b;
  if (s == "-0.00") s = "0.00";
  return s;
}

std::string Attributes(const std::string& css_class, const Data& data) {
  std::string s;
  if (!css_class.empty()) s += " class=\"" + Escape(css_class) + "\"";
  for (const auto& [k, v] : data) s += " data-" + Escape(k) + "=\"" + Escape(v) + "\"";
  return s;
}

std::string Dash(LineStyle style) {
  switch (style) {
    case LineStyle::kDashed: return " stroke-dasharray=\"7 4\"";
    case LineStyle::kDotted: return " stroke-dasharray=\"2 3\"";
    case LineStyle::kSolid: break;
  }
  return "";
}

void CheckAxis(const Axis& a, const char* which) {
  if (!std::isfinite(a.min) || !std::isfinite(a.max) || !(a.min < a.max))
    throw std::invalid_argument(std::string("RenderSvg: the ") + which + " axis '" + a.label + "' needs finite min < max, got [" +
                                DataNumber(a.min) + ", " + DataNumber(a.max) + "]");
  if (a.scale == Scale::kLog10 && !(a.min > 0.0))
    throw std::invalid_argument(std::string("RenderSvg: the logarithmic ") + which + " axis '" + a.label + "' needs min > 0");
}

// Maps data to pixels within one panel's plotting area.
struct Frame {
  double left, top, width, height;
  Axis x, y;
  double Fx(double v) const { return left + width * Fraction(x, v); }
  double Fy(double v) const { return top + height * (1.0 - Fraction(y, v)); }
  static double Fraction(const Axis& a, double v) {
    if (a.scale == Scale::kLog10) return (std::log10(v) - std::log10(a.min)) / (std::log10(a.max) - std::log10(a.min));
    return (v - a.min) / (a.max - a.min);
  }
  bool Inside(double vx, double vy) const {
    auto in = [](const Axis& a, double v) {
      const double slack = 1e-9 * (a.max - a.min);
      return v >= a.min - slack && v <= a.max + slack;
    };
    return in(x, vx) && in(y, vy);
  }
  bool Drawable(double vx, double vy) const {
    return std::isfinite(vx) && std::isfinite(vy) && (x.scale == Scale::kLinear || vx > 0.0) &&
           (y.scale == Scale::kLinear || vy > 0.0);
  }
};

// Grows the shorter range of an equal-aspect panel about its centre.
void EqualAspect(Axis& x, Axis& y, double width_px, double height_px) {
  const double per_px = std::max((x.max - x.min) / width_px, (y.max - y.min) / height_px);
  const double cx = 0.5 * (x.min + x.max), cy = 0.5 * (y.min + y.max);
  x.min = cx - 0.5 * per_px * width_px;
  x.max = cx + 0.5 * per_px * width_px;
  y.min = cy - 0.5 * per_px * height_px;
  y.max = cy + 0.5 * per_px * height_px;
}

void MarkerShape(std::ostringstream& o, Shape shape, double px, double py, const std::string& color) {
  const double r = 4.5;
  switch (shape) {
    case Shape::kCircle:
      o << "<circle cx=\"" << Px(px) << "\" cy=\"" << Px(py) << "\" r=\"" << Px(r) << "\" fill=\"" << color
        << "\" stroke=\"#000\" stroke-width=\"0.6\"/>";
      break;
    case Shape::kSquare:
      o << "<rect x=\"" << Px(px - r) << "\" y=\"" << Px(py - r) << "\" width=\"" << Px(2 * r) << "\" height=\"" << Px(2 * r)
        << "\" fill=\"" << color << "\" stroke=\"#000\" stroke-width=\"0.6\"/>";
      break;
    case Shape::kDiamond:
      o << "<path d=\"M" << Px(px) << " " << Px(py - r - 1) << "L" << Px(px + r + 1) << " " << Px(py) << "L" << Px(px) << " "
        << Px(py + r + 1) << "L" << Px(px - r - 1) << " " << Px(py) << "Z\" fill=\"" << color
        << "\" stroke=\"#000\" stroke-width=\"0.6\"/>";
      break;
    case Shape::kCross:
      o << "<path d=\"M" << Px(px - r) << " " << Px(py - r) << "L" << Px(px + r) << " " << Px(py + r) << "M" << Px(px - r) << " "
        << Px(py + r) << "L" << Px(px + r) << " " << Px(py - r) << "\" stroke=\"" << color << "\" stroke-width=\"2\"/>";
      break;
  }
}

struct Clipped {
  int curves = 0;
  int markers = 0;
};

void RenderPanel(std::ostringstream& o, const Panel& panel, const Frame& f, int index, Clipped& clipped) {
  const std::string clip = "panel-" + std::to_string(index);
  o << "<g class=\"panel\" data-x-label=\"" << Escape(f.x.label) << "\" data-x-min=\"" << DataNumber(f.x.min) << "\" data-x-max=\""
    << DataNumber(f.x.max) << "\" data-x-scale=\"" << (f.x.scale == Scale::kLog10 ? "log" : "linear") << "\" data-y-label=\""
    << Escape(f.y.label) << "\" data-y-min=\"" << DataNumber(f.y.min) << "\" data-y-max=\"" << DataNumber(f.y.max)
    << "\" data-y-scale=\"" << (f.y.scale == Scale::kLog10 ? "log" : "linear") << "\">\n";
  o << "<clipPath id=\"" << clip << "\"><rect x=\"" << Px(f.left) << "\" y=\"" << Px(f.top) << "\" width=\"" << Px(f.width)
    << "\" height=\"" << Px(f.height) << "\"/></clipPath>\n";
  o << "<rect class=\"plot-area\" x=\"" << Px(f.left) << "\" y=\"" << Px(f.top) << "\" width=\"" << Px(f.width) << "\" height=\""
    << Px(f.height) << "\" fill=\"#fff\" stroke=\"#444\" stroke-width=\"1\"/>\n";
  // Grid and ticks.
  o << "<g class=\"ticks\" font-size=\"11\" fill=\"#333\">\n";
  for (double t : Ticks(f.x)) {
    const double px = f.Fx(t);
    o << "<line x1=\"" << Px(px) << "\" y1=\"" << Px(f.top) << "\" x2=\"" << Px(px) << "\" y2=\"" << Px(f.top + f.height)
      << "\" stroke=\"#e3e3e3\" stroke-width=\"0.8\"/>";
    o << "<text class=\"x-tick\" data-value=\"" << DataNumber(t) << "\" x=\"" << Px(px) << "\" y=\"" << Px(f.top + f.height + 15)
      << "\" text-anchor=\"middle\">" << Escape(TickLabel(t)) << "</text>\n";
  }
  for (double t : panel.y_ticks ? Ticks(f.y) : std::vector<double>{}) {
    const double py = f.Fy(t);
    o << "<line x1=\"" << Px(f.left) << "\" y1=\"" << Px(py) << "\" x2=\"" << Px(f.left + f.width) << "\" y2=\"" << Px(py)
      << "\" stroke=\"#e3e3e3\" stroke-width=\"0.8\"/>";
    o << "<text class=\"y-tick\" data-value=\"" << DataNumber(t) << "\" x=\"" << Px(f.left - 6) << "\" y=\"" << Px(py + 4)
      << "\" text-anchor=\"end\">" << Escape(TickLabel(t)) << "</text>\n";
  }
  o << "</g>\n";
  if (panel.x_label)
    o << "<text class=\"x-label\" x=\"" << Px(f.left + f.width / 2) << "\" y=\"" << Px(f.top + f.height + 36)
      << "\" text-anchor=\"middle\" font-size=\"12\">" << Escape(f.x.label) << "</text>\n";
  o << "<text class=\"y-label\" transform=\"translate(" << Px(f.left - 56) << " " << Px(f.top + f.height / 2)
    << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"12\">" << Escape(f.y.label) << "</text>\n";

  o << "<g clip-path=\"url(#" << clip << ")\">\n";
  for (const auto& p : panel.polygons) {
    o << "<path" << Attributes(p.css_class, p.data) << " d=\"";
    for (std::size_t k = 0; k < p.x.size(); ++k) o << (k == 0 ? "M" : "L") << Px(f.Fx(p.x[k])) << " " << Px(f.Fy(p.y[k]));
    o << "Z\" fill=\"" << p.fill << "\" fill-opacity=\"" << Px(p.fill_opacity) << "\" stroke=\"" << p.stroke
      << "\" stroke-width=\"1\"/>\n";
  }
  for (const auto& c : panel.circles) {
    const double r_px = c.r / (f.x.max - f.x.min) * f.width;
    o << "<circle" << Attributes(c.css_class, c.data) << " data-cx=\"" << DataNumber(c.cx) << "\" data-cy=\"" << DataNumber(c.cy)
      << "\" data-r=\"" << DataNumber(c.r) << "\" cx=\"" << Px(f.Fx(c.cx)) << "\" cy=\"" << Px(f.Fy(c.cy)) << "\" r=\"" << Px(r_px)
      << "\" fill=\"" << c.fill << "\" fill-opacity=\"" << Px(c.fill_opacity) << "\" stroke=\"" << c.stroke
      << "\" stroke-width=\"1.2\"" << Dash(c.style) << "/>\n";
  }
  for (const auto& c : panel.curves) {
    if (c.x.size() != c.y.size()) throw std::invalid_argument("RenderSvg: curve '" + c.label + "' has unequal x and y");
    std::string d;
    bool pen_down = false;
    int outside = 0;
    for (std::size_t k = 0; k < c.x.size(); ++k) {
      if (!f.Drawable(c.x[k], c.y[k])) {
        pen_down = false;
        continue;
      }
      if (!f.Inside(c.x[k], c.y[k])) ++outside;
      d += (pen_down ? "L" : "M") + Px(f.Fx(c.x[k])) + " " + Px(f.Fy(c.y[k]));
      pen_down = true;
    }
    Data data = c.data;
    if (outside > 0) {
      data.emplace_back("clipped-points", std::to_string(outside));
      ++clipped.curves;
    }
    if (!c.label.empty()) data.emplace_back("label", c.label);
    o << "<path" << Attributes(c.css_class, data) << " d=\"" << d << "\" fill=\"none\" stroke=\"" << c.color << "\" stroke-width=\""
      << Px(c.width_px) << "\"" << Dash(c.style) << " stroke-linejoin=\"round\"/>\n";
  }
  for (const auto& a : panel.arrows) {
    const double px = f.Fx(a.x), py = f.Fy(a.y);
    double ux = f.Fx(a.x + a.dx) - px, uy = f.Fy(a.y + a.dy) - py;
    const double n = std::hypot(ux, uy);
    if (!(n > 0.0) || !std::isfinite(n)) continue;
    ux /= n;
    uy /= n;
    const double len = 9.0, half = 4.0;
    o << "<path" << Attributes(a.css_class, {}) << " d=\"M" << Px(px + ux * len / 2) << " " << Px(py + uy * len / 2) << "L"
      << Px(px - ux * len / 2 - uy * half) << " " << Px(py - uy * len / 2 + ux * half) << "L" << Px(px - ux * len / 2 + uy * half)
      << " " << Px(py - uy * len / 2 - ux * half) << "Z\" fill=\"" << a.color << "\"/>\n";
  }
  o << "</g>\n";
  // Labels are moved up a line at a time until they overlap no label placed before them.
  struct Box {
    double x0, x1, y;
  };
  std::vector<Box> placed;
  for (const auto& m : panel.markers) {
    if (!f.Drawable(m.x, m.y)) continue;
    // A marker outside the frame is drawn on its edge and says so: never silently off the canvas.
    const bool inside = f.Inside(m.x, m.y);
    const double px = std::clamp(f.Fx(m.x), f.left, f.left + f.width), py = std::clamp(f.Fy(m.y), f.top, f.top + f.height);
    Data data = m.data;
    if (!inside) {
      data.emplace_back("clipped", "true");
      ++clipped.markers;
    }
    o << "<g" << Attributes(m.css_class, data) << " data-x=\"" << DataNumber(m.x) << "\" data-y=\"" << DataNumber(m.y) << "\">";
    MarkerShape(o, inside ? m.shape : Shape::kSquare, px, py, m.color);
    if (!m.label.empty()) {
      const bool right_half = px > f.left + 0.7 * f.width;
      const double w = 6.3 * static_cast<double>(m.label.size());
      const double x0 = right_half ? px - 7 - w : px + 7, x1 = x0 + w;
      double y = py - 7;
      for (int tries = 0; tries < 6; ++tries) {
        bool clash = false;
        for (const Box& b : placed) clash = clash || (x0 < b.x1 && b.x0 < x1 && std::abs(y - b.y) < 12.0);
        if (!clash) break;
        y -= 13.0;
      }
      placed.push_back(Box{x0, x1, y});
      o << "<text x=\"" << Px(right_half ? px - 7 : px + 7) << "\" y=\"" << Px(y) << "\" font-size=\"11\" text-anchor=\""
        << (right_half ? "end" : "start") << "\" fill=\"" << m.color << "\">" << Escape(m.label) << (inside ? "" : " (off scale)")
        << "</text>";
    }
    o << "</g>\n";
  }
  // Legend: top right, one line per labelled curve.
  std::vector<const Curve*> listed;
  for (const auto& c : panel.curves)
    if (!c.label.empty()) listed.push_back(&c);
  if (!listed.empty()) {
    std::size_t longest = 0;
    for (const Curve* c : listed) longest = std::max(longest, c->label.size());
    const double w = 34.0 + 6.2 * static_cast<double>(longest), h = 8.0 + 15.0 * static_cast<double>(listed.size());
    const double x0 = f.left + f.width - w - 6, y0 = f.top + 6;
    o << "<g class=\"legend\"><rect x=\"" << Px(x0) << "\" y=\"" << Px(y0) << "\" width=\"" << Px(w) << "\" height=\"" << Px(h)
      << "\" fill=\"#fff\" fill-opacity=\"0.85\" stroke=\"#bbb\"/>";
    for (std::size_t k = 0; k < listed.size(); ++k) {
      const double y = y0 + 14.0 + 15.0 * static_cast<double>(k);
      o << "<line x1=\"" << Px(x0 + 6) << "\" y1=\"" << Px(y - 4) << "\" x2=\"" << Px(x0 + 26) << "\" y2=\"" << Px(y - 4)
        << "\" stroke=\"" << listed[k]->color << "\" stroke-width=\"2\"" << Dash(listed[k]->style) << "/><text x=\"" << Px(x0 + 30)
        << "\" y=\"" << Px(y) << "\" font-size=\"11\">" << Escape(listed[k]->label) << "</text>";
    }
    o << "</g>\n";
  }
  o << "</g>\n";
}

}  // namespace

std::string DataNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", v == 0.0 ? 0.0 : v);
  return b;
}

std::string TickLabel(double v) {
  if (std::abs(v) < 1e-300) return "0";
  char b[40];
  const double a = std::abs(v);
  if (a >= 1e-4 && a < 1e6) {  // fixed notation, as few decimals as round-trip the value
    for (int decimals = 0; decimals <= 10; ++decimals) {
      std::snprintf(b, sizeof b, "%.*f", decimals, v);
      if (std::abs(std::strtod(b, nullptr) - v) <= 1e-9 * a) return b;
    }
  }
  for (int digits = 1; digits <= 6; ++digits) {
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    if (std::abs(std::strtod(b, nullptr) - v) <= 1e-9 * a) break;
  }
  return b;
}

namespace {
// "Nice" steps (1, 2, 2.5, 5 x 10^k) over [lo, hi], at most kMaxTicks of them: counted by an
// integer, so that a range narrower than the rounding of its ends cannot loop.
constexpr int kMaxTicks = 40;
std::vector<double> LinearTicks(double lo, double hi) {
  std::vector<double> t;
  const double span = hi - lo;
  if (!(span > 0.0) || !std::isfinite(span)) return t;
  const double raw = span / 6.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  const double first = std::ceil(lo / step - 1e-9);
  for (int k = 0; k < kMaxTicks; ++k) {
    const double v = (first + k) * step;
    if (v > hi + 1e-9 * span) break;
    t.push_back(std::abs(v) < 1e-12 * span ? 0.0 : v);
  }
  return t;
}
}  // namespace

std::vector<double> Ticks(const Axis& a) {
  if (a.scale == Scale::kLog10) {
    std::vector<double> t;
    const int lo = static_cast<int>(std::floor(std::log10(a.min) + 1e-9));
    const int hi = static_cast<int>(std::ceil(std::log10(a.max) - 1e-9));
    const bool fine = hi - lo <= 2;
    const int stride = std::max(1, (hi - lo + 9) / 10);  // at most about ten labelled decades
    for (int e = lo; e <= hi; ++e) {
      if ((e - lo) % stride != 0) continue;
      for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
        const double v = m * std::pow(10.0, e);
        if (v >= a.min * (1 - 1e-9) && v <= a.max * (1 + 1e-9)) t.push_back(v);
      }
    }
    // A band narrower than the 1-2-5 ticks: linear ticks within it.
    return t.size() >= 2 ? t : LinearTicks(a.min, a.max);
  }
  return LinearTicks(a.min, a.max);
}

Axis NiceLinearAxis(std::string label, double lo, double hi) {
  // A range at the rounding level of its ends (a constant up to rounding) is widened to one a
  // tick step can resolve.
  const double scale = std::max({std::abs(lo), std::abs(hi), 1e-300});
  if (!(hi - lo > 1e-9 * scale)) {
    const double w = std::max(1e-6 * scale, 1e-12);
    const double mid = 0.5 * (lo + hi);
    lo = mid - w;
    hi = mid + w;
  }
  Axis a{std::move(label), Scale::kLinear, lo, hi};
  const std::vector<double> t = Ticks(a);
  const double step = t.size() >= 2 ? t[1] - t[0] : (hi - lo);
  a.min = std::floor(lo / step + 1e-9) * step;
  a.max = std::ceil(hi / step - 1e-9) * step;
  if (!(a.max > a.min)) a.max = a.min + step;
  return a;
}

Axis DecadeAxis(std::string label, double lo, double hi) {
  const double e_lo = std::floor(std::log10(lo) + 1e-9), e_hi = std::ceil(std::log10(hi) - 1e-9);
  return Axis{std::move(label), Scale::kLog10, std::pow(10.0, e_lo), std::pow(10.0, std::max(e_hi, e_lo + 1))};
}

std::string RenderSvg(const Figure& figure) {
  const double plot_w = figure.width_px - kLeftPx - kRightPx;
  double height = kTitlePx;
  std::vector<Frame> frames;
  for (const auto& p : figure.panels) {
    Axis x = p.x, y = p.y;
    CheckAxis(x, "x");
    CheckAxis(y, "y");
    if (p.equal_aspect) {
      if (x.scale != Scale::kLinear || y.scale != Scale::kLinear)
        throw std::invalid_argument("RenderSvg: an equal-aspect panel needs two linear axes");
      EqualAspect(x, y, plot_w, p.height_px);
    } else if (!p.circles.empty()) {
      throw std::invalid_argument("RenderSvg: circles are drawn only on an equal-aspect panel");
    }
    frames.push_back(Frame{kLeftPx, height, plot_w, p.height_px, x, y});
    height += p.height_px + (p.x_label ? kBelowPanelPx : kBelowPanelPx - 22.0);
  }
  const double caption_top = height;
  std::ostringstream body;
  Clipped clipped;
  for (std::size_t k = 0; k < frames.size(); ++k) RenderPanel(body, figure.panels[k], frames[k], static_cast<int>(k), clipped);
  std::vector<std::string> given = figure.caption;
  if (clipped.curves > 0)
    given.push_back(std::to_string(clipped.curves) +
                    " curve(s) leave the plotted range; the parts outside are cut at the frame (data-clipped-points)");
  if (clipped.markers > 0)
    given.push_back(std::to_string(clipped.markers) + " marker(s) lie beyond the plotted range: drawn as squares on the frame, "
                    "labelled off scale (data-clipped)");
  // Lines wrap at a word to the width of the figure (about 5.9 px a character at 11.5 px).
  const std::size_t columns = static_cast<std::size_t>((figure.width_px - kLeftPx - kRightPx) / 5.9);
  std::vector<std::string> caption;
  for (const std::string& line : given) {
    std::string rest = line;
    while (rest.size() > columns) {
      std::size_t cut = rest.rfind(' ', columns);
      if (cut == std::string::npos || cut == 0) cut = columns;
      caption.push_back(rest.substr(0, cut));
      rest = "    " + rest.substr(rest[cut] == ' ' ? cut + 1 : cut);
    }
    caption.push_back(rest);
  }
  height += kCaptionLinePx * static_cast<double>(caption.size()) + 10.0;

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\"" << Attributes(figure.css_class, figure.data) << " width=\""
    << Px(figure.width_px) << "\" height=\"" << Px(height) << "\" viewBox=\"0 0 " << Px(figure.width_px) << " " << Px(height)
    << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
  o << "<title>" << Escape(figure.title) << "</title>\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  o << "<text class=\"title\" x=\"" << Px(figure.width_px / 2) << "\" y=\"26\" text-anchor=\"middle\" font-size=\"14\">"
    << Escape(figure.title) << "</text>\n";
  o << body.str();
  o << "<g class=\"caption\" font-size=\"11.5\" fill=\"#222\">\n";
  for (std::size_t k = 0; k < caption.size(); ++k)
    o << "<text x=\"" << Px(kLeftPx) << "\" y=\"" << Px(caption_top + kCaptionLinePx * static_cast<double>(k + 1)) << "\">"
      << Escape(caption[k]) << "</text>\n";
  o << "</g>\n</svg>\n";
  return o.str();
}

}  // namespace galata::reporting::plot
