// The smallest stable w_kv (threshold.hpp; spec adequacy.md, "What the seed reports": TrapSpDr
// diverges for w_kv <= about 210, TrapPSEZv for <= about 165). Each probe compiles the model over
// `real` and reads the pole radius of the network's own register map.
#include "models/control/experiment/threshold.hpp"

#include <cmath>
#include <numbers>

#include "models/control/compile/z_domain.hpp"

namespace mvl::control {

std::optional<double> model_pole_radius(const ContinuousSystem& sys, CompileOptions options,
                                        double wkv, Diagnostics& diags) {
  options.T = 2 * std::numbers::pi / wkv;
  options.word.reset();
  options.status_nodes = false;
  auto m = compile_system(sys, options, diags);
  if (!m) return std::nullopt;
  auto ss = digital_state_space(*m);
  if (!ss) return std::nullopt;
  return ss->pole_radius();
}

std::optional<ThresholdResult> divergence_threshold(const ContinuousSystem& sys,
                                                    const CompileOptions& options,
                                                    Diagnostics& diags, double w_lo, double w_hi) {
  ThresholdResult r;
  const double omega = omega_mean(sys);
  r.w_lo = w_lo > 0 ? w_lo : 0.01 * omega;
  r.w_hi = w_hi > 0 ? w_hi : 1000 * omega;
  auto stable = [&](double w) -> std::optional<bool> {
    auto rad = model_pole_radius(sys, options, w, diags);
    if (!rad) return std::nullopt;
    return *rad < 1.0;
  };
  double above = 0;  // the lowest stable grid point so far (0: none)
  for (double w = r.w_hi; w >= r.w_lo; w /= 1.02) {
    auto s = stable(w);
    if (!s) return std::nullopt;
    if (*s) {
      above = w;
      r.stable_somewhere = true;
      continue;
    }
    if (above == 0) continue;   // unstable from the top: keep looking for a stable range
    double lo = w, hi = above;  // lo unstable, hi stable
    while (hi - lo > 1e-9 * hi) {
      const double mid = 0.5 * (lo + hi);
      auto sm = stable(mid);
      if (!sm) return std::nullopt;
      (*sm ? hi : lo) = mid;
    }
    r.wkv_min = hi;
    r.radius_at_min = *model_pole_radius(sys, options, hi, diags);
    return r;
  }
  return r;
}

}  // namespace mvl::control
