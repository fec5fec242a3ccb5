// The dense form of the levelized sweep (engine/iterate/dense_sweep.hpp) against the sparse one
// and against the buckets (the sweep turned off by an observer): every tact of random acyclic
// .bench circuits with flip-flops, gates of arity 1 to 6 (each fixed loop, the table loops, the
// run-time arity loop and the generic path), with tacts that change every input and tacts that
// change one, so that the adaptive form switches both ways; and circuits of mostly NOT and BUFF
// chains, for the sparse sweep's followers (levelized_run.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>
#include <optional>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "engine/compiled/eval_program.hpp"
#include "engine/iterate/dense_sweep.hpp"
#include "engine/iterate/iterator.hpp"
#include "engine/iterate/trace.hpp"
#include "engine/simulate/simulator.hpp"
#include "engine/structure/structure.hpp"
#include "support/sweep_testing.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

using test::levelized;

// Inputs i0.., gates g0.. each reading earlier gates, inputs or flip-flop outputs q0.. (so the
// combinational part is acyclic); a flip-flop latches every seventh gate. Deep circuits read mostly
// recent signals, so that their ranks hold several short runs; wide ones read any signal and are
// mostly two-input ands, so that a rank also holds groups long enough for their own loops; chained
// ones are deep and two thirds NOT or BUFF, so that chains of them hang off gates, inputs and
// flip-flops, and branch.
enum class Shape { deep, wide, chained };
std::string random_bench(std::mt19937_64& rng, int inputs, int gates, Shape shape) {
  const bool wide = shape == Shape::wide;
  static constexpr const char* kKinds[] = {"AND", "NAND", "OR", "NOR", "XOR", "XNOR"};
  std::string text;
  std::vector<std::string> signals;
  for (int i = 0; i < inputs; ++i) {
    text += "INPUT(i" + std::to_string(i) + ")\n";
    signals.push_back("i" + std::to_string(i));
  }
  const int dffs = gates / 7;
  for (int d = 0; d < dffs; ++d) signals.push_back("q" + std::to_string(d));
  for (int g = 0; g < gates; ++g) {
    const bool common = wide && rng() % 3 != 0;
    const bool follower = shape == Shape::chained && rng() % 3 != 0;
    const int arity = common ? 2 : follower ? 1 : static_cast<int>(rng() % 6) + 1;
    std::string kind = common       ? "AND"
                       : arity == 1 ? (rng() % 2 ? "NOT" : "BUFF")
                                    : kKinds[rng() % 6];
    std::string line = "g" + std::to_string(g) + " = " + kind + "(";
    for (int a = 0; a < arity; ++a) {
      // Mostly recent signals, so that the circuit is deep and its ranks hold several runs.
      const std::size_t back = std::min<std::size_t>(signals.size(), 12);
      const std::size_t k =
          wide || rng() % 3 == 0 ? rng() % signals.size() : signals.size() - 1 - rng() % back;
      line += (a ? ", " : "") + signals[k];
    }
    text += line + ")\n";
    signals.push_back("g" + std::to_string(g));
  }
  for (int d = 0; d < dffs; ++d)
    text += "q" + std::to_string(d) + " = DFF(g" + std::to_string(7 * d + 3) + ")\n";
  text += "OUTPUT(g" + std::to_string(gates - 1) + ")\n";
  return text;
}

IterationOptions with_form(SweepForm form) {
  IterationOptions o;
  o.sweep = form;
  return o;
}

// One dense sweep of every node (a first tact) from the named inputs at the bits of `bits`, input
// i at bit i: the state and the sweep's counts.
struct Swept {
  State state;
  std::uint64_t evaluations = 0, steps = 0;
};
Swept sweep_all(const Network& net, const DenseSweep& sweep, const std::vector<std::string>& inputs,
                Value bits) {
  Swept r{net.first_state()};
  for (std::size_t i = 0; i < inputs.size(); ++i)
    r.state[net.find(inputs[i])->index()] = (bits >> i) & 1;
  std::vector<std::uint32_t> changes(net.var_count(), 0);
  std::vector<Value> scratch(std::max<std::size_t>(net.max_arity(), 1));
  DenseSweep::Tact t{r.state.data(), changes.data(), true, scratch.data()};
  sweep.run(t);
  r.evaluations = t.evaluations;
  r.steps = t.steps;
  return r;
}

