// mvlsim adequacy threshold: the smallest w_kv above which the compiled network is stable (spec
// adequacy.md, "What the seed reports": TrapSpDr diverges for w_kv <= about 210, TrapPSEZv for
// <= about 165; the implicit policy never). A scan of the pole radius from --whi down to --wlo and
// a bisection (models/control/experiment/threshold.hpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <ostream>

#include "apps/adequacy_control_options.hpp"
#include "models/control/experiment/threshold.hpp"

namespace mvl::cli {
namespace {

class Threshold final : public AdequacySub {
 public:
  void setup(CLI::App& sub) override {
    model_.setup(sub, false);
    sub.add_option("--wlo", wlo_, "lowest w_kv scanned (default 0.01 Omega)");
    sub.add_option("--whi", whi_, "highest w_kv scanned (default 1000 Omega)");
  }

  int run(bool json, Io& io) override {
    Reporter rep(io, json);
    auto sys = resolve_system(model_.system, rep.diags());
    auto co = model_.resolve(rep.diags());
    if (wlo_ < 0 || whi_ < 0 || (wlo_ > 0 && whi_ > 0 && wlo_ >= whi_))
      rep.diags().error(kBadArgument, {}, "--wlo and --whi must be > 0 with --wlo < --whi");
    if (rep.diags().has_errors() || !sys || !co) return rep.fail();
    auto t = control::divergence_threshold(*sys, *co, rep.diags(), wlo_, whi_);
    if (!t) return rep.fail();
    if (json) {
      Json out = model_.json();
      out["wkv_min"] = t->wkv_min ? Json(*t->wkv_min) : Json(nullptr);
      out["stable_somewhere"] = t->stable_somewhere;
      out["radius_at_min"] = t->wkv_min ? Json(t->radius_at_min) : Json(nullptr);
      out["range"] = {t->w_lo, t->w_hi};
      rep.print(out);
      return kExitOk;
    }
    std::ostream& o = rep.out();
    o << model_.describe() << "\n";
    char line[200];
    if (t->wkv_min)
      std::snprintf(line, sizeof line,
                    "diverges for w_kv <= %.6g (stable above it; pole radius there %.6f)\n",
                    *t->wkv_min, t->radius_at_min);
    else if (t->stable_somewhere)
      std::snprintf(line, sizeof line, "stable at every w_kv in [%.4g, %.4g]\n", t->w_lo, t->w_hi);
    else
      std::snprintf(line, sizeof line, "unstable at every w_kv in [%.4g, %.4g]\n", t->w_lo,
                    t->w_hi);
    o << line;
    return kExitOk;
  }

 private:
  ControlModelOptions model_;
  double wlo_ = 0, whi_ = 0;
};

const AdequacySubRegistrar<Threshold> kRegistrar(
    "threshold", "The smallest w_kv at which the compiled network is stable (pole radius < 1)");

}  // namespace
}  // namespace mvl::cli
