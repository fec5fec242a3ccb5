// mvlsim adequacy km / tf / error / c2d (issue 5, item 6): JSON keys and values against the
// library and closed forms, the readable output, the SVG plots (parsed minimally), and the bad
// input of the issue (non-proper W, zero leading coefficient, unknown scheme, w_kv <= 0, x < 2:
// a clear message, exit 1).
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "models/control/analysis/c2d.hpp"
#include "models/control/analysis/model_error.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

using nlohmann::json;
using test::run_mvlsim;

using test::run_mvlsim_json;

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "adeq-" + std::to_string(::getpid()) + "-" + name;
}

// A minimal XML well-formedness check: a prolog, one root <svg>, balanced tags, escaped text.
// Returns the number of elements named `count_tag`.
int check_xml(const std::string& text, const std::string& count_tag) {
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  std::vector<std::string> stack;
  int count = 0, roots = 0;
  std::size_t i = text.find("?>") + 2;
  while (true) {
    std::size_t lt = text.find('<', i);
    std::string between = text.substr(i, lt == std::string::npos ? std::string::npos : lt - i);
    EXPECT_EQ(between.find('>'), std::string::npos) << "stray '>' in text";
    if (lt == std::string::npos) break;
    std::size_t gt = text.find('>', lt);
    EXPECT_NE(gt, std::string::npos);
    if (gt == std::string::npos) return -1;
    std::string tag = text.substr(lt + 1, gt - lt - 1);
    EXPECT_EQ(tag.find('<'), std::string::npos);
    if (tag[0] == '/') {
      EXPECT_FALSE(stack.empty());
      if (stack.empty()) return -1;
      EXPECT_EQ(stack.back(), tag.substr(1));
      stack.pop_back();
    } else {
      std::string name = tag.substr(0, tag.find_first_of(" /"));
      if (stack.empty()) ++roots;
      if (name == count_tag) ++count;
      if (tag.back() != '/') stack.push_back(name);
    }
    i = gt + 1;
  }
  EXPECT_TRUE(stack.empty());
  EXPECT_EQ(roots, 1);
  EXPECT_NE(text.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  return count;
}

TEST(CliAdequacy, KmJson) {
  json j = run_mvlsim_json("adequacy km --json --scheme trap --wbar 0.1,0.5,1");
  EXPECT_EQ(j["scheme"], "trap");
  ASSERT_EQ(j["points"].size(), 3u);
  const double ws[] = {0.1, 0.5, 1.0};
  for (std::size_t i = 0; i < 3; ++i) {
    const json& p = j["points"][i];
    EXPECT_DOUBLE_EQ(p["wbar"].get<double>(), ws[i]);
    EXPECT_NEAR(p["Km"].get<double>(), 1 - (ws[i] / 2) / std::tan(ws[i] / 2), 1e-14);
    EXPECT_EQ(p["phase_deg"].get<double>(), 0.0);
  }
  // Simpson 1/3 over-integrates: K_m = mu - 1, phase 180 (the spec's repair).
  json s = run_mvlsim_json("adequacy km --json --scheme simp13 --wbar 1");
  double mu = 1 / std::sin(1.0) * (2 + std::cos(1.0)) / 3;
  EXPECT_NEAR(s["points"][0]["Km"].get<double>(), mu - 1, 1e-14);
  EXPECT_EQ(s["points"][0]["phase_deg"].get<double>(), 180.0);
  // At the pole of Simpson 1/3 (wbar = pi) K_m is infinite: null in JSON.
  json pole = run_mvlsim_json("adequacy km --json --scheme simp13 --wbar 3.141592653589793");
  EXPECT_TRUE(pole["points"][0]["Km"].is_null() || pole["points"][0]["Km"].get<double>() > 1e10);
}

TEST(CliAdequacy, KmTextAndPlot) {
  std::string svg = temp_path("km.svg");
  auto r = run_mvlsim("adequacy km --scheme rect --wbar 0.5 --plot " + svg);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("K_m of scheme rect"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("plot: " + svg), std::string::npos);
  std::string text = test::slurp_file(svg);
  EXPECT_GE(check_xml(text, "polyline"), 6);  // one curve (or more pieces) per scheme
  for (const char* name : {"rect", "trap", "simp13", "simp38", "weddle", "rk4"})
    EXPECT_NE(text.find(std::string(">") + name + "<"), std::string::npos) << name;
  std::remove(svg.c_str());
}

TEST(CliAdequacy, TfJson) {
  json j = run_mvlsim_json("adequacy tf --json --system wh");
  EXPECT_NEAR(j["Omega"].get<double>(), 5.31890, 1e-5);
  ASSERT_EQ(j["d"].size(), 8u);
  ASSERT_EQ(j["c"].size(), 5u);
  ASSERT_EQ(j["b"].size(), 7u);
  EXPECT_NEAR(j["d"][0].get<double>() / 1.204345858908e5, 1, 1e-9);
  EXPECT_NEAR(j["c"][4].get<double>() / -1.072373639689e2, 1, 1e-9);
  EXPECT_NEAR(j["b"][6].get<double>() / 1.784017986653e7, 1, 1e-9);
  double wn = j["nyquist_w"].get<double>();
  EXPECT_GT(wn, 30.0);
  EXPECT_LT(wn, 36.0);
  EXPECT_DOUBLE_EQ(j["wkv"].get<double>(), 2 * wn);
  EXPECT_EQ(j["threshold"].get<double>(), 0.004);
  json j01 = run_mvlsim_json("adequacy tf --json --threshold 0.01");
  EXPECT_LT(j01["nyquist_w"].get<double>(), wn);
  // The example files give the same system.
  for (const char* f : {"control/wh.tf", "control/wh_links.tf"}) {
    json k = run_mvlsim_json("adequacy tf --json --system " + test::example(f));
    EXPECT_NEAR(k["Omega"].get<double>(), j["Omega"].get<double>(), 1e-12);
    EXPECT_NEAR(k["nyquist_w"].get<double>(), wn, 1e-9);
  }
  auto r = run_mvlsim("adequacy tf");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("Omega = (d0/dn)^(1/n) = 5.318897"), std::string::npos) << r.out;
}

