// The time-domain experiment run by the engine (models/control/experiment): the fitted delA and
// dfi agree with the network's own H(z) within 1e-6 in `real`; diverging models are reported as
// such; fixed-point runs report overflow through the status nodes.
#include <gtest/gtest.h>

#include <cmath>

#include "models/control/experiment/sine_experiment.hpp"

namespace mvl::control {
namespace {

SineOptions opts(Realization r, Scheme s, Policy p, double wkv, double x) {
  SineOptions o;
  o.wkv = wkv;
  o.x = x;
  o.compile.realization = r;
  o.compile.scheme = s;
  o.compile.policy = p;
  return o;
}

TEST(ControlSine, SimulationAgreesWithTheTransferFunction) {
  struct Case {
    Realization r;
    Scheme s;
    Policy p;
    double wkv, x;
  };
  const Case cases[] = {{Realization::companion, Scheme::trap, Policy::seidel, 300, 50},
                        {Realization::cascade, Scheme::trap, Policy::seidel, 300, 50},
                        {Realization::cascade, Scheme::trap, Policy::implicit, 300, 50},
                        {Realization::companion, Scheme::trap, Policy::jacobi, 2000, 20},
                        {Realization::cascade, Scheme::rect, Policy::seidel, 1000, 10},
                        {Realization::cascade, Scheme::rect, Policy::jacobi, 3000, 7.5}};
  for (const auto& c : cases) {
    Diagnostics d;
    const auto r = run_sine(wh_system(), opts(c.r, c.s, c.p, c.wkv, c.x), d);
    ASSERT_TRUE(r) << d.to_string();
    ASSERT_TRUE(r->stable) << r->pole_radius;
    ASSERT_TRUE(r->delA && r->delA_analytic);
    EXPECT_NEAR(*r->delA, *r->delA_analytic, 1e-6) << realization_name(c.r) << c.wkv;
    EXPECT_NEAR(*r->dfi_deg, *r->dfi_analytic_deg, 1e-6) << realization_name(c.r) << c.wkv;
    EXPECT_GT(*r->settling_s, 0.0);
    EXPECT_LT(*r->settling_s, static_cast<double>(r->tacts) * r->T);
  }
}

TEST(ControlSine, TrapSpDrReproducesTheSeedsPointInTheEngine) {
  Diagnostics d;
  const auto r =
      run_sine(wh_system(), opts(Realization::companion, Scheme::trap, Policy::seidel, 300, 50), d);
  ASSERT_TRUE(r && r->delA);
  EXPECT_EQ(std::round(*r->delA * 1000) / 1000, 0.386) << *r->delA;
  EXPECT_EQ(std::round(*r->dfi_deg * 10) / 10, 19.2) << *r->dfi_deg;
}

TEST(ControlSine, ADivergingModelHasNoResult) {
  Diagnostics d;
  const auto r =
      run_sine(wh_system(), opts(Realization::companion, Scheme::trap, Policy::seidel, 200, 50), d);
  ASSERT_TRUE(r) << d.to_string();
  EXPECT_FALSE(r->stable);
  EXPECT_GE(r->pole_radius, 1.0);
  EXPECT_FALSE(r->delA);
  EXPECT_FALSE(r->dfi_deg);
  EXPECT_FALSE(r->delA_analytic);
}

TEST(ControlSine, BadArgumentsAreErrors) {
  Diagnostics d;
  EXPECT_FALSE(
      run_sine(wh_system(), opts(Realization::cascade, Scheme::trap, Policy::seidel, 0, 50), d));
  EXPECT_FALSE(
      run_sine(wh_system(), opts(Realization::cascade, Scheme::trap, Policy::seidel, 300, 1.5), d));
  EXPECT_NE(d.to_string().find("x must be >= 2"), std::string::npos) << d.to_string();
}

TEST(ControlSine, FixedPointWordsApproachTheRealModelAndReportOverflow) {
  auto o = opts(Realization::cascade, Scheme::trap, Policy::implicit, 300, 50);
  Diagnostics d;
  const auto real = run_sine(wh_system(), o, d);
  ASSERT_TRUE(real && real->delA);
  o.compile.word = QFormat{8, 40};  // the real run peaks at |r4| = 86
  const auto q = run_sine(wh_system(), o, d);
  ASSERT_TRUE(q && q->delA) << d.to_string();
  EXPECT_FALSE(q->overflow_tact) << q->overflow_node << " at " << *q->overflow_tact << " max "
                                 << real->max_abs_signal;
  EXPECT_NEAR(*q->delA, *real->delA, 1e-4);
  EXPECT_NEAR(*q->dfi_deg, *real->dfi_deg, 1e-2);
  // Too few integer bits: a status node reports saturation.
  o.compile.word = QFormat{0, 30};
  const auto small = run_sine(wh_system(), o, d);
  ASSERT_TRUE(small) << d.to_string();
  ASSERT_TRUE(small->overflow_tact);
  EXPECT_FALSE(small->overflow_node.empty());
}

}  // namespace
}  // namespace mvl::control
