// mvlsim solve: system (10) from each of its four starts with every method, Figure 1, and a ring of
// three inverters, which has no solution and must end in 'oscillation' naming its nodes and the
// two-state cycle 000 <-> 111 of simple iteration.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "engine/value.hpp"
#include "support/test_paths.hpp"

namespace mvl::test {
namespace {

using nlohmann::json;
using Names = std::vector<std::string>;

std::string write_temp(const std::string& name, const std::string& text) {
  auto path = std::filesystem::temp_directory_path() /
              ("mvlsim-cli-solve-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(path) << text;
  return path.string();
}

const std::string kSystem10 = example("paper/system10.mvl");

TEST(CliSolve, System10FromEveryStartWithSimpleAndEvent) {
  for (const char* method : {"simple", "event"}) {
    for (const char* init : {"first", "x1=0,x2=1", "x1=1,x2=0", "x1=1 --init x2=1"}) {
      for (const char* file : {"paper/system10.mvl", "paper/system10.bench"}) {
        auto r =
            run_mvlsim("solve " + example(file) + " --json --method " + method + " --init " + init);
        ASSERT_EQ(r.exit_code, 0) << method << " " << init << ": " << r.err;
        json j = json::parse(r.out);
        EXPECT_EQ(j["status"], "solved");
        EXPECT_EQ(j["values"], json::parse(R"({"x1": "0", "x2": "1"})")) << method << " " << init;
        EXPECT_EQ(j["method"], method);
      }
    }
  }
}

TEST(CliSolve, SimpleFromFirstTakesTheChainOfTheStateGraph) {
  // 00 -> 11 -> 10 -> 01 -> 01: three changing steps and one that confirms the fixed point.
  auto simple = json::parse(run_mvlsim("solve " + kSystem10 + " --json --method simple").out);
  EXPECT_EQ(simple["steps"], 4);
  EXPECT_EQ(simple["evaluations"], 8);  // both equations on every step
  // Event-driven iteration visits the same states, and here every step has a changed argument
  // of both equations, so it evaluates just as often.
  auto event = json::parse(run_mvlsim("solve " + kSystem10 + " --json").out);
  EXPECT_EQ(event["method"], "event");
  EXPECT_EQ(event["steps"], simple["steps"]);
  EXPECT_EQ(event["values"], simple["values"]);
  EXPECT_LE(event["evaluations"].get<int>(), 8);
}

TEST(CliSolve, System10WithSeidelRankedAndAnExplicitTrace) {
  for (const char* method : {"seidel", "seidel:x2,x1", "ranked", "trace:{x1}{x2}"}) {
    auto r = run_mvlsim("solve " + kSystem10 + " --json --method " + method);
    ASSERT_EQ(r.exit_code, 0) << method << ": " << r.err;
    json j = json::parse(r.out);
    EXPECT_EQ(j["status"], "solved") << method;
    EXPECT_EQ(j["values"], json::parse(R"({"x1": "0", "x2": "1"})")) << method;
  }
  auto j = json::parse(run_mvlsim("solve " + kSystem10 + " --json --method trace:{x1}{x2}").out);
  EXPECT_EQ(j["method"], "{x1}{x2}");
}

TEST(CliSolve, Fig1ReachesOneOfItsThreeSolutions) {
  const std::set<std::string> solutions = {"10010000", "10011111", "10101101"};
  int solved = 0;
  for (const char* init : {"first", "x3=1,x4=0,x5=1,x6=1", "x3=0,x4=1,x5=1,x6=1"}) {
    auto r = run_mvlsim("solve " + example("paper/fig1.bench") +
                        " --json --set x9=1,x10=1,x11=1 --method seidel --init " + init);
    json j = json::parse(r.out);
    if (j["status"] != "solved") continue;  // Seidel need not converge (Theorem 4)
    ++solved;
    std::string x;
    for (int i = 1; i <= 8; ++i) x += j["values"]["x" + std::to_string(i)].get<std::string>();
    EXPECT_TRUE(solutions.count(x)) << init << ": " << x;
  }
  EXPECT_GE(solved, 1);
  // A start that is a solution stays where it is.
  auto j = json::parse(run_mvlsim("solve " + example("paper/fig1.mvl") +
                                  " --json --set x9=1,x10=1,x11=1 --init "
                                  "x1=1,x2=0,x3=1,x4=0,x5=1,x6=1,x7=0,x8=1")
                           .out);
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["values"], json::parse(R"({"x1":"1","x2":"0","x3":"1","x4":"0","x5":"1","x6":"1",
                                         "x7":"0","x8":"1"})"));
}

const std::string kRing = "node x1 = not(x3)\nnode x2 = not(x1)\nnode x3 = not(x2)\n";

TEST(CliSolve, RingOfThreeInvertersOscillates) {
  std::string file = write_temp("ring.mvl", kRing);
  auto r = run_mvlsim("solve " + file + " --json --limit 20");
  EXPECT_EQ(r.exit_code, 1);
  json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "oscillation");
  EXPECT_EQ(j["oscillating"].get<Names>(), (Names{"x1", "x2", "x3"}));
  EXPECT_EQ(j["limit"], 20);
  // Event-driven simple iteration from 000 alternates 000 and 111.
  ASSERT_EQ(j["cycle"].size(), 2u);
  std::set<std::string> states;
  for (const auto& s : j["cycle"])
    states.insert(s["x1"].get<std::string>() + s["x2"].get<std::string>() +
                  s["x3"].get<std::string>());
  EXPECT_EQ(states, (std::set<std::string>{"000", "111"}));
  EXPECT_EQ(
      r.err,
      "error[E032]: no solution: 3 nodes still changing after 20 changes (limit): x1, x2, x3; "
      "they cycle through 2 states\n"
      "  note: on the cycle x1 -> x2 -> x3 -> x1 of the structural graph\n"
      "  note: they cycle through 2 states: x1=0 x2=0 x3=0 -> x1=1 x2=1 x3=1 -> ...\n");
  std::filesystem::remove(file);
}

TEST(CliSolve, RingOscillatesInTextModeAndWithSeidel) {
  std::string file = write_temp("ring2.mvl", kRing);
  auto r = run_mvlsim("solve " + file + " --method seidel");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("status: oscillation\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("oscillating: x1, x2, x3\n"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("after 1000 changes (limit): x1, x2, x3"), std::string::npos) << r.err;
  std::filesystem::remove(file);
}

TEST(CliSolve, KValuedStartAndInputsByValueName) {
  // With a = lo, b = hi, en = 1 every q holds; the start decides which one.
  for (const char* q : {"lo", "mid", "hi"}) {
    auto r = run_mvlsim("solve " + example("mvl/window3.mvl") +
                        " --json --set a=lo,b=hi,en=1 --method simple --init m=" + q + ",h=" + q +
                        ",q=" + q);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    json j = json::parse(r.out);
    EXPECT_EQ(j["values"]["q"], q);
    EXPECT_EQ(j["values"]["top"], std::string(q) == "hi" ? "hi" : "lo");
  }
}

}  // namespace
}  // namespace mvl::test
