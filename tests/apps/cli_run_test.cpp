// mvlsim run: tact simulation under a stimulus file. The text and --json output of a 3-bit
// counter (exact lines, and steps and evaluations equal to the library's Simulator), --tacts,
// --method, --passes, --checksum (the README's worked example on c17), the errors with their exit
// codes and messages (a missing stimulus file E012, bad stimulus lines E001/E010 with
// file:line:column, --tacts beyond the stimulus E023, inputs without a stimulus E020, a network
// without inputs and without --tacts E020, a bad method E022, --passes with --vcd E011), and
// oscillation under --on-oscillation stop, continue (every tact without a solution counted, also
// when nothing changed between them) and x (the X reaching the outputs in the same tact; E032 when
// the ring oscillates again from X).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/simulate/output_checksum.hpp"
#include "engine/simulate/simulator.hpp"
#include "support/bench_counter.hpp"
#include "support/test_paths.hpp"

namespace mvl::test {
namespace {

using nlohmann::json;

std::string write_temp(const std::string& name, const std::string& text) {
  auto path = std::filesystem::temp_directory_path() /
              ("mvlsim-cli-run-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

constexpr const char* kCounter = test::kBenchCounter;

// A ring of three inverters that runs only while en = 1 (a = NAND(en, c)).
constexpr const char* kGatedRing = R"(INPUT(en)
OUTPUT(a)
OUTPUT(en)
a = NAND(en, c)
b = NOT(a)
c = NOT(b)
)";

class CliRun : public ::testing::Test {
 protected:
  void SetUp() override {
    counter_ = temp("counter.bench", kCounter);
    counter_stim_ = temp("counter.stim", "1\n1\n0\n1\n1\n");
    ring_ = temp("ring.bench", kGatedRing);
    ring_stim_ = temp("ring.stim", "0\n0\n1\n0\n");
  }
  // Every file written by temp() is removed, also after a failed assertion.
  void TearDown() override {
    for (const auto& f : files_) std::filesystem::remove(f);
  }
  std::string temp(const std::string& name, const std::string& text) {
    files_.push_back(write_temp(name, text));
    return files_.back();
  }
  std::string counter_, counter_stim_, ring_, ring_stim_;

 private:
  std::vector<std::string> files_;
};

TEST_F(CliRun, TextOutputIsTheTactAndTheOutputsOfEveryTact) {
  auto r = run_mvlsim("run " + counter_ + " --stimulus " + counter_stim_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, "0 000\n1 100\n2 010\n3 010\n4 110\n");
}

TEST_F(CliRun, JsonOutputCountsLikeTheLibrary) {
  auto r =
      run_mvlsim("run " + counter_ + " --stimulus " + counter_stim_ + " --method event --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["tacts"], 5);
  EXPECT_EQ(j["outputs"], json::parse(R"(["000", "100", "010", "010", "110"])"));
  EXPECT_EQ(j["oscillations"], 0);
  EXPECT_FALSE(j.contains("checksum"));

  // The same tacts through the library.
  const Network net = parse_or_fail(kCounter, "bench");
  Simulator sim(net, Trace::event(net));
  for (Value en : {1, 1, 0, 1, 1}) {
    const Value in[] = {en};
    sim.settle(in);
    sim.clock();
  }
  EXPECT_EQ(j["steps"], sim.steps());
  EXPECT_EQ(j["evaluations"], sim.evaluations());
  EXPECT_GT(sim.evaluations(), 0u);
}

TEST_F(CliRun, TactsRunsThatManyLinesOfTheStimulus) {
  EXPECT_EQ(run_mvlsim("run " + counter_ + " --stimulus " + counter_stim_ + " --tacts 2").out,
            "0 000\n1 100\n");
  auto none = run_mvlsim("run " + counter_ + " --stimulus " + counter_stim_ + " --tacts 0 --json");
  EXPECT_EQ(none.exit_code, 0);
  EXPECT_EQ(json::parse(none.out)["outputs"], json::array());
}

// --passes K: the run K times, each from reset; what is printed and counted is one pass's (the
// counts would be K times as large if a pass went on from the previous one's state and totals).
TEST_F(CliRun, PassesRepeatTheRunFromResetAndReportOnePass) {
  const std::string base = "run " + counter_ + " --stimulus " + counter_stim_;
  EXPECT_EQ(run_mvlsim(base + " --passes 3").out, "0 000\n1 100\n2 010\n3 010\n4 110\n");
  const json one = run_mvlsim_json(base + " --json");
  const json three = run_mvlsim_json(base + " --passes 3 --json");
  EXPECT_EQ(one["passes"], 1);
  EXPECT_EQ(three["passes"], 3);
  EXPECT_EQ(three["outputs"], one["outputs"]);
  EXPECT_EQ(three["steps"], one["steps"]);
  EXPECT_EQ(three["evaluations"], one["evaluations"]);
  ASSERT_TRUE(three["sim_cpu_s"].is_number());
  EXPECT_GE(three["sim_cpu_s"].get<double>(), 0.0);
  EXPECT_EQ(run_mvlsim(base + " --passes 4 --checksum").out, run_mvlsim(base + " --checksum").out);
  // One waveform of K runs would be meaningless: a usage the run refuses, before simulating.
  const std::string vcd = temp("passes.vcd", "");
  auto r = run_mvlsim(base + " --passes 2 --vcd " + vcd);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("error[E011]: --passes repeats the run for timing and --vcd writes one run"),
            std::string::npos)
      << r.err;
}

TEST_F(CliRun, EveryMethodGivesTheSameOutputs) {
  for (const char* method :
       {"event", "simple", "seidel", "ranked", "seidel:c1,d2,c0,d1,d0", "{d0}{c0}{d1}{c1}{d2}"}) {
    auto r = run_mvlsim("run " + counter_ + " --stimulus " + counter_stim_ + " --method " +
                        std::string("'") + method + "'");
    EXPECT_EQ(r.exit_code, 0) << method << ": " << r.err;
    EXPECT_EQ(r.out, "0 000\n1 100\n2 010\n3 010\n4 110\n") << method;
  }
}

TEST_F(CliRun, ChecksumOfTheWorkedExample) {
  MVL_REQUIRE_SHARED();
  // ../shared/peers/README.md, "Checksum": c17 and the first 4 lines of gen_stim.py.
  const std::string stim = temp("c17.stim", "10111\n11001\n01111\n00110\n");
  const std::string c17 = shared_dir() + "/netlists/iscas85/c17.bench";
  auto r = run_mvlsim("run " + c17 + " --stimulus " + stim + " --checksum");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "65f5dfa29b358fa1\n");
  // The outputs of those tacts, as the README lists them.
  EXPECT_EQ(run_mvlsim("run " + c17 + " --stimulus " + stim).out, "0 10\n1 11\n2 00\n3 00\n");
  // Three tacts: the README's h after the third fold.
  EXPECT_EQ(run_mvlsim("run " + c17 + " --stimulus " + stim + " --checksum --tacts 3").out,
            "15306fc44c8196fc\n");
  json j = json::parse(run_mvlsim("run " + c17 + " --stimulus " + stim + " --checksum --json").out);
  EXPECT_EQ(j["checksum"], "65f5dfa29b358fa1");
  EXPECT_EQ(j["tacts"], 4);
  EXPECT_FALSE(j.contains("outputs"));
}

TEST_F(CliRun, ChecksumFoldsTheOutputsOfTheTextOutput) {
  auto r = run_mvlsim("run " + counter_ + " --stimulus " + counter_stim_ + " --checksum");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  OutputChecksum sum;
  for (const char* po : {"000", "100", "010", "010", "110"}) sum.add(po);
  EXPECT_EQ(r.out, sum.hex() + "\n");
}

// Runs a command that must fail with exit 1; its stderr, which must be one line with `message`,
// and the JSON error object must carry the code.
std::string expect_error(const std::string& args, const std::string& code) {
  auto r = run_mvlsim(args);
  EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.err;
  EXPECT_EQ(r.out, "") << args;
  auto js = run_mvlsim(args + " --json");
  EXPECT_EQ(js.exit_code, 1) << args;
  json j = json::parse(js.out);
  EXPECT_EQ(j["status"], "error");
  EXPECT_EQ(j["diagnostics"][0]["code"], code) << js.out;
  return r.err;
}

TEST_F(CliRun, MissingStimulusFile) {
  EXPECT_EQ(expect_error("run " + counter_ + " --stimulus /nonexistent/s.stim", "E012"),
            "/nonexistent/s.stim: error[E012]: cannot open stimulus file: No such file or "
            "directory\n");
}

TEST_F(CliRun, BadStimulusLinesWithTheirLocation) {
  const std::string stim = temp("bad.stim", "1\n0 1\n1\nx\n");
  EXPECT_EQ(expect_error("run " + counter_ + " --stimulus " + stim, "E001"),
            stim + ":2:1: error[E001]: expected 1 input value, found 2\n" + stim +
                ":4:1: error[E010]: 'x' is not a value of domain 'bit' of input 'en'\n");
  const std::string c17 =
      temp("c17like.bench", "INPUT(a)\nINPUT(b)\nINPUT(c)\nOUTPUT(y)\ny = AND(a, b, c)\n");
  const std::string stim3 = temp("bad3.stim", "101\r\n\r\n# c\r\n1021\r\n10z\r\n");
  EXPECT_EQ(expect_error("run " + c17 + " --stimulus " + stim3, "E001"),
            stim3 + ":4:1: error[E001]: expected 3 input values (one per input, or one string " +
                "of 3 characters), found 1\n" + stim3 +
                ":5:3: error[E010]: 'z' is not a value of domain 'bit' of input 'c'\n");
  json j = json::parse(run_mvlsim("run " + c17 + " --stimulus " + stim3 + " --json").out);
  EXPECT_EQ(j["diagnostics"][1]["code"], "E010");
  EXPECT_EQ(j["diagnostics"][1]["file"], stim3);
  EXPECT_EQ(j["diagnostics"][1]["line"], 5);
  EXPECT_EQ(j["diagnostics"][1]["column"], 3);
}

TEST_F(CliRun, TactsBeyondTheStimulus) {
  EXPECT_EQ(expect_error("run " + counter_ + " --stimulus " + counter_stim_ + " --tacts 6", "E023"),
            "error[E023]: --tacts 6 asks for more tacts than the stimulus has (5)\n");
}

TEST_F(CliRun, InputsNeedAStimulus) {
  EXPECT_EQ(expect_error("run " + counter_, "E020"),
            "error[E020]: the network has inputs: give their values with --stimulus FILE\n");
}

TEST_F(CliRun, NetworkWithoutInputsNeedsTacts) {
  const std::string toggle = temp("toggle.bench", "OUTPUT(q)\nq = DFF(nq)\nnq = NOT(q)\n");
  EXPECT_EQ(expect_error("run " + toggle, "E020"),
            "error[E020]: the network has no inputs: give the number of tacts with --tacts N\n");
  auto r = run_mvlsim("run " + toggle + " --tacts 4");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "0 0\n1 1\n2 0\n3 1\n");
  // A stimulus of blank lines and comments is accepted; the tacts still come from --tacts.
  const std::string empty = temp("empty.stim", "# no inputs\n\n");
  EXPECT_EQ(run_mvlsim("run " + toggle + " --stimulus " + empty + " --tacts 3").out,
            "0 0\n1 1\n2 0\n");
}

TEST_F(CliRun, BadMethod) {
  const std::string err = expect_error(
      "run " + counter_ + " --stimulus " + counter_stim_ + " --method sideways", "E022");
  EXPECT_NE(err.find("error[E022]: "), std::string::npos) << err;
}

TEST_F(CliRun, OscillationStopsTheRunAtItsTact) {
  // The ring is still while en = 0 (tacts 0 and 1) and oscillates in tact 2.
  auto r = run_mvlsim("run " + ring_ + " --stimulus " + ring_stim_);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "0 10\n1 10\n");
  EXPECT_EQ(r.err,
            "error[E032]: tact 2: no solution: 3 nodes still changing after 1000 changes "
            "(limit): a, b, c\n"
            "  note: on the cycle a -> b -> c -> a of the structural graph\n"
            "  note: they cycle through 2 states: a=1 b=1 c=0 -> a=0 b=0 c=1 -> ...\n");
  auto limited = run_mvlsim("run " + ring_ + " --stimulus " + ring_stim_ +
                            " --on-oscillation stop --limit 7 --json");
  EXPECT_EQ(limited.exit_code, 1);
  json j = json::parse(limited.out);
  EXPECT_EQ(j["status"], "error");
  EXPECT_EQ(j["diagnostics"][0]["code"], "E032");
  EXPECT_EQ(j["diagnostics"][0]["message"],
            "tact 2: no solution: 3 nodes still changing after 7 changes (limit): a, b, c");
}