TEST(CliAdequacy, ErrorJson) {
  json j = run_mvlsim_json("adequacy error --json --system wh --scheme trap --wkv 300 --w 1,5,10");
  ASSERT_EQ(j["points"].size(), 3u);
  const auto& wh = control::wh_system();
  double T = control::period(300);
  const double ws[] = {1, 5, 10};
  for (std::size_t i = 0; i < 3; ++i) {
    auto n = control::substitution_error(wh, control::Scheme::trap, ws[i], T);
    EXPECT_NEAR(j["points"][i]["N_abs"].get<double>(), std::abs(n), 1e-12);
    EXPECT_NEAR(j["points"][i]["N_phase_deg"].get<double>(), std::arg(n) * 180 / M_PI, 1e-9);
  }
  EXPECT_LT(j["pole_radius"].get<double>(), 1.0);
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_TRUE(j["wkv_min_stable"].is_null());
  EXPECT_TRUE(j["stable_at_any_wkv"].get<bool>());
  // Simpson 1/3: N small, but the model diverges (Milne's parasitic root).
  json s = run_mvlsim_json("adequacy error --json --scheme simp13 --wkv 300 --w 1");
  EXPECT_FALSE(s["stable"].get<bool>());
  EXPECT_GT(s["pole_radius"].get<double>(), 1.0);
  EXPECT_LT(s["points"][0]["N_abs"].get<double>(), 1e-3);
  // rect: a finite smallest stable w_kv, and it is stable just above it.
  json r = run_mvlsim_json("adequacy error --json --scheme rect --wkv 1000 --w 1");
  ASSERT_TRUE(r["wkv_min_stable"].is_number());
  double wmin = r["wkv_min_stable"].get<double>();
  json above = run_mvlsim_json("adequacy error --json --scheme rect --w 1 --wkv " +
                               std::to_string(wmin * 1.001));
  json below = run_mvlsim_json("adequacy error --json --scheme rect --w 1 --wkv " +
                               std::to_string(wmin * 0.999));
  EXPECT_TRUE(above["stable"].get<bool>());
  EXPECT_FALSE(below["stable"].get<bool>());
}

TEST(CliAdequacy, ErrorTextAndPlot) {
  std::string svg = temp_path("err.svg");
  auto r = run_mvlsim("adequacy error --scheme simp13 --wkv 70 --w 1,5 --plot " + svg);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("UNSTABLE"), std::string::npos) << r.out;
  std::string text = test::slurp_file(svg);
  EXPECT_GE(check_xml(text, "polyline"), 7);  // |W| and 3 models; 3 N curves
  EXPECT_NE(text.find("Relative model error"), std::string::npos);
  std::remove(svg.c_str());
}

