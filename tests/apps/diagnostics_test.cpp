// The diagnostics of a simulation that fails (spec "The simulation algorithm", steps 3-5), in text
// and in --json: an oscillation (a ring of three inverters) names the limit, the tact, the nodes
// still changing, the cycle of the structural graph they lie on and their repeating states; a
// forbidden combination (an SR latch given S = R = 1) names the model, its inputs and its state;
// a bus contention on a strict resolution names the node, its drivers, their values and what
// each driver read.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "support/test_paths.hpp"

namespace mvl::test {
namespace {

using nlohmann::json;
using Names = std::vector<std::string>;

class FailureDiagnostics : public ::testing::Test {
 protected:
  void TearDown() override {
    for (const auto& f : files_) std::filesystem::remove(f);
  }
  std::string temp(const std::string& name, const std::string& text) {
    auto path = std::filesystem::temp_directory_path() /
                ("mvlsim-diag-" + std::to_string(::getpid()) + "-" + name);
    std::ofstream(path, std::ios::binary) << text;
    files_.push_back(path.string());
    return files_.back();
  }

 private:
  std::vector<std::string> files_;
};

// x1 -> x2 -> x3 -> x1, and y reading the ring (it oscillates too, on no cycle).
constexpr const char* kRing = R"(node x1 = not(x3)
node x2 = not(x1)
node x3 = not(x2)
node y = buf(x2)
output y
)";

TEST_F(FailureDiagnostics, RingOfThreeInvertersInRun) {
  const std::string net = temp("ring.mvl", kRing);
  auto r = run_mvlsim("run " + net + " --tacts 2 --method event --limit 5");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "error[E032]: tact 0: no solution: 4 nodes still changing after 5 changes (limit): "
            "x1, x2, x3, y\n"
            "  note: on the cycle x1 -> x2 -> x3 -> x1 of the structural graph\n"
            "  note: they cycle through 2 states: x1=1 x2=1 x3=1 y=0 -> x1=0 x2=0 x3=0 y=1 -> "
            "...\n");
  auto j = json::parse(run_mvlsim("run " + net + " --tacts 2 --method event --limit 5 --json").out);
  EXPECT_EQ(j["status"], "error");
  ASSERT_EQ(j["diagnostics"].size(), 1u);
  const json& d = j["diagnostics"][0];
  EXPECT_EQ(d["code"], "E032");
  EXPECT_EQ(d["message"],
            "tact 0: no solution: 4 nodes still changing after 5 changes (limit): x1, x2, x3, y");
  EXPECT_EQ(d["tact"], 0);
  EXPECT_EQ(d["limit"], 5);
  EXPECT_EQ(d["oscillating"].get<Names>(), (Names{"x1", "x2", "x3", "y"}));
  EXPECT_EQ(d["structural_cycle"].get<Names>(), (Names{"x1", "x2", "x3"}));
  EXPECT_EQ(d["cycle"], json::parse(R"([{"x1": "1", "x2": "1", "x3": "1", "y": "0"},
                                        {"x1": "0", "x2": "0", "x3": "0", "y": "1"}])"));
  // The keys every diagnostic has keep their places, before the new ones.
  const auto ordered = nlohmann::ordered_json::parse(
      run_mvlsim("run " + net + " --tacts 2 --method event --limit 5 --json").out);
  std::vector<std::string> keys;
  for (const auto& item : ordered["diagnostics"][0].items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (Names{"severity", "code", "message", "file", "line", "column", "notes", "tact",
                         "limit", "oscillating", "structural_cycle", "cycle"}));
}

TEST_F(FailureDiagnostics, RingWithSeidel) {
  // Seidel iteration (x1, x2, x3, y, one at a time): the states at the period starts alternate.
  const std::string net = temp("ring-seidel.mvl", kRing);
  auto j = json::parse(run_mvlsim("run " + net + " --tacts 1 --method seidel --limit 5 --json")
                           .out)["diagnostics"][0];
  EXPECT_EQ(j["structural_cycle"].get<Names>(), (Names{"x1", "x2", "x3"}));
  ASSERT_EQ(j["cycle"].size(), 2u);
  std::set<std::string> states;
  for (const auto& s : j["cycle"])
    states.insert(s["x1"].get<std::string>() + s["x2"].get<std::string>() +
                  s["x3"].get<std::string>() + s["y"].get<std::string>());
  EXPECT_EQ(states, (std::set<std::string>{"1010", "0101"}));
}

TEST_F(FailureDiagnostics, RingInSolve) {
  const std::string net = temp("ring-solve.mvl", kRing);
  auto r = run_mvlsim("solve " + net + " --method event --limit 5");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "error[E032]: no solution: 4 nodes still changing after 5 changes (limit): x1, x2, "
            "x3, y; they cycle through 2 states\n"
            "  note: on the cycle x1 -> x2 -> x3 -> x1 of the structural graph\n"
            "  note: they cycle through 2 states: x1=1 x2=1 x3=1 y=0 -> x1=0 x2=0 x3=0 y=1 -> "
            "...\n");
  EXPECT_NE(r.out.find("\nstructural cycle: x1 -> x2 -> x3 -> x1\n"), std::string::npos) << r.out;
  auto j = json::parse(run_mvlsim("solve " + net + " --method event --limit 5 --json").out);
  EXPECT_EQ(j["status"], "oscillation");
  EXPECT_EQ(j["oscillating"].get<Names>(), (Names{"x1", "x2", "x3", "y"}));
  EXPECT_EQ(j["limit"], 5);
  EXPECT_EQ(j["structural_cycle"].get<Names>(), (Names{"x1", "x2", "x3"}));
  ASSERT_EQ(j["diagnostics"].size(), 1u);
  EXPECT_EQ(j["diagnostics"][0]["code"], "E032");
  EXPECT_EQ(j["diagnostics"][0]["structural_cycle"], j["structural_cycle"]);
  EXPECT_EQ(j["diagnostics"][0]["cycle"].size(), 2u);
}

