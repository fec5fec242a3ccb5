// Standard discretizations (issue 5, item 4) against independent facts: zoh is step invariant,
// foh ramp invariant, tustin is the trapezoid substitution, prewarp is exact at w_c, matched maps
// poles and zeros by exp(pT), forward Euler is the rectangle substitution, backward Euler is
// p = (z - 1)/(z T); and the sine pair delA/dfi of each at w_c = w_kv / x.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "models/control/analysis/c2d.hpp"
#include "models/control/analysis/model_error.hpp"

namespace mvl::control {
namespace {

using Cx = std::complex<double>;
const Cx kJ(0.0, 1.0);

// Runs the difference equation of H(z) = num/den (ascending powers) on the input u from rest.
std::vector<double> run(const ZTransfer& h, const std::vector<double>& u) {
  int n = degree(h.den);
  std::vector<double> y(u.size(), 0.0);
  // den_n y[k] + den_{n-1} y[k-1] + ... = num_n u[k] + ... (shifting by z^-n).
  for (std::size_t k = 0; k < u.size(); ++k) {
    double acc = 0;
    for (int i = 0; i <= n; ++i) {
      std::size_t lag = static_cast<std::size_t>(n - i);
      if (lag > k) continue;
      if (static_cast<std::size_t>(i) < h.num.size())
        acc += h.num[static_cast<std::size_t>(i)] * u[k - lag];
      if (i < n) acc -= h.den[static_cast<std::size_t>(i)] * y[k - lag];
    }
    y[k] = acc / h.den[static_cast<std::size_t>(n)];
  }
  return y;
}

const ContinuousSystem kLag{"lag", {2.0}, {2.0, 1.0}, {}};  // 2/(p + 2)

TEST(ControlC2d, ZohIsStepInvariant) {
  double T = 0.1, a = 2.0;
  ZTransfer h = discretize(kLag, C2dMethod::zoh, T, 1.0);
  std::vector<double> y = run(h, std::vector<double>(60, 1.0));
  for (std::size_t k = 0; k < y.size(); ++k)
    EXPECT_NEAR(y[k], 1 - std::exp(-a * T * static_cast<double>(k)), 1e-12) << k;
  // The textbook form: (1 - e^{-aT}) / (z - e^{-aT}).
  ASSERT_EQ(h.den.size(), 2u);
  EXPECT_NEAR(h.den[0] / h.den[1], -std::exp(-a * T), 1e-14);
}

TEST(ControlC2d, ZohOfSecondOrderStepInvariant) {
  // 1/((p+1)(p+3)): step response 1/3 - e^{-t}/2 + e^{-3t}/6.
  ContinuousSystem sys{"two", {1.0}, {3.0, 4.0, 1.0}, {}};
  double T = 0.05;
  std::vector<double> y = run(discretize(sys, C2dMethod::zoh, T, 1.0), std::vector<double>(80, 1));
  for (std::size_t k = 0; k < y.size(); ++k) {
    double t = T * static_cast<double>(k);
    EXPECT_NEAR(y[k], 1.0 / 3 - std::exp(-t) / 2 + std::exp(-3 * t) / 6, 1e-12) << k;
  }
}

TEST(ControlC2d, FohIsRampInvariant) {
  double T = 0.1, a = 2.0;
  ZTransfer h = discretize(kLag, C2dMethod::foh, T, 1.0);
  std::vector<double> u(60);
  for (std::size_t k = 0; k < u.size(); ++k) u[k] = T * static_cast<double>(k);
  std::vector<double> y = run(h, u);
  for (std::size_t k = 0; k < y.size(); ++k) {
    double t = T * static_cast<double>(k);
    // a/(p+a) driven by u = t: y = t - (1 - e^{-at})/a.
    EXPECT_NEAR(y[k], t - (1 - std::exp(-a * t)) / a, 1e-12) << k;
  }
}

TEST(ControlC2d, TustinIsTrapezoidSubstitution) {
  const ContinuousSystem& wh = wh_system();
  double T = period(150);
  ZTransfer a = discretize(wh, C2dMethod::tustin, T, 1.0);
  ZTransfer b = substitute(wh, Scheme::trap, T);
  ASSERT_EQ(a.den.size(), b.den.size());
  ASSERT_EQ(a.num.size(), b.num.size());
  for (std::size_t i = 0; i < a.den.size(); ++i)
    EXPECT_NEAR(a.den[i], b.den[i], 1e-12 * std::max(1.0, std::abs(b.den[i])));
  for (std::size_t i = 0; i < a.num.size(); ++i)
    EXPECT_NEAR(a.num[i], b.num[i], 1e-12 * std::max(1.0, std::abs(b.num[i])));
  ZTransfer e = discretize(wh, C2dMethod::euler, T, 1.0);
  ZTransfer r = substitute(wh, Scheme::rect, T);
  for (double w : {1.0, 10.0})
    EXPECT_LT(std::abs(e.response(w, T) - r.response(w, T)), 1e-9 * std::abs(r.response(w, T)));
}

TEST(ControlC2d, PrewarpExactAtWc) {
  const ContinuousSystem& wh = wh_system();
  for (double x : {3.0, 10.0, 50.0}) {
    double wkv = 150, T = period(wkv), wc = wkv / x;
    ZTransfer h = discretize(wh, C2dMethod::prewarp, T, wc);
    EXPECT_LT(std::abs(h.response(wc, T) - wh.response(wc)), 1e-9 * std::abs(wh.response(wc)));
    SinePair sp = sine_pair(wh, h, wkv, x);
    EXPECT_NEAR(sp.delA, 0.0, 1e-9);
    EXPECT_NEAR(sp.dfi_deg, 0.0, 1e-7);
    // Plain Tustin is not exact there.
    SinePair st = sine_pair(wh, discretize(wh, C2dMethod::tustin, T, wc), wkv, x);
    EXPECT_GT(std::abs(st.delA) + std::abs(st.dfi_deg), 1e-6);
  }
}

TEST(ControlC2d, MatchedMapsPolesAndZeros) {
  const ContinuousSystem& wh = wh_system();
  double T = period(300);
  ZTransfer h = discretize(wh, C2dMethod::matched, T, 1.0);
  auto zp = poles(h);
  auto sp = roots(wh.d);
  ASSERT_EQ(zp.size(), sp.size());
  for (const auto& s : sp) {
    double best = 1e9;
    for (const auto& z : zp) best = std::min(best, std::abs(z - std::exp(s * T)));
    EXPECT_LT(best, 1e-7);  // roots of the expanded den, clustered near z = 1
  }
  auto zz = roots(h.num);
  ASSERT_EQ(zz.size(), 7u);
  int at_minus_one = 0;
  for (const auto& z : zz) at_minus_one += std::abs(z + 1.0) < 1e-4;
  EXPECT_EQ(at_minus_one, 3);  // 7 poles, 4 finite zeros
  for (const auto& s : roots(wh.c)) {
    double best = 1e9;
    for (const auto& z : zz) best = std::min(best, std::abs(z - std::exp(s * T)));
    EXPECT_LT(best, 1e-8);
  }
  // DC gain matched.
  EXPECT_NEAR(std::abs(h.at(1.0) - wh.response(0.0)), 0.0, 1e-10);
}

TEST(ControlC2d, BackwardEuler) {
  double T = 0.1;
  ZTransfer h = discretize(kLag, C2dMethod::backward, T, 1.0);
  for (double w : {0.3, 3.0}) {
    Cx z = std::exp(kJ * (w * T));
    Cx p = (z - 1.0) / (z * T);
    EXPECT_LT(std::abs(h.response(w, T) - 2.0 / (p + 2.0)), 1e-14);
  }
  EXPECT_NEAR(pole_radius(h), 1 / (1 + 2 * T), 1e-14);
}

TEST(ControlC2d, ZohOfWhHasExpPoles) {
  const ContinuousSystem& wh = wh_system();
  double T = period(70);
  ZTransfer h = discretize(wh, C2dMethod::zoh, T, 1.0);
  // DC gain of W_h is c0/d0 = 1 (den(1) is tiny: the expanded form loses digits there).
  EXPECT_NEAR(std::abs(h.at(1.0) - 1.0), 0.0, 1e-6);
  double r = 0;
  for (const auto& s : roots(wh.d)) r = std::max(r, std::abs(std::exp(s * T)));
  EXPECT_NEAR(pole_radius(h), r, 1e-9);
  // zoh's response is close to W at low frequency, with about half a period of lag.
  double w = 1.0;
  Cx ratio = h.response(w, T) / wh.response(w);
  EXPECT_NEAR(std::abs(ratio), 1.0, 1e-3);
  EXPECT_NEAR(std::arg(ratio), -w * T / 2, 2e-3);
}

TEST(ControlC2d, NamesRoundTrip) {
  for (C2dMethod m : kAllC2dMethods) EXPECT_EQ(parse_c2d_method(c2d_method_name(m)), m);
  EXPECT_FALSE(parse_c2d_method("bilinear"));
}

}  // namespace
}  // namespace mvl::control
