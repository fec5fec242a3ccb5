// K_m closed forms (spec adequacy.md, "Numerical integration schemes") against the schemes'
// difference equations: the frequency response of each recursion computed independently from
// its coefficients, a time-domain run of the recursion from the closed form's steady state, and
// for rk4 the classic Runge-Kutta stages applied to the double integrator.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>

#include "models/control/analysis/km.hpp"

namespace mvl::control {
namespace {

using Cx = std::complex<double>;
const Cx kJ(0.0, 1.0);

// The recursion y[n] = y[n-k] + T sum b_i x[n-i] (T = 1) written out here, independently of
// scheme.cpp: the spec's table.
struct Recursion {
  int k;
  std::vector<double> b;
};
Recursion recursion(Scheme s) {
  switch (s) {
    case Scheme::rect:
      return {1, {0, 1}};
    case Scheme::trap:
      return {1, {0.5, 0.5}};
    case Scheme::simp13:
      return {2, {1.0 / 3, 4.0 / 3, 1.0 / 3}};
    case Scheme::simp38:
      return {3, {3.0 / 8, 9.0 / 8, 9.0 / 8, 3.0 / 8}};
    case Scheme::weddle:
      return {6, {3.0 / 10, 15.0 / 10, 3.0 / 10, 18.0 / 10, 3.0 / 10, 15.0 / 10, 3.0 / 10}};
    default:
      return {0, {}};
  }
}

// H(e^{j wbar}) of the recursion with T = 1: y = H x for x[n] = e^{j wbar n}.
Cx recursion_response(const Recursion& r, double wbar) {
  Cx sum = 0;
  for (std::size_t i = 0; i < r.b.size(); ++i) sum += r.b[i] * std::exp(-kJ * (wbar * i));
  return sum / (1.0 - std::exp(-kJ * (wbar * r.k)));
}

const Scheme kMultistep[] = {Scheme::rect, Scheme::trap, Scheme::simp13, Scheme::simp38,
                             Scheme::weddle};

bool near_pole(Scheme s, double w) {
  double p = (s == Scheme::simp38 || s == Scheme::weddle) ? 2 * M_PI / 3 : M_PI;
  return std::abs(w - p) < 0.05 || (s == Scheme::weddle && std::abs(w - M_PI) < 1e-9);
}

TEST(ControlKm, ClosedFormsEqualRecursionResponse) {
  for (Scheme s : kMultistep) {
    Recursion r = recursion(s);
    for (double w = 0.01; w < M_PI; w += 0.0173) {
      if (near_pole(s, w)) continue;
      Cx g_rec = kJ * w * recursion_response(r, w);  // G = jw W_scheme, T = 1
      Cx g = scheme_gain(s, w);
      EXPECT_LT(std::abs(g - g_rec), 1e-10 * std::max(1.0, std::abs(g_rec)))
          << scheme_name(s) << " wbar=" << w;
      KmPoint p = methodical_error(s, w);
      EXPECT_NEAR(p.km, std::abs(1.0 - g_rec), 1e-10 * std::max(1.0, p.km)) << scheme_name(s);
      // Compared on the circle: 180 and -180 are the same phase (1 - G negative real).
      // (Only where K_m is well above the rounding of 1 - G: at K_m ~ 1e-11 the phase of the
      // recursion's 1 - G is noise.)
      double ph = std::arg(1.0 - g_rec) * 180 / M_PI;
      if (p.km > 1e-6) {
        EXPECT_NEAR(std::remainder(p.phase_deg - ph, 360.0), 0.0, 1e-8)
            << scheme_name(s) << " wbar=" << w;
      }
      EXPECT_GT(p.phase_deg, -180.0);
      EXPECT_LE(p.phase_deg, 180.0);
    }
  }
}

// y[n] = H x[n] is the recursion's steady state: start there and run it.
TEST(ControlKm, ClosedFormIsSteadyStateOfDifferenceEquation) {
  for (Scheme s : kMultistep) {
    Recursion r = recursion(s);
    for (double w : {0.05, 0.4, 1.0, 1.7, 2.5}) {
      if (near_pole(s, w)) continue;
      Cx h = scheme_gain(s, w) / (kJ * w);  // W_scheme with T = 1
      const int n_steps = 300;
      std::vector<Cx> x(n_steps), y(n_steps);
      for (int n = 0; n < n_steps; ++n) x[static_cast<std::size_t>(n)] = std::exp(kJ * (w * n));
      int start = std::max<int>(r.k, static_cast<int>(r.b.size()) - 1);
      for (int n = 0; n < start; ++n)
        y[static_cast<std::size_t>(n)] = h * x[static_cast<std::size_t>(n)];
      double worst = 0;
      for (int n = start; n < n_steps; ++n) {
        Cx v = y[static_cast<std::size_t>(n - r.k)];
        for (std::size_t i = 0; i < r.b.size(); ++i)
          v += r.b[i] * x[static_cast<std::size_t>(n) - i];
        y[static_cast<std::size_t>(n)] = v;
        worst = std::max(worst, std::abs(v - h * x[static_cast<std::size_t>(n)]));
      }
      EXPECT_LT(worst, 1e-10 * std::max(1.0, std::abs(h)) * 1e2) << scheme_name(s) << " " << w;
    }
  }
}

// Classic RK4 for x1' = x2, x2' = f(t) with the input sampled every T (the RK step is 2T: the
// stage at the half step uses the sample in between). Steady state X e^{jwt} from the step map.
Cx rk4_double_integrator_response(double w, double T) {
  double hstep = 2 * T;
  auto f = [&](double t) { return std::exp(kJ * (w * t)); };
  auto step = [&](std::array<Cx, 2> x, bool input) {
    auto F = [&](double t, std::array<Cx, 2> s) {
      return std::array<Cx, 2>{s[1], input ? f(t) : Cx(0)};
    };
    auto add = [](std::array<Cx, 2> a, std::array<Cx, 2> b, double k) {
      return std::array<Cx, 2>{a[0] + k * b[0], a[1] + k * b[1]};
    };
    auto k1 = F(0, x);
    auto k2 = F(hstep / 2, add(x, k1, hstep / 2));
    auto k3 = F(hstep / 2, add(x, k2, hstep / 2));
    auto k4 = F(hstep, add(x, k3, hstep));
    std::array<Cx, 2> out;
    for (int i = 0; i < 2; ++i)
      out[static_cast<std::size_t>(i)] =
          x[static_cast<std::size_t>(i)] +
          hstep / 6 *
              (k1[static_cast<std::size_t>(i)] + 2.0 * k2[static_cast<std::size_t>(i)] +
               2.0 * k3[static_cast<std::size_t>(i)] + k4[static_cast<std::size_t>(i)]);
    return out;
  };
  // x_next = M x + v; steady state X: e^{jwH} X = M X + v.
  auto c0 = step({1.0, 0.0}, false), c1 = step({0.0, 1.0}, false), v = step({0.0, 0.0}, true);
  Cx e = std::exp(kJ * (w * hstep));
  Cx a = e - c0[0], b = -c1[0], c = -c0[1], d = e - c1[1];
  Cx det = a * d - b * c;
  return (d * v[0] - b * v[1]) / det;  // X1
}

TEST(ControlKm, Rk4DoubleIntegratorClosedForm) {
  const double T = 0.01;
  for (double wbar = 0.02; wbar < M_PI - 0.05; wbar += 0.031) {
    double w = wbar / T;
    Cx x1 = rk4_double_integrator_response(w, T);
    Cx g_rec = (kJ * w) * (kJ * w) * x1;
    Cx g = scheme_gain(Scheme::rk4, wbar);
    EXPECT_LT(std::abs(g - g_rec), 1e-10 * std::max(1.0, std::abs(g))) << "wbar=" << wbar;
  }
}

// The repaired x1(z) of rk4: X1/F = (4T^2/3) z (z^2 + z + 1)/(z^2 - 1)^2, not z(z^2 + 4z + 1).
TEST(ControlKm, Rk4RepairedNumerator) {
  const double T = 0.01;
  for (double wbar : {0.3, 1.1, 2.2}) {
    Cx z = std::exp(kJ * wbar);
    Cx repaired = 4 * T * T / 3 * z * (z * z + z + 1.0) / ((z * z - 1.0) * (z * z - 1.0));
    Cx printed = 4 * T * T / 3 * z * (z * z + 4.0 * z + 1.0) / ((z * z - 1.0) * (z * z - 1.0));
    Cx rec = rk4_double_integrator_response(wbar / T, T);
    EXPECT_LT(std::abs(repaired - rec), 1e-10 * std::abs(rec));
    EXPECT_GT(std::abs(printed - rec), 0.1 * std::abs(rec));
  }
}

TEST(ControlKm, RepairedRegionsMuAboveOne) {
  for (double w = 0.01; w < M_PI - 0.01; w += 0.01) {
    // Simpson 1/3: mu > 1 everywhere: K_m = mu - 1, phase 180.
    MuNu m = scheme_mu_nu(Scheme::simp13, w);
    KmPoint p = methodical_error(Scheme::simp13, w);
    EXPECT_GT(m.mu, 1.0);
    EXPECT_NEAR(p.km, m.mu - 1, 1e-12);
    EXPECT_EQ(p.phase_deg, 180.0);
    // Simpson 3/8 below 2pi/3, Weddle above it.
    KmPoint p38 = methodical_error(Scheme::simp38, w), pw = methodical_error(Scheme::weddle, w);
    if (w < 2 * M_PI / 3 - 0.01) {
      EXPECT_EQ(p38.phase_deg, 180.0) << w;
    }
    if (w > 2 * M_PI / 3 + 0.01) {
      EXPECT_EQ(pw.phase_deg, 180.0) << w;
    }
    // The trapezoid under-integrates: mu < 1, phase 0.
    EXPECT_EQ(methodical_error(Scheme::trap, w).phase_deg, 0.0);
  }
  // Poles of the schemes.
  EXPECT_GT(methodical_error(Scheme::simp38, 2 * M_PI / 3 - 1e-7).km, 1e5);
  EXPECT_GT(methodical_error(Scheme::weddle, 2 * M_PI / 3 + 1e-7).km, 1e5);
  EXPECT_GT(methodical_error(Scheme::simp13, M_PI - 1e-7).km, 1e5);
  EXPECT_GT(methodical_error(Scheme::rk4, M_PI - 1e-7).km, 1e5);
}

TEST(ControlKm, ExactValues) {
  // Trapezoid at wbar = 1: K_m = 1 - 0.5/tan(0.5).
  EXPECT_NEAR(methodical_error(Scheme::trap, 1.0).km, 1 - 0.5 / std::tan(0.5), 1e-15);
  // Rectangle: 1 - G = 1 - (wbar/2)/sin(wbar/2) e^{-j wbar/2}.
  Cx g = 0.5 / std::sin(0.5) * std::exp(-kJ * 0.5);
  EXPECT_NEAR(methodical_error(Scheme::rect, 1.0).km, std::abs(1.0 - g), 1e-15);
  EXPECT_NEAR(methodical_error(Scheme::rect, 1.0).phase_deg, std::arg(1.0 - g) * 180 / M_PI, 1e-12);
  // The seed's phase formula arctg(mu nu/(1 - mu + nu^2)) for rect.
  MuNu m = scheme_mu_nu(Scheme::rect, 0.5);
  EXPECT_NEAR(methodical_error(Scheme::rect, 0.5).phase_deg,
              std::atan2(m.mu * m.nu, 1 - m.mu + m.nu * m.nu) * 180 / M_PI, 1e-12);
  // Small wbar: the schemes' orders (trap O(w^2)/12, simp13 O(w^4)/180).
  EXPECT_NEAR(methodical_error(Scheme::trap, 1e-2).km / 1e-4, 1.0 / 12, 1e-5);
  EXPECT_NEAR(methodical_error(Scheme::simp13, 1e-2).km / 1e-8, 1.0 / 180, 1e-4);
}

}  // namespace
}  // namespace mvl::control
