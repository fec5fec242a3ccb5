// A minimal SVG line-chart writer: each chart gets a frame, "nice" linear ticks (1-2-5 steps) or
// decade ticks on a log axis, one polyline per run of drawable points, and a legend. Values
// outside the clip range are clamped just beyond the frame and clipped by a clipPath, so a curve
// that runs into a pole (K_m at 2pi/3) leaves the chart at the right place.
#include "models/control/plot/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace mvl::control {
namespace {

constexpr double kWidth = 820, kHeight = 420;
constexpr double kLeft = 80, kRight = 190, kTop = 40, kBottom = 55;
constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                   "#9467bd", "#8c564b", "#e377c2", "#17becf"};

std::string escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

constexpr double kMaxDecades = 8;

struct Axis {
  double lo, hi;
  bool log;
  double map(double v, double a, double b) const {  // value -> pixel between a and b
    double t = log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
                   : (v - lo) / (hi - lo);
    return a + t * (b - a);
  }
  bool drawable(double v) const { return std::isfinite(v) && (!log || v > 0); }
};

std::vector<double> ticks(const Axis& ax) {
  std::vector<double> t;
  if (ax.log) {
    for (double e = std::floor(std::log10(ax.lo)); e <= std::ceil(std::log10(ax.hi)); ++e) {
      double v = std::pow(10.0, e);
      if (v >= ax.lo * (1 - 1e-9) && v <= ax.hi * (1 + 1e-9)) t.push_back(v);
    }
    return t;
  }
  double span = ax.hi - ax.lo;
  double raw = span / 6;
  double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (double v = std::ceil(ax.lo / step) * step; v <= ax.hi + step * 1e-9; v += step)
    t.push_back(v);
  return t;
}

Axis range(const std::vector<PlotSeries>& series, bool x, bool log, std::optional<double> lo,
           std::optional<double> hi) {
  double a = std::numeric_limits<double>::infinity(), b = -a;
  for (const auto& s : series) {
    std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      double v = x ? s.x[i] : s.y[i];
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || (log && v <= 0)) continue;
      a = std::min(a, v);
      b = std::max(b, v);
    }
  }
  if (lo) a = *lo;
  if (hi) b = *hi;
  if (!std::isfinite(a) || !std::isfinite(b)) a = log ? 1 : 0, b = log ? 10 : 1;
  // A value near zero on a log axis (a model's zero at Nyquist) would squeeze the rest into a
  // sliver: the axis shows kMaxDecades below its top, the line leaves the bottom edge.
  if (log && a < b * std::pow(10.0, -kMaxDecades)) a = b * std::pow(10.0, -kMaxDecades);
  if (b <= a) {
    double pad = log ? a : std::max(std::abs(a) * 0.1, 1e-12);
    a = log ? a / 2 : a - pad;
    b = log ? b * 2 : b + pad;
  }
  return {a, b, log};
}

void chart_svg(std::string& out, const Chart& c, double top, int index) {
  double x0 = kLeft, x1 = kWidth - kRight, y0 = top + kTop, y1 = top + kHeight - kBottom;
  Axis ax = range(c.series, true, c.log_x, std::nullopt, std::nullopt);
  Axis ay = range(c.series, false, c.log_y, c.y_min, c.y_max);
  std::string clip = "clip" + std::to_string(index);
  out += "<clipPath id=\"" + clip + "\"><rect x=\"" + num(x0) + "\" y=\"" + num(y0) +
         "\" width=\"" + num(x1 - x0) + "\" height=\"" + num(y1 - y0) + "\"/></clipPath>\n";
  out += "<text x=\"" + num((x0 + x1) / 2) + "\" y=\"" + num(top + 24) +
         "\" text-anchor=\"middle\" font-size=\"16\">" + escape(c.title) + "</text>\n";
  // grid and ticks
  for (double t : ticks(ax)) {
    double px = ax.map(t, x0, x1);
    out += "<line x1=\"" + num(px) + "\" y1=\"" + num(y0) + "\" x2=\"" + num(px) + "\" y2=\"" +
           num(y1) + "\" stroke=\"#ddd\"/>\n";
    out += "<text x=\"" + num(px) + "\" y=\"" + num(y1 + 18) +
           "\" text-anchor=\"middle\" font-size=\"12\">" + label(t) + "</text>\n";
  }
  for (double t : ticks(ay)) {
    double py = ay.map(t, y1, y0);
    out += "<line x1=\"" + num(x0) + "\" y1=\"" + num(py) + "\" x2=\"" + num(x1) + "\" y2=\"" +
           num(py) + "\" stroke=\"#ddd\"/>\n";
    out += "<text x=\"" + num(x0 - 6) + "\" y=\"" + num(py + 4) +
           "\" text-anchor=\"end\" font-size=\"12\">" + label(t) + "</text>\n";
  }
  out += "<rect x=\"" + num(x0) + "\" y=\"" + num(y0) + "\" width=\"" + num(x1 - x0) +
         "\" height=\"" + num(y1 - y0) + "\" fill=\"none\" stroke=\"black\"/>\n";
  out += "<text x=\"" + num((x0 + x1) / 2) + "\" y=\"" + num(y1 + 40) +
         "\" text-anchor=\"middle\" font-size=\"14\">" + escape(c.x_label) + "</text>\n";
  out += "<text x=\"" + num(20) + "\" y=\"" + num((y0 + y1) / 2) +
         "\" text-anchor=\"middle\" font-size=\"14\" transform=\"rotate(-90 20 " +
         num((y0 + y1) / 2) + ")\">" + escape(c.y_label) + "</text>\n";
  // series
  double span = y1 - y0;
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const PlotSeries& s = c.series[k];
    const char* color = kColors[k % std::size(kColors)];
    std::string pts;
    auto flush = [&] {
      if (!pts.empty())
        out += "<polyline clip-path=\"url(#" + clip + ")\" fill=\"none\" stroke=\"" + color +
               "\" stroke-width=\"1.6\" points=\"" + pts + "\"/>\n";
      pts.clear();
    };
    std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!ax.drawable(s.x[i]) || !ay.drawable(s.y[i])) {
        flush();
        continue;
      }
      double px = ax.map(s.x[i], x0, x1);
      double py = std::clamp(ay.map(s.y[i], y1, y0), y0 - span, y1 + span);
      pts += num(px) + "," + num(py) + " ";
    }
    flush();
    double ly = y0 + 14 + 20.0 * static_cast<double>(k);
    out += "<line x1=\"" + num(x1 + 12) + "\" y1=\"" + num(ly) + "\" x2=\"" + num(x1 + 36) +
           "\" y2=\"" + num(ly) + "\" stroke=\"" + color + "\" stroke-width=\"2\"/>\n";
    out += "<text x=\"" + num(x1 + 42) + "\" y=\"" + num(ly + 4) + "\" font-size=\"12\">" +
           escape(s.name) + "</text>\n";
  }
}

}  // namespace

std::string render_svg(const std::vector<Chart>& charts) {
  double height = kHeight * static_cast<double>(std::max<std::size_t>(charts.size(), 1));
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kWidth) + "\" height=\"" +
         num(height) + "\" viewBox=\"0 0 " + num(kWidth) + " " + num(height) +
         "\" font-family=\"sans-serif\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::size_t i = 0; i < charts.size(); ++i)
    chart_svg(out, charts[i], kHeight * static_cast<double>(i), static_cast<int>(i));
  out += "</svg>\n";
  return out;
}

}  // namespace mvl::control
