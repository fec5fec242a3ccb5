// mvlsim adequacy error: the relative model error N(jw) = (W - W_model)/W of the integrator
// substitution model of a scheme at sampling frequency w_kv, the model's pole radius, and the
// smallest stable w_kv (bisection on the pole radius) (spec adequacy.md, "Digital model of W(p)
// ... by integrator substitution"). --plot draws |W| against the models' |W_model| and |N| over
// the band up to Nyquist (the seed's Figs. 2 and 3).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "apps/adequacy_command.hpp"
#include "models/control/analysis/model_error.hpp"
#include "models/control/plot/svg_plot.hpp"

namespace mvl::cli {
namespace {

using control::Scheme;

std::string error_plot(const control::ContinuousSystem& sys, Scheme chosen, double wkv) {
  double T = control::period(wkv), top = wkv / 2;
  double bottom = std::min(top / 1e3, control::omega_mean(sys) / 100);
  std::vector<Scheme> schemes{Scheme::rect, Scheme::trap, Scheme::simp13};
  if (chosen != Scheme::rect && chosen != Scheme::trap && chosen != Scheme::simp13)
    schemes.push_back(chosen);
  control::Chart mag, err;
  mag.title = "|W(jw)| of " + sys.name + " and of its digital models, w_kv = " +
              std::to_string(static_cast<long long>(std::lround(wkv)));
  mag.x_label = err.x_label = "w (rad/s)";
  mag.y_label = "|W|";
  err.title = "Relative model error |N(jw)| = |W - W_model| / |W|";
  err.y_label = "|N|";
  mag.log_x = err.log_x = true;
  mag.log_y = err.log_y = true;
  err.y_min = 1e-6;
  err.y_max = 10.0;
  const int n = 600;
  std::vector<double> ws;
  for (int i = 0; i <= n; ++i) ws.push_back(bottom * std::pow(top / bottom, double(i) / n));
  control::PlotSeries analog{"W (analog)", ws, {}};
  for (double w : ws) analog.y.push_back(std::abs(sys.response(w)));
  mag.series.push_back(analog);
  for (Scheme s : schemes) {
    control::PlotSeries m{std::string("W_") + control::scheme_name(s), ws, {}};
    control::PlotSeries e{std::string("N_") + control::scheme_name(s), ws, {}};
    for (double w : ws) {
      m.y.push_back(std::abs(control::substitution_response(sys, s, w, T)));
      e.y.push_back(std::abs(control::substitution_error(sys, s, w, T)));
    }
    mag.series.push_back(std::move(m));
    err.series.push_back(std::move(e));
  }
  return control::render_svg({mag, err});
}

class Error final : public AdequacySub {
 public:
  void setup(CLI::App& sub) override {
    add_system_option(sub, system_);
    add_scheme_option(sub, scheme_);
    add_wkv_option(sub, wkv_);
    add_list_option(sub, "--w", w_, "Angular frequencies w (rad/s), in (0, w_kv/2]")
        ->capture_default_str();
    add_plot_option(sub, plot_);
  }

  int run(bool json, Io& io) override {
    Reporter rep(io, json);
    Diagnostics& diags = rep.diags();
    auto scheme = resolve_scheme(scheme_, diags);
    if (scheme == Scheme::rk4)
      diags.error(kBadArgument, {},
                  "rk4 is the double-integrator scheme: it has no integrator substitution model "
                  "(use rect, trap, simp13, simp38 or weddle)");
    bool ok_wkv = check_wkv(wkv_, diags);
    for (double w : w_)
      if (ok_wkv && !(w > 0 && w <= wkv_ / 2))
        diags.error(
            kBadArgument, {},
            "--w values must lie in (0, w_kv/2] (at or below Nyquist), got " + std::to_string(w));
    if (diags.has_errors()) return rep.fail();
    auto sys = resolve_system(system_, diags);
    if (!sys) return rep.fail();
    double T = control::period(wkv_);
    double radius = control::substitution_radius(*sys, *scheme, wkv_);
    bool stable = radius < 1.0;
    control::StabilityBound bound = control::smallest_stable_wkv(*sys, *scheme);
    if (!plot_.empty() && !write_text_file(plot_, error_plot(*sys, *scheme, wkv_), diags))
      return rep.fail();
    struct Row {
      double w;
      std::complex<double> W, H, N;
    };
    std::vector<Row> rows;
    for (double w : w_)
      rows.push_back({w, sys->response(w), control::substitution_response(*sys, *scheme, w, T),
                      control::substitution_error(*sys, *scheme, w, T)});
    if (json) {
      Json points = Json::array();
      for (const Row& r : rows)
        points.push_back({{"w", r.w},
                          {"N_abs", number_json(std::abs(r.N))},
                          {"N_phase_deg", number_json(wrap_degrees(std::arg(r.N)))},
                          {"W_abs", number_json(std::abs(r.W))},
                          {"model_abs", number_json(std::abs(r.H))}});
      Json out;
      out["system"] = sys->name;
      out["scheme"] = scheme_;
      out["wkv"] = wkv_;
      out["points"] = points;
      out["pole_radius"] = radius;
      out["stable"] = stable;
      out["wkv_min_stable"] = bound.wkv_min ? Json(*bound.wkv_min) : Json(nullptr);
      out["stable_at_any_wkv"] = bound.stable_everywhere;
      if (!plot_.empty()) out["plot"] = plot_;
      rep.print(out);
      return kExitOk;
    }
    std::ostream& o = rep.out();
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s model of %s at w_kv = %g rad/s (T = %.6g s):\n",
                  scheme_.c_str(), sys->name.c_str(), wkv_, T);
    o << buf;
    o << "  w (rad/s)   |W|           |W_model|     |N|           arg N (deg)\n";
    for (const Row& r : rows) {
      std::snprintf(buf, sizeof buf, "  %-10.6g  %-12.6g  %-12.6g  %-12.6g  %.4f\n", r.w,
                    std::abs(r.W), std::abs(r.H), std::abs(r.N), wrap_degrees(std::arg(r.N)));
      o << buf;
    }
    std::snprintf(buf, sizeof buf, "pole radius %.9f: %s\n", radius,
                  stable ? "stable"
                         : "UNSTABLE - the digital model diverges; N describes a steady state "
                           "it never reaches");
    o << buf;
    if (bound.wkv_min) {
      std::snprintf(buf, sizeof buf, "smallest stable w_kv: %.6g rad/s\n", *bound.wkv_min);
      o << buf;
    } else {
      o << (bound.stable_everywhere ? "stable at every w_kv scanned\n"
                                    : "unstable at every w_kv (parasitic root)\n");
    }
    if (!plot_.empty()) o << "plot: " << plot_ << "\n";
    return kExitOk;
  }

 private:
  std::string system_ = "wh";
  std::string scheme_ = "trap";
  double wkv_ = 300;
  std::vector<double> w_{1.0, 5.0, 10.0};
  std::string plot_;
};

const AdequacySubRegistrar<Error> kRegistrar(
    "error", "Relative model error N(jw) of an integrator substitution model, its pole radius");

}  // namespace
}  // namespace mvl::cli
