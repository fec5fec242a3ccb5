// The compiler of continuous systems into networks (models/control/compile): the realizations
// against W(s), the network's own H(z) against integrator substitution where they must coincide,
// and the seed's reported points (spec adequacy.md, "What the seed reports").
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "engine/simulate/simulator.hpp"
#include "models/control/analysis/km.hpp"
#include "models/control/analysis/substitution.hpp"
#include "models/control/compile/compiler.hpp"
#include "models/control/compile/z_domain.hpp"
#include "models/control/experiment/sine_experiment.hpp"
#include "models/control/experiment/threshold.hpp"
#include "models/control/fixed_point/real_domain.hpp"
#include "netlists/netlist_reader.hpp"
#include "support/test_paths.hpp"

namespace mvl::control {
namespace {

constexpr double kPi = std::numbers::pi;

// Small systems beside W_h: a lag, a lead-lag, an oscillatory link, and a product of both.
std::vector<ContinuousSystem> small_systems() {
  std::vector<ContinuousSystem> v;
  v.push_back(from_links("lag", {{{1.0}, {1.0, 0.5}}}));
  v.push_back(from_links("leadlag", {{{1.0, 2.0}, {1.0, 0.3}}}));
  v.push_back(from_links("osc", {{{1.0, 0.1}, {4.0, 0.4, 1.0}}}));
  v.push_back(from_links("prod", {{{2.0, 1.0}, {1.0, 0.2}}, {{1.0}, {1.0, 0.3, 0.05}}}));
  return v;
}

double rel(std::complex<double> a, std::complex<double> b) {
  return std::abs(a - b) / std::max(std::abs(b), 1e-300);
}

TEST(ControlRealization, BothFormsOfWhEqualW) {
  const auto& wh = wh_system();
  for (auto r : {Realization::companion, Realization::cascade}) {
    Diagnostics d;
    const auto ss = realize(wh, r, d);
    ASSERT_TRUE(ss) << d.to_string();
    EXPECT_EQ(ss->n, 7u);
    for (double w : {0.01, 0.3, 1.0, 5.0, 30.0, 200.0})
      // The 7th-order companion form spans coefficients of 1e-5..1e5: about 1e-9 is its accuracy.
      EXPECT_LT(rel(ss->response({0, w}), wh.response(w)), 1e-8) << realization_name(r) << w;
  }
}

TEST(ControlRealization, CascadeHasTheSeedsOutputAndFirstLink) {
  // Seed eq. (7) repaired: z = x1 - k1 x3 with k1 = tau_k^2 / tau_B2^2, and x7' = -x7/T_B + k5 f.
  Diagnostics d;
  const auto ss = realize(wh_system(), Realization::cascade, d);
  ASSERT_TRUE(ss);
  const double k1 = 0.0422 * 0.0422 / (0.175 * 0.175);
  EXPECT_NEAR(ss->c[0], 1.0, 1e-12);
  EXPECT_NEAR(ss->c[2], -k1, 1e-12);
  for (std::size_t j : {1u, 3u, 4u, 5u, 6u}) EXPECT_EQ(ss->c[j], 0.0) << j;
  EXPECT_NEAR(ss->at(6, 6), -1 / 4.4, 1e-12);
  EXPECT_NEAR(ss->b[6], (1.0 - 5.0 / 4.4) / 4.4, 1e-12);  // n0 - a0 g with g = T_i / T_B
  EXPECT_EQ(ss->groups.size(), 5u);
}

TEST(ControlRealization, CascadeOfATransferFunctionWithoutLinksIsAnError) {
  ContinuousSystem s;
  s.name = "cd";
  s.c = {1.0};
  s.d = {1.0, 1.0};
  Diagnostics d;
  EXPECT_FALSE(realize(s, Realization::cascade, d));
  EXPECT_NE(d.to_string().find("product form"), std::string::npos) << d.to_string();
}

DigitalStateSpace compiled(const ContinuousSystem& sys, Realization r, Scheme s, Policy p,
                           double T) {
  CompileOptions o;
  o.realization = r;
  o.scheme = s;
  o.policy = p;
  o.T = T;
  Diagnostics d;
  auto m = compile_system(sys, o, d);
  EXPECT_TRUE(m) << d.to_string();
  auto ss = digital_state_space(*m);
  EXPECT_TRUE(ss);
  return *ss;
}

// Where the network's H(z) must equal W(p(z)): the implicit policy for every scheme whose
// integrator has b0 != 0 (each integrator sees the current integrand: exactly the substitution),
// and rect with the jacobi policy (the literal y[n-1] + T x[n-1] with every view delayed: forward
// Euler, p = (z-1)/T).
TEST(ControlCompile, NetworkTransferFunctionEqualsSubstitution) {
  auto systems = small_systems();
  systems.push_back(wh_system());
  const double T = 2 * kPi / 300;
  struct Case {
    Scheme s;
    Policy p;
  };
  for (const auto& sys : systems)
    for (auto r : {Realization::companion, Realization::cascade})
      for (Case c : {Case{Scheme::trap, Policy::implicit}, Case{Scheme::simp13, Policy::implicit},
                     Case{Scheme::simp38, Policy::implicit}, Case{Scheme::weddle, Policy::implicit},
                     Case{Scheme::rect, Policy::jacobi}}) {
        const auto h = compiled(sys, r, c.s, c.p, T);
        const ZTransfer sub = substitute(sys, c.s, T);
        for (double w : {0.05, 1.0, 6.0, 40.0, 120.0}) {
          if (std::abs(sub.response(w, T)) < 1e-12) continue;
          // W_h in companion form is ill-conditioned (coefficients 1e-5..1e5); the small systems
          // agree to rounding.
          const double tol = sys.name == "wh" ? 1e-6 : 1e-10;
          EXPECT_LT(rel(h.response(w, T), sub.response(w, T)), tol)
              << sys.name << " " << realization_name(r) << " " << scheme_name(c.s) << " w=" << w;
        }
      }
}

TEST(ControlCompile, ImplicitTrapIsTustinAndSeidelIsNot) {
  // Tustin = W((2/T)(z-1)/(z+1)) directly, independent of substitution.cpp.
  const auto& wh = wh_system();
  const double T = 2 * kPi / 300;
  const auto h = compiled(wh, Realization::cascade, Scheme::trap, Policy::implicit, T);
  const auto hs = compiled(wh, Realization::cascade, Scheme::trap, Policy::seidel, T);
  for (double w : {0.5, 6.0, 60.0}) {
    const auto z = std::polar(1.0, w * T);
    const auto p = (2 / T) * (z - 1.0) / (z + 1.0);
    const auto tustin = evaluate(wh.c, p) / evaluate(wh.d, p);
    EXPECT_LT(rel(h.response(w, T), tustin), 1e-8) << w;
    EXPECT_GT(rel(hs.response(w, T), tustin), 1e-3) << w;
  }
}

TEST(ControlCompile, TrapSpDrAt300And50IsTheSeedsPoint) {
  // Seed Fig. 4a: delA = 0.386, dfi = 19.2 degrees (TrapSpDr: companion, trap, seidel x7..x1).
  const auto& wh = wh_system();
  const double wkv = 300, x = 50, T = 2 * kPi / wkv, wc = wkv / x;
  const auto h = compiled(wh, Realization::companion, Scheme::trap, Policy::seidel, T);
  double da = 0, df = 0;
  adequacy_pair(wh.response(wc), h.response(wc, T), da, df);
  EXPECT_EQ(std::round(da * 1000) / 1000, 0.386) << da;
  EXPECT_EQ(std::round(df * 10) / 10, 19.2) << df;
  EXPECT_LT(h.pole_radius(), 1.0);
}

TEST(ControlCompile, DivergenceThresholdsAreJustAbove210And165) {
  const auto& wh = wh_system();
  CompileOptions o;
  o.scheme = Scheme::trap;
  o.policy = Policy::seidel;
  for (auto [r, lo] : {std::pair{Realization::companion, 210.0}, {Realization::cascade, 165.0}}) {
    o.realization = r;
    Diagnostics d;
    const auto t = divergence_threshold(wh, o, d);
    ASSERT_TRUE(t) << d.to_string();
    ASSERT_TRUE(t->wkv_min) << realization_name(r);
    EXPECT_GT(*t->wkv_min, lo) << realization_name(r);
    EXPECT_LT(*t->wkv_min, lo + 10) << realization_name(r);
    EXPECT_NEAR(t->radius_at_min, 1.0, 1e-6);
    // Just below it the model diverges, just above it it does not.
    EXPECT_GE(*model_pole_radius(wh, o, *t->wkv_min * 0.999, d), 1.0);
    EXPECT_LT(*model_pole_radius(wh, o, *t->wkv_min * 1.001, d), 1.0);
  }
}

TEST(ControlCompile, ImplicitIsStableAtEveryWkvTried) {
  const auto& wh = wh_system();
  CompileOptions o;
  o.scheme = Scheme::trap;
  o.policy = Policy::implicit;
  for (auto r : {Realization::companion, Realization::cascade}) {
    o.realization = r;
    for (double wkv = 1; wkv <= 1e5; wkv *= 1.5) {
      Diagnostics d;
      EXPECT_LT(*model_pole_radius(wh, o, wkv, d), 1.0) << realization_name(r) << " " << wkv;
    }
    Diagnostics d;
    const auto t = divergence_threshold(wh, o, d);
    ASSERT_TRUE(t);
    EXPECT_FALSE(t->wkv_min);
    EXPECT_TRUE(t->stable_somewhere);
  }
}

TEST(ControlCompile, TheTraceIsTheSeidelOrderAndEveryDelayedViewIsARegister) {
  CompileOptions o;
  o.T = 0.01;
  Diagnostics d;
  const auto m = compile_system(wh_system(), o, d);
  ASSERT_TRUE(m) << d.to_string();
  const Network& net = m->net;
  EXPECT_EQ(m->order.size(), net.nodes().size());
  // x7 is evaluated first, x1 last among the states.
  std::vector<std::size_t> at(net.var_count());
  for (std::size_t k = 0; k < m->order.size(); ++k) at[m->order[k].index()] = k;
  for (std::size_t i = 0; i + 1 < 7; ++i)
    EXPECT_GT(at[m->states[i].index()], at[m->states[i + 1].index()]);
  // Every node reads only nodes earlier in the trace (an acyclic tact) or registers.
  for (VarId v : net.nodes())
    for (VarId a : net.args(v))
      if (net.is_node(a)) {
        EXPECT_LT(at[a.index()], at[v.index()]) << net.name(v);
      }
  // x7's integrand reads x1's register (delayed), x1's reads x2's node (current).
  const auto r7 = *net.find("r7");
  const auto r1 = *net.find("r1");
  auto reads = [&](VarId node, const char* name) {
    for (VarId a : net.args(node))
      if (net.name(a) == name) return true;
    return false;
  };
  EXPECT_TRUE(reads(r7, "x1_d1"));
  EXPECT_TRUE(reads(r1, "x2"));
  EXPECT_FALSE(reads(r1, "x2_d1"));
}

// Classic RK4 for x1' = x2, x2' = f, written here from its stages (k1..k4) with the step h = 2T:
// the stage at t reads f[k-2], the two at t + h/2 read f[k-1], the one at t + h reads f[k].
std::array<double, 2> rk4_step(std::array<double, 2> x, double f0, double fh, double f1, double h) {
  auto F = [](std::array<double, 2> s, double f) { return std::array<double, 2>{s[1], f}; };
  auto add = [](std::array<double, 2> a, std::array<double, 2> b, double k) {
    return std::array<double, 2>{a[0] + k * b[0], a[1] + k * b[1]};
  };
  const auto k1 = F(x, f0), k2 = F(add(x, k1, h / 2), fh), k3 = F(add(x, k2, h / 2), fh),
             k4 = F(add(x, k3, h), f1);
  return {x[0] + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]),
          x[1] + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])};
}