// Every tact of one circuit, against the buckets: state, steps, evaluations and change counts. The
// forms that defer nodes (sweep_equations.hpp) agree among themselves on the same, and with the
// buckets on the state once completed. Returns the tacts at which they evaluated fewer nodes than
// the buckets.
int expect_forms_agree(const std::string& bench, int inputs, std::mt19937_64& rng, int trial) {
  test::SilentObserver silent;
  IterationOptions observed;
  observed.observer = &silent;
  Network net = test::parse_or_fail(bench, "bench");
  Simulator buckets(net, levelized(net), observed);
  std::vector<Simulator> sweeps, deferring;
  sweeps.reserve(3);
  deferring.reserve(3);
  for (SweepForm f : {SweepForm::sparse, SweepForm::dense, SweepForm::adaptive}) {
    sweeps.emplace_back(net, levelized(net), with_form(f));
    IterationOptions defer = with_form(f);
    defer.defer_internal = true;
    deferring.emplace_back(net, levelized(net), defer);
  }
  EXPECT_TRUE(Iterator(net, levelized(net), with_form(SweepForm::dense)).sweeps());
  int fewer = 0;
  std::vector<Value> in(static_cast<std::size_t>(inputs), 0);
  for (int t = 0; t < 60; ++t) {
    // Busy tacts (every input drawn) and quiet ones (one input flipped), enough of them for the
    // adaptive form's moving average to fall below its threshold.
    if (t % 20 < 5) {
      for (Value& v : in) v = rng() % 2;
    } else {
      in[rng() % in.size()] ^= 1;
    }
    const IterationResult& want = buckets.settle(in);
    EXPECT_EQ(want.status, IterationStatus::solved);
    for (Simulator& s : sweeps) {
      const IterationResult& got = s.settle(in);
      EXPECT_EQ(got.status, IterationStatus::solved);
      EXPECT_EQ(got.state, want.state) << "trial " << trial << " tact " << t;
      EXPECT_EQ(got.steps, want.steps) << "trial " << trial << " tact " << t;
      EXPECT_EQ(got.evaluations, want.evaluations) << "trial " << trial << " tact " << t;
      EXPECT_EQ(got.changes, want.changes) << "trial " << trial << " tact " << t;
      EXPECT_TRUE(s.clock());
    }
    std::optional<IterationResult> first;
    for (Simulator& s : deferring) {
      const IterationResult& got = s.settle(in);
      EXPECT_EQ(got.status, IterationStatus::solved);
      if (!first) {
        first = got;
        fewer += got.evaluations < want.evaluations ? 1 : 0;
      }
      EXPECT_EQ(got.state, first->state) << "trial " << trial << " tact " << t;
      EXPECT_EQ(got.steps, first->steps) << "trial " << trial << " tact " << t;
      EXPECT_EQ(got.evaluations, first->evaluations) << "trial " << trial << " tact " << t;
      EXPECT_EQ(got.changes, first->changes) << "trial " << trial << " tact " << t;
      s.complete_state();
      EXPECT_EQ(s.state(), want.state) << "deferring, trial " << trial << " tact " << t;
      EXPECT_TRUE(s.clock());
    }
    EXPECT_TRUE(buckets.clock());
    if (::testing::Test::HasFailure()) return fewer;
  }
  return fewer;
}

TEST(DenseSweep, EveryFormEqualsTheBucketsAtEveryTact) {
  std::mt19937_64 rng(20261212);
  for (int trial = 0; trial < 40; ++trial) {
    const int inputs = 2 + static_cast<int>(rng() % 10);
    const Shape shape = trial % 4 == 3   ? Shape::wide
                        : trial % 4 == 1 ? Shape::chained
                                         : Shape::deep;
    const int gates = shape == Shape::wide ? 300 + static_cast<int>(rng() % 300)
                                           : 20 + static_cast<int>(rng() % 200);
    const int fewer =
        expect_forms_agree(random_bench(rng, inputs, gates, shape), inputs, rng, trial);
    if (HasFailure()) return;
    // A chained circuit's busy tacts reach some of its many followers, most of them deferred.
    if (shape == Shape::chained) {
      EXPECT_GT(fewer, 0) << "trial " << trial;
    }
  }
}

