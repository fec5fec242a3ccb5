// The active structure (spec "Choice of method", point 3): Block::active_args of the tri-state
// gates and the multiplexer checked exhaustively against what the output really depends on; the
// active structure with every argument active against Structure::compute on random networks; and
// two bus segments joined by a bidirectional transceiver: the static graph has the cycle A <-> B,
// the active graph in either direction is acyclic with the ranks asserted here, the values
// propagate both ways through the Simulator's active-structure mode, and the structure is
// recomputed exactly at the tacts where the direction changes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "engine/simulate/simulator.hpp"
#include "engine/structure/active_structure.hpp"
#include "engine/structure/structure.hpp"
#include "support/random_network.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

// Every argument combination of `node`'s block: an argument said inactive must not change the
// output whatever value it takes (and the flags must be 0 or 1). Returns how many inactive
// flags were seen, so that a test can require that the block does say something.
std::size_t check_active_args_sound(const Network& net, VarId node) {
  const auto args = net.args(node);
  const Block& b = net.block(node);
  std::vector<std::uint64_t> sizes;
  for (VarId a : args) sizes.push_back(net.domain(a).size());
  std::vector<Value> v(args.size(), 0), w;
  std::vector<std::uint8_t> active(args.size());
  std::size_t inactive = 0;
  while (true) {
    b.active_args(v, active);
    const Value out = b.eval(v);
    for (std::size_t i = 0; i < v.size(); ++i) {
      EXPECT_LE(active[i], 1);
      if (active[i]) continue;
      ++inactive;
      w = v;
      for (Value x = 0; x < sizes[i]; ++x) {
        w[i] = x;
        EXPECT_EQ(b.eval(w), out) << net.name(node) << " argument " << i;
      }
    }
    std::size_t k = 0;
    while (k < v.size() && ++v[k] == sizes[k]) v[k++] = 0;
    if (k == v.size()) break;
  }
  return inactive;
}

TEST(ActiveArgs, TristateGatesAndMuxSayOnlyWhatIsTrue) {
  const Network net = test::parse_or_fail(
      "domain s2 = word4(2)\ndomain s1 = word4(1)\n"
      "input d, c : verilog4\ninput s : s2\ninput t : s1\ninput d0, d1, d2 : verilog4\n"
      "node b1 : verilog4 = bufif1(d, c)\nnode b0 : verilog4 = bufif0(d, c)\n"
      "node n1 : verilog4 = notif1(d, c)\nnode n0 : verilog4 = notif0(d, c)\n"
      "node m : verilog4 = mux(s, d0, d1, d2)\nnode m2 : verilog4 = mux(t, d0, d1)\n");
  for (const char* name : {"b1", "b0", "n1", "n0", "m", "m2"}) {
    const VarId v = *net.find(name);
    EXPECT_TRUE(net.block(v).conditional_args()) << name;
    EXPECT_GT(check_active_args_sound(net, v), 0u) << name;
  }
  // The exact flags of bufif1 (data, control) by control 0 1 x z: data active only for 1.
  const Block& b1 = net.block(*net.find("b1"));
  std::vector<std::uint8_t> active(2);
  std::vector<int> data_active;
  for (Value c = 0; c < 4; ++c) {
    b1.active_args(std::vector<Value>{1, c}, active);
    data_active.push_back(active[0]);
    EXPECT_EQ(active[1], 1);
  }
  EXPECT_EQ(data_active, (std::vector<int>{0, 1, 0, 0}));
  // mux(s, d0, d1, d2): s = 10 picks d2; s = x0 keeps d0 and d2; s = 11 is past the end (x).
  const Block& m = net.block(*net.find("m"));
  const Domain& s2 = net.domain(*net.find("s"));
  std::vector<std::uint8_t> mact(4);
  const auto flags = [&](const char* sel) {
    m.active_args(std::vector<Value>{*s2.parse(sel), 0, 1, 0}, mact);
    return std::vector<int>(mact.begin(), mact.end());
  };
  EXPECT_EQ(flags("10"), (std::vector<int>{1, 0, 0, 1}));
  EXPECT_EQ(flags("x0"), (std::vector<int>{1, 1, 0, 1}));
  EXPECT_EQ(flags("0x"), (std::vector<int>{1, 1, 1, 0}));
  EXPECT_EQ(flags("11"), (std::vector<int>{1, 0, 0, 0}));
  // An ordinary gate has unconditional arguments.
  const Network gate = test::parse_or_fail("input a, b\nnode y = and(a, b)\n");
  EXPECT_FALSE(gate.block(*gate.find("y")).conditional_args());
}

