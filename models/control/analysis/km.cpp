// Closed forms of mu and nu for each scheme (the seed's eq. (2) and the W_scheme list, with
// z = exp(+j w T) as the spec repairs eq. (1)), and K_m = |1 - G|, phase arg(1 - G). The complex
// form gives the spec's repair for free: where mu > 1 and nu = 0, 1 - G is negative real, so
// K_m = mu - 1 and the phase is 180 degrees (the seed printed 1 - mu and 0).
#include "models/control/analysis/km.hpp"

#include <cmath>
#include <limits>

namespace mvl::control {

MuNu scheme_mu_nu(Scheme s, double w) {
  const double h = w / 2;
  switch (s) {
    case Scheme::rect:
      return {w / std::sin(w), std::tan(h)};
    case Scheme::trap:
      return {h / std::tan(h), 0.0};
    case Scheme::simp13:
      return {w / std::sin(w) * (2 + std::cos(w)) / 3, 0.0};
    case Scheme::simp38: {
      double c = std::cos(h);
      return {h / std::sin(h) * 3 * c * c * c / (4 * c * c - 1), 0.0};
    }
    case Scheme::weddle: {
      double c = std::cos(w);
      return {w / std::sin(w) * 3 * (c * c + 3 * c + 1) / (5 * (1 + 2 * c)), 0.0};
    }
    case Scheme::rk4: {
      double r = w / std::sin(w);
      return {(2 * std::cos(w) + 1) / 3 * r * r, 0.0};
    }
  }
  return {std::numeric_limits<double>::quiet_NaN(), 0.0};
}

std::complex<double> scheme_gain(Scheme s, double wbar) {
  MuNu m = scheme_mu_nu(s, wbar);
  return m.mu / std::complex<double>(1.0, m.nu);
}

KmPoint methodical_error(Scheme s, double wbar) {
  MuNu m = scheme_mu_nu(s, wbar);
  KmPoint p{wbar, 0.0, 0.0};
  if (!std::isfinite(m.mu) || !std::isfinite(m.nu)) {
    p.km = std::numeric_limits<double>::infinity();
    p.phase_deg = std::numeric_limits<double>::quiet_NaN();
    return p;
  }
  // (1 - mu + j nu)/(1 + j nu) = ((1 - mu + nu^2) + j mu nu) / (1 + nu^2)
  double re = 1 - m.mu + m.nu * m.nu, im = m.mu * m.nu;
  p.km = std::hypot(1 - m.mu, m.nu) / std::sqrt(1 + m.nu * m.nu);
  double deg = std::atan2(im, re) * 180.0 / M_PI;
  p.phase_deg = deg <= -180.0 ? deg + 360.0 : deg;
  return p;
}

}  // namespace mvl::control