std::optional<CompiledModel> rk4_model(double T) {
  CompileOptions o;
  o.scheme = Scheme::rk4;
  o.T = T;
  Diagnostics d;
  auto m = compile_double_integrator(o, d);
  EXPECT_TRUE(m) << d.to_string();
  return m;
}

TEST(ControlCompile, Rk4DoubleIntegratorRunsTheRungeKuttaStages) {
  const double T = 0.05;
  const auto m = rk4_model(T);
  ASSERT_TRUE(m);
  // The history registers of the step 2T.
  for (const char* r : {"f_d1", "f_d2", "x1_d1", "x1_d2", "x2_d1", "x2_d2"})
    EXPECT_TRUE(m->net.find(r) && m->net.is_register(*m->net.find(r))) << r;
  Simulator sim(m->net, m->trace());
  sim.reset(true);
  std::vector<double> f(200);
  for (std::size_t k = 0; k < f.size(); ++k) f[k] = std::sin(0.37 * k) + 0.2 * std::cos(1.9 * k);
  // Two interleaved RK sequences (even and odd tacts), each from rest.
  std::vector<std::array<double, 2>> x(f.size());
  auto at = [&](std::size_t k, int back) {
    return k >= static_cast<std::size_t>(back) ? f[k - back] : 0.0;
  };
  for (std::size_t k = 0; k < f.size(); ++k) {
    const std::array<double, 2> prev = k >= 2 ? x[k - 2] : std::array<double, 2>{0, 0};
    x[k] = rk4_step(prev, at(k, 2), at(k, 1), f[k], 2 * T);
    const Value in[] = {real_code(f[k])};
    ASSERT_EQ(sim.settle(in).status, IterationStatus::solved);
    EXPECT_NEAR(real_value(sim.state()[m->output.index()]), x[k][0], 1e-12) << k;
    EXPECT_NEAR(real_value(sim.state()[m->states[1].index()]), x[k][1], 1e-12) << k;
    ASSERT_TRUE(sim.clock());
  }
}

