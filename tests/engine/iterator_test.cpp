// The iteration engine (spec "Iteration methods") on hand-computed examples: system (10) and the
// Figure 1 network under simple, event-driven, Seidel, explicit and ranked traces (exact state
// sequences, step, evaluation and change counts), oscillators (the change limit, Brent's cycle
// detection, the cycle and the oscillating variables), and 200 random networks on which
// event-driven iteration must visit exactly the states of simple iteration.
#include "engine/iterate/iterator.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "engine/network_builder.hpp"
#include "engine/structure/structure.hpp"
#include "support/random_network.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

constexpr const char* kSystem10 = "node x1 = xnor(x1, x2)\nnode x2 = nand(x1, x2)\n";

// Figure 1 of the spec, x5 = NOT(x4 AND NOT x6) through nx6 = NOT x6. Node order x1..x8, nx6.
constexpr const char* kFig1 = R"(
input x9, x10, x11
node x1 = and(x9, x10)
node x2 = not(x1)
node x3 = nand(x4, x11)
node x4 = nand(x1, x3, x5)
node x5 = nand(x4, nx6)
node x6 = or(x2, x5)
node x7 = xnor(x4, x6)
node x8 = xor(x2, x5)
node nx6 = not(x6)
)";

constexpr const char* kRing3 = "node x1 = not(x3)\nnode x2 = not(x1)\nnode x3 = not(x2)\n";
// x1 = NOT x2, x2 = x1: a cycle of 4 states under simple iteration, 2 period states under Seidel.
constexpr const char* kOscillator2 = "node x1 = not(x2)\nnode x2 = buf(x1)\n";

// The node values in node order, one character each: "1001".
std::string bits(const Network& net, std::span<const Value> state) {
  std::string s;
  for (VarId v : net.nodes()) s += net.format(v, state[v.index()]);
  return s;
}

// Nodes from `node_bits` (node order), inputs from `input_bits` (input order).
State state_of(const Network& net, std::string_view node_bits, std::string_view input_bits = "") {
  State s = net.first_state();
  EXPECT_EQ(node_bits.size(), net.nodes().size());
  EXPECT_EQ(input_bits.size(), net.inputs().size());
  for (std::size_t i = 0; i < node_bits.size(); ++i)
    s[net.nodes()[i].index()] = static_cast<Value>(node_bits[i] - '0');
  for (std::size_t i = 0; i < input_bits.size(); ++i)
    s[net.inputs()[i].index()] = static_cast<Value>(input_bits[i] - '0');
  return s;
}

std::string names(const Network& net, std::span<const VarId> vars) {
  std::string s;
  for (VarId v : vars) s.append(s.empty() ? "" : ",").append(net.name(v));
  return s;
}

class Recorder final : public StepObserver {
 public:
  explicit Recorder(const Network& net) : net_(net) {}
  void on_step(std::uint64_t step, std::span<const VarId> evaluated, std::span<const VarId> changed,
               std::span<const Value> state) override {
    EXPECT_EQ(step, states.size() + 1);
    states.push_back(bits(net_, state));
    evaluated_sets.push_back(names(net_, evaluated));
    changed_sets.push_back(names(net_, changed));
    if (!changed.empty()) changing.emplace_back(state.begin(), state.end());
  }
  std::vector<std::string> states, evaluated_sets, changed_sets;
  std::vector<State> changing;  // full states after the steps that changed something

 private:
  const Network& net_;
};

IterationResult run(const Network& net, Trace trace, const State& start, Recorder* rec = nullptr,
                    std::uint32_t limit = 1000, std::uint32_t max_cycle = 64) {
  IterationOptions options;
  options.change_limit = limit;
  options.max_cycle = max_cycle;
  options.observer = rec;
  return Iterator(net, std::move(trace), options).run(start);
}

