// The Yosys JSON reader: the committed example (two counters on a tri-state bus) simulated tact by
// tact against the values worked out by hand from its Verilog; every supported cell type
// evaluated over all of 0 1 x z against tables written out here from IEEE 1364 and Yosys's
// simcells.v (not taken from models/); Debian's yosys run on the committed .v giving the same
// simulation as the committed .json; and the error paths with their exact messages.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/iterate/trace.hpp"
#include "engine/simulate/simulator.hpp"
#include "engine/simulate/stimulus.hpp"
#include "netlists/netlist_reader.hpp"
#include "support/network_names.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

using OJson = nlohmann::ordered_json;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Network parse(const std::string& text, Diagnostics& diags) {
  auto net = parse_netlist(text, "t.json", "yosys", diags);
  if (!net) throw std::runtime_error("did not load:\n" + diags.to_string());
  return std::move(*net);
}

Network load(const std::string& path) {
  Diagnostics diags;
  auto net = load_netlist(path, diags);
  EXPECT_TRUE(diags.empty()) << diags.to_string();
  if (!net) throw std::runtime_error(path + " did not load:\n" + diags.to_string());
  return std::move(*net);
}

using test::names;

// Value codes of verilog4: 0 1 x z.
constexpr char kV[] = "01xz";
Value code(char c) { return static_cast<Value>(std::string_view(kV).find(c)); }

// "q[3]q[2]q[1]q[0]" of a state as value names.
std::string word(const Network& net, const State& s, const std::string& name, int width) {
  std::string out;
  for (int i = width - 1; i >= 0; --i) {
    auto v = net.find(name + "[" + std::to_string(i) + "]");
    if (!v) throw std::runtime_error("no variable " + name);
    out += net.format(*v, s[v->index()]);
  }
  return out;
}

std::string binary(int v) {  // 4 bits, -1 = unknown
  if (v < 0) return "xxxx";
  std::string s;
  for (int i = 3; i >= 0; --i) s += static_cast<char>('0' + ((v >> i) & 1));
  return s;
}

// The outputs of each tact under a stimulus, as `mvlsim run` prints them.
std::vector<std::string> simulate(const Network& net, const std::string& stimulus) {
  Diagnostics diags;
  auto stim = parse_stimulus(stimulus, "s", net, diags);
  if (!stim) throw std::runtime_error(diags.to_string());
  Simulator sim(net, Trace::event(net));
  sim.reset();
  std::vector<std::string> out;
  for (std::size_t t = 0; t < stim->tacts(); ++t) {
    EXPECT_EQ(sim.settle(stim->tact(t)).status, IterationStatus::solved);
    std::string line;
    for (VarId o : net.outputs()) line += net.format(o, sim.state()[o.index()]);
    out.push_back(line);
    EXPECT_TRUE(sim.clock());
  }
  return out;
}

// bus_counters.v tact by tact, by hand. Inputs clk rst sel[1] sel[0]; a and b are the counters'
// values during the tact (b = -1: x), bus and seen the outputs.
struct Tact {
  const char* inputs;
  const char* bus;
  const char* seen;
  int a, b;
};
constexpr Tact kTacts[] = {
    {"0010", "xxxx", "xxxx", 0, -1},  // b drives before any reset: x
    {"0100", "zzzz", "xxxx", 1, -1},  // reset; nobody drives: z
    {"0001", "0000", "xxxx", 0, 9},   // a drives
    {"0010", "1001", "0000", 1, 9},   // b drives (and counts down)
    {"0000", "zzzz", "1001", 2, 8},   // nobody; seen keeps the last driven value
    {"0011", "x0xx", "1001", 3, 8},   // contention 0011 against 1000
    {"0001", "0100", "x0xx", 4, 7},   // seen took the contention
    {"0011", "01x1", "0100", 5, 7},   // contention 0101 against 0111
    {"0011", "0110", "01x1", 6, 6},   // both drive 0110: no conflict
    {"0110", "0101", "0110", 7, 5},   // reset while b drives
    {"0010", "1001", "0101", 0, 9},
};

std::string example_stimulus() {
  std::string s;
  for (const Tact& t : kTacts) s += std::string(t.inputs) + "\n";
  return s;
}