// Rank 1 holds a not, the two-input ands (16: a group long enough for the and loop; 15: not), an
// or, a nor and an xor; rank 2 a nand. Short groups of one rank share a table run unless one
// group is alone, the not padded to two arguments; each run's nodes are then computed right,
// whatever their loop.
TEST(DenseSweep, ShortGroupsShareATableRun) {
  for (const int ands : {16, 15}) {
    std::string text = "INPUT(a)\nINPUT(b)\nINPUT(c)\nOUTPUT(z)\ni = NOT(a)\n";
    static constexpr const char* kPairs[] = {"a, b", "b, c", "a, c"};
    for (int k = 0; k < ands; ++k)
      text += "g" + std::to_string(k) + " = AND(" + kPairs[k % 3] + ")\n";
    text += "o = OR(a, c)\nn = NOR(b, c)\nx = XOR(a, b)\nz = NAND(o, n)\n";
    Network net = test::parse_or_fail(text, "bench");
    const EvalProgram prog(net);
    const SweepEquations eq(net, prog, false);
    // The sweep's order: by rank, then arity, then operation.
    std::vector<std::uint32_t> nodes{net.find("i")->index()};
    for (int k = 0; k < ands; ++k) nodes.push_back(net.find("g" + std::to_string(k))->index());
    for (const char* name : {"o", "n", "x", "z"}) nodes.push_back(net.find(name)->index());
    std::vector<std::uint32_t> ranks(nodes.size(), 1);
    ranks.back() = 2;
    const DenseSweep sweep(net, prog, eq, nodes, ranks);
    // 16: 16 ands | not, or, nor, xor (table) | nand. 15: not, 15 ands, or, nor, xor | nand.
    EXPECT_EQ(sweep.runs(), ands == 16 ? 3u : 2u) << ands << " ands";
    for (Value bits = 0; bits < 8; ++bits) {
      const Value a = bits & 1, b = (bits >> 1) & 1, c = bits >> 2;
      const Swept r = sweep_all(net, sweep, {"a", "b", "c"}, bits);
      const State& state = r.state;
      EXPECT_EQ(r.evaluations, nodes.size());
      EXPECT_EQ(r.steps, 2u);
      const Value pairs[] = {a & b, b & c, a & c};
      for (int k = 0; k < ands; ++k)
        EXPECT_EQ(state[net.find("g" + std::to_string(k))->index()], pairs[k % 3]) << bits;
      const Value o = a | c, n = 1 ^ (b | c);
      EXPECT_EQ(state[net.find("i")->index()], 1 ^ a) << bits;
      EXPECT_EQ(state[net.find("o")->index()], o) << bits;
      EXPECT_EQ(state[net.find("n")->index()], n) << bits;
      EXPECT_EQ(state[net.find("x")->index()], a ^ b) << bits;
      EXPECT_EQ(state[net.find("z")->index()], 1 ^ (o & n)) << bits;
    }
  }
}

// Gates of one to four arguments in one rank (two of each arity), and a reader of two of them.
constexpr const char* kShortGroups =
    "INPUT(a)\nINPUT(b)\nINPUT(c)\nINPUT(d)\nOUTPUT(z)\n"
    "i = NOT(a)\nf = BUFF(d)\nx2 = XOR(a, b)\nn2 = NAND(b, c)\n"
    "x3 = XOR(a, b, c)\no3 = NOR(a, c, d)\na4 = AND(a, b, c, d)\ne4 = XNOR(a, b, c, d)\n"
    "z = AND(i, x3)\n";

// Short groups of one and two arguments join a rank's table run of three (or, without one, four)
// arguments, their first argument repeated; three-argument groups keep their own run beside a
// four-argument one. Every node against its truth table, for every input.
TEST(DenseSweep, ShortGroupsJoinAWiderTableRun) {
  Network net = test::parse_or_fail(kShortGroups, "bench");
  const EvalProgram prog(net);
  const SweepEquations eq(net, prog, false);
  std::vector<std::uint32_t> nodes;
  for (const char* name : {"i", "f", "x2", "n2", "x3", "o3", "a4", "e4", "z"})
    nodes.push_back(net.find(name)->index());
  std::vector<std::uint32_t> ranks(nodes.size(), 1);
  ranks.back() = 2;
  const DenseSweep sweep(net, prog, eq, nodes, ranks);
  // Rank 1: not, buff, xor2, nand2, xor3, nor3 (three arguments) | and4, xnor4. Rank 2: and.
  EXPECT_EQ(sweep.runs(), 3u);
  for (Value bits = 0; bits < 16; ++bits) {
    const Value a = bits & 1, b = (bits >> 1) & 1, c = (bits >> 2) & 1, d = bits >> 3;
    const State state = sweep_all(net, sweep, {"a", "b", "c", "d"}, bits).state;
    auto at = [&](const char* name) { return state[net.find(name)->index()]; };
    EXPECT_EQ(at("i"), 1 ^ a) << bits;
    EXPECT_EQ(at("f"), d) << bits;
    EXPECT_EQ(at("x2"), a ^ b) << bits;
    EXPECT_EQ(at("n2"), 1 ^ (b & c)) << bits;
    EXPECT_EQ(at("x3"), a ^ b ^ c) << bits;
    EXPECT_EQ(at("o3"), 1 ^ (a | c | d)) << bits;
    EXPECT_EQ(at("a4"), a & b & c & d) << bits;
    EXPECT_EQ(at("e4"), 1 ^ a ^ b ^ c ^ d) << bits;
    EXPECT_EQ(at("z"), (1 ^ a) & (a ^ b ^ c)) << bits;
  }
}

