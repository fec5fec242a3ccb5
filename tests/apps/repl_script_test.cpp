// mvlsim repl from a script and from standard input (issue 4, item 2): exact outputs on the
// paper's Figure 1 network and on the Yosys bus example, checked against independent runs of the
// batch subcommands (solve, run) and against the paper's three solutions; errors with their
// script line numbers, and the exit code they give.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_paths.hpp"

namespace mvl::test {
namespace {

class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("mvlsim-repl-script-" + std::to_string(::getpid()) + "-" + std::to_string(count_++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string write(const std::string& name, const std::string& text) const {
    std::string p = (path_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  static inline int count_ = 0;
  std::filesystem::path path_;
};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

const std::string kFig1 = example("paper/fig1.mvl");
const std::string kBus = example("yosys/bus_counters.json");
const std::string kBusStim = example("yosys/bus_counters.stim");

CommandResult script(const std::string& netlist, const std::string& text,
                     const std::string& options = "") {
  TempDir dir;
  std::string s = dir.write("s.repl", text);
  return run_mvlsim("repl " + netlist + " --script " + s + " " + options);
}

TEST(ReplScript, Fig1SetStepPrintAgreesWithSolve) {
  auto r = script(kFig1,
                  "# Figure 1 with every input at 1\n"
                  "set x9=1 x10=1 x11=1\n"
                  "trace seidel\n"
                  "step\n"
                  "print x1 x2 x3 x4 x5 x6 x7 x8\n"
                  "print\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  // The independent path: one Seidel iteration of `solve` from the same start (simple and
  // event-driven iteration oscillate from there).
  auto solve = run_mvlsim("solve " + kFig1 + " --set x9=1,x10=1,x11=1 --method seidel --json");
  ASSERT_EQ(solve.exit_code, 0) << solve.err;
  auto j = nlohmann::json::parse(solve.out);
  std::string expected = "trace: seidel\nperiod: 8 steps: {x1}{x2}{x3}{x4}{x5}{x6}{x7}{x8}\n";
  expected += "tact 0: solved in " + std::to_string(j["steps"].get<int>()) + " steps\n";
  for (int i = 1; i <= 8; ++i) {
    std::string x = "x" + std::to_string(i);
    expected += x + "=" + j["values"][x].get<std::string>() + "\n";
  }
  expected += "x7=" + j["values"]["x7"].get<std::string>() + "\n";
  expected += "x8=" + j["values"]["x8"].get<std::string>() + "\n";
  EXPECT_EQ(r.out, expected);
}

TEST(ReplScript, Fig1SolutionsAreThePapersThree) {
  auto r = script(kFig1, "set x9=1 x10=1 x11=1\nsolutions\nstep\nsolutions\n", "--method seidel");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto out = lines(r.out);
  // count, cut, 3 solutions; the tact line; count, cut, 3 solutions, one marked current.
  ASSERT_EQ(out.size(), 11u) << r.out;
  EXPECT_EQ(out[0], "count: 3");
  std::set<std::string> paper = {
      "x1=1 x2=0 x3=0 x4=1 x5=0 x6=0 x7=0 x8=0",
      "x1=1 x2=0 x3=0 x4=1 x5=1 x6=1 x7=1 x8=1",
      "x1=1 x2=0 x3=1 x4=0 x5=1 x6=1 x7=0 x8=1",
  };
  std::set<std::string> found;
  for (int i = 2; i < 5; ++i) {
    std::string prefix = "solution " + std::to_string(i - 1) + ": ";
    ASSERT_EQ(out[i].rfind(prefix, 0), 0u) << out[i];
    found.insert(out[i].substr(prefix.size()));
  }
  EXPECT_EQ(found, paper);
  EXPECT_EQ(out[6], "count: 3");
  // After the step the simulation is in exactly one of them.
  int marked = 0;
  for (int i = 8; i < 11; ++i)
    if (out[i].find(" (the current state)") != std::string::npos) ++marked;
  EXPECT_EQ(marked, 1) << r.out;
}

TEST(ReplScript, Fig1Structure) {
  auto r = script(kFig1, "scc\ncut\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto out = lines(r.out);
  ASSERT_EQ(out.size(), 2u) << r.out;
  EXPECT_EQ(out[0], "component 1: x3, x4, x5, x6");
  EXPECT_NE(out[1].find("(product 4, exact)"), std::string::npos) << out[1];
}

TEST(ReplScript, SubstepsRevealTheIterationOfSolve) {
  // Seidel: one node per step; the substeps of the tact are exactly the steps of solve.
  auto solve = run_mvlsim("solve " + kFig1 + " --set x9=1,x10=1,x11=1 --method seidel --json");
  ASSERT_EQ(solve.exit_code, 0) << solve.err;
  auto j = nlohmann::json::parse(solve.out);
  const int steps = j["steps"].get<int>();
  std::string text = "trace seidel\nset x9=1 x10=1 x11=1\n";
  for (int i = 0; i < steps; ++i) text += "substep\n";
  text += "print x1 x2 x3 x4 x5 x6 x7 x8\n";
  auto r = script(kFig1, text);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto out = lines(r.out);
  // trace + period, "tact 0: N steps recorded", N step lines, the tact line, 8 values.
  ASSERT_EQ(out.size(), 2u + 1u + steps + 1u + 8u) << r.out;
  EXPECT_EQ(out[0], "trace: seidel");
  EXPECT_EQ(out[2], "tact 0: " + std::to_string(steps) + " steps recorded");
  EXPECT_EQ(out[3], "tact 0 step 1: evaluated x1; changed x1=1");
  for (int i = 0; i < steps; ++i) {
    std::string prefix = "tact 0 step " + std::to_string(i + 1) + ": evaluated x";
    EXPECT_EQ(out[3 + i].rfind(prefix, 0), 0u) << out[3 + i];
  }
  EXPECT_EQ(out[3 + steps], "tact 0: solved in " + std::to_string(steps) + " steps");
  for (int i = 1; i <= 8; ++i) {
    std::string x = "x" + std::to_string(i);
    EXPECT_EQ(out[3 + steps + i], x + "=" + j["values"][x].get<std::string>());
  }
}

TEST(ReplScript, SubstepShowsTheIntermediateState) {
  // After the first Seidel step only x1 has its new value; x2 has not been evaluated yet.
  auto r = script(kFig1, "trace seidel\nset x9=1 x10=1 x11=1\nsubstep\nprint x1 x2\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto out = lines(r.out);
  ASSERT_GE(out.size(), 2u);
  EXPECT_EQ(out[out.size() - 2], "x1=1");
  EXPECT_EQ(out[out.size() - 1], "x2=0");
}

// The tacts of `mvlsim run` (one output string per tact), to compare the REPL with.
std::vector<std::string> batch_outputs() {
  auto run = run_mvlsim("run " + kBus + " --stimulus " + kBusStim);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  std::vector<std::string> out;
  for (const auto& l : lines(run.out)) out.push_back(l.substr(l.find(' ') + 1));
  return out;
}

TEST(ReplScript, BusCountersWatchAgreesWithRun) {
  const auto expected = batch_outputs();
  const std::size_t n = expected.size();
  ASSERT_GE(n, 7u);
  // The outputs in order, from the JSON of analyze.
  auto analyze = run_mvlsim("analyze " + kBus + " --json");
  ASSERT_EQ(analyze.exit_code, 0) << analyze.err;
  auto outputs = nlohmann::json::parse(analyze.out)["outputs"];
  std::string watch = "watch";
  for (const auto& o : outputs) watch += " " + o.get<std::string>();
  auto r = script(kBus, "load " + kBusStim + "\n" + watch + "\nrun\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto out = lines(r.out);
  ASSERT_EQ(out.size(), 2u + n + 1u) << r.out;
  EXPECT_EQ(out[0], "loaded " + kBusStim + ": " + std::to_string(n) + " tacts");
  for (std::size_t t = 0; t < n; ++t) {
    // "tact T: solved in S steps; o1=v o2=v ...": the values, concatenated, are run's string.
    const std::string& l = out[2 + t];
    ASSERT_EQ(l.rfind("tact " + std::to_string(t) + ": solved in ", 0), 0u) << l;
    std::string values = l.substr(l.find("; ") + 2), po;
    std::istringstream items(values);
    std::string item;
    while (items >> item) po += item.substr(item.rfind('=') + 1);
    EXPECT_EQ(po, expected[t]) << "tact " << t << ": " << l;
  }
  EXPECT_EQ(out[2 + n], "ran " + std::to_string(n) + " tacts (0.." + std::to_string(n - 1) + ")");
}

TEST(ReplScript, BreakpointAndRunUntilStopAtTheFirstTactThatHolds) {
  const auto expected = batch_outputs();
  auto analyze = run_mvlsim("analyze " + kBus + " --json");
  auto outputs = nlohmann::json::parse(analyze.out)["outputs"];
  const std::string first = outputs[0].get<std::string>();
  // The first tact (after tact 0) at which the first output is x, from run's strings.
  int at = -1;
  const std::string loaded =
      "loaded " + kBusStim + ": " + std::to_string(expected.size()) + " tacts";
  for (int t = 1; t < static_cast<int>(expected.size()) && at < 0; ++t)
    if (expected[t][0] == 'x') at = t;
  ASSERT_GT(at, 0) << "the example no longer has an x on its first output";
  auto r = script(kBus, "load " + kBusStim + "\nstep\nbreak " + first +
                            "=x\nbreaks\nrun\ndelete 1\nbreaks\nreset\nload " + kBusStim +
                            "\nstep\nrun until " + first + "==x\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto out = lines(r.out);
  std::vector<std::string> want = {
      loaded,
      out.size() > 1 ? out[1] : "",  // tact 0
      "breakpoint 1: " + first + "=x",
      "breakpoint 1: " + first + "=x",
      "breakpoint 1 at tact " + std::to_string(at) + ": " + first + "=x",
      at == 1 ? "ran 1 tact (1), stopped at breakpoint 1"
              : "ran " + std::to_string(at) + " tacts (1.." + std::to_string(at) +
                    "), stopped at breakpoint 1",
      "deleted breakpoint 1",
      "no breakpoints",
      "reset: tact 0 next",
      loaded,
      out.size() > 10 ? out[10] : "",
      at == 1 ? "ran 1 tact (1), " + first + "=x holds at tact 1"
              : "ran " + std::to_string(at) + " tacts (1.." + std::to_string(at) + "), " + first +
                    "=x holds at tact " + std::to_string(at),
  };
  EXPECT_EQ(out, want) << r.out;
}

TEST(ReplScript, ErrorsNameTheLineAndTheSessionGoesOn) {
  TempDir dir;
  std::string s = dir.write("bad.repl",
                            "stpe\n"
                            "set x99=1\n"
                            "set x9=7\n"
                            "set x1=0\n"
                            "print x12\n"
                            "run abc\n"
                            "\n"
                            "set x9=1 x10=1 x11=1\n"
                            "step\n"
                            "print x1\n");
  auto r = run_mvlsim("repl " + kFig1 + " --method seidel --script " + s);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "error: " + s +
                       ":1: unknown command 'stpe' (did you mean 'step'?); type help for the "
                       "list\n"
                       "error: " +
                       s +
                       ":2: unknown node 'x99' (did you mean 'x9'?)\n"
                       "error: " +
                       s +
                       ":3: '7' is not a value of domain 'bit' of 'x9' (values: 0, 1)\n"
                       "error: " +
                       s +
                       ":4: 'x1' is a node: set gives values to inputs (and registers), "
                       "nodes follow\n"
                       "error: " +
                       s +
                       ":5: unknown node 'x12' (did you mean 'x10'?)\n"
                       "error: " +
                       s +
                       ":6: usage: run [N] [until CONDITION] (run alone: the rest of the "
                       "stimulus)\n");
  auto out = lines(r.out);
  ASSERT_EQ(out.size(), 2u) << r.out;
  EXPECT_EQ(out[1], "x1=1");
}

TEST(ReplScript, StandardInputEndsCleanly) {
  auto r =
      run_mvlsim("repl " + kFig1 + " --method seidel", "set x9=0 x10=1 x11=1\nstep\nprint x1 x2\n");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  auto out = lines(r.out);
  ASSERT_EQ(out.size(), 3u) << r.out;
  EXPECT_EQ(out[1], "x1=0");
  EXPECT_EQ(out[2], "x2=1");
  auto bad = run_mvlsim("repl " + kFig1, "print x1\nfrobnicate\nquit\nfoo\n");
  EXPECT_EQ(bad.exit_code, 1);
  // quit ends the session: the second foo is not read.
  EXPECT_EQ(bad.err, "error: <stdin>:2: unknown command 'frobnicate'; type help for the list\n");
  EXPECT_EQ(bad.out, "x1=0\n");
}

TEST(ReplScript, JsonLines) {
  auto r =
      script(kFig1, "set x9=1 x10=1 x11=1\nstep\nprint x7 x8\nprnt\n", "--json --method seidel");
  EXPECT_EQ(r.exit_code, 1);
  auto out = lines(r.out);
  ASSERT_EQ(out.size(), 4u) << r.out;
  auto set = nlohmann::json::parse(out[0]);
  EXPECT_EQ(set["command"], "set");
  EXPECT_EQ(set["ok"], true);
  EXPECT_EQ(set["set"], (nlohmann::json{{"x9", "1"}, {"x10", "1"}, {"x11", "1"}}));
  auto step = nlohmann::json::parse(out[1]);
  EXPECT_EQ(step["command"], "step");
  EXPECT_EQ(step["tact"], 0);
  EXPECT_EQ(step["status"], "solved");
  auto print = nlohmann::json::parse(out[2]);
  EXPECT_EQ(print["command"], "print");
  ASSERT_TRUE(print["values"].is_object());
  EXPECT_EQ(print["values"].size(), 2u);
  auto error = nlohmann::json::parse(out[3]);
  EXPECT_EQ(error["command"], "prnt");
  EXPECT_EQ(error["ok"], false);
  EXPECT_EQ(error["line"], 4);
  EXPECT_EQ(error["error"],
            "unknown command 'prnt' (did you mean 'print'?); type help for the list");
}

TEST(ReplScript, OscillationIsReportedAndTheSessionGoesOn) {
  TempDir dir;
  std::string net = dir.write("ring.mvl", "input a\nnode x = xor(a, x)\noutput x\n");
  auto r = run_mvlsim("repl " + net + " --limit 5 --script " +
                      dir.write("s.repl", "set a=1\nstep\nset a=0\nstep\nprint x\n"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  auto out = lines(r.out);
  ASSERT_EQ(out.size(), 3u) << r.out;
  EXPECT_EQ(
      out[0].rfind("tact 0: no solution: 1 node still changing after 5 changes (limit): x", 0), 0u)
      << out[0];
  EXPECT_EQ(out[1].rfind("tact 1: solved in ", 0), 0u) << out[1];
}

TEST(ReplScript, HelpForEveryCommand) {
  auto list = script(kFig1, "help\n");
  ASSERT_EQ(list.exit_code, 0);
  std::string text;
  int commands = 0;
  for (const auto& l : lines(list.out)) {
    if (l.rfind("  ", 0) != 0) continue;
    std::istringstream words(l);
    std::string name;
    words >> name;
    text += "help " + name + "\n";
    ++commands;
  }
  EXPECT_GE(commands, 20);
  auto r = script(kFig1, text);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  auto step = script(kFig1, "help step\n");
  EXPECT_EQ(lines(step.out)[0], "usage: step");
}

TEST(ReplScript, VcdStartAndStop) {
  TempDir dir;
  std::string vcd = dir.file("fig1.vcd");
  auto r = script(kFig1,
                  "vcd start " + vcd + "\nset x9=1 x10=1 x11=1\nstep\nset x9=0\nstep\nvcd stop\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto out = lines(r.out);
  ASSERT_EQ(out.size(), 4u) << r.out;
  EXPECT_EQ(out[0], "vcd: writing " + vcd);
  EXPECT_EQ(out[3], "vcd: wrote " + vcd);
  std::ifstream in(vcd);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_NE(s.str().find("$enddefinitions"), std::string::npos);
  EXPECT_NE(s.str().find("#100"), std::string::npos) << s.str();
  auto bad = script(kFig1, "vcd start /nonexistent-dir/x.vcd\nvcd stop\n");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(lines(bad.err).size(), 2u) << bad.err;
}

// A RAM through the REPL's tact loop (the Simulator's, memories included): the write of tact 0
// reaches the words at its clock, and the read-first port shows it from tact 1 on. `print` after
// `step` shows the state after the clock, i.e. what `mvlsim run` samples in the next tact.
TEST(ReplScript, RamIsWrittenAndReadBack) {
  TempDir dir;
  dir.write("init.hex", "0x11\n0x22\n");
  const std::string net =
      dir.write("r.mvl",
                "domain a4 = word(2)\ndomain byte = word(8)\ninput addr : a4\ninput data : byte\n"
                "input we\nregister q : byte = ram[init.hex](addr, data, we)\noutput q\n");
  const std::string s = dir.write("s.repl",
                                  "set addr=1 data=0x5a we=1\nstep\nprint q\nset we=0 data=0\n"
                                  "step\nprint q\nset addr=0\nstep\nprint q\n");
  auto r = run_mvlsim("repl " + net + " --script " + s);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "tact 0: solved in 0 steps\nq=00100010\n"
            "tact 1: solved in 0 steps\nq=01011010\n"
            "tact 2: solved in 0 steps\nq=00010001\n");
  const std::string stim = dir.write("r.stim", "1 0x5a 1\n1 0 0\n0 0 0\n0 0 0\n");
  auto run = run_mvlsim("run " + net + " --stimulus " + stim);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "0 00000000\n1 00100010\n2 01011010\n3 00010001\n");
}

}  // namespace
}  // namespace mvl::test