TEST(ControlCompile, Rk4ExampleNetlistIsTheCompiledNetwork) {
  // netlists/examples/control/rk4_double_integrator.mvl, written by hand with the same blocks and
  // registers (T = 0.05), under a unit step: the same x1 and x2 as the RK stages at every tact.
  Diagnostics d;
  auto net = load_netlist(test::example("control/rk4_double_integrator.mvl"), d);
  ASSERT_TRUE(net) << d.to_string();
  Simulator sim(*net, Trace::event(*net));
  sim.reset();
  std::vector<std::array<double, 2>> x(8);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const std::array<double, 2> prev = k >= 2 ? x[k - 2] : std::array<double, 2>{0, 0};
    x[k] = rk4_step(prev, k >= 2 ? 1 : 0, k >= 1 ? 1 : 0, 1, 0.1);
    const Value in[] = {real_code(1)};
    ASSERT_EQ(sim.settle(in).status, IterationStatus::solved);
    EXPECT_NEAR(real_value(sim.state()[net->find("x1")->index()]), x[k][0], 1e-15) << k;
    EXPECT_NEAR(real_value(sim.state()[net->find("x2")->index()]), x[k][1], 1e-15) << k;
    ASSERT_TRUE(sim.clock());
  }
}

TEST(ControlCompile, Rk4NetworkTransferFunctionIsTheClosedForm) {
  // (j w)^2 H(e^{j w T}) of the compiled network equals mu of rk4 (spec: W_rk-2, whose x1
  // numerator is z(z^2 + z + 1)), and H is (4/3) T^2 z (z^2 + z + 1) / (z^2 - 1)^2.
  const double T = 0.02;
  const auto m = rk4_model(T);
  ASSERT_TRUE(m);
  const auto ds = digital_state_space(*m);
  ASSERT_TRUE(ds);
  for (double wbar = 0.05; wbar < kPi - 0.1; wbar += 0.137) {
    const double w = wbar / T;
    const std::complex<double> jw(0, w), z = std::polar(1.0, wbar);
    const auto h = ds->response(w, T);
    EXPECT_LT(rel(jw * jw * h, scheme_gain(Scheme::rk4, wbar)), 1e-9) << wbar;
    const auto closed = 4.0 / 3 * T * T * z * (z * z + z + 1.0) / ((z * z - 1.0) * (z * z - 1.0));
    EXPECT_LT(rel(h, closed), 1e-9) << wbar;
  }
}

TEST(ControlCompile, BadOptionsAreErrors) {
  CompileOptions o;
  o.T = 0.01;
  o.scheme = Scheme::rk4;
  Diagnostics d;
  EXPECT_FALSE(compile_system(wh_system(), o, d));
  o.scheme = Scheme::trap;
  o.T = 0;
  EXPECT_FALSE(compile_system(wh_system(), o, d));
  o.T = 0.01;
  o.order = {7, 6, 5, 4, 3, 2, 2};
  EXPECT_FALSE(compile_system(wh_system(), o, d));
  EXPECT_NE(d.to_string().find("every state 1..7 once"), std::string::npos) << d.to_string();
  EXPECT_FALSE(compile_double_integrator(o, d));  // trap
  EXPECT_NE(d.to_string().find("compiled with rk4, not trap"), std::string::npos);
  o.scheme = Scheme::rk4;
  o.T = -1;
  EXPECT_FALSE(compile_double_integrator(o, d));
}

}  // namespace
}  // namespace mvl::control
