#pragma once
// How far a digital model H(z) is from the analog W(p) (spec adequacy.md): the relative model
// error N(jw) = (W - W_model)/W, the sine pair delA/dfi at w_c = w_kv/x, and the smallest stable
// sampling frequency of a substitution model (bisection on its pole radius).
#include <complex>
#include <optional>

#include "models/control/analysis/substitution.hpp"

namespace mvl::control {

// T = 2 pi / w_kv.
double period(double wkv);

// N(jw) = (W(jw) - H(e^{jwT}))/W(jw).
std::complex<double> relative_error(const ContinuousSystem& sys, const ZTransfer& h, double w,
                                    double T);

// The same for the substitution model of a scheme, from substitution_response (accurate).
std::complex<double> substitution_error(const ContinuousSystem& sys, Scheme s, double w, double T);

struct SinePair {
  double delA;     // |H| / |W| - 1 at w_c
  double dfi_deg;  // arg W - arg H in degrees, (-180, 180], positive when the model lags
};
SinePair sine_pair(const ContinuousSystem& sys, const ZTransfer& h, double wkv, double x);

// The pole radius of the substitution model of `s` at w_kv.
double substitution_radius(const ContinuousSystem& sys, Scheme s, double wkv);

struct StabilityBound {
  // The smallest stable w_kv: the model is stable above it (within the scan); nullopt when no
  // boundary was found (see the flags).
  std::optional<double> wkv_min;
  bool stable_at_top = false;      // stable at the highest w_kv scanned
  bool stable_everywhere = false;  // stable at every w_kv scanned
};
// Scans w_kv on a logarithmic grid from far above the system's fastest pole down to far below
// its slowest one, then bisects between the lowest stable grid point of the top stable run and
// the unstable point below it (relative 1e-9).
StabilityBound smallest_stable_wkv(const ContinuousSystem& sys, Scheme s);

}  // namespace mvl::control
