#pragma once
// A small SVG line-chart writer for the adequacy plots (K_m curves, |W| against |W_model|, N over
// a band, time responses). Charts are stacked vertically in one document. Points whose y is not
// finite (poles of K_m) or x not positive on a log axis break the line instead of being drawn.
#include <optional>
#include <string>
#include <vector>

namespace mvl::control {

struct PlotSeries {
  std::string name;  // shown in the legend
  std::vector<double> x, y;
};

struct Chart {
  std::string title, x_label, y_label;
  bool log_x = false;
  bool log_y = false;
  std::optional<double> y_min, y_max;  // clip range (default: the data's range)
  std::vector<PlotSeries> series;
};

// A standalone SVG document (valid XML, text escaped) with the charts one below the other.
std::string render_svg(const std::vector<Chart>& charts);

}  // namespace mvl::control