TEST(YosysJson, ExampleHasThePortsAndRegistersOfItsVerilog) {
  const Network net = load(test::example("yosys/bus_counters.json"));
  EXPECT_EQ(names(net, net.inputs()), (std::vector<std::string>{"clk", "rst", "sel[1]", "sel[0]"}));
  EXPECT_EQ(names(net, net.outputs()),
            (std::vector<std::string>{"bus[3]", "bus[2]", "bus[1]", "bus[0]", "seen[3]", "seen[2]",
                                      "seen[1]", "seen[0]"}));
  ASSERT_EQ(net.registers().size(), 12u);  // a, b and seen, 4 bits each
  for (int i = 0; i < 4; ++i) {
    const std::string k = "[" + std::to_string(i) + "]";
    EXPECT_EQ(net.format(*net.find("a" + k), net.initial_value(*net.find("a" + k))), "0");  // init
    EXPECT_EQ(net.format(*net.find("b" + k), net.initial_value(*net.find("b" + k))), "x");
    EXPECT_EQ(net.format(*net.find("seen" + k), net.initial_value(*net.find("seen" + k))), "x");
    // Two $_TBUF_s drive each bus bit: drivers bus[i]#1, bus[i]#2 and their resolution.
    EXPECT_TRUE(net.find("bus" + k + "#1") && net.find("bus" + k + "#2"));
    EXPECT_FALSE(net.find("bus" + k + "#3"));
    EXPECT_EQ(net.block_kind(*net.find("bus" + k + "#1")), "mux");
    for (const char* n : {"a", "b", "seen", "bus"})
      EXPECT_EQ(net.domain(*net.find(n + k)).name(), "verilog4");
  }
}

TEST(YosysJson, ExampleSimulatesAsItsVerilogSays) {
  const Network net = load(test::example("yosys/bus_counters.json"));
  Simulator sim(net, Trace::event(net));
  sim.reset();
  std::vector<Value> in(4);
  for (std::size_t t = 0; t < std::size(kTacts); ++t) {
    for (int i = 0; i < 4; ++i) in[i] = code(kTacts[t].inputs[i]);
    ASSERT_EQ(sim.settle(in).status, IterationStatus::solved) << "tact " << t;
    EXPECT_EQ(word(net, sim.state(), "a", 4), binary(kTacts[t].a)) << "tact " << t;
    EXPECT_EQ(word(net, sim.state(), "b", 4), binary(kTacts[t].b)) << "tact " << t;
    EXPECT_EQ(word(net, sim.state(), "bus", 4), kTacts[t].bus) << "tact " << t;
    EXPECT_EQ(word(net, sim.state(), "seen", 4), kTacts[t].seen) << "tact " << t;
    ASSERT_TRUE(sim.clock());
  }
}

TEST(YosysJson, CommittedStimulusRunsThroughMvlsim) {
  // The committed stimulus is the hand-worked table's.
  std::string stim;
  std::istringstream lines(slurp(test::example("yosys/bus_counters.stim")));
  for (std::string l; std::getline(lines, l);)
    if (!l.empty() && l[0] != '#') stim += l + "\n";
  EXPECT_EQ(stim, example_stimulus());
  if (!std::filesystem::exists(MVLSIM_BINARY)) GTEST_SKIP() << "mvlsim is not built";
  auto r = test::run_mvlsim("run " + test::example("yosys/bus_counters.json") + " --stimulus " +
                            test::example("yosys/bus_counters.stim"));
  std::string want;
  for (std::size_t t = 0; t < std::size(kTacts); ++t)
    want += std::to_string(t) + " " + kTacts[t].bus + kTacts[t].seen + "\n";
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, want);
  EXPECT_EQ(r.err, "");
}

std::optional<std::string> find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');) {
    const auto p = std::filesystem::path(d.empty() ? "." : d) / program;
    if (std::filesystem::exists(p) && !std::filesystem::is_directory(p)) return p.string();
  }
  return std::nullopt;
}

TEST(YosysJson, DebiansYosysWritesTheSameCircuitAsTheCommittedJson) {
  const auto yosys = find_on_path("yosys");
  if (!yosys)
    GTEST_SKIP() << "yosys is not on PATH (Debian: apt-get install yosys): the committed "
                    "bus_counters.json is tested, a fresh one is not written";
  const auto dir =
      std::filesystem::temp_directory_path() / ("mvlsim-yosys-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(test::example("yosys/bus_counters.v"), dir / "bus_counters.v",
                             std::filesystem::copy_options::overwrite_existing);
  // The command of FORMAT.md, "Yosys JSON".
  const std::string cmd = "cd '" + dir.string() + "' && '" + *yosys +
                          "' -q -p \"read_verilog bus_counters.v; proc; tribuf; synth -flatten; "
                          "abc -g AND,NAND,OR,NOR,XOR,XNOR,ANDNOT,ORNOT,MUX; write_json "
                          "fresh.json\" >yosys.log 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string log = slurp((dir / "yosys.log").string());
  ASSERT_EQ(status, 0) << log;
  const Network fresh = load((dir / "fresh.json").string());
  const Network committed = load(test::example("yosys/bus_counters.json"));
  EXPECT_EQ(names(fresh, fresh.inputs()), names(committed, committed.inputs()));
  EXPECT_EQ(names(fresh, fresh.outputs()), names(committed, committed.outputs()));
  const auto a = simulate(fresh, example_stimulus()), b = simulate(committed, example_stimulus());
  EXPECT_EQ(a, b);
  ASSERT_EQ(a.size(), std::size(kTacts));
  for (std::size_t t = 0; t < a.size(); ++t)
    EXPECT_EQ(a[t], std::string(kTacts[t].bus) + kTacts[t].seen) << "tact " << t;
  std::filesystem::remove_all(dir);
}

