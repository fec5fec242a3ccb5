#pragma once
// The time-domain experiment (issue 5 item 5; spec adequacy.md, "Conventions"): the sine
// f[n] = sin(w_c n T), w_c = w_kv / x, T = 2 pi / w_kv, into the compiled network, run by the
// engine's Simulator from rest (registers 0) until the transient has decayed below 1e-13 of its
// start (from the real model's pole radius), then over whole periods; y[n] ~ a sin + b cos fitted
// by least squares over those periods gives the amplitude A and phase phi; delA = A/|W(j w_c)| - 1,
// dfi = arg W - phi in degrees (positive when the digital output lags). The settling time is the
// end of the last tact where |y - fitted sine| exceeds 2 % of A. The same pair is computed
// analytically from the real model's H(e^{j w_c T}) (z_domain.hpp). A model whose pole radius is
// >= 1 is not run: stable = false and no delA/dfi.
#include <optional>
#include <string>
#include <vector>

#include "models/control/compile/compiler.hpp"

namespace mvl::control {

struct SineOptions {
  double wkv = 0, x = 0;
  CompileOptions compile;  // its T is set from wkv
  std::size_t max_tacts = 2'000'000;
  bool keep_series = false;  // fill t, y for a plot
};

struct SineResult {
  bool stable = false;
  double pole_radius = 0;
  double T = 0, wc = 0;
  // The experiment (absent when unstable or not settled within max_tacts).
  std::optional<double> delA, dfi_deg, settling_s;
  // The same analytically from the real model's H(z) (absent when unstable).
  std::optional<double> delA_analytic, dfi_analytic_deg;
  std::size_t tacts = 0;
  // q words: the first tact where an *_ovf node was not ok, and its node.
  std::optional<std::size_t> overflow_tact;
  std::string overflow_node;
  double max_abs_signal = 0;  // the largest |value| of any node of the run (real: for sizing m)
  std::vector<double> t, y;   // when keep_series
};

// nullopt + diagnostics when the system cannot be compiled (bad options, a bad system) or when
// w_kv <= 0 or x < 2.
std::optional<SineResult> run_sine(const ContinuousSystem& sys, const SineOptions& options,
                                   Diagnostics& diags);

// delA and dfi (degrees, in (-180, 180]) of a digital response H against the analog W.
void adequacy_pair(std::complex<double> w, std::complex<double> h, double& delA, double& dfi_deg);

}  // namespace mvl::control