TEST(ActiveStructure, AllActiveIsTheStaticStructure) {
  std::mt19937_64 rng(11);
  for (int round = 0; round < 200; ++round) {
    test::RandomNetworkOptions opt;
    opt.require_feedback = round % 2 == 0;
    const Network net = test::random_network(rng, opt);
    const Structure st = Structure::compute(net);
    Activity act(net);
    EXPECT_TRUE(act.update(net.first_state()));
    EXPECT_FALSE(act.update(test::random_state(net, rng)));  // nothing conditional: no change
    const ActiveStructure as = ActiveStructure::compute(act);
    ASSERT_EQ(as.core(), st.core()) << test::to_native_text(net);
    EXPECT_EQ(as.cyclic_components(), st.cyclic_components());
    EXPECT_EQ(as.input_acyclic(), st.input_acyclic());
    EXPECT_EQ(as.output_acyclic(), st.output_acyclic());
    EXPECT_EQ(as.cut(), st.cut());
    EXPECT_EQ(as.cut_product(), st.cut_product());
    EXPECT_EQ(as.rank_sets(), st.rank_sets());
    EXPECT_EQ(as.rank_order(), st.rank_order());
    EXPECT_EQ(as.active_edges(), as.static_edges());
    for (std::uint32_t i = 0; i < net.var_count(); ++i) {
      EXPECT_EQ(as.part(VarId(i)), st.part(VarId(i)));
      EXPECT_EQ(as.rank(VarId(i)), st.rank(VarId(i)));
    }
  }
}

// Two bus segments A and B, each with a tri-state driver of its own (enable ea, eb), joined by a
// transceiver: A drives B through bufif1 when dir = 1, B drives A through bufif0 when dir = 0.
constexpr const char* kTransceiver =
    "input dir, ea, eb, da, db : verilog4\n"
    "node A : verilog4 = bufif1(da, ea)\n"
    "node A : verilog4 = bufif0(B, dir)\n"
    "node B : verilog4 = bufif1(db, eb)\n"
    "node B : verilog4 = bufif1(A, dir)\n"
    "output A, B\n";

struct Ids {
  VarId a1, a2, b1, b2, a, b;
  explicit Ids(const Network& net)
      : a1(*net.find("A#1")),
        a2(*net.find("A#2")),
        b1(*net.find("B#1")),
        b2(*net.find("B#2")),
        a(*net.find("A")),
        b(*net.find("B")) {}
};

template <class S>
std::vector<std::uint32_t> ranks_of(const S& s, const Ids& n) {
  return {s.rank(n.a1), s.rank(n.a2), s.rank(n.b1), s.rank(n.b2), s.rank(n.a), s.rank(n.b)};
}

TEST(ActiveStructure, TransceiverIsCyclicStaticallyAndAcyclicInEitherDirection) {
  const Network net = test::parse_or_fail(kTransceiver);
  const Ids n(net);
  const Structure st = Structure::compute(net);
  EXPECT_EQ(st.core(), (std::vector<VarId>{n.a2, n.b2, n.a, n.b}));
  ASSERT_EQ(st.cut().size(), 1u);
  EXPECT_EQ(st.cut_product(), 4u);

  Activity act(net);
  State s = net.first_state();
  const auto set = [&](Value dir) {
    s[net.find("dir")->index()] = dir;
    return act.update(s);
  };
  // dir = 1: A drives B; B -> A#2 is inactive.
  EXPECT_TRUE(set(1));
  ActiveStructure one = ActiveStructure::compute(act);
  EXPECT_TRUE(one.core().empty());
  EXPECT_TRUE(one.cut().empty());
  EXPECT_EQ(one.cut_product(), 1u);
  EXPECT_EQ(one.static_edges(), 6u);
  EXPECT_EQ(one.active_edges(), 5u);
  EXPECT_EQ(ranks_of(one, n), (std::vector<std::uint32_t>{1, 1, 1, 3, 2, 4}));
  EXPECT_EQ(one.input_acyclic().size(), 6u);
  EXPECT_FALSE(set(1));
  // dir = 0: B drives A; A -> B#2 is inactive.
  EXPECT_TRUE(set(0));
  ActiveStructure zero = ActiveStructure::compute(act);
  EXPECT_TRUE(zero.core().empty());
  EXPECT_EQ(zero.active_edges(), 5u);
  EXPECT_EQ(ranks_of(zero, n), (std::vector<std::uint32_t>{1, 3, 1, 1, 4, 2}));
  // dir = x: neither passes anything (both give x), so both edges are inactive.
  EXPECT_TRUE(set(2));
  ActiveStructure x = ActiveStructure::compute(act);
  EXPECT_EQ(x.active_edges(), 4u);
  EXPECT_EQ(ranks_of(x, n), (std::vector<std::uint32_t>{1, 1, 1, 1, 2, 2}));
}