std::vector<std::uint32_t> node_changes(const Network& net, const IterationResult& r) {
  std::vector<std::uint32_t> c;
  for (VarId v : net.nodes()) c.push_back(r.changes[v.index()]);
  return c;
}

using Strings = std::vector<std::string>;
using Counts = std::vector<std::uint32_t>;

TEST(Iterator, System10SimpleIterationFromEveryStart) {
  Network net = test::parse_or_fail(kSystem10);
  struct Expect {
    const char* start;
    Strings states;
    std::uint64_t steps, evaluations;
    Counts changes;
  };
  for (const Expect& e : {
           Expect{"00", {"11", "10", "01", "01"}, 4, 8, {2, 3}},
           Expect{"11", {"10", "01", "01"}, 3, 6, {1, 2}},
           Expect{"10", {"01", "01"}, 2, 4, {1, 1}},
           Expect{"01", {"01"}, 1, 2, {0, 0}},
       }) {
    SCOPED_TRACE(e.start);
    for (Trace trace : {Trace::simple(net), Trace::event(net)}) {
      SCOPED_TRACE(trace.describe(net));
      Recorder rec(net);
      auto r = run(net, trace, state_of(net, e.start), &rec);
      EXPECT_EQ(r.status, IterationStatus::solved);
      EXPECT_EQ(bits(net, r.state), "01");
      EXPECT_EQ(rec.states, e.states);
      // Every step of both evaluates both equations (each reads both variables), so the event
      // trace saves nothing here.
      EXPECT_EQ(r.steps, e.steps);
      EXPECT_EQ(r.evaluations, e.evaluations);
      EXPECT_EQ(node_changes(net, r), e.changes);
      EXPECT_TRUE(r.oscillating.empty());
      EXPECT_TRUE(r.cycle.empty());
      EXPECT_EQ(rec.evaluated_sets, Strings(e.steps, "x1,x2"));
    }
  }
}

TEST(Iterator, System10Seidel) {
  Network net = test::parse_or_fail(kSystem10);
  // x1 = xnor(0,0) = 1; x2 = nand(1,0) = 1; x1 = xnor(1,1) = 1 (same); x2 = nand(1,1) = 0;
  // x1 = xnor(1,0) = 0; x2 = nand(0,0) = 1; then x1 and x2 both keep their values: solved.
  const Strings states = {"10", "11", "11", "10", "00", "01", "01", "01"};
  Diagnostics diags;
  auto explicit_trace = Trace::parse("{x1}{x2}", net, nullptr, diags);
  ASSERT_TRUE(explicit_trace.has_value()) << diags.to_string();
  for (Trace trace : {Trace::seidel(net), *explicit_trace}) {
    SCOPED_TRACE(trace.describe(net));
    Recorder rec(net);
    auto r = run(net, trace, state_of(net, "00"), &rec);
    EXPECT_EQ(r.status, IterationStatus::solved);
    EXPECT_EQ(rec.states, states);
    EXPECT_EQ(rec.evaluated_sets, (Strings{"x1", "x2", "x1", "x2", "x1", "x2", "x1", "x2"}));
    EXPECT_EQ(rec.changed_sets, (Strings{"x1", "x2", "", "x2", "x1", "x2", "", ""}));
    EXPECT_EQ(r.steps, 8u);
    EXPECT_EQ(r.evaluations, 8u);
    EXPECT_EQ(node_changes(net, r), (Counts{2, 3}));
    EXPECT_EQ(bits(net, r.state), "01");
  }
}

