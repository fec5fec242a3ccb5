// The SVG line-chart writer: escaping, one document with several charts, lines broken at
// non-finite values and at non-positive values on a log axis.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "models/control/plot/svg_plot.hpp"

namespace mvl::control {
namespace {

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
  return n;
}

TEST(ControlSvg, DocumentAndEscaping) {
  Chart c;
  c.title = "a < b & \"c\"";
  c.x_label = "x";
  c.y_label = "y";
  c.series.push_back({"s1", {1, 2, 3}, {1, 4, 9}});
  std::string svg = render_svg({c, c});
  EXPECT_EQ(svg.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg ", 0), 0u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_NE(svg.find("a &lt; b &amp; &quot;c&quot;"), std::string::npos);
  EXPECT_EQ(svg.find("a < b"), std::string::npos);
  EXPECT_EQ(count(svg, "<polyline"), 2);
  EXPECT_NE(svg.find("height=\"840.00\""), std::string::npos);  // two charts stacked
}

TEST(ControlSvg, BreaksAtNonFiniteAndLogNonPositive) {
  const double inf = std::numeric_limits<double>::infinity();
  Chart c;
  c.series.push_back({"p", {1, 2, 3, 4, 5}, {1, 2, inf, 4, 5}});
  EXPECT_EQ(count(render_svg({c}), "<polyline"), 2);
  Chart l;
  l.log_y = true;
  l.series.push_back({"q", {1, 2, 3, 4, 5, 6}, {1, 2, 0, 4, -1, 6}});
  EXPECT_EQ(count(render_svg({l}), "<polyline"), 3);
  // Decade ticks on a log axis: 1, 10, 100 labelled.
  Chart g;
  g.log_x = true;
  g.series.push_back({"r", {1, 10, 100}, {0, 1, 2}});
  std::string svg = render_svg({g});
  for (const char* t : {">1<", ">10<", ">100<"}) EXPECT_NE(svg.find(t), std::string::npos) << t;
}

TEST(ControlSvg, LogAxisShowsEightDecadesBelowItsTop) {
  // A value of 1e-300 (a model's zero at Nyquist) must not stretch the axis: ticks 1e-08..1 only.
  Chart c;
  c.log_y = true;
  c.series.push_back({"w", {1, 2, 3}, {1, 1e-3, 1e-300}});
  const std::string svg = render_svg({c});
  EXPECT_EQ(count(svg, "text-anchor=\"end\""), 9) << svg;  // y tick labels 1e-08 .. 1
  EXPECT_NE(svg.find(">1e-08<"), std::string::npos);
  EXPECT_EQ(svg.find(">1e-09<"), std::string::npos);
}

}  // namespace
}  // namespace mvl::control