// nodes() lists the nodes as the records hold them, which the sparse sweep takes as its positions:
// each once, the ranks kept in order, a rank's short groups in the order of their host runs (one
// and two arguments in the run of three, before the three-argument gates), not as given.
TEST(DenseSweep, NodesAreInTheOrderOfTheRecords) {
  Network net = test::parse_or_fail(kShortGroups, "bench");
  const EvalProgram prog(net);
  const SweepEquations eq(net, prog, false);
  auto ids = [&](std::initializer_list<const char*> names) {
    std::vector<std::uint32_t> out;
    for (const char* name : names) out.push_back(net.find(name)->index());
    return out;
  };
  const std::vector<std::uint32_t> ranks{1, 1, 1, 1, 1, 1, 1, 1, 2};
  const DenseSweep sweep(net, prog, eq, ids({"x3", "o3", "a4", "e4", "i", "f", "x2", "n2", "z"}),
                         ranks);
  EXPECT_EQ(sweep.nodes(), ids({"i", "f", "x2", "n2", "x3", "o3", "a4", "e4", "z"}));
}

// The repeats have a budget: sixteen one-argument gates (two groups) would need 32 repeats in the
// three-argument run, so they keep a run of their own.
TEST(DenseSweep, ManyShortGroupsKeepTheirArity) {
  std::string text = "INPUT(a)\nINPUT(b)\nINPUT(c)\nOUTPUT(z)\n";
  for (int k = 0; k < 9; ++k) text += "i" + std::to_string(k) + " = NOT(a)\n";
  for (int k = 0; k < 7; ++k) text += "f" + std::to_string(k) + " = BUFF(b)\n";
  text += "x = XOR(a, b, c)\nz = AND(a, b, c)\n";
  Network net = test::parse_or_fail(text, "bench");
  const EvalProgram prog(net);
  const SweepEquations eq(net, prog, false);
  std::vector<std::uint32_t> nodes;
  nodes.reserve(18);
  for (int k = 0; k < 9; ++k) nodes.push_back(net.find("i" + std::to_string(k))->index());
  for (int k = 0; k < 7; ++k) nodes.push_back(net.find("f" + std::to_string(k))->index());
  nodes.push_back(net.find("x")->index());
  nodes.push_back(net.find("z")->index());
  const std::vector<std::uint32_t> ranks(nodes.size(), 1);
  const DenseSweep sweep(net, prog, eq, nodes, ranks);
  EXPECT_EQ(sweep.runs(), 2u);  // not, buff | xor, and
  for (Value bits = 0; bits < 8; ++bits) {
    const Value a = bits & 1, b = (bits >> 1) & 1, c = bits >> 2;
    const State state = sweep_all(net, sweep, {"a", "b", "c"}, bits).state;
    EXPECT_EQ(state[net.find("i8")->index()], 1 ^ a) << bits;
    EXPECT_EQ(state[net.find("f6")->index()], b) << bits;
    EXPECT_EQ(state[net.find("x")->index()], a ^ b ^ c) << bits;
    EXPECT_EQ(state[net.find("z")->index()], a & b & c) << bits;
  }
}

// A hand-checked tact: y = NAND(a, b), z = NOR(y, c), w = XOR(a, b, c); only c changes, so the
// dense form evaluates every node but counts (and commits) only z and w, the readers of c.
TEST(DenseSweep, CountsOnlyThePendingNodes) {
  Network net = test::parse_or_fail(
      "INPUT(a)\nINPUT(b)\nINPUT(c)\nOUTPUT(z)\nOUTPUT(w)\n"
      "y = NAND(a, b)\nz = NOR(y, c)\nw = XOR(a, b, c)\n",
      "bench");
  Simulator s(net, levelized(net), with_form(SweepForm::dense));
  const IterationResult& first = s.settle(std::vector<Value>{1, 1, 0});
  EXPECT_EQ(first.evaluations, 3u);  // the first tact evaluates everything
  EXPECT_EQ(first.state[net.find("y")->index()], 0u);
  EXPECT_EQ(first.state[net.find("z")->index()], 1u);
  EXPECT_EQ(first.state[net.find("w")->index()], 0u);
  const IterationResult& second = s.settle(std::vector<Value>{1, 1, 1});
  EXPECT_EQ(second.evaluations, 2u);
  EXPECT_EQ(second.steps, 2u);  // w (rank 1, beside y) and z (rank 2)
  EXPECT_EQ(second.state[net.find("z")->index()], 0u);
  EXPECT_EQ(second.state[net.find("w")->index()], 1u);
  EXPECT_EQ(second.changes[net.find("y")->index()], 0u);
  EXPECT_EQ(second.changes[net.find("z")->index()], 1u);
  EXPECT_EQ(second.changes[net.find("w")->index()], 1u);
  const IterationResult& third = s.settle(std::vector<Value>{1, 1, 1});
  EXPECT_EQ(third.evaluations, 0u);
  EXPECT_EQ(third.steps, 0u);
  EXPECT_EQ(third.changes[net.find("z")->index()], 0u);
}