TEST(Iterator, AnExplicitTraceOfSingletonsIsSeidel) {
  Network net = test::parse_or_fail(kFig1);
  Diagnostics diags;
  auto steps = Trace::parse("{x1}{x2}{x3}{x4}{x5}{x6}{x7}{x8}{nx6}", net, nullptr, diags);
  ASSERT_TRUE(steps.has_value()) << diags.to_string();
  auto reversed = Trace::parse("trace:{nx6}{x8}{x7}{x6}{x5}{x4}{x3}{x2}{x1}", net, nullptr, diags);
  auto seidel_reversed = Trace::parse("seidel:nx6,x8,x7,x6,x5,x4,x3,x2,x1", net, nullptr, diags);
  ASSERT_TRUE(reversed && seidel_reversed) << diags.to_string();
  for (std::uint32_t code = 0; code < 512; code += 7) {
    State start = state_of(net, "000000000", "111");
    for (std::size_t i = 0; i < 9; ++i) start[net.nodes()[i].index()] = code >> i & 1;
    for (auto [a, b] :
         {std::pair{Trace::seidel(net), *steps}, std::pair{*seidel_reversed, *reversed}}) {
      Recorder ra(net), rb(net);
      auto x = run(net, a, start, &ra, 20), y = run(net, b, start, &rb, 20);
      EXPECT_EQ(ra.states, rb.states);
      EXPECT_EQ(x.status, y.status);
      EXPECT_EQ(x.state, y.state);
      EXPECT_EQ(x.evaluations, y.evaluations);
      EXPECT_EQ(x.changes, y.changes);
      EXPECT_EQ(x.cycle, y.cycle);
    }
  }
}

// The three solutions of the spec, x1..x8 (and nx6 = NOT x6).
const std::set<std::string> kFig1Solutions = {"100100001", "100111110", "101011010"};

TEST(Iterator, Fig1SimpleIterationOscillatesFromTheFirstState) {
  // From all 0 (inputs 1), by hand: x3 = NOT x4 and x4 = NOT(x3) once x1 = x5 = 1, and Jacobi
  // iteration of two crossed inverters swaps 00 and 11 forever; x7 = XNOR(x4, x6) follows.
  Network net = test::parse_or_fail(kFig1);
  const State start = state_of(net, "000000000", "111");
  const Strings first = {"111110101", "100001001", "101110000", "100011011",
                         "101111010", "100011110", "101111010"};
  for (Trace trace : {Trace::simple(net), Trace::event(net)}) {
    SCOPED_TRACE(trace.describe(net));
    Recorder rec(net);
    auto r = run(net, trace, start, &rec);
    ASSERT_GE(rec.states.size(), first.size());
    EXPECT_EQ(Strings(rec.states.begin(), rec.states.begin() + 7), first);
    EXPECT_EQ(r.status, IterationStatus::oscillation);
    // x3 changes on every step and passes the limit of 1000 on step 1001 (state s5); Brent's
    // tortoise waits there, then at 1002; the hare meets it at 1004: lambda = 2; one more trip.
    EXPECT_EQ(r.steps, 1006u);
    EXPECT_EQ(r.evaluations, trace.dynamic() ? 4039u : 9054u);
    EXPECT_EQ(node_changes(net, r), (Counts{1, 2, 1006, 1006, 3, 3, 1003, 1, 4}));
    EXPECT_EQ(names(net, r.oscillating), "x3,x4,x7");
    ASSERT_EQ(r.cycle.size(), 2u);
    EXPECT_EQ(bits(net, r.cycle[0]), "100011110");
    EXPECT_EQ(bits(net, r.cycle[1]), "101111010");
    EXPECT_EQ(bits(net, r.state), "100011110");
    for (VarId v : net.inputs()) EXPECT_EQ(r.state[v.index()], 1u);
  }
}

