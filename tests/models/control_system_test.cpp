// The altitude channel W_h against the seed's printed expansion (spec adequacy.md, "The worked
// example"), Omega, the Nyquist choice, the polynomial helpers, and the system file reader.
#include <gtest/gtest.h>

#include <cmath>

#include "models/control/system/continuous_system.hpp"
#include "support/test_paths.hpp"

namespace mvl::control {
namespace {

void expect_rel(double got, double want, double rel, const std::string& what) {
  if (want == 0.0)
    EXPECT_NEAR(got, 0.0, 1e-9) << what;
  else
    EXPECT_NEAR(got / want, 1.0, rel) << what << ": got " << got << ", want " << want;
}

// The seed's printed values (d7..d0, c4..c0, b1..b7).
const double kD[] = {1.204345858908e5, 6.013982941978e5, 3.305770829126e5, 7.314025929716e4,
                     1.150189146773e4, 8.177014435790e2, 4.077715517871e1, 1.0};
const double kC[] = {1.204345858908e5, 6.133422256451e5, 5.554458998651e4, -1.530902311598e3,
                     -1.072373639689e2};
const double kB[] = {0.0,
                     0.0,
                     -1.072373639689e2,
                     2.841932319918e3,
                     2.734682209280e4,
                     -1.592203021373e6,
                     1.784017986653e7};

TEST(ControlSystem, WhExpansionMatchesSeed) {
  const ContinuousSystem& wh = wh_system();
  ASSERT_EQ(wh.d.size(), 8u);
  ASSERT_EQ(wh.c.size(), 5u);
  for (std::size_t i = 0; i < 8; ++i) expect_rel(wh.d[i], kD[i], 1e-9, "d" + std::to_string(i));
  for (std::size_t i = 0; i < 5; ++i) expect_rel(wh.c[i], kC[i], 1e-9, "c" + std::to_string(i));
  ASSERT_EQ(wh.links.size(), 5u);
  EXPECT_EQ(wh.order(), 7);
}

TEST(ControlSystem, CompanionBMatchesSeed) {
  auto b = companion_b(wh_system());
  ASSERT_EQ(b.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) expect_rel(b[i], kB[i], 1e-9, "b" + std::to_string(i + 1));
}

// The companion form (seed eq. 6: x_i' = x_{i+1} + b_i f, x_n' = -sum d_i x_{i+1} + b_n f,
// output x1) has the transfer function W: solve (jw I - A) x = b f at a few frequencies.
TEST(ControlSystem, CompanionFormRealizesW) {
  const ContinuousSystem& wh = wh_system();
  auto b = companion_b(wh);
  for (double w : {0.3, 2.0, 17.0, 80.0}) {
    std::complex<double> s(0, w);
    // x_{i+1} = s x_i - b_i  (i = 1..n-1), starting from x1 = X; the last row fixes X linearly.
    // x_i = alpha_i X + beta_i; the last equation s x_n = -sum d_{i-1} x_i + b_n.
    std::vector<std::complex<double>> al(8), be(8);
    al[1] = 1;
    be[1] = 0;
    for (int i = 1; i < 7; ++i) {
      al[i + 1] = s * al[i];
      be[i + 1] = s * be[i] - b[static_cast<std::size_t>(i - 1)];
    }
    std::complex<double> ca = s * al[7], cb = s * be[7] - b[6];
    for (int i = 1; i <= 7; ++i) {
      ca += wh.d[static_cast<std::size_t>(i - 1)] * al[i];
      cb += wh.d[static_cast<std::size_t>(i - 1)] * be[i];
    }
    std::complex<double> x1 = -cb / ca;
    std::complex<double> w_h = wh.response(w);
    EXPECT_LT(std::abs(x1 - w_h) / std::abs(w_h), 1e-9) << "w=" << w;
  }
}

TEST(ControlSystem, OmegaIsSeedValue) {
  EXPECT_NEAR(omega_mean(wh_system()), 5.31890, 1e-5);
  // By definition: (d0/dn)^(1/n).
  EXPECT_NEAR(omega_mean(wh_system()), std::pow(kD[0], 1.0 / 7), 1e-9);
}

TEST(ControlSystem, NyquistChoiceForThreshold) {
  const ContinuousSystem& wh = wh_system();
  double w = nyquist_w(wh, 0.004);
  // The seed reads "from w = 35, |W| < 0.004" off its plot.
  EXPECT_GT(w, 30.0);
  EXPECT_LT(w, 36.0);
  // Exactly at the threshold, and below it everywhere beyond (dense check up to 1e5).
  EXPECT_NEAR(std::abs(wh.response(w)), 0.004, 1e-9);
  for (double v = w * 1.0001; v < 1e5; v *= 1.001) ASSERT_LT(std::abs(wh.response(v)), 0.004);
  // A larger threshold gives a lower frequency.
  EXPECT_LT(nyquist_w(wh, 0.01), w);
  // A first-order lag 1/(p+1): |W| = 1/sqrt(1+w^2) = t at w = sqrt(1/t^2 - 1).
  ContinuousSystem lag{"lag", {1.0}, {1.0, 1.0}, {}};
  EXPECT_NEAR(nyquist_w(lag, 0.1), std::sqrt(99.0), 1e-9);
  EXPECT_EQ(nyquist_w(lag, 2.0), 0.0);  // below the threshold everywhere
}

TEST(ControlPolynomial, RootsMultiplyEvaluate) {
  Poly p = multiply({-1.0, 1.0}, multiply({2.0, 1.0}, {0.0, 1.0}));  // (x-1)(x+2)x
  EXPECT_EQ(degree(p), 3);
  auto r = roots(p);
  ASSERT_EQ(r.size(), 3u);
  std::vector<double> re;
  for (auto& x : r) {
    EXPECT_NEAR(x.imag(), 0.0, 1e-12);
    re.push_back(x.real());
  }
  std::sort(re.begin(), re.end());
  EXPECT_NEAR(re[0], -2.0, 1e-12);
  EXPECT_NEAR(re[1], 0.0, 1e-12);
  EXPECT_NEAR(re[2], 1.0, 1e-12);
  EXPECT_NEAR(std::abs(evaluate(p, 3.0) - 30.0), 0.0, 1e-12);
  auto q = from_roots({{0, 1}, {0, -1}});  // x^2 + 1
  ASSERT_EQ(q.size(), 3u);
  EXPECT_NEAR(std::abs(q[0] - 1.0), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(q[1]), 0.0, 1e-15);
  EXPECT_EQ(degree({1.0, 0.0, 0.0}), 0);
  EXPECT_EQ(degree({0.0}), -1);
}

// ---- the system file reader

TEST(ControlSystemFile, ExamplesLoadToWh) {
  const ContinuousSystem& wh = wh_system();
  for (const char* file : {"control/wh.tf", "control/wh_links.tf"}) {
    Diagnostics diags;
    auto sys = load_system(test::example(file), diags);
    ASSERT_TRUE(sys) << file << "\n" << diags.to_string();
    EXPECT_TRUE(diags.empty()) << diags.to_string();
    ASSERT_EQ(sys->d.size(), wh.d.size()) << file;
    ASSERT_EQ(sys->c.size(), wh.c.size()) << file;
    double dn = sys->d.back();
    for (std::size_t i = 0; i < wh.d.size(); ++i)
      EXPECT_NEAR(sys->d[i] / dn / wh.d[i], 1.0, 1e-12) << file << " d" << i;
    for (std::size_t i = 0; i < wh.c.size(); ++i)
      EXPECT_NEAR(sys->c[i] / dn / wh.c[i], 1.0, 1e-12) << file << " c" << i;
    for (double w : {0.1, 5.0, 50.0})
      EXPECT_LT(std::abs(sys->response(w) - wh.response(w)), 1e-12 * std::abs(wh.response(w)));
  }
  Diagnostics diags;
  auto links = load_system(test::example("control/wh_links.tf"), diags);
  ASSERT_TRUE(links);
  EXPECT_EQ(links->links.size(), 5u);
  auto cd = load_system(test::example("control/wh.tf"), diags);
  ASSERT_TRUE(cd);
  EXPECT_TRUE(cd->links.empty());
}

TEST(ControlSystemFile, BuiltinName) {
  Diagnostics diags;
  auto sys = load_system("wh", diags);
  ASSERT_TRUE(sys);
  EXPECT_EQ(sys->name, "wh");
}

struct BadFile {
  const char* text;
  const char* code;
  const char* location;  // "line:column"
  const char* message_part;
};

TEST(ControlSystemFile, Errors) {
  const BadFile cases[] = {
      {"c 1 2 3\nd 1 1\n", "E008", "1:1",
       "non-proper transfer function: deg C = 2 exceeds deg D = 1"},
      {"c 1\nd 1 2 0\n", "E008", "2:1", "zero leading coefficient d_2"},
      {"c 1 0\nd 1 2\n", "E008", "1:1", "zero leading coefficient c_1"},
      {"c 1\nd 5\n", "E008", "2:1", "degree 1 or more"},
      {"c 1\nd 1 x2\n", "E001", "2:5", "expected a number, found 'x2'"},
      {"c 1\n  dd 1 2\n", "E001", "2:3", "unknown keyword 'dd'"},
      {"c 1\nc 2\nd 1 1\n", "E003", "2:1", "'c' given twice"},
      {"link 1 / 1 2 3 4\n", "E008", "1:8", "degree 1 or 2, not 3"},
      {"link 1 2 3 / 1 2\n", "E008", "1:1", "non-proper link"},
      {"link 1 2\n", "E001", "1:1", "a link is"},
      {"link 1 / 1 0\n", "E008", "1:12", "zero leading coefficient in a link"},
      {"c 1\nd 1 1\nlink 1 / 1 1\n", "E001", "3:1", "not both"},
      {"# nothing\n", "E001", "", "no system"},
  };
  for (const auto& bad : cases) {
    Diagnostics diags;
    auto sys = parse_system(bad.text, "f.tf", diags);
    EXPECT_FALSE(sys) << bad.text;
    ASSERT_EQ(diags.error_count(), 1u) << bad.text << diags.to_string();
    const Diagnostic& d = diags.items()[0];
    EXPECT_EQ(d.code, bad.code) << bad.text;
    std::string where = std::string("f.tf") + (bad.location[0] ? ":" : "") + bad.location;
    EXPECT_EQ(d.loc.to_string(), where) << bad.text;
    EXPECT_NE(d.message.find(bad.message_part), std::string::npos) << d.message;
  }
  Diagnostics diags;
  EXPECT_FALSE(load_system("/nonexistent/x.tf", diags));
  ASSERT_EQ(diags.error_count(), 1u);
  EXPECT_EQ(diags.items()[0].code, "E012");
}

TEST(ControlSystemFile, CommentsCommasAndName) {
  Diagnostics diags;
  auto sys =
      parse_system("# lag\nname lag1  # the name\nc 2\nd 1, 0.5   # 1 + 0.5 p\n", "f", diags);
  ASSERT_TRUE(sys) << diags.to_string();
  EXPECT_EQ(sys->name, "lag1");
  EXPECT_EQ(sys->c, (Poly{2.0}));
  EXPECT_EQ(sys->d, (Poly{1.0, 0.5}));
  EXPECT_NEAR(std::abs(sys->response(2.0) - 2.0 / std::complex<double>(1, 1)), 0, 1e-15);
}

}  // namespace
}  // namespace mvl::control