TEST_F(FailureDiagnostics, OscillationWithoutAShortCycleOfStates) {
  // With --on-oscillation x and no X in the domain the note says so, after the report.
  const std::string net = temp("ring-x.mvl", kRing);
  auto r = run_mvlsim("run " + net + " --tacts 1 --method event --limit 5 --on-oscillation x");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.substr(r.err.rfind("  note:")),
            "  note: a domain of these nodes has no X value\n");
}

TEST_F(FailureDiagnostics, SrLatchGivenSAndR) {
  const std::string net = temp("sr.mvl", "input s, r\nnode q = sr(s, r, q)\noutput q\n");
  const std::string stim = temp("sr.stim", "10\n00\n11\n");
  auto r = run_mvlsim("run " + net + " --stimulus " + stim + " --method event");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "0 1\n1 1\n");
  EXPECT_EQ(r.err, net +
                       ":2:6: error[E030]: tact 2: the block 'sr' of 'q' refuses its arguments: S "
                       "and R are both 1\n  note: arguments: s=1, r=1, q=1\n  note: state: q=1\n");
  auto j =
      json::parse(run_mvlsim("run " + net + " --stimulus " + stim + " --method event --json").out);
  const json& d = j["diagnostics"][0];
  EXPECT_EQ(d["code"], "E030");
  EXPECT_EQ(d["line"], 2);
  EXPECT_EQ(d["tact"], 2);
  EXPECT_EQ(d["node"], "q");
  EXPECT_EQ(d["block"], "sr");
  EXPECT_EQ(d["reason"], "S and R are both 1");
  EXPECT_EQ(d["inputs"], json::parse(R"({"s": "1", "r": "1", "q": "1"})"));
  EXPECT_EQ(d["state"], json::parse(R"({"q": "1"})"));
  // The same from solve.
  auto s = run_mvlsim("solve " + net + " --set s=1,r=1 --init q=1 --json");
  EXPECT_EQ(s.exit_code, 1);
  auto sj = json::parse(s.out);
  EXPECT_EQ(sj["status"], "failure");
  EXPECT_EQ(sj["diagnostics"][0]["inputs"], json::parse(R"({"s": "1", "r": "1", "q": "1"})"));
  EXPECT_EQ(sj["diagnostics"][0]["state"], json::parse(R"({"q": "1"})"));
}

// Two tri-state drivers on a strict bus: equal values stay, z gives way, 0 with 1 is a conflict.
constexpr const char* kBus = R"(domain bus3 = {0, 1, z} resolve strict
input a, b, en1, en2
node bus : bus3 = table(a, en1) { - 0 : z; 0 1 : 0; 1 1 : 1 }
node bus : bus3 = table(b, en2) { - 0 : z; 0 1 : 0; 1 1 : 1 }
output bus
)";

TEST_F(FailureDiagnostics, BusContentionOnAStrictResolution) {
  const std::string net = temp("bus.mvl", kBus);
  // a b en1 en2: a drives 0, then both drive 0, then a drives 0 and b drives 1.
  const std::string stim = temp("bus.stim", "0010\n0011\n0111\n");
  auto r = run_mvlsim("run " + net + " --stimulus " + stim + " --method event");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "0 0\n1 0\n");
  EXPECT_EQ(r.err, net +
                       ":3:6: error[E031]: tact 2: node 'bus': its drivers conflict and domain "
                       "'bus3' cannot resolve them\n"
                       "  note: drivers: bus#1=0 (table), bus#2=1 (table)\n"
                       "  note: bus#1 = table(a=0, en1=1)\n"
                       "  note: bus#2 = table(b=1, en2=1)\n");
  auto j =
      json::parse(run_mvlsim("run " + net + " --stimulus " + stim + " --method event --json").out);
  const json& d = j["diagnostics"][0];
  EXPECT_EQ(d["code"], "E031");
  EXPECT_EQ(d["tact"], 2);
  EXPECT_EQ(d["node"], "bus");
  EXPECT_EQ(d["domain"], "bus3");
  EXPECT_EQ(d["reason"], "its drivers conflict and domain 'bus3' cannot resolve them");
  EXPECT_EQ(d["drivers"], json::parse(R"([
    {"name": "bus#1", "value": "0", "block": "table", "inputs": {"a": "0", "en1": "1"}},
    {"name": "bus#2", "value": "1", "block": "table", "inputs": {"b": "1", "en2": "1"}}])"));
}

}  // namespace
}  // namespace mvl::test