TEST(Iterator, Fig1SeidelReachesTheSecondSolution) {
  Network net = test::parse_or_fail(kFig1);
  Recorder rec(net);
  auto r = run(net, Trace::seidel(net), state_of(net, "000000000", "111"), &rec);
  EXPECT_EQ(r.status, IterationStatus::solved);
  // Period 1: x1 = 1, x3 = NOT(0) = 1, x4 = NOT(1 AND 1 AND 0) = 1, x5 = 1, x6 = 1, x7 = 1,
  // x8 = 1; period 2: only x3 = NOT x4 = 0 changes (step 12); nothing changes in the 9 steps that
  // follow: solved after 21 steps in (1,0,0,1,1,1,1,1).
  ASSERT_EQ(rec.states.size(), 21u);
  EXPECT_EQ(rec.states[8], "101111110");
  EXPECT_EQ(rec.changed_sets[11], "x3");
  EXPECT_EQ(r.steps, 21u);
  EXPECT_EQ(r.evaluations, 21u);
  EXPECT_EQ(bits(net, r.state), "100111110");
  EXPECT_EQ(node_changes(net, r), (Counts{1, 0, 2, 1, 1, 1, 1, 1, 0}));
  EXPECT_TRUE(kFig1Solutions.count(bits(net, r.state)));
  EXPECT_TRUE(test::satisfies_every_equation(net, r.state));
}

TEST(Iterator, Fig1EventIterationSavesEvaluations) {
  Network net = test::parse_or_fail(kFig1);
  // x9 = 0: x1 = 0 breaks the x3/x4 loop. By hand, simple iteration from all 0 changes
  // {x2,x3,x4,x5,x7,nx6}, {x3,x5,x6,x7}, {x7,x8,nx6}, {x5}, {x8}, then nothing.
  const State start = state_of(net, "000000000", "011");
  const Strings states = {"011110101", "010101001", "010101110", "010111110", "010111100"};
  Recorder simple_rec(net), event_rec(net);
  auto simple = run(net, Trace::simple(net), start, &simple_rec);
  auto event = run(net, Trace::event(net), start, &event_rec);
  Strings simple_states = states;
  simple_states.push_back(states.back());
  EXPECT_EQ(simple_rec.states, simple_states);
  EXPECT_EQ(simple.steps, 6u);
  EXPECT_EQ(simple.evaluations, 54u);
  // The event trace recomputes the fanouts of what changed, and stops once x8, read by nothing,
  // was the last change: 9 + 6 + 5 + 1 + 3 evaluations.
  EXPECT_EQ(event_rec.states, states);
  EXPECT_EQ(event_rec.evaluated_sets, (Strings{"x1,x2,x3,x4,x5,x6,x7,x8,nx6", "x3,x4,x5,x6,x7,x8",
                                               "x4,x6,x7,x8,nx6", "x5", "x4,x6,x8"}));
  EXPECT_EQ(event_rec.changed_sets,
            (Strings{"x2,x3,x4,x5,x7,nx6", "x3,x5,x6,x7", "x7,x8,nx6", "x5", "x8"}));
  EXPECT_EQ(event.steps, 5u);
  EXPECT_EQ(event.evaluations, 24u);
  for (const auto* r : {&simple, &event}) {
    EXPECT_EQ(r->status, IterationStatus::solved);
    EXPECT_EQ(bits(net, r->state), "010111100");
    EXPECT_EQ(node_changes(net, *r), (Counts{0, 1, 2, 1, 3, 1, 3, 2, 2}));
    EXPECT_TRUE(test::satisfies_every_equation(net, r->state));
  }

  // A solution with a wrong output x8: simple needs a second step to see nothing change, the
  // event trace stops at once because x8 has no fanout.
  const State almost = state_of(net, "100100011", "111");
  auto s2 = run(net, Trace::simple(net), almost), e2 = run(net, Trace::event(net), almost);
  EXPECT_EQ(s2.steps, 2u);
  EXPECT_EQ(s2.evaluations, 18u);
  EXPECT_EQ(e2.steps, 1u);
  EXPECT_EQ(e2.evaluations, 9u);
  EXPECT_EQ(bits(net, s2.state), "100100001");
  EXPECT_EQ(bits(net, e2.state), "100100001");
}