TEST(CliAdequacy, C2dJson) {
  json p = run_mvlsim_json("adequacy c2d --json --method prewarp --wkv 150 --x 10");
  EXPECT_NEAR(p["delA"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(p["dfi_deg"].get<double>(), 0.0, 1e-7);
  EXPECT_TRUE(p["stable"].get<bool>());
  EXPECT_DOUBLE_EQ(p["w_c"].get<double>(), 15.0);
  const auto& wh = control::wh_system();
  for (control::C2dMethod m : control::kAllC2dMethods) {
    std::string name = control::c2d_method_name(m);
    json j = run_mvlsim_json("adequacy c2d --json --method " + name + " --wkv 300 --x 50");
    control::ZTransfer h = control::discretize(wh, m, control::period(300), 6.0);
    double radius = control::pole_radius(h);
    EXPECT_NEAR(j["pole_radius"].get<double>(), radius, 1e-12) << name;
    EXPECT_EQ(j["stable"].get<bool>(), radius < 1) << name;
    if (radius < 1) {
      auto sp = control::sine_pair(wh, h, 300, 50);
      EXPECT_NEAR(j["delA"].get<double>(), sp.delA, 1e-12) << name;
      EXPECT_NEAR(j["dfi_deg"].get<double>(), sp.dfi_deg, 1e-9) << name;
    } else {
      EXPECT_TRUE(j["delA"].is_null()) << name;
    }
  }
  // zoh lags by about half a sampling period: dfi ~ w_c T / 2 = 360 / (2 x) degrees.
  json z = run_mvlsim_json("adequacy c2d --json --method zoh --wkv 300 --x 50");
  EXPECT_NEAR(z["dfi_deg"].get<double>(), 3.6, 0.05);
}

void expect_bad(const std::string& args, const std::string& message) {
  auto r = run_mvlsim(args);
  EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.out << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  auto j = run_mvlsim(args + " --json");
  EXPECT_EQ(j.exit_code, 1) << args;
  EXPECT_NE(j.out.find("\"status\": \"error\""), std::string::npos) << j.out;
}

TEST(CliAdequacy, BadInput) {
  std::string nonproper = temp_path("nonproper.tf"), zero = temp_path("zero.tf");
  std::ofstream(nonproper) << "c 1 2 3\nd 1 1\n";
  std::ofstream(zero) << "c 1\nd 1 2 0\n";
  expect_bad("adequacy tf --system " + nonproper, "non-proper transfer function");
  expect_bad("adequacy tf --system " + nonproper, nonproper + ":1:1: error[E008]");
  expect_bad("adequacy error --system " + zero + " --scheme trap --wkv 100",
             "zero leading coefficient d_2");
  expect_bad("adequacy km --scheme simpson", "unknown scheme 'simpson' (known: rect, trap");
  expect_bad("adequacy error --scheme milne", "unknown scheme 'milne'");
  expect_bad("adequacy error --wkv 0", "--wkv must be a positive sampling frequency");
  expect_bad("adequacy error --wkv -5", "--wkv must be a positive");
  expect_bad("adequacy c2d --wkv 0 --x 10", "--wkv must be a positive");
  expect_bad("adequacy c2d --wkv 100 --x 1.5", "--x must be at least 2");
  expect_bad("adequacy c2d --method bogus", "unknown method 'bogus'");
  expect_bad("adequacy c2d --method prewarp --x 2", "prewarp needs x > 2");
  expect_bad("adequacy km --wbar 0,1", "--wbar values must lie in (0, pi]");
  expect_bad("adequacy error --wkv 100 --w 60", "--w values must lie in (0, w_kv/2]");
  expect_bad("adequacy error --scheme rk4", "rk4 is the double-integrator scheme");
  expect_bad("adequacy tf --system /nonexistent.tf", "cannot read the system file");
  std::remove(nonproper.c_str());
  std::remove(zero.c_str());
  // A usage error (unknown option) is exit 2.
  EXPECT_EQ(run_mvlsim("adequacy km --bogus").exit_code, 2);
}

}  // namespace
}  // namespace mvl
