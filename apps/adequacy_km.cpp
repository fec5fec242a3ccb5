// mvlsim adequacy km: the methodical error coefficient K_m(wbar) = |1 - G| and its phase of one
// integration scheme at the given relative frequencies wbar = w T (spec adequacy.md, "Numerical
// integration schemes"); --plot draws K_m of every scheme over (0, pi) (the seed's Fig. 1).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "apps/adequacy_command.hpp"
#include "models/control/analysis/km.hpp"
#include "models/control/plot/svg_plot.hpp"

namespace mvl::cli {
namespace {

std::string km_plot() {
  control::Chart chart;
  chart.title = "Methodical error coefficient K_m of the integration schemes";
  chart.x_label = "relative frequency wbar = w T (rad)";
  chart.y_label = "K_m = |1 - G|";
  chart.y_min = 0.0;
  chart.y_max = 1.0;
  for (control::Scheme s : control::kAllSchemes) {
    control::PlotSeries series{control::scheme_name(s), {}, {}};
    for (int i = 1; i < 1000; ++i) {
      double w = M_PI * i / 1000.0;
      series.x.push_back(w);
      series.y.push_back(control::methodical_error(s, w).km);
    }
    chart.series.push_back(std::move(series));
  }
  return control::render_svg({chart});
}

class Km final : public AdequacySub {
 public:
  void setup(CLI::App& sub) override {
    add_scheme_option(sub, scheme_);
    add_list_option(sub, "--wbar", wbar_, "Relative frequencies wbar = w T, in (0, pi]")
        ->capture_default_str();
    add_plot_option(sub, plot_);
  }

  int run(bool json, Io& io) override {
    Reporter rep(io, json);
    auto scheme = resolve_scheme(scheme_, rep.diags());
    for (double w : wbar_)
      if (!(w > 0 && w <= M_PI))
        rep.diags().error(
            kBadArgument, {},
            "--wbar values must lie in (0, pi] (at or below Nyquist), got " + std::to_string(w));
    if (rep.diags().has_errors()) return rep.fail();
    if (!plot_.empty() && !write_text_file(plot_, km_plot(), rep.diags())) return rep.fail();
    Json points = Json::array();
    for (double w : wbar_) {
      control::KmPoint p = control::methodical_error(*scheme, w);
      points.push_back(
          {{"wbar", w}, {"Km", number_json(p.km)}, {"phase_deg", number_json(p.phase_deg)}});
    }
    if (json) {
      Json out;
      out["scheme"] = scheme_;
      out["points"] = points;
      if (!plot_.empty()) out["plot"] = plot_;
      rep.print(out);
      return kExitOk;
    }
    std::ostream& o = rep.out();
    o << "K_m of scheme " << scheme_ << " (K_m = |1 - G|, G = jw W_scheme(jw)):\n";
    o << "  wbar        K_m           phase (deg)\n";
    for (double w : wbar_) {
      control::KmPoint p = control::methodical_error(*scheme, w);
      char line[128];
      std::snprintf(line, sizeof line, "  %-10.6g  %-12.6g  %.4g\n", w, p.km, p.phase_deg);
      o << line;
    }
    if (!plot_.empty()) o << "plot: " << plot_ << "\n";
    return kExitOk;
  }

 private:
  std::string scheme_ = "trap";
  std::vector<double> wbar_{0.1, 0.5, 1.0};
  std::string plot_;
};

const AdequacySubRegistrar<Km> kRegistrar(
    "km", "Methodical error coefficient K_m(wbar) and its phase of an integration scheme");

}  // namespace
}  // namespace mvl::cli
