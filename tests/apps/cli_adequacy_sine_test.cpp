// mvlsim adequacy sine / threshold / wordlength (issue 5, items 5-7): the paper's TrapSpDr point
// (w_kv = 300, x = 50: delA 0.386, dfi 19.2 degrees) from the engine run and from H(z), a
// diverging model reported as stable: false with no numbers, the divergence threshold of
// TrapSpDr just above 210, the implicit policy stable everywhere, and bad input with exit 1.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_paths.hpp"

namespace mvl {
namespace {

using nlohmann::json;
using test::run_mvlsim;

using test::run_mvlsim_json;

const std::string kTrapSpDr =
    "adequacy sine --system wh --realization companion --scheme trap --policy seidel";

TEST(CliAdequacySine, TrapSpDrReproducesThePapersPoint) {
  const json sim = run_mvlsim_json(kTrapSpDr + " --wkv 300 --x 50 --json");
  EXPECT_EQ(sim["stable"], true);
  EXPECT_EQ(sim["method"], "simulation");
  EXPECT_NEAR(sim["delA"].get<double>(), 0.386, 0.0005);
  EXPECT_NEAR(sim["dfi_deg"].get<double>(), 19.2, 0.05);
  EXPECT_LT(sim["pole_radius"].get<double>(), 1.0);
  EXPECT_GT(sim["settling_s"].get<double>(), 0.0);

  const json ana = run_mvlsim_json(kTrapSpDr + " --wkv 300 --x 50 --analytic --json");
  EXPECT_EQ(ana["method"], "analytic");
  EXPECT_NEAR(ana["delA"].get<double>(), sim["delA"].get<double>(), 1e-6);
  EXPECT_NEAR(ana["dfi_deg"].get<double>(), sim["dfi_deg"].get<double>(), 1e-6);
}

TEST(CliAdequacySine, ADivergingModelGivesNoNumbers) {
  const json j = run_mvlsim_json(kTrapSpDr + " --wkv 200 --x 50 --json");
  EXPECT_EQ(j["stable"], false);
  EXPECT_GT(j["pole_radius"].get<double>(), 1.0);
  EXPECT_TRUE(j["delA"].is_null());
  EXPECT_TRUE(j["dfi_deg"].is_null());
}

TEST(CliAdequacySine, ThresholdsOfSeidelAndImplicit) {
  const json seidel = run_mvlsim_json(
      "adequacy threshold --system wh --realization companion --scheme trap --policy seidel "
      "--json");
  ASSERT_FALSE(seidel["wkv_min"].is_null());
  EXPECT_GT(seidel["wkv_min"].get<double>(), 210.0);
  EXPECT_LT(seidel["wkv_min"].get<double>(), 220.0);
  const json implicit = run_mvlsim_json(
      "adequacy threshold --system wh --realization cascade --scheme trap --policy implicit "
      "--json");
  EXPECT_TRUE(implicit["wkv_min"].is_null());
}

TEST(CliAdequacySine, BadInputIsExitOne) {
  for (const char* bad : {" --wkv 300 --x 1", " --wkv 0 --x 50", " --wkv -5 --x 50"}) {
    auto r = run_mvlsim(kTrapSpDr + bad);
    EXPECT_EQ(r.exit_code, 1) << bad << "\n" << r.out;
    EXPECT_FALSE(r.err.empty()) << bad;
  }
  auto policy = run_mvlsim(
      "adequacy sine --system wh --realization companion --scheme trap --policy gauss --wkv 300 "
      "--x 50");
  EXPECT_NE(policy.exit_code, 0);
  EXPECT_NE(policy.err.find("gauss"), std::string::npos) << policy.err;
}

}  // namespace
}  // namespace mvl
