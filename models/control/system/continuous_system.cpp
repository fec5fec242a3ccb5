// W(p) = C(p)/D(p): its frequency response, the expansion of a product of links, the companion
// form b_i (spec adequacy.md, variant "companion", the seed's eq. 6), Omega (seed eq. 4) and the
// Nyquist choice for a threshold, and the built-in altitude channel W_h (seed eq. 5 with the
// spec's repair tau_B1 = 0.046).
#include <algorithm>
#include <cmath>
#include <limits>

#include "models/control/system/continuous_system.hpp"

namespace mvl::control {

std::complex<double> ContinuousSystem::response(double w) const {
  std::complex<double> s(0.0, w);
  return evaluate(c, s) / evaluate(d, s);
}

ContinuousSystem from_links(std::string name, std::vector<Link> links) {
  ContinuousSystem sys;
  sys.name = std::move(name);
  sys.c = {1.0};
  sys.d = {1.0};
  for (const Link& l : links) {
    sys.c = multiply(sys.c, l.num);
    sys.d = multiply(sys.d, l.den);
  }
  sys.c = trim(sys.c);
  sys.d = trim(sys.d);
  // Monic D, as the seed prints the expansion (d7 = 1); W is unchanged.
  double lead = sys.d.empty() ? 1.0 : sys.d.back();
  sys.c = scale(sys.c, 1.0 / lead);
  sys.d = scale(sys.d, 1.0 / lead);
  sys.links = std::move(links);
  return sys;
}

const ContinuousSystem& wh_system() {
  static const ContinuousSystem sys = [] {
    const double t_i = 5, t_pv = 0.1, tau_k = 0.0422, eta_k = 0.086, t_b = 4.4, t_b1 = 0.360,
                 tau_b1 = 0.046, tau_b2 = 0.175, xi_b2 = 0.416, tau_b = 0.061, eta_b = 0.344;
    std::vector<Link> links = {
        {{1.0, t_i}, {1.0, t_b}},
        {{1.0}, {1.0, t_b1}},
        {{1.0}, {1.0, tau_b1}},
        {{1.0, t_pv}, {1.0, 2 * eta_b * tau_b, tau_b * tau_b}},
        {{1.0, -2 * eta_k * tau_k, -tau_k * tau_k}, {1.0, 2 * xi_b2 * tau_b2, tau_b2 * tau_b2}},
    };
    return from_links("wh", std::move(links));
  }();
  return sys;
}

std::vector<double> companion_b(const ContinuousSystem& sys) {
  int n = degree(sys.d);
  if (n <= 0) return {};
  auto N = static_cast<std::size_t>(n);
  double lead = sys.d[N];
  auto d = [&](std::size_t i) { return sys.d[i] / lead; };
  auto c = [&](std::size_t i) { return i < sys.c.size() ? sys.c[i] / lead : 0.0; };
  std::vector<double> b(N + 1, 0.0);  // b[1..n]
  for (std::size_t k = 1; k <= N; ++k) {
    double v = c(N - k);
    for (std::size_t i = 1; i < k; ++i) v -= d(N - k + i) * b[i];
    b[k] = v;
  }
  return {b.begin() + 1, b.end()};
}

double omega_mean(const ContinuousSystem& sys) {
  int n = degree(sys.d);
  if (n <= 0) return 0.0;
  return std::pow(std::abs(sys.d[0] / sys.d[static_cast<std::size_t>(n)]), 1.0 / n);
}

double nyquist_w(const ContinuousSystem& sys, double threshold) {
  // The scale of the system: the largest modulus of its poles and zeros; far above it |W|
  // behaves as |c_m/d_n| w^(m-n) and no longer crosses the threshold.
  double scale = 1.0;
  for (const auto& r : roots(sys.d)) scale = std::max(scale, std::abs(r));
  for (const auto& r : roots(sys.c)) scale = std::max(scale, std::abs(r));
  double hi = scale * 1e4;
  auto above = [&](double w) { return std::abs(sys.response(w)) >= threshold; };
  if (above(hi)) return std::numeric_limits<double>::infinity();
  const int per_decade = 400;
  double lo = scale * 1e-8;
  int steps = 12 * per_decade;
  double last_above = -1.0, next = 0.0;
  for (int i = 0; i <= steps; ++i) {
    double w = lo * std::pow(10.0, static_cast<double>(i) / per_decade);
    if (above(w)) {
      last_above = w;
      next = lo * std::pow(10.0, static_cast<double>(i + 1) / per_decade);
    }
  }
  if (last_above < 0) return 0.0;
  double a = last_above, b = next;  // |W(a)| >= threshold > |W(b)|
  for (int i = 0; i < 200 && b - a > 1e-13 * b; ++i) {
    double m = 0.5 * (a + b);
    (above(m) ? a : b) = m;
  }
  return b;
}

}  // namespace mvl::control