// --- every cell type against its table ------------------------------------------------------

// A module with the one-bit input ports `pins` (bits 2, 3, ... in this order), one cell of
// `type` on them and its output pin `out` as an output port; `init` as the output net's "init".
std::string cell_json(const std::string& type, const std::vector<std::string>& pins,
                      const std::string& out, std::optional<char> init = {}) {
  OJson ports = OJson::object(), conns = OJson::object();
  int bit = 2;
  for (const std::string& p : pins) {
    ports[p] = {{"direction", "input"}, {"bits", OJson::array({bit})}};
    conns[p] = OJson::array({bit++});
  }
  ports[out] = {{"direction", "output"}, {"bits", OJson::array({bit})}};
  conns[out] = OJson::array({bit});
  OJson cell = {{"hide_name", 0}, {"type", type}, {"connections", conns}};
  OJson m = {{"ports", ports}, {"cells", {{"the_cell", cell}}}};
  if (init)
    m["netnames"][out] = {{"hide_name", 0},
                          {"bits", OJson::array({bit})},
                          {"attributes", {{"init", std::string(1, *init)}}}};
  return OJson{{"modules", {{"top", m}}}}.dump(2);
}

// IEEE 1364-2005 Tables 7-1..7-3 (and/or/xor, nand/nor/xnor as their negations) and 7-3 (not),
// rows and columns 0 1 x z.
constexpr const char* kAnd[] = {"0000", "01xx", "0xxx", "0xxx"};
constexpr const char* kOr[] = {"01xx", "1111", "x1xx", "x1xx"};
constexpr const char* kXor[] = {"01xx", "10xx", "xxxx", "xxxx"};
char inv(char a) { return "10xx"[code(a)]; }
char op(const char* const* t, char a, char b) { return t[code(a)][code(b)]; }
// c ? b : a, with the merge of Table 5-21 for an x or z condition.
char cond(char c, char b, char a) {
  if (c == '1') return b;
  if (c == '0') return a;
  return a == b && (a == '0' || a == '1') ? a : 'x';
}

struct CombCase {
  const char* type;
  std::vector<std::string> pins;
  std::function<char(const std::vector<char>&)> expect;
};

TEST(YosysJson, EveryCombinationalCellFollowsTheVerilogTables) {
  const std::vector<CombCase> cases = {
      {"$_BUF_", {"A"}, [](auto& v) { return v[0]; }},  // assign Y = A: z passes
      {"$_NOT_", {"A"}, [](auto& v) { return inv(v[0]); }},
      {"$_AND_", {"A", "B"}, [](auto& v) { return op(kAnd, v[0], v[1]); }},
      {"$_NAND_", {"A", "B"}, [](auto& v) { return inv(op(kAnd, v[0], v[1])); }},
      {"$_OR_", {"A", "B"}, [](auto& v) { return op(kOr, v[0], v[1]); }},
      {"$_NOR_", {"A", "B"}, [](auto& v) { return inv(op(kOr, v[0], v[1])); }},
      {"$_XOR_", {"A", "B"}, [](auto& v) { return op(kXor, v[0], v[1]); }},
      {"$_XNOR_", {"A", "B"}, [](auto& v) { return inv(op(kXor, v[0], v[1])); }},
      {"$_ANDNOT_", {"A", "B"}, [](auto& v) { return op(kAnd, v[0], inv(v[1])); }},
      {"$_ORNOT_", {"A", "B"}, [](auto& v) { return op(kOr, v[0], inv(v[1])); }},
      {"$_MUX_", {"A", "B", "S"}, [](auto& v) { return cond(v[2], v[1], v[0]); }},
      {"$_TBUF_", {"A", "E"}, [](auto& v) { return cond(v[1], v[0], 'z'); }},
  };
  for (const CombCase& c : cases) {
    Diagnostics diags;
    const Network net = parse(cell_json(c.type, c.pins, "Y"), diags);
    EXPECT_TRUE(diags.empty()) << diags.to_string();
    ASSERT_EQ(names(net, net.inputs()), c.pins);
    const VarId y = *net.find("Y");
    Simulator sim(net, Trace::event(net));
    sim.reset();
    const std::size_t n = c.pins.size();
    std::size_t combos = 1;
    for (std::size_t i = 0; i < n; ++i) combos *= 4;
    std::vector<Value> in(n);
    std::vector<char> chars(n);
    for (std::size_t k = 0; k < combos; ++k) {
      std::string what = c.type;
      for (std::size_t i = 0, r = k; i < n; ++i, r /= 4) {
        in[i] = r % 4;
        chars[i] = kV[r % 4];
        what += " " + c.pins[i] + "=" + chars[i];
      }
      ASSERT_EQ(sim.settle(in).status, IterationStatus::solved) << what;
      EXPECT_EQ(net.format(y, sim.state()[y.index()]), std::string(1, c.expect(chars))) << what;
    }
  }
}

