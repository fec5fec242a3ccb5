// mvlsim adequacy c2d: a standard discretization of the whole W(p) (zoh, foh, tustin, prewarp,
// matched, euler, backward) as the reference beside the integrator models, and its sine pair
// delA, dfi at w_c = w_kv / x (spec adequacy.md, "Conventions"). A diverging model reports
// stable: false with its pole radius and no delA/dfi (null), never numbers that look valid.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "apps/adequacy_command.hpp"
#include "models/control/analysis/c2d.hpp"
#include "models/control/analysis/model_error.hpp"

namespace mvl::cli {
namespace {

class C2d final : public AdequacySub {
 public:
  void setup(CLI::App& sub) override {
    add_system_option(sub, system_);
    sub.add_option("--method", method_,
                   std::string("Discretization: ") + control::c2d_method_names())
        ->type_name("M")
        ->capture_default_str();
    add_wkv_option(sub, wkv_);
    add_x_option(sub, x_);
  }

  int run(bool json, Io& io) override {
    Reporter rep(io, json);
    Diagnostics& diags = rep.diags();
    auto method = control::parse_c2d_method(method_);
    if (!method)
      diags.error(kBadArgument, {},
                  "unknown method '" + method_ + "' (known: " + control::c2d_method_names() + ")");
    check_wkv(wkv_, diags);
    if (check_x(x_, diags) && method == control::C2dMethod::prewarp && x_ <= 2)
      diags.error(kBadArgument, {}, "prewarp needs x > 2 (tan(w_c T / 2) is infinite at x = 2)");
    if (diags.has_errors()) return rep.fail();
    auto sys = resolve_system(system_, diags);
    if (!sys) return rep.fail();
    double T = control::period(wkv_), wc = wkv_ / x_;
    control::ZTransfer h = control::discretize(*sys, *method, T, wc);
    double radius = control::pole_radius(h);
    bool stable = radius < 1.0;
    control::SinePair sp = control::sine_pair(*sys, h, wkv_, x_);
    if (json) {
      Json out;
      out["system"] = sys->name;
      out["method"] = method_;
      out["wkv"] = wkv_;
      out["x"] = x_;
      out["w_c"] = wc;
      out["delA"] = stable ? number_json(sp.delA) : Json(nullptr);
      out["dfi_deg"] = stable ? number_json(sp.dfi_deg) : Json(nullptr);
      out["pole_radius"] = radius;
      out["stable"] = stable;
      rep.print(out);
      return kExitOk;
    }
    std::ostream& o = rep.out();
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "%s discretization of %s at w_kv = %g rad/s (T = %.6g s), sine at w_c = %g "
                  "rad/s (x = %g):\n",
                  method_.c_str(), sys->name.c_str(), wkv_, T, wc, x_);
    o << buf;
    if (stable) {
      std::snprintf(buf, sizeof buf, "  delA = %.6f  dfi = %.4f deg (positive: the model lags)\n",
                    sp.delA, sp.dfi_deg);
      o << buf;
    }
    std::snprintf(buf, sizeof buf, "  pole radius %.9f: %s\n", radius,
                  stable ? "stable" : "UNSTABLE - the digital model diverges (no steady state)");
    o << buf;
    return kExitOk;
  }

 private:
  std::string system_ = "wh";
  std::string method_ = "zoh";
  double wkv_ = 300;
  double x_ = 50;
};

const AdequacySubRegistrar<C2d> kRegistrar(
    "c2d", "A standard discretization of the whole W(p) and its delA, dfi for a sine");

}  // namespace
}  // namespace mvl::cli
