// mvlsim adequacy sine: the time-domain experiment (spec adequacy.md, "Conventions"; issue 5 item
// 5): the system compiled into a network (realization, scheme, update policy), a sine at
// w_c = w_kv / x run through it by the engine's Simulator to steady state, and delA, dfi fitted by
// least squares; with --analytic the pair from the network's H(z) instead. A diverging model is
// reported as stable: false with its pole radius and no delA/dfi.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <ostream>

#include "apps/adequacy_control_options.hpp"
#include "models/control/experiment/sine_experiment.hpp"
#include "models/control/plot/svg_plot.hpp"

namespace mvl::cli {
namespace {

std::string sine_plot(const control::ContinuousSystem& sys, const control::SineResult& r,
                      double x) {
  const auto w = sys.response(r.wc);
  auto analog = [&](double t) { return std::abs(w) * std::sin(r.wc * t + std::arg(w)); };
  control::Chart head{"Response to f = sin(w_c t), the first ten periods",
                      "t (s)",
                      "y",
                      false,
                      false,
                      std::nullopt,
                      std::nullopt,
                      {}};
  control::PlotSeries dig{"digital y[n]", r.t, r.y}, ana{"analog, steady state", {}, {}};
  for (double t : r.t) ana.x.push_back(t), ana.y.push_back(analog(t));
  control::Chart tail = head;
  tail.title = "The last three periods";
  // Points [from, to) of both series.
  auto window = [&](control::Chart& c, std::size_t from, std::size_t to) {
    for (const auto* s : {&ana, &dig}) {
      control::PlotSeries part{s->name, {}, {}};
      part.x.assign(s->x.begin() + static_cast<std::ptrdiff_t>(from),
                    s->x.begin() + static_cast<std::ptrdiff_t>(to));
      part.y.assign(s->y.begin() + static_cast<std::ptrdiff_t>(from),
                    s->y.begin() + static_cast<std::ptrdiff_t>(to));
      c.series.push_back(std::move(part));
    }
  };
  const std::size_t n = r.t.size();
  const auto periods = [&](double k) {
    return std::min(n, static_cast<std::size_t>(std::ceil(k * x)) + 1);
  };
  window(head, 0, periods(10));
  window(tail, n - periods(3), n);
  return control::render_svg({head, tail});
}

class Sine final : public AdequacySub {
 public:
  void setup(CLI::App& sub) override {
    model_.setup(sub);
    add_wkv_option(sub, wkv_)->capture_default_str();
    add_x_option(sub, x_)->capture_default_str();
    sub.add_flag("--analytic", analytic_,
                 "delA and dfi from the network's z-domain H(e^{j w_c T}) instead of the run");
    add_plot_option(sub, plot_);
  }

  int run(bool json, Io& io) override {
    Reporter rep(io, json);
    auto sys = resolve_system(model_.system, rep.diags());
    auto co = model_.resolve(rep.diags());
    check_wkv(wkv_, rep.diags());
    check_x(x_, rep.diags());
    if (rep.diags().has_errors() || !sys || !co) return rep.fail();
    control::SineOptions so;
    so.wkv = wkv_;
    so.x = x_;
    so.compile = *co;
    so.keep_series = !plot_.empty();
    auto r = control::run_sine(*sys, so, rep.diags());
    if (!r) return rep.fail();
    const bool settled = r->delA.has_value();
    if (r->stable && !analytic_ && !settled)
      rep.diags().error(codes::kLimit, {},
                        "the transient does not decay within 2000000 tacts (pole radius " +
                            std::to_string(r->pole_radius) + "): no steady state to fit");
    if (rep.diags().has_errors()) return rep.fail();
    if (!plot_.empty() && r->stable &&
        !write_text_file(plot_, sine_plot(*sys, *r, x_), rep.diags()))
      return rep.fail();
    const std::optional<double> da = analytic_ ? r->delA_analytic : r->delA;
    const std::optional<double> df = analytic_ ? r->dfi_analytic_deg : r->dfi_deg;
    if (json) {
      Json out = model_.json();
      out["wkv"] = wkv_;
      out["x"] = x_;
      out["T"] = r->T;
      out["wc"] = r->wc;
      out["method"] = analytic_ ? "analytic" : "simulation";
      out["stable"] = r->stable;
      out["pole_radius"] = r->pole_radius;
      out["delA"] = da ? number_json(*da) : Json(nullptr);
      out["dfi_deg"] = df ? number_json(*df) : Json(nullptr);
      out["settling_s"] = !analytic_ && r->settling_s ? number_json(*r->settling_s) : Json(nullptr);
      out["tacts"] = r->tacts;
      if (r->overflow_tact)
        out["overflow"] = {{"tact", *r->overflow_tact}, {"node", r->overflow_node}};
      if (!plot_.empty() && r->stable) out["plot"] = plot_;
      rep.print(out);
      return kExitOk;
    }
    std::ostream& o = rep.out();
    o << model_.describe() << ", w_kv = " << wkv_ << ", x = " << x_ << "\n";
    char line[160];
    if (!r->stable) {
      std::snprintf(line, sizeof line,
                    "DIVERGES: pole radius %.6f >= 1 (no steady state, no delA/dfi)\n",
                    r->pole_radius);
      o << line;
      return kExitOk;
    }
    std::snprintf(line, sizeof line, "delA = %.6f  dfi = %.4f deg  (%s)\n", *da, *df,
                  analytic_ ? "analytic, from H(z)" : "engine run, least squares");
    o << line;
    std::snprintf(line, sizeof line, "pole radius = %.6f", r->pole_radius);
    o << line;
    if (!analytic_) {
      std::snprintf(line, sizeof line, "  settling = %.4g s  (%zu tacts run)", *r->settling_s,
                    r->tacts);
      o << line;
    }
    o << "\n";
    if (r->overflow_tact)
      o << "overflow first at tact " << *r->overflow_tact << " in node " << r->overflow_node
        << "\n";
    if (!plot_.empty()) o << "plot: " << plot_ << "\n";
    return kExitOk;
  }

 private:
  ControlModelOptions model_;
  double wkv_ = 300, x_ = 50;
  bool analytic_ = false;
  std::string plot_;
};

const AdequacySubRegistrar<Sine> kRegistrar(
    "sine", "Time-domain experiment: a sine through the compiled network, delA and dfi");

}  // namespace
}  // namespace mvl::cli
