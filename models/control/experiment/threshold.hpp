#pragma once
// The divergence threshold of a compiled model (issue 5 items 4-6, `mvlsim adequacy threshold`):
// the smallest w_kv above which the digital model is stable, by its pole radius (z_domain.hpp).
// A geometric scan from w_hi down to w_lo (ratio 1.02) finds the highest w_kv where the radius
// reaches 1; bisection between it and the stable grid point above it brings it to 1e-9 relative.
#include <optional>

#include "models/control/compile/compiler.hpp"

namespace mvl::control {

struct ThresholdResult {
  // The threshold; nullopt when the model is stable at every w_kv tried, or at none.
  std::optional<double> wkv_min;
  bool stable_somewhere = false;  // false: unstable at every w_kv tried (e.g. Simpson's root)
  double w_lo = 0, w_hi = 0;      // the range scanned
  double radius_at_min = 0;       // the pole radius at wkv_min (1 within the bisection)
};

// options.T is ignored (set from each w_kv). w_lo, w_hi default to 0.01 * Omega .. 1000 * Omega
// (Omega = (d0/dn)^(1/n)) when 0.
std::optional<ThresholdResult> divergence_threshold(const ContinuousSystem& sys,
                                                    const CompileOptions& options,
                                                    Diagnostics& diags, double w_lo = 0,
                                                    double w_hi = 0);

// The pole radius of the model compiled over `real` at w_kv; nullopt on a compile error.
std::optional<double> model_pole_radius(const ContinuousSystem& sys, CompileOptions options,
                                        double wkv, Diagnostics& diags);

}  // namespace mvl::control