TEST(Iterator, Fig1EverySolvedRunEndsInOneOfTheThreeSolutions) {
  Network net = test::parse_or_fail(kFig1);
  Structure structure = Structure::compute(net);
  Diagnostics diags;
  std::vector<Trace> traces = {
      Trace::simple(net), Trace::event(net), Trace::seidel(net), Trace::ranked(structure),
      *Trace::parse("{x1,x2}{x3,x4}{x5,x6,nx6}{x7,x8}", net, nullptr, diags)};
  std::set<std::string> reached;
  int oscillations = 0;
  for (std::uint32_t code = 0; code < 512; ++code) {
    State start = state_of(net, "000000000", "111");
    for (std::size_t i = 0; i < 9; ++i) start[net.nodes()[i].index()] = code >> i & 1;
    for (const Trace& trace : traces) {
      auto r = run(net, trace, start, nullptr, 30);
      if (r.status == IterationStatus::solved) {
        EXPECT_TRUE(kFig1Solutions.count(bits(net, r.state))) << bits(net, r.state);
        EXPECT_TRUE(test::satisfies_every_equation(net, r.state));
        reached.insert(bits(net, r.state));
      } else {
        ++oscillations;
        EXPECT_FALSE(r.oscillating.empty());
      }
    }
  }
  EXPECT_EQ(reached, kFig1Solutions);  // every solution is reached from some start
  EXPECT_GT(oscillations, 0);
}

TEST(Iterator, RingOfThreeInvertersOscillates) {
  Network net = test::parse_or_fail(kRing3);
  for (Trace trace : {Trace::simple(net), Trace::event(net)}) {
    SCOPED_TRACE(trace.describe(net));
    Recorder rec(net);
    // Every step flips all three; the 11th change (step 11) passes the limit of 10. Brent: the
    // tortoise at step 11, then 12; the hare meets it at 14 (lambda = 2); steps 15 and 16 record
    // the cycle.
    auto r = run(net, trace, state_of(net, "000"), &rec, 10);
    EXPECT_EQ(r.status, IterationStatus::oscillation);
    EXPECT_EQ(r.steps, 16u);
    EXPECT_EQ(r.evaluations, 48u);
    EXPECT_EQ(node_changes(net, r), (Counts{16, 16, 16}));
    EXPECT_EQ(names(net, r.oscillating), "x1,x2,x3");
    ASSERT_EQ(r.cycle.size(), 2u);
    EXPECT_EQ(bits(net, r.cycle[0]), "000");
    EXPECT_EQ(bits(net, r.cycle[1]), "111");
    EXPECT_EQ(bits(net, r.state), "000");
    for (std::size_t i = 0; i < rec.states.size(); ++i)
      EXPECT_EQ(rec.states[i], i % 2 == 0 ? "111" : "000");
    // The limit holds up to the detection window (to the period start, 2 * bit_ceil(max_cycle)
    // periods, one trip round the cycle).
    for (auto c : r.changes) EXPECT_LE(c, 10u + 1 + 2 * 64 + 64);
  }
  // A cycle longer than max_cycle is not listed: with max_cycle 1 Brent gets 2 periods, finds
  // nothing, and the variables that changed in that window are named.
  auto r1 = run(net, Trace::simple(net), state_of(net, "000"), nullptr, 10, 1);
  EXPECT_EQ(r1.status, IterationStatus::oscillation);
  EXPECT_TRUE(r1.cycle.empty());
  EXPECT_EQ(r1.steps, 13u);
  EXPECT_EQ(names(net, r1.oscillating), "x1,x2,x3");
  EXPECT_EQ(bits(net, r1.state), "111");
  auto r2 = run(net, Trace::simple(net), state_of(net, "000"), nullptr, 10, 2);
  EXPECT_EQ(r2.cycle.size(), 2u);
  EXPECT_EQ(r2.steps, 16u);
}

