// Model error, sine pair and stability boundary of digital models (spec adequacy.md:
// "Relative model error N(jw)", "delA ... dfi", "Report the digital model's pole radius"). The
// stability scan uses the pole-by-pole substitution poles, the better-conditioned computation.
#include "models/control/analysis/model_error.hpp"

#include <algorithm>
#include <cmath>

namespace mvl::control {

double period(double wkv) { return 2 * M_PI / wkv; }

std::complex<double> relative_error(const ContinuousSystem& sys, const ZTransfer& h, double w,
                                    double T) {
  std::complex<double> W = sys.response(w);
  return (W - h.response(w, T)) / W;
}

std::complex<double> substitution_error(const ContinuousSystem& sys, Scheme s, double w, double T) {
  std::complex<double> W = sys.response(w);
  return (W - substitution_response(sys, s, w, T)) / W;
}

SinePair sine_pair(const ContinuousSystem& sys, const ZTransfer& h, double wkv, double x) {
  double T = period(wkv), wc = wkv / x;
  std::complex<double> W = sys.response(wc), H = h.response(wc, T);
  double d = std::remainder((std::arg(W) - std::arg(H)) * 180.0 / M_PI, 360.0);
  if (d <= -180.0) d += 360.0;
  return {std::abs(H) / std::abs(W) - 1.0, d};
}

double substitution_radius(const ContinuousSystem& sys, Scheme s, double wkv) {
  double r = 0.0;
  for (const auto& p : substitution_poles(sys, s, period(wkv))) r = std::max(r, std::abs(p));
  return r;
}

StabilityBound smallest_stable_wkv(const ContinuousSystem& sys, Scheme s) {
  double fast = 1.0, slow = 1.0;
  auto ps = roots(sys.d);
  if (!ps.empty()) {
    fast = 0.0;
    slow = std::abs(ps.front());
    for (const auto& p : ps) {
      fast = std::max(fast, std::abs(p));
      if (std::abs(p) > 0) slow = std::min(slow, std::abs(p));
    }
    if (slow <= 0) slow = fast;
  }
  double top = fast * 1e5, bottom = slow * 1e-3;
  const int per_decade = 40;
  auto stable = [&](double wkv) { return substitution_radius(sys, s, wkv) < 1.0; };
  StabilityBound b;
  b.stable_at_top = stable(top);
  if (!b.stable_at_top) return b;
  int steps = static_cast<int>(std::ceil(std::log10(top / bottom) * per_decade));
  double prev = top;
  for (int i = 1; i <= steps; ++i) {
    double w = top * std::pow(10.0, -static_cast<double>(i) / per_decade);
    if (!stable(w)) {
      double lo = w, hi = prev;  // unstable at lo, stable at hi
      while (hi - lo > 1e-9 * hi) {
        double m = 0.5 * (lo + hi);
        (stable(m) ? hi : lo) = m;
      }
      b.wkv_min = hi;
      return b;
    }
    prev = w;
  }
  b.stable_everywhere = true;
  return b;
}

}  // namespace mvl::control