TEST(ActiveStructure, SimulatorRecomputesExactlyWhenTheDirectionChanges) {
  const Network net = test::parse_or_fail(kTransceiver);
  const Ids n(net);
  Simulator sim(net, Trace::event(net));
  sim.set_active_structure(true);
  ASSERT_NE(sim.active_structure(), nullptr);
  // (dir, ea, eb, da, db) per tact, and the expected (A, B) in verilog4 codes (0 1 x z): with
  // nothing driving, A floats (z) and the transceiver passes z on as x; at the end both drivers
  // of B conflict (x).
  const std::vector<std::vector<Value>> rows = {{1, 1, 0, 1, 0}, {1, 1, 0, 0, 0}, {0, 0, 1, 0, 1},
                                                {0, 0, 1, 0, 0}, {0, 0, 1, 1, 1}, {1, 1, 0, 0, 0},
                                                {1, 0, 0, 0, 0}, {1, 1, 1, 1, 0}};
  const std::vector<std::pair<Value, Value>> expected = {{1, 1}, {0, 0}, {1, 1}, {0, 0},
                                                         {1, 1}, {0, 0}, {3, 2}, {1, 2}};
  for (std::size_t t = 0; t < rows.size(); ++t) {
    const IterationResult& r = sim.settle(rows[t]);
    ASSERT_EQ(r.status, IterationStatus::solved) << "tact " << t;
    EXPECT_EQ(std::make_pair(sim.state()[n.a.index()], sim.state()[n.b.index()]), expected[t])
        << "tact " << t;
    // The trace is the ranked trace of the structure of this tact's direction.
    const auto& s = sim.active_structure()->structure();
    EXPECT_EQ(ranks_of(s, n), rows[t][0] == 1 ? (std::vector<std::uint32_t>{1, 1, 1, 3, 2, 4})
                                              : (std::vector<std::uint32_t>{1, 3, 1, 1, 4, 2}))
        << "tact " << t;
    ASSERT_TRUE(sim.clock());
  }
  EXPECT_EQ(sim.active_structure()->recomputed_at(), (std::vector<std::uint64_t>{0, 2, 5}));
  EXPECT_EQ(sim.active_structure()->recomputations(), 3u);

  // The same values as the static event trace, tact by tact.
  Simulator plain(net, Trace::event(net));
  Simulator active(net, Trace::event(net));
  active.set_active_structure(true);
  std::mt19937 rng(3);
  for (int t = 0; t < 200; ++t) {
    std::vector<Value> row(5);
    for (auto& v : row) v = rng() % 4;
    const auto& p = plain.settle(row);
    const auto& a = active.settle(row);
    ASSERT_EQ(p.status, IterationStatus::solved);
    ASSERT_EQ(a.status, IterationStatus::solved);
    ASSERT_EQ(plain.state(), active.state()) << "tact " << t;
    plain.clock();
    active.clock();
  }
  // reset() starts a fresh tracker.
  active.reset();
  EXPECT_EQ(active.active_structure()->recomputations(), 0u);
}

TEST(ActiveStructure, RunCountsTheRecomputations) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string net = (dir / "mvlsim-transceiver.mvl").string();
  const std::string stim = (dir / "mvlsim-transceiver.stim").string();
  std::ofstream(net) << kTransceiver;
  std::ofstream(stim) << "# dir ea eb da db\n11010\n11000\n00101\n00100\n00111\n11000\n";
  auto r = test::run_mvlsim("run " + net + " --stimulus " + stim + " --active-structure --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["outputs"], nlohmann::json::parse(R"(["11", "00", "11", "00", "11", "00"])"));
  EXPECT_EQ(j["structure_recomputations"], 3);
  auto plain = test::run_mvlsim("run " + net + " --stimulus " + stim + " --json");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(nlohmann::json::parse(plain.out)["outputs"], j["outputs"]);
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("structure_recomputations"));
  std::filesystem::remove(net);
  std::filesystem::remove(stim);
}

}  // namespace
}  // namespace mvl