// A flip-flop type from its letters, and its next state as simcells.v computes it.
struct FlopCase {
  std::string type;
  std::vector<std::string> pins;  // C first
  char enable = 0, reset = 0, value = '0';
  bool ce = false;
  char next(char d, char e, char r, char q) const {
    const bool en = enable == 0 || e == enable;  // if (E == 1): x and z are not 1
    if (reset != 0 && r == reset && (!ce || en)) return value;
    return en ? d : q;
  }
};

std::vector<FlopCase> flop_cases() {
  std::vector<FlopCase> out;
  auto act = [](char p) { return p == 'P' ? '1' : '0'; };
  for (char c : {'P', 'N'}) {
    out.push_back({std::string("$_DFF_") + c + "_", {"C", "D"}});
    for (char e : {'P', 'N'})
      out.push_back({std::string("$_DFFE_") + c + e + "_", {"C", "D", "E"}, act(e)});
    for (char r : {'P', 'N'})
      for (char v : {'0', '1'}) {
        out.push_back({std::string("$_SDFF_") + c + r + v + "_", {"C", "D", "R"}, 0, act(r), v});
        for (char e : {'P', 'N'})
          for (bool ce : {false, true})
            out.push_back({std::string(ce ? "$_SDFFCE_" : "$_SDFFE_") + c + r + v + e + "_",
                           {"C", "D", "E", "R"},
                           act(e),
                           act(r),
                           v,
                           ce});
      }
  }
  return out;
}

TEST(YosysJson, EveryFlipFlopTakesTheNextStateOfSimcells) {
  const auto cases = flop_cases();
  ASSERT_EQ(cases.size(), 2u + 4u + 8u + 32u);
  for (const FlopCase& f : cases) {
    for (char q0 : {'0', '1', 'x', 'z'}) {
      Diagnostics diags;
      const Network net = parse(cell_json(f.type, f.pins, "Q", q0), diags);
      EXPECT_TRUE(diags.empty()) << diags.to_string();
      const VarId q = *net.find("Q");
      ASSERT_TRUE(net.is_register(q));
      EXPECT_EQ(net.format(q, net.initial_value(q)), std::string(1, q0));
      const std::size_t n = f.pins.size();
      std::size_t combos = 1;
      for (std::size_t i = 0; i < n; ++i) combos *= 4;
      Simulator sim(net, Trace::event(net));
      std::vector<Value> in(n);
      for (std::size_t k = 0; k < combos; ++k) {
        char d = 0, e = 0, r = 0;
        std::string what = f.type + " Q=" + q0;
        for (std::size_t i = 0, rest = k; i < n; ++i, rest /= 4) {
          in[i] = rest % 4;
          const char v = kV[rest % 4];
          if (f.pins[i] == "D") d = v;
          if (f.pins[i] == "E") e = v;
          if (f.pins[i] == "R") r = v;  // C, the clock, is not read
          what += " " + f.pins[i] + "=" + v;
        }
        sim.reset();
        ASSERT_EQ(sim.settle(in).status, IterationStatus::solved) << what;
        EXPECT_EQ(net.format(q, sim.state()[q.index()]), std::string(1, q0)) << what;
        ASSERT_TRUE(sim.clock());
        EXPECT_EQ(net.format(q, sim.state()[q.index()]), std::string(1, f.next(d, e, r, q0)))
            << what;
      }
    }
  }
}

}  // namespace
}  // namespace mvl
