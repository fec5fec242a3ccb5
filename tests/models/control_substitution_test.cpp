// Integrator substitution models (spec adequacy.md, "Digital model of W(p) = C(p)/D(p) by
// integrator substitution"): W(p(z)) as a rational function, its poles computed two ways, the
// relative model error N(jw), the Simpson-family instability (Milne's parasitic root), and the
// smallest stable w_kv by bisection on the pole radius.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "models/control/analysis/model_error.hpp"
#include "models/control/analysis/substitution.hpp"

namespace mvl::control {
namespace {

using Cx = std::complex<double>;
const Cx kJ(0.0, 1.0);

// p(z) of the scheme written out independently: 1 / (T sum b_i z^-i / (1 - z^-k)).
Cx p_of_z(Scheme s, Cx z, double T) {
  switch (s) {
    case Scheme::rect:
      return (z - 1.0) / T;
    case Scheme::trap:
      return 2.0 / T * (z - 1.0) / (z + 1.0);
    case Scheme::simp13:
      return 3.0 / T * (z * z - 1.0) / (z * z + 4.0 * z + 1.0);
    case Scheme::simp38: {
      Cx zi = 1.0 / z;
      return (1.0 - zi * zi * zi) / (3.0 * T / 8 * (1.0 + 3.0 * zi + 3.0 * zi * zi + zi * zi * zi));
    }
    case Scheme::weddle: {
      const double b[] = {1, 5, 1, 6, 1, 5, 1};
      Cx sum = 0, zi = 1.0 / z;
      for (int i = 0; i < 7; ++i) sum += b[i] * std::pow(zi, i);
      return (1.0 - std::pow(zi, 6)) / (3.0 * T / 10 * sum);
    }
    default:
      return 0;
  }
}

Cx w_of(const ContinuousSystem& sys, Cx p) { return evaluate(sys.c, p) / evaluate(sys.d, p); }

const Scheme kMultistep[] = {Scheme::rect, Scheme::trap, Scheme::simp13, Scheme::simp38,
                             Scheme::weddle};

TEST(ControlSubstitution, EqualsWOfPz) {
  const ContinuousSystem& wh = wh_system();
  for (Scheme s : kMultistep) {
    for (double wkv : {70.0, 300.0, 1000.0}) {
      double T = period(wkv);
      ZTransfer h = substitute(wh, s, T);
      EXPECT_EQ(degree(h.den), 7 * coefficients(s).k) << scheme_name(s);
      // The expanded polynomials lose digits near z = 1 (roots clustered there): the
      // tolerance grows with w_kv; substitution_response() is accurate to rounding.
      double tol = wkv <= 70 ? 1e-8 : wkv <= 300 ? 1e-6 : 1e-3;
      for (double w : {0.5, 3.0, 11.0, 30.0}) {
        Cx z = std::exp(kJ * (w * T));
        Cx want = w_of(wh, p_of_z(s, z, T));
        EXPECT_LT(std::abs(h.response(w, T) - want), tol * std::abs(want))
            << scheme_name(s) << " wkv=" << wkv << " w=" << w;
        EXPECT_LT(std::abs(substitution_response(wh, s, w, T) - want), 1e-12 * std::abs(want))
            << scheme_name(s) << " wkv=" << wkv << " w=" << w;
        EXPECT_LT(std::abs(substitution_error(wh, s, w, T) - (1.0 - want / wh.response(w))), 1e-12);
      }
    }
  }
  EXPECT_TRUE(substitute(wh, Scheme::rk4, 0.01).den.empty());
}

// A first-order lag: rect is forward Euler, H = T/(z - 1 + aT) exactly.
TEST(ControlSubstitution, RectOfLagIsForwardEuler) {
  ContinuousSystem lag{"lag", {1.0}, {2.0, 1.0}, {}};
  double T = 0.1;
  ZTransfer h = substitute(lag, Scheme::rect, T);
  ASSERT_EQ(h.den.size(), 2u);
  ASSERT_EQ(h.num.size(), 1u);
  EXPECT_NEAR(h.den[1], 1.0, 1e-15);
  EXPECT_NEAR(h.den[0], -1 + 2 * T, 1e-15);
  EXPECT_NEAR(h.num[0], T, 1e-15);
  EXPECT_NEAR(pole_radius(h), 0.8, 1e-12);
}

TEST(ControlSubstitution, PolesTwoWaysAgree) {
  const ContinuousSystem& wh = wh_system();
  for (Scheme s : {Scheme::rect, Scheme::trap, Scheme::simp13}) {
    for (double wkv : {150.0, 300.0}) {
      double T = period(wkv);
      auto a = substitution_poles(wh, s, T);
      ZTransfer h = substitute(wh, s, T);
      auto b = poles(h);
      ASSERT_EQ(a.size(), b.size());
      // Each pole of one set has a partner in the other.
      for (const auto& p : a) {
        double best = 1e9;
        for (const auto& q : b) best = std::min(best, std::abs(p - q));
        EXPECT_LT(best, 1e-5) << scheme_name(s) << " wkv=" << wkv << " pole " << p;
      }
      // And every one satisfies P(z) = s_i Q(z) for a pole s_i of W: p(z) is a pole of W.
      for (const auto& z : a) EXPECT_LT(std::abs(evaluate(wh.d, p_of_z(s, z, T))), 1e-6 * 1e5);
    }
  }
}

// Milne's parasitic root: every Simpson-family model of a system with a real (stable) pole is
// unstable, at every sampling period; the trapezoid and a fine rectangle are stable.
TEST(ControlSubstitution, SimpsonFamilyUnstable) {
  for (double a : {0.5, 2.0, 20.0}) {
    ContinuousSystem lag{"lag", {a}, {a, 1.0}, {}};
    for (double T : {1e-4, 1e-3, 0.01, 0.1}) {
      for (Scheme s : {Scheme::simp13, Scheme::simp38, Scheme::weddle}) {
        ZTransfer h = substitute(lag, s, T);
        EXPECT_GT(pole_radius(h), 1.0) << scheme_name(s) << " a=" << a << " T=" << T;
      }
      EXPECT_LT(pole_radius(substitute(lag, Scheme::trap, T)), 1.0);
      if (a * T < 2) {
        EXPECT_LT(pole_radius(substitute(lag, Scheme::rect, T)), 1.0);
      }
    }
    // Simpson 1/3, closed form: (z^2 - 1) + aT/3 (z^2 + 4z + 1) = 0 has the root
    // z = (-2r - sqrt(3 r^2 + 1))/(1 + r), r = aT/3, of modulus > 1.
    double T = 0.01, r = a * T / 3;
    double parasitic = (-2 * r - std::sqrt(3 * r * r + 1)) / (1 + r);
    EXPECT_NEAR(pole_radius(substitute(lag, Scheme::simp13, T)), std::abs(parasitic), 1e-12);
  }
  // W_h: the Simpson model is unstable although N looks small in the band.
  const ContinuousSystem& wh = wh_system();
  double T = period(300);
  ZTransfer h = substitute(wh, Scheme::simp13, T);
  EXPECT_GT(substitution_radius(wh, Scheme::simp13, 300), 1.0);
  EXPECT_LT(std::abs(relative_error(wh, h, 1.0, T)), 1e-3);
  EXPECT_LT(substitution_radius(wh, Scheme::trap, 300), 1.0);
}

// N(jw) = (W - W_model)/W, against the seed's Re/Im formula with the repaired denominator
// W_Re^2 + W_Im^2 (the printed W_Re^2 - W_Im^2 gives a different value).
TEST(ControlSubstitution, RelativeErrorMatchesSeedFormula) {
  const ContinuousSystem& wh = wh_system();
  double T = period(70);
  ZTransfer h = substitute(wh, Scheme::trap, T);
  for (double w : {0.7, 4.0, 20.0}) {
    Cx W = wh.response(w), Wt = h.response(w, T);
    double re = ((W.real() - Wt.real()) * W.real() + (W.imag() - Wt.imag()) * W.imag());
    double im = ((W.imag() - Wt.imag()) * W.real() - (W.real() - Wt.real()) * W.imag());
    double good = W.real() * W.real() + W.imag() * W.imag();
    double bad = W.real() * W.real() - W.imag() * W.imag();
    Cx n = relative_error(wh, h, w, T);
    EXPECT_LT(std::abs(n - Cx(re, im) / good), 1e-12 * std::abs(n));
    EXPECT_GT(std::abs(n - Cx(re, im) / bad), 1e-3 * std::abs(n));
  }
}

// Forward Euler of 1/(p + a) is stable iff |1 - aT| < 1, i.e. w_kv > pi a.
TEST(ControlSubstitution, SmallestStableWkvFirstOrder) {
  ContinuousSystem lag{"lag", {3.0}, {3.0, 1.0}, {}};
  StabilityBound b = smallest_stable_wkv(lag, Scheme::rect);
  ASSERT_TRUE(b.wkv_min);
  EXPECT_NEAR(*b.wkv_min / (M_PI * 3.0), 1.0, 1e-8);
  EXPECT_TRUE(b.stable_at_top);
  EXPECT_FALSE(b.stable_everywhere);
  // An oscillatory pair p = -s +- j u: |1 + pT|^2 < 1 iff T < 2 s/(s^2 + u^2).
  double s = 1.0, u = 4.0;
  ContinuousSystem osc{"osc", {s * s + u * u}, {s * s + u * u, 2 * s, 1.0}, {}};
  StabilityBound bo = smallest_stable_wkv(osc, Scheme::rect);
  ASSERT_TRUE(bo.wkv_min);
  EXPECT_NEAR(*bo.wkv_min / (2 * M_PI * (s * s + u * u) / (2 * s)), 1.0, 1e-8);
  // The trapezoid is A-stable; Simpson is never stable.
  StabilityBound bt = smallest_stable_wkv(lag, Scheme::trap);
  EXPECT_FALSE(bt.wkv_min);
  EXPECT_TRUE(bt.stable_everywhere);
  StabilityBound bs = smallest_stable_wkv(lag, Scheme::simp13);
  EXPECT_FALSE(bs.wkv_min);
  EXPECT_FALSE(bs.stable_at_top);
}

TEST(ControlSubstitution, SmallestStableWkvOfWh) {
  const ContinuousSystem& wh = wh_system();
  StabilityBound b = smallest_stable_wkv(wh, Scheme::rect);
  ASSERT_TRUE(b.wkv_min);
  double w = *b.wkv_min;
  // Checked with the other pole computation (roots of the expanded denominator).
  EXPECT_LT(pole_radius(substitute(wh, Scheme::rect, period(w * (1 + 1e-6)))), 1.0);
  EXPECT_GT(pole_radius(substitute(wh, Scheme::rect, period(w * (1 - 1e-6)))), 1.0);
  // Forward Euler of the fastest real pole 1/tau_B1 alone needs w_kv > pi/0.046 = 68.3; the
  // oscillatory tau_B pair needs more.
  EXPECT_GT(w, M_PI / 0.046);
  EXPECT_TRUE(smallest_stable_wkv(wh, Scheme::trap).stable_everywhere);
}

}  // namespace
}  // namespace mvl::control