// Iterator::run may name a node as changed; its readers must be pending although the dense form
// would overwrite the node's flag, so such a run is swept sparsely, with the same result.
TEST(DenseSweep, AChangedNodeIsHonoured) {
  Network net = test::parse_or_fail("INPUT(a)\nOUTPUT(z)\ny = NOT(a)\nz = BUFF(y)\n", "bench");
  Iterator dense(net, levelized(net), with_form(SweepForm::dense));
  State s = dense.run(net.first_state()).state;
  s[net.find("y")->index()] ^= 1;  // y now disagrees with z
  const VarId changed[] = {*net.find("y")};
  IterationResult r = dense.run(s, changed);
  EXPECT_EQ(r.evaluations, 1u);  // z only
  EXPECT_EQ(r.state[net.find("z")->index()], s[net.find("y")->index()]);
  // The dense form raised y's flag before it saw y was a node; the sparse run that took over
  // counts only what the iteration changed, also when the run before it was sparse too (and so
  // left no counts for it to clear).
  EXPECT_EQ(r.changes[net.find("y")->index()], 0u);
  EXPECT_EQ(r.changes[net.find("z")->index()], 1u);
  State again = r.state;
  again[net.find("y")->index()] ^= 1;
  r = dense.run(again, changed);
  EXPECT_EQ(r.evaluations, 1u);
  EXPECT_EQ(r.changes[net.find("y")->index()], 0u);
  EXPECT_EQ(r.changes[net.find("z")->index()], 1u);
}

// The sparse sweep's followers, by hand: n1, n2 and n3 hang off the gate g in a chain that
// branches, m off the input c. When g changes they take their values without being scanned, and
// still count as evaluations at their ranks (steps), as the buckets count them.
TEST(DenseSweep, FollowersCountAsEvaluations) {
  Network net = test::parse_or_fail(
      "INPUT(a)\nINPUT(c)\nOUTPUT(z)\nOUTPUT(w)\n"
      "g = AND(a, c)\nm = NOT(c)\nn1 = NOT(g)\nn2 = NOT(n1)\nn3 = BUFF(n1)\n"
      "z = OR(n2, c)\nw = AND(n3, a)\n",
      "bench");
  Simulator s(net, levelized(net), with_form(SweepForm::sparse));
  // Each named node's value and change count.
  using Want = std::tuple<const char*, Value, std::uint32_t>;
  auto expect = [&](const IterationResult& r, std::initializer_list<Want> want) {
    for (const auto& [name, value, count] : want) {
      EXPECT_EQ(r.state[net.find(name)->index()], value) << name;
      EXPECT_EQ(r.changes[net.find(name)->index()], count) << name;
    }
  };
  EXPECT_EQ(s.settle(std::vector<Value>{1, 0}).evaluations, 7u);
  // c rises: g and m from the scan, n1, n2, n3 as g's followers, then z and w.
  const IterationResult& second = s.settle(std::vector<Value>{1, 1});
  EXPECT_EQ(second.evaluations, 7u);
  EXPECT_EQ(second.steps, 4u);
  expect(second, {{"m", 0, 1}, {"n1", 0, 1}, {"n2", 1, 1}, {"n3", 0, 1}, {"z", 1, 1}, {"w", 0, 1}});
  // a falls: g, its followers and w (a reader of a and of n3); z, reached through n2, keeps 1.
  const IterationResult& third = s.settle(std::vector<Value>{0, 1});
  EXPECT_EQ(third.evaluations, 6u);
  EXPECT_EQ(third.steps, 4u);
  expect(third, {{"m", 0, 0}, {"n2", 0, 1}, {"n3", 1, 1}, {"z", 1, 0}, {"w", 0, 0}});
  EXPECT_EQ(s.settle(std::vector<Value>{0, 1}).evaluations, 0u);
}

}  // namespace
}  // namespace mvl