TEST_F(CliRun, OscillationContinue) {
  auto r = run_mvlsim("run " + ring_ + " --stimulus " + ring_stim_ +
                      " --on-oscillation continue --limit 9 --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["tacts"], 4);
  EXPECT_EQ(j["oscillations"], 1);
  ASSERT_EQ(j["outputs"].size(), 4u);
  EXPECT_EQ(j["outputs"][0], "10");
  EXPECT_EQ(j["outputs"][1], "10");
  EXPECT_EQ(j["outputs"][3], "10");  // en = 0 again: a = 1, settled
  auto text = run_mvlsim("run " + ring_ + " --stimulus " + ring_stim_ +
                         " --on-oscillation CONTINUE --limit 9");
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_EQ(text.out.substr(0, 10), "0 10\n1 10\n");
  EXPECT_EQ(text.out.substr(text.out.size() - 5), "3 10\n");
}

TEST_F(CliRun, OscillationContinueReportsEveryTactWithoutASolution) {
  // A free-running ring: every tact oscillates, although nothing changes between tacts.
  const std::string ring = temp("free.bench", "OUTPUT(a)\na = NOT(c)\nb = NOT(a)\nc = NOT(b)\n");
  auto r = run_mvlsim("run " + ring + " --tacts 3 --on-oscillation continue --limit 5 --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["oscillations"], 3);
}

TEST_F(CliRun, OscillationToXNeedsAnXValue) {
  auto r = run_mvlsim("run " + ring_ + " --stimulus " + ring_stim_ + " --on-oscillation x");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "0 10\n1 10\n");
  EXPECT_EQ(r.err,
            "error[E032]: tact 2: no solution: 3 nodes still changing after 1000 changes "
            "(limit): a, b, c\n"
            "  note: on the cycle a -> b -> c -> a of the structural graph\n"
            "  note: they cycle through 2 states: a=1 b=1 c=0 -> a=0 b=0 c=1 -> ...\n"
            "  note: a domain of these nodes has no X value\n");
}

TEST_F(CliRun, OscillationToXInKleeneLogic) {
  // The gated ring in Kleene logic, with y = a AND e read from it: in tact 1 the ring oscillates,
  // is put at X, and the tact settles again, so that y is X too; in tact 2 e = 0 makes y 0 while
  // the ring stays X.
  const std::string net = temp("kring.mvl",
                               "input en, e : kleene3\n"
                               "node a : kleene3 = nand(en, c)\n"
                               "node b : kleene3 = not(a)\n"
                               "node c : kleene3 = not(b)\n"
                               "node y : kleene3 = and(a, e)\n"
                               "output a, b, c, y\n");
  const std::string stim = temp("kring.stim", "01\n11\n10\n");
  auto r = run_mvlsim("run " + net + " --stimulus " + stim + " --on-oscillation x --limit 10");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "0 1011\n1 XXXX\n2 XXX0\n");
  auto j = json::parse(
      run_mvlsim("run " + net + " --stimulus " + stim + " --on-oscillation x --limit 10 --json")
          .out);
  EXPECT_EQ(j["oscillations"], 1);
}

TEST_F(CliRun, OscillationToXThatStillOscillatesIsAnError) {
  // a = table(c) maps X to 1, so after a b c are put at X the ring starts again from 1 X X.
  const std::string net = temp("xring.mvl",
                               "node a : kleene3 = table(c) { 0 : 1; 1 : 0; X : 1 }\n"
                               "node b : kleene3 = not(a)\n"
                               "node c : kleene3 = not(b)\n"
                               "output a, b, c\n");
  EXPECT_EQ(expect_error("run " + net + " --tacts 2 --on-oscillation x --limit 10", "E032"),
            "error[E032]: tact 0: no solution even with the oscillating nodes at X: a, b, c still "
            "changing\n"
            "  note: on the cycle a -> b -> c -> a of the structural graph\n"
            "  note: they cycle through 2 states: a=0 b=0 c=1 -> a=1 b=1 c=0 -> ...\n");
}

}  // namespace
}  // namespace mvl::test
