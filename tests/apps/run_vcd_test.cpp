// mvlsim run --vcd: the VCD opens in a real reader (GTKWave's vcd2fst converts it to FST, fst2vcd
// back) and the round-tripped file holds, at the start of every tact, exactly the values the
// library's Simulator settles (on the Yosys bus example with its stimulus, on ISCAS c432 under
// 300 vectors of the peers' gen_stim.py, and on a k-valued network with string companions);
// --vcd-steps keeps the settled values at the end of each tact and shows steps in between; an
// unwritable --vcd path is E040 before anything is simulated.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/simulate/simulator.hpp"
#include "engine/simulate/stimulus.hpp"
#include "netlists/netlist_reader.hpp"
#include "support/test_paths.hpp"

namespace mvl::test {
namespace {

class Scratch {
 public:
  explicit Scratch(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("mvlsim-run-vcd-" + std::to_string(::getpid()) + "-" + name)) {
    std::filesystem::create_directories(path_);
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
    return file(name);
  }

 private:
  std::filesystem::path path_;
};

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A VCD file as a reader sees it: every variable by its full name (scopes below the top joined
// by '.'), and its value changes in time order.
struct Waveform {
  std::string top;
  std::map<std::string, int> width;  // by full name
  std::map<std::string, std::string> type;
  std::map<std::string, std::vector<std::pair<std::uint64_t, std::string>>> changes;
  std::set<std::uint64_t> times;

  // The value at time t: the last change at or before t ("" before the first).
  std::string at(const std::string& name, std::uint64_t t) const {
    auto it = changes.find(name);
    if (it == changes.end()) return "<no variable " + name + ">";
    std::string v;
    for (const auto& [time, value] : it->second) {
      if (time > t) break;
      v = value;
    }
    return v;
  }
};

// IEEE 1364-2005 18.2: declarations up to $enddefinitions, then #time and value changes
// (scalars "0!", vectors "b0101 !" left-extended to the width, strings "stext !").
Waveform parse_vcd(const std::string& text) {
  Waveform w;
  std::istringstream in(text);
  std::vector<std::string> scopes;
  std::map<std::string, std::string> names;  // id -> full name
  std::string tok;
  std::uint64_t now = 0;
  auto full_name = [&](const std::string& leaf) {
    std::string s;
    for (std::size_t i = 1; i < scopes.size(); ++i) s += scopes[i] + ".";
    return s + leaf;
  };
  auto change = [&](const std::string& id, std::string value) {
    auto n = names.find(id);
    if (n == names.end()) {
      ADD_FAILURE() << "value change of an undeclared identifier " << id;
      return;
    }
    if (value.size() < static_cast<std::size_t>(w.width[n->second]) &&
        w.type[n->second] != "string") {
      const char fill = value[0] == 'x' || value[0] == 'z' ? value[0] : '0';
      value = std::string(w.width[n->second] - value.size(), fill) + value;
    }
    w.changes[n->second].emplace_back(now, std::move(value));
  };
  bool definitions = true;
  while (in >> tok) {
    if (definitions) {
      if (tok == "$scope") {
        std::string kind, name;
        in >> kind >> name >> tok;
        if (scopes.empty()) w.top = name;
        scopes.push_back(name);
      } else if (tok == "$upscope") {
        in >> tok;
        scopes.pop_back();
      } else if (tok == "$var") {
        std::string type, id, ref;
        int size = 0;
        in >> type >> size >> id >> ref;
        for (std::string more; in >> more && more != "$end";) ref += more;  // "q [3]"
        names[id] = full_name(ref);
        w.width[names[id]] = size;
        w.type[names[id]] = type;
      } else if (tok == "$enddefinitions") {
        in >> tok;
        definitions = false;
      } else if (tok[0] == '$') {
        while (in >> tok && tok != "$end") {
        }
      }
      continue;
    }
    if (tok == "$dumpvars" || tok == "$end" || tok == "$dumpall" || tok == "$dumpon" ||
        tok == "$dumpoff")
      continue;
    if (tok[0] == '#') {
      now = std::stoull(tok.substr(1));
      w.times.insert(now);
    } else if (tok[0] == 'b' || tok[0] == 'B' || tok[0] == 's' || tok[0] == 'r' || tok[0] == 'R') {
      std::string id;
      in >> id;
      std::string value = tok.substr(1);
      if (tok[0] == 'b' || tok[0] == 'B')
        for (char& c : value) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      change(id, value);
    } else {
      change(tok.substr(1),
             std::string(1, static_cast<char>(std::tolower(static_cast<unsigned char>(tok[0])))));
    }
  }
  return w;
}

bool have_gtkwave_tools() { return std::system("command -v vcd2fst fst2vcd >/dev/null 2>&1") == 0; }

#define MVL_REQUIRE_VCD2FST()                                                                \
  ASSERT_TRUE(have_gtkwave_tools())                                                          \
      << "vcd2fst and fst2vcd (Debian package gtkwave) are not installed: run `make deps`, " \
         "which installs them"

// Our VCD through GTKWave's reader: VCD -> FST -> VCD.
std::string round_trip(const Scratch& dir, const std::string& vcd) {
  const std::string fst = dir.file("wave.fst"), back = dir.file("back.vcd");
  const std::string cmd = "vcd2fst '" + vcd + "' '" + fst + "' >'" + dir.file("vcd2fst.log") +
                          "' 2>&1 && fst2vcd '" + fst + "' >'" + back + "' 2>'" +
                          dir.file("fst2vcd.log") + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << read_all(dir.file("vcd2fst.log"));
  return read_all(back);
}

// The settled state of every tact, from the library (the event trace, as --method event).
std::vector<State> simulate(const Network& net, const Stimulus* stim, std::uint64_t tacts) {
  Simulator sim(net, Trace::event(net));
  std::vector<State> states;
  for (std::uint64_t t = 0; t < tacts; ++t) {
    const auto& r = sim.settle(stim ? stim->tact(t) : std::span<const Value>{});
    EXPECT_EQ(r.status, IterationStatus::solved) << "tact " << t;
    states.push_back(sim.state());
    EXPECT_TRUE(sim.clock());
  }
  return states;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The loaded network, its stimulus and its simulation.
struct Case {
  Network net;
  Stimulus stim;
  std::vector<State> states;
};

Case load_case(const std::string& netlist, const std::string& stimulus) {
  Diagnostics diags;
  auto net = load_netlist(netlist, diags);
  EXPECT_TRUE(net) << diags.to_string();
  auto stim = parse_stimulus(read_all(stimulus), stimulus, *net, diags);
  EXPECT_TRUE(stim) << diags.to_string();
  Case c{std::move(*net), std::move(*stim), {}};
  c.states = simulate(c.net, &c.stim, c.stim.tacts());
  return c;
}

// Every variable of a network of 0/1/x/z domains at every tact start of the waveform.
void expect_tact_values(const Case& c, const Waveform& w, std::uint64_t offset) {
  ASSERT_EQ(w.width.size(), c.net.var_count());
  for (std::size_t t = 0; t < c.states.size(); ++t)
    for (std::size_t i = 0; i < c.net.var_count(); ++i) {
      const VarId v(static_cast<std::uint32_t>(i));
      ASSERT_EQ(w.at(std::string(c.net.name(v)), t * 100 + offset),
                lower(c.net.format(v, c.states[t][i])))
          << c.net.name(v) << " in tact " << t;
    }
}

TEST(RunVcd, BusCountersThroughGtkwave) {
  MVL_REQUIRE_VCD2FST();
  Scratch dir("bus");
  const std::string net = example("yosys/bus_counters.json");
  const std::string stim = example("yosys/bus_counters.stim");
  const std::string vcd = dir.file("bus.vcd");
  auto run = run_mvlsim("run " + net + " --stimulus " + stim + " --method event --vcd " + vcd);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // --vcd changes nothing else.
  EXPECT_EQ(run.out, run_mvlsim("run " + net + " --stimulus " + stim + " --method event").out);
  const Case c = load_case(net, stim);
  const std::string text = read_all(vcd);
  EXPECT_NE(text.find("$scope module bus_counters $end\n"), std::string::npos);
  EXPECT_NE(text.find("$version\n\tmvlsim "), std::string::npos);
  EXPECT_NE(text.find("$var reg 1 "), std::string::npos);  // the registers
  const Waveform ours = parse_vcd(text);
  const Waveform back = parse_vcd(round_trip(dir, vcd));
  EXPECT_EQ(back.top, "bus_counters");
  expect_tact_values(c, ours, 0);
  expect_tact_values(c, back, 0);
  EXPECT_EQ(*back.times.rbegin(), c.states.size() * 100);  // the end of the last tact
}

TEST(RunVcd, StepsKeepTheSettledValuesAtTheEndOfEachTact) {
  MVL_REQUIRE_VCD2FST();
  Scratch dir("steps");
  const std::string net = example("yosys/bus_counters.json");
  const std::string stim = example("yosys/bus_counters.stim");
  const std::string vcd = dir.file("steps.vcd");
  auto run = run_mvlsim("run " + net + " --stimulus " + stim +
                        " --method event --vcd-steps --vcd-timescale 10ps --vcd " + vcd);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Case c = load_case(net, stim);
  const Waveform back = parse_vcd(round_trip(dir, vcd));
  expect_tact_values(c, back, 99);
  // The steps between the tact starts: more times than tacts, each inside its tact's 100 units.
  std::size_t inner = 0;
  for (std::uint64_t t : back.times) inner += t % 100 != 0;
  EXPECT_GT(inner, c.states.size());
  // At a tact start the inputs already have the tact's values.
  for (std::size_t t = 0; t < c.states.size(); ++t)
    for (VarId in : c.net.inputs())
      EXPECT_EQ(back.at(std::string(c.net.name(in)), t * 100),
                lower(c.net.format(in, c.states[t][in.index()])));
  EXPECT_NE(read_all(vcd).find("$timescale\n\t10ps\n$end\n"), std::string::npos);
}

TEST(RunVcd, IscasC432ThroughGtkwave) {
  MVL_REQUIRE_SHARED();
  MVL_REQUIRE_VCD2FST();
  Scratch dir("c432");
  const std::string bench = shared_dir() + "/netlists/iscas85/c432.bench";
  const std::string stim = dir.file("c432.stim");
  const std::string gen = "python3 '" + shared_dir() + "/peers/gen_stim.py' '" + bench +
                          "' -n 300 -o '" + stim + "' >/dev/null";
  ASSERT_EQ(std::system(gen.c_str()), 0) << gen;
  const std::string vcd = dir.file("c432.vcd");
  auto run = run_mvlsim("run '" + bench + "' --stimulus '" + stim +
                        "' --method event --checksum --vcd '" + vcd + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Case c = load_case(bench, stim);
  ASSERT_EQ(c.states.size(), 300u);
  const Waveform back = parse_vcd(round_trip(dir, vcd));
  EXPECT_EQ(back.top, "c432");
  expect_tact_values(c, back, 0);
}

// k-valued and word domains: the wire says 0/1/x, the string companion the exact name.
constexpr const char* kMixed = R"(domain k3 = {lo, mid, hi}
domain w = word4(4)
input a : k3
input s : std_logic
node q : k3 = succ(a)
node v : w = const[01xz]()
output q
)";

TEST(RunVcd, StringCompanionsThroughGtkwave) {
  MVL_REQUIRE_VCD2FST();
  Scratch dir("mixed");
  const std::string net = dir.write("mixed.mvl", kMixed);
  const std::string stim = dir.write("mixed.stim", "lo U\nhi 1\nmid L\nmid -\n");
  const std::string vcd = dir.file("mixed.vcd");
  auto run = run_mvlsim("run " + net + " --stimulus " + stim + " --vcd " + vcd);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "0 mid\n1 lo\n2 hi\n3 hi\n");
  const Waveform back = parse_vcd(round_trip(dir, vcd));
  const std::vector<std::string> a = {"lo", "hi", "mid", "mid"}, s = {"U", "1", "L", "-"};
  const std::vector<std::string> q = {"mid", "lo", "hi", "hi"};
  const std::vector<std::string> a_wire = {"0", "1", "x", "x"}, s_wire = {"x", "1", "0", "x"};
  const std::vector<std::string> q_wire = {"x", "0", "1", "1"};
  for (std::uint64_t t = 0; t < 4; ++t) {
    EXPECT_EQ(back.at("a", t * 100), a_wire[t]) << t;
    EXPECT_EQ(back.at("a_value", t * 100), a[t]) << t;
    EXPECT_EQ(back.at("s", t * 100), s_wire[t]) << t;
    EXPECT_EQ(back.at("s_value", t * 100), s[t]) << t;
    EXPECT_EQ(back.at("q", t * 100), q_wire[t]) << t;
    EXPECT_EQ(back.at("q_value", t * 100), q[t]) << t;
    EXPECT_EQ(back.at("v", t * 100), "01xz") << t;
  }
  EXPECT_EQ(back.type.at("a_value"), "string");
  EXPECT_EQ(back.width.at("v"), 4);
}

TEST(RunVcd, UnwritableFileIsAnErrorBeforeTheSimulation) {
  Scratch dir("unwritable");
  const std::string net = dir.write("t.mvl", "input a\nnode b = not(a)\noutput b\n");
  const std::string stim = dir.write("t.stim", "0\n1\n");
  auto r = run_mvlsim("run " + net + " --stimulus " + stim + " --vcd /nonexistent-mvlsim/x.vcd");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");  // no tact was simulated
  EXPECT_EQ(r.err,
            "/nonexistent-mvlsim/x.vcd: error[E040]: cannot write VCD file: No such file or "
            "directory\n");
  auto j =
      run_mvlsim("run " + net + " --stimulus " + stim + " --json --vcd /nonexistent-mvlsim/x.vcd");
  EXPECT_EQ(j.exit_code, 1);
  auto json = nlohmann::json::parse(j.out);
  EXPECT_EQ(json["status"], "error");
  EXPECT_EQ(json["diagnostics"][0]["code"], "E040");
  EXPECT_EQ(json["diagnostics"][0]["file"], "/nonexistent-mvlsim/x.vcd");
  auto bad = run_mvlsim("run " + net + " --stimulus " + stim + " --vcd " + dir.file("x.vcd") +
                        " --vcd-timescale 3ns");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_EQ(bad.out, "");
  EXPECT_EQ(bad.err,
            "error[E040]: bad VCD timescale '3ns': expected 1, 10 or 100 followed by s, ms, us, "
            "ns, ps or fs\n");
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.vcd")));
}

TEST(RunVcd, OscillatingTactIsInTheWaveform) {
  // The run stops at the oscillation, and the VCD shows the tact's steps up to there.
  Scratch dir("ring");
  const std::string net =
      dir.write("ring.bench", "INPUT(en)\nOUTPUT(a)\na = NAND(en, c)\nb = NOT(a)\nc = NOT(b)\n");
  const std::string stim = dir.write("ring.stim", "0\n1\n");
  const std::string vcd = dir.file("ring.vcd");
  auto r = run_mvlsim("run " + net + " --stimulus " + stim +
                      " --method event --limit 5 --vcd-steps --vcd-tact-time 50 --vcd " + vcd);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "0 1\n");
  const Waveform w = parse_vcd(read_all(vcd));
  // Tact 1 starts at 50 with en = 1 (a = 1, b = 0, c = 1 from tact 0); event-driven iteration
  // then runs round the ring one node per step: a at 51, b at 52, c at 53, a again at 54.
  EXPECT_EQ(w.at("en", 50), "1");
  EXPECT_EQ(w.at("a", 50), "1");
  EXPECT_EQ(w.at("a", 51), "0");
  EXPECT_EQ(w.at("b", 51), "0");
  EXPECT_EQ(w.at("b", 52), "1");
  EXPECT_EQ(w.at("c", 52), "1");
  EXPECT_EQ(w.at("c", 53), "0");
  EXPECT_EQ(w.at("a", 53), "0");
  EXPECT_EQ(w.at("a", 54), "1");
  EXPECT_GE(w.changes.at("a").size(), 6u);  // tact 0 and five changes at least
}

}  // namespace
}  // namespace mvl::test