TEST(Iterator, TwoNodeOscillator) {
  Network net = test::parse_or_fail(kOscillator2);
  // Simple: 00 -> 10 -> 11 -> 01 -> 00, x1 changes on odd steps and passes 10 on step 21. Brent's
  // tortoise sits at steps 21, 22 and 24; the hare meets it at 28 (lambda = 4); 4 more steps.
  Recorder rec(net);
  auto simple = run(net, Trace::simple(net), state_of(net, "00"), &rec, 10);
  EXPECT_EQ(simple.status, IterationStatus::oscillation);
  EXPECT_EQ(simple.steps, 32u);
  EXPECT_EQ(simple.evaluations, 64u);
  EXPECT_EQ(node_changes(net, simple), (Counts{16, 16}));
  ASSERT_EQ(simple.cycle.size(), 4u);
  EXPECT_EQ(bits(net, simple.cycle[0]), "00");
  EXPECT_EQ(bits(net, simple.cycle[1]), "10");
  EXPECT_EQ(bits(net, simple.cycle[2]), "11");
  EXPECT_EQ(bits(net, simple.cycle[3]), "01");
  EXPECT_EQ(names(net, simple.oscillating), "x1,x2");
  ASSERT_EQ(rec.states.size(), 32u);
  EXPECT_EQ(Strings(rec.states.begin(), rec.states.begin() + 4), (Strings{"10", "11", "01", "00"}));

  // Seidel: x1 = NOT x2 then x2 = x1, one change per step; the states at period starts alternate
  // 11, 00. The limit passes at step 21, mid-period; step 22 ends it; the tortoise sits at the
  // period ends 11 and 12, the hare meets it at period 14; periods 15 and 16 record the cycle.
  Recorder srec(net);
  auto seidel = run(net, Trace::seidel(net), state_of(net, "00"), &srec, 10);
  EXPECT_EQ(seidel.status, IterationStatus::oscillation);
  EXPECT_EQ(seidel.steps, 32u);
  EXPECT_EQ(seidel.evaluations, 32u);
  EXPECT_EQ(node_changes(net, seidel), (Counts{16, 16}));
  ASSERT_EQ(seidel.cycle.size(), 2u);
  EXPECT_EQ(bits(net, seidel.cycle[0]), "00");
  EXPECT_EQ(bits(net, seidel.cycle[1]), "11");
  EXPECT_EQ(names(net, seidel.oscillating), "x1,x2");
  EXPECT_EQ(bits(net, seidel.state), "00");
  ASSERT_EQ(srec.states.size(), 32u);
  EXPECT_EQ(Strings(srec.states.begin(), srec.states.begin() + 4),
            (Strings{"10", "11", "01", "00"}));
}

TEST(Iterator, NoNodesIsSolvedInZeroSteps) {
  NetworkBuilder b;
  b.add_input("a", b.bit_domain(), {});
  Diagnostics diags;
  auto net = b.build(diags);
  ASSERT_TRUE(net.has_value()) << diags.to_string();
  for (Trace trace : {Trace::simple(*net), Trace::event(*net), Trace::seidel(*net)}) {
    auto r = run(*net, trace, State{1});
    EXPECT_EQ(r.status, IterationStatus::solved);
    EXPECT_EQ(r.steps, 0u);
    EXPECT_EQ(r.evaluations, 0u);
    EXPECT_EQ(r.state, State{1});
    EXPECT_EQ(r.changes, (Counts{0}));
  }
}

TEST(Iterator, RepeatedRunsReuseTheBuffersCleanly) {
  Network net = test::parse_or_fail(kFig1);
  for (Trace trace : {Trace::simple(net), Trace::event(net), Trace::seidel(net)}) {
    IterationOptions options;
    options.change_limit = 15;
    Iterator it(net, trace, options);
    std::mt19937_64 rng(5);
    for (int k = 0; k < 50; ++k) {
      State start = test::random_state(net, rng);
      auto once = it.run(start), twice = it.run(start);
      auto fresh = run(net, trace, start, nullptr, 15);
      EXPECT_EQ(once.state, fresh.state);
      EXPECT_EQ(twice.state, fresh.state);
      EXPECT_EQ(twice.steps, fresh.steps);
      EXPECT_EQ(twice.evaluations, fresh.evaluations);
      EXPECT_EQ(twice.changes, fresh.changes);
      EXPECT_EQ(twice.cycle, fresh.cycle);
      for (VarId v : net.inputs()) EXPECT_EQ(once.state[v.index()], start[v.index()]);
    }
  }
}

// pi(s): every equation from s, directly through the blocks.
State pi(const Network& net, const State& s) {
  State next = s;
  for (VarId v : net.nodes()) {
    std::vector<Value> args;
    for (VarId a : net.args(v)) args.push_back(s[a.index()]);
    next[v.index()] = net.block(v).eval(args);
  }
  return next;
}

TEST(Iterator, EventAndSimpleVisitTheSameStatesOnRandomNetworks) {
  std::mt19937_64 rng(2024);
  int oscillating = 0, with_cycle = 0, fewer = 0;
  for (int i = 0; i < 200; ++i) {
    Network net = test::random_network(rng);
    State start = test::random_state(net, rng);
    const std::uint32_t max_cycle = i % 3 == 0 ? 3 : 64;
    Recorder simple_rec(net), event_rec(net);
    auto simple = run(net, Trace::simple(net), start, &simple_rec, 12, max_cycle);
    auto event = run(net, Trace::event(net), start, &event_rec, 12, max_cycle);
    SCOPED_TRACE("network #" + std::to_string(i) + ":\n" + test::to_native_text(net));
    EXPECT_EQ(event_rec.changing, simple_rec.changing);
    EXPECT_EQ(event.status, simple.status);
    EXPECT_EQ(event.state, simple.state);
    EXPECT_EQ(event.changes, simple.changes);
    EXPECT_EQ(event.oscillating, simple.oscillating);
    EXPECT_EQ(event.cycle, simple.cycle);
    EXPECT_LE(event.evaluations, simple.evaluations);
    fewer += event.evaluations < simple.evaluations;
    // Independently of the engine: the states are pi applied again and again.
    State s = start;
    for (const State& got : simple_rec.changing) {
      s = pi(net, s);
      ASSERT_EQ(got, s);
    }
    if (simple.status == IterationStatus::solved) {
      EXPECT_EQ(pi(net, simple.state), simple.state);
      EXPECT_TRUE(test::satisfies_every_equation(net, simple.state));
      continue;
    }
    ++oscillating;
    EXPECT_FALSE(simple.oscillating.empty());
    bool over = false;
    for (auto c : simple.changes) over |= c > 12;
    EXPECT_TRUE(over);
    if (simple.cycle.empty()) continue;
    ++with_cycle;
    // A true cycle of distinct states of pi, no longer than max_cycle, named by what differs.
    const auto& cycle = simple.cycle;
    EXPECT_LE(cycle.size(), max_cycle);
    EXPECT_EQ(std::set<State>(cycle.begin(), cycle.end()).size(), cycle.size());
    for (std::size_t k = 0; k < cycle.size(); ++k)
      EXPECT_EQ(pi(net, cycle[k]), cycle[(k + 1) % cycle.size()]);
    std::vector<VarId> differ;
    for (VarId v : net.nodes())
      for (const State& c : cycle)
        if (c[v.index()] != cycle[0][v.index()]) {
          differ.push_back(v);
          break;
        }
    std::sort(differ.begin(), differ.end());
    EXPECT_EQ(simple.oscillating, differ);
  }
  // Both outcomes occur often enough to be compared.
  EXPECT_GT(oscillating, 40);
  EXPECT_GT(with_cycle, 40);
  EXPECT_GT(200 - oscillating, 40);
  EXPECT_GT(fewer, 100);
}

}  // namespace
}  // namespace mvl
