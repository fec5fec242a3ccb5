// The levelized trace (engine/iterate/levelized_run.cpp) and the compiled evaluation program
// (engine/compiled/eval_program.cpp), against independent answers: the brute-force solutions of
// random networks (tests/support/random_network.hpp), every equation checked through the blocks,
// the event trace, and hand-worked oscillations (a ring of three inverters, a NOR latch).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <string>

#include "engine/compiled/eval_program.hpp"
#include "engine/iterate/iterator.hpp"
#include "engine/iterate/trace.hpp"
#include "engine/simulate/simulator.hpp"
#include "engine/structure/structure.hpp"
#include "support/random_network.hpp"
#include "support/sweep_testing.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

using test::levelized;

State start_with_inputs(const Network& net, std::mt19937_64& rng) {
  return test::random_state(net, rng);
}

std::vector<Value> inputs_of(const Network& net, const State& s) {
  std::vector<Value> in;
  for (VarId v : net.inputs()) in.push_back(s[v.index()]);
  return in;
}

// Records every step: its subset and the ranks it holds.
class Recorder final : public StepObserver {
 public:
  void on_step(std::uint64_t, std::span<const VarId> evaluated, std::span<const VarId>,
               std::span<const Value>) override {
    steps.emplace_back(evaluated.begin(), evaluated.end());
  }
  std::vector<std::vector<VarId>> steps;
};

TEST(Levelized, ParsesAndDescribes) {
  Network net = test::parse_or_fail("input a\nnode x = not(a)\nnode y = and(x, a)\noutput y\n");
  Diagnostics diags;
  auto t = Trace::parse(" levelized ", net, nullptr, diags);
  ASSERT_TRUE(t) << diags.to_string();
  EXPECT_EQ(t->kind(), TraceKind::levelized);
  EXPECT_TRUE(t->dynamic());
  EXPECT_EQ(t->describe(net), "levelized");
  ASSERT_EQ(t->ranks().size(), net.var_count());
  EXPECT_EQ(t->ranks()[net.find("a")->index()], 0u);
  EXPECT_EQ(t->ranks()[net.find("x")->index()], 1u);
  EXPECT_EQ(t->ranks()[net.find("y")->index()], 2u);
}

// Acyclic networks: the one solution, each node evaluated at most once, the steps in rank order.
// Random networks drawn without the demand for feedback (most of the small ones are acyclic).
test::RandomNetworkOptions acyclic_options(std::uint32_t max_nodes, std::uint32_t max_inputs) {
  test::RandomNetworkOptions opt;
  opt.require_feedback = false;
  opt.max_nodes = max_nodes;
  opt.max_inputs = max_inputs;
  return opt;
}

TEST(Levelized, AcyclicReachesTheUniqueSolutionEvaluatingEachNodeAtMostOnce) {
  std::mt19937_64 rng(20261212);
  test::RandomNetworkOptions opt = acyclic_options(9, 3);
  int acyclic = 0;
  opt.max_arity = 2;
  for (int trial = 0; trial < 3000 && acyclic < 300; ++trial) {
    Network net = test::random_network(rng, opt);
    if (test::has_feedback(net)) continue;
    ++acyclic;
    Structure s = Structure::compute(net);
    State start = start_with_inputs(net, rng);
    auto solutions = test::brute_force_solutions(net, start);
    ASSERT_EQ(solutions.size(), 1u) << test::to_native_text(net);
    Recorder rec;
    IterationOptions o;
    o.observer = &rec;
    IterationResult r = Iterator(net, Trace::levelized(net, s), o).run(start);
    ASSERT_EQ(r.status, IterationStatus::solved) << test::to_native_text(net);
    EXPECT_EQ(r.state, *solutions.begin()) << test::to_native_text(net);
    EXPECT_LE(r.evaluations, net.nodes().size());
    // One round: strictly increasing ranks, every step within one rank.
    std::uint32_t last = 0;
    for (const auto& j : rec.steps) {
      ASSERT_FALSE(j.empty());
      const std::uint32_t rk = s.rank(j[0]);
      for (VarId v : j) EXPECT_EQ(s.rank(v), rk);
      EXPECT_GT(rk, last);
      last = rk;
    }
    EXPECT_EQ(r.steps, rec.steps.size());
    // The event trace (simple iteration) agrees, with at least as many evaluations.
    IterationResult e = Iterator(net, Trace::event(net)).run(start);
    EXPECT_EQ(e.state, r.state);
    EXPECT_GE(e.evaluations, r.evaluations);
  }
  EXPECT_GE(acyclic, 100);
}

// With feedback: a converged run is a solution (every equation holds); where the event trace
// converges to the only solution, so does the levelized one or it reports an oscillation.
TEST(Levelized, FeedbackConvergesToSolutionsOrReportsOscillation) {
  std::mt19937_64 rng(77);
  test::RandomNetworkOptions opt;
  opt.max_nodes = 6;
  int solved = 0, oscillating = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Network net = test::random_network(rng, opt);
    State start = start_with_inputs(net, rng);
    auto solutions = test::brute_force_solutions(net, start);
    IterationOptions o;
    o.change_limit = 50;
    IterationResult r = Iterator(net, levelized(net), o).run(start);
    if (r.status == IterationStatus::solved) {
      ++solved;
      EXPECT_TRUE(test::satisfies_every_equation(net, r.state)) << test::to_native_text(net);
      EXPECT_EQ(solutions.count(r.state), 1u);
    } else {
      ASSERT_EQ(r.status, IterationStatus::oscillation);
      ++oscillating;
      EXPECT_FALSE(r.oscillating.empty());
      for (VarId v : r.oscillating) EXPECT_TRUE(net.is_node(v));
      // No fixed point is ever on a cycle of states.
      for (const State& c : r.cycle) EXPECT_EQ(solutions.count(c), 0u);
    }
  }
  EXPECT_GT(solved, 100);
  EXPECT_GT(oscillating, 5);
}

// The tact loop: after a solved tact only the readers of changed inputs are recomputed, and the
// result equals a fresh brute-force solution of the new inputs (acyclic networks), or at least
// satisfies every equation (with feedback).
TEST(Levelized, IncrementalTactsMatchFreshSolutions) {
  std::mt19937_64 rng(5);
  for (bool feedback : {false, true}) {
    test::RandomNetworkOptions opt;
    opt.require_feedback = feedback;
    opt.min_inputs = 1;
    opt.max_inputs = 3;
    opt.max_nodes = feedback ? 6 : 9;
    for (int trial = 0; trial < 150; ++trial) {
      Network net = test::random_network(rng, opt);
      if (!feedback && test::has_feedback(net)) continue;
      IterationOptions o;
      o.change_limit = 50;
      Simulator sim(net, levelized(net), o);
      for (int t = 0; t < 12; ++t) {
        const State full = test::random_state(net, rng);
        std::vector<Value> in = inputs_of(net, full);
        const IterationResult& r = sim.settle(in);
        if (r.status != IterationStatus::solved) continue;
        EXPECT_TRUE(test::satisfies_every_equation(net, r.state)) << test::to_native_text(net);
        if (!feedback) {
          auto sols = test::brute_force_solutions(net, full);
          ASSERT_EQ(sols.size(), 1u);
          EXPECT_EQ(r.state, *sols.begin()) << test::to_native_text(net);
          EXPECT_LE(r.evaluations, net.nodes().size());
        }
        // The change counts are those of this tact only.
        std::uint32_t total = 0;
        for (auto c : r.changes) total += c;
        EXPECT_LE(total, r.evaluations);
      }
    }
  }
}

TEST(Levelized, RingOfThreeInvertersOscillatesWithACycleOfTwoRounds) {
  Network net =
      test::parse_or_fail("node a = not(c)\nnode b = not(a)\nnode c = not(b)\noutput a, b, c\n");
  IterationOptions o;
  o.change_limit = 20;
  IterationResult r = Iterator(net, levelized(net), o).run(net.first_state());
  ASSERT_EQ(r.status, IterationStatus::oscillation);
  std::vector<std::string> names;
  for (VarId v : r.oscillating) names.emplace_back(net.name(v));
  EXPECT_EQ(names, (std::vector<std::string>{"a", "b", "c"}));
  // Whichever node is cut, each round flips all three: two round-start states, complements.
  ASSERT_EQ(r.cycle.size(), 2u);
  for (VarId v : net.nodes()) EXPECT_EQ(r.cycle[0][v.index()] ^ 1, r.cycle[1][v.index()]);
  // The limit is what stopped it: some node passed it.
  EXPECT_GT(*std::max_element(r.changes.begin(), r.changes.end()), 20u);
}

// A NOR latch released from q = qn = 0: simple (event) iteration flips both nodes forever, the
// levelized trace evaluates one after the other and settles in one of the two stored states.
TEST(Levelized, NorLatchSettlesWhereSimpleIterationOscillates) {
  Network net =
      test::parse_or_fail("input s, r\nnode q = nor(r, qn)\nnode qn = nor(s, q)\noutput q, qn\n");
  const VarId q = *net.find("q"), qn = *net.find("qn");
  IterationOptions o;
  o.change_limit = 10;
  State start = net.first_state();  // s = r = 0, q = qn = 0
  IterationResult e = Iterator(net, Trace::event(net), o).run(start);
  EXPECT_EQ(e.status, IterationStatus::oscillation);
  EXPECT_EQ(e.cycle.size(), 2u);
  IterationResult l = Iterator(net, levelized(net), o).run(start);
  ASSERT_EQ(l.status, IterationStatus::solved);
  EXPECT_TRUE(test::satisfies_every_equation(net, l.state));
  EXPECT_NE(l.state[q.index()], l.state[qn.index()]);
  EXPECT_LE(l.evaluations, 3u);

  // As a memory: set, hold, reset, hold.
  Simulator sim(net, levelized(net), o);
  const Value set[] = {1, 0}, hold[] = {0, 0}, reset[] = {0, 1};
  EXPECT_EQ(sim.settle(set).state[q.index()], 1u);
  EXPECT_EQ(sim.settle(hold).state[q.index()], 1u);
  EXPECT_EQ(sim.settle(reset).state[q.index()], 0u);
  const IterationResult& h = sim.settle(hold);
  EXPECT_EQ(h.status, IterationStatus::solved);
  EXPECT_EQ(h.state[q.index()], 0u);
  EXPECT_EQ(h.state[qn.index()], 1u);
  EXPECT_EQ(h.evaluations, 1u);  // q, the only reader of r, keeps its value
}

TEST(Levelized, RefusedArgumentsStopTheRunUncommitted) {
  Network net = test::parse_or_fail("input s, r\nnode q = sr(s, r, q)\noutput q\n");
  Simulator sim(net, levelized(net));
  const Value set[] = {1, 0}, both[] = {1, 1}, reset[] = {0, 1};
  EXPECT_EQ(sim.settle(set).state[net.find("q")->index()], 1u);
  sim.clock();
  const IterationResult& r = sim.settle(both);
  ASSERT_EQ(r.status, IterationStatus::failure);
  EXPECT_EQ(net.name(r.failed), "q");
  EXPECT_EQ(r.failure, "S and R are both 1");
  EXPECT_EQ(r.state[net.find("q")->index()], 1u);
  // The next tact starts afresh and works.
  EXPECT_EQ(sim.settle(reset).state[net.find("q")->index()], 0u);
  EXPECT_EQ(sim.last().status, IterationStatus::solved);
}

// The compiled program computes exactly what the blocks compute.
void expect_program_matches(const Network& net, std::mt19937_64& rng, int states) {
  EvalProgram prog(net);
  std::vector<Value> scratch(std::max<std::size_t>(net.max_arity(), 1));
  for (int k = 0; k < states; ++k) {
    State s = test::random_state(net, rng);
    for (VarId v : net.nodes())
      ASSERT_EQ(prog.eval(v.index(), s.data(), scratch.data()), net.eval(v, s, scratch))
          << net.name(v) << " (" << net.block_kind(v) << ")";
  }
}

TEST(EvalProgram, MatchesTheBlocksOnRandomNetworks) {
  std::mt19937_64 rng(99);
  test::RandomNetworkOptions opt;
  opt.all_binary_chance = 0.5;
  opt.gate_chance = 0.7;
  std::size_t gates = 0, tables = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Network net = test::random_network(rng, opt);
    expect_program_matches(net, rng, 20);
    EvalProgram prog(net);
    tables += prog.count(EvalProgram::Op::table);
    for (auto op : {EvalProgram::Op::b_buf, EvalProgram::Op::b_inv, EvalProgram::Op::b_and,
                    EvalProgram::Op::b_nand, EvalProgram::Op::b_or, EvalProgram::Op::b_nor,
                    EvalProgram::Op::b_xor, EvalProgram::Op::b_xnor})
      gates += prog.count(op);
    EXPECT_EQ(prog.count(EvalProgram::Op::call), 0u);  // every random block is small
  }
  EXPECT_GT(gates, 100u);
  EXPECT_GT(tables, 100u);
}

// Every gate over every value system, each argument count 1..3, all combinations exhaustively.
TEST(EvalProgram, FourStateAndMultiValuedGatesExhaustively) {
  for (const char* domain : {"verilog4", "kleene3", "std_logic", "bit"}) {
    std::string text = "input a, b, c : " + std::string(domain) + "\n";
    int n = 0;
    for (const char* g : {"and", "nand", "or", "nor", "xor", "xnor"}) {
      text += "node g" + std::to_string(n++) + " : " + domain + " = " + g + "(a)\n";
      text += "node g" + std::to_string(n++) + " : " + domain + " = " + g + "(a, b)\n";
      text += "node g" + std::to_string(n++) + " : " + domain + " = " + g + "(a, b, c)\n";
    }
    text += "node g" + std::to_string(n++) + " : " + domain + " = not(a)\n";
    text += "node g" + std::to_string(n++) + " : " + domain + " = buf(a)\n";
    Network net = test::parse_or_fail(text);
    EvalProgram prog(net);
    EXPECT_EQ(prog.count(EvalProgram::Op::call), 0u) << domain;
    const Value k = net.domain(*net.find("a")).size();
    std::vector<Value> scratch(3);
    State s = net.first_state();
    for (Value a = 0; a < k; ++a)
      for (Value b = 0; b < k; ++b)
        for (Value c = 0; c < k; ++c) {
          s[net.find("a")->index()] = a;
          s[net.find("b")->index()] = b;
          s[net.find("c")->index()] = c;
          for (VarId v : net.nodes())
            ASSERT_EQ(prog.eval(v.index(), s.data(), scratch.data()), net.eval(v, s, scratch))
                << domain << " " << net.name(v) << " " << a << b << c;
        }
  }
}

TEST(EvalProgram, BenchGatesAreCompiledToSwitchOps) {
  Network net = test::parse_or_fail(
      "INPUT(a)\nINPUT(b)\nOUTPUT(y)\nx = NAND(a, b)\nz = XOR(a, x)\ny = NOT(z)\nw = BUFF(y)\n",
      "bench");
  EvalProgram prog(net);
  EXPECT_EQ(prog.op(net.find("x")->index()), EvalProgram::Op::b_nand);
  EXPECT_EQ(prog.op(net.find("z")->index()), EvalProgram::Op::b_xor);
  EXPECT_EQ(prog.op(net.find("y")->index()), EvalProgram::Op::b_inv);
  EXPECT_EQ(prog.op(net.find("w")->index()), EvalProgram::Op::b_buf);
}

// The fast path reuses the result: a tact's change counts must not leak into the next.
TEST(Levelized, RerunResetsChangeCounts) {
  Network net = test::parse_or_fail("input a, b\nnode x = and(a, b)\nnode y = not(x)\noutput y\n");
  Iterator it(net, levelized(net));
  IterationResult r;
  r.state = net.first_state();
  it.rerun(r);
  EXPECT_EQ(r.changes[net.find("y")->index()], 1u);  // y = not(0) = 1
  r.state[net.find("a")->index()] = 1;
  r.state[net.find("b")->index()] = 1;
  const VarId changed[] = {*net.find("a"), *net.find("b")};
  it.rerun(r, changed);
  EXPECT_EQ(r.status, IterationStatus::solved);
  EXPECT_EQ(r.changes[net.find("x")->index()], 1u);
  EXPECT_EQ(r.changes[net.find("y")->index()], 1u);
  EXPECT_EQ(r.state[net.find("y")->index()], 0u);
  EXPECT_EQ(r.evaluations, 2u);
  const VarId only_a[] = {*net.find("a")};
  r.state[net.find("a")->index()] = 0;
  it.rerun(r, only_a);
  EXPECT_EQ(r.evaluations, 2u);
  EXPECT_EQ(r.state[net.find("y")->index()], 1u);
  // A result filled elsewhere is not trusted: its counts are cleared in full.
  IterationResult other = r;
  other.run_token = 0;
  other.changes.assign(net.var_count(), 7);
  it.rerun(other, only_a);
  for (auto c : other.changes) EXPECT_EQ(c, 0u);
}

// What the Simulator's clock learns from a run (Iterator::changed_watched): the watched nodes the
// sparse sweep changed, none left out, whether the scan or a follower's list (y) evaluated them;
// nothing before watch(), nor from the dense sweep (which writes every count instead) or from the
// buckets and the event trace.
TEST(Levelized, ChangedWatchedAreThoseOfTheSparseSweep) {
  Network net = test::parse_or_fail(
      "input a, b\nnode x = and(a, b)\nnode y = not(x)\nnode z = or(a, b)\noutput y, z\n");
  auto names = [&](const Iterator& it) {
    std::set<std::string> s;
    const auto nodes = it.changed_watched();
    for (std::uint32_t v : *nodes) s.insert(std::string(net.name(VarId(v))));
    return s;
  };
  auto form = [](SweepForm f) {
    IterationOptions o;
    o.sweep = f;
    return o;
  };
  const VarId a = *net.find("a"), b = *net.find("b");
  const VarId x_y[] = {*net.find("x"), *net.find("y")}, z[] = {*net.find("z")};
  Iterator watch_x_y(net, levelized(net), form(SweepForm::sparse));
  Iterator watch_z(net, levelized(net), form(SweepForm::sparse));
  IterationResult r, s;
  r.state = s.state = net.first_state();
  watch_x_y.rerun(r);
  EXPECT_TRUE(watch_x_y.lists_changes());
  EXPECT_FALSE(watch_x_y.changed_watched().has_value());
  watch_x_y.watch(x_y);
  watch_z.watch(z);
  r.state = net.first_state();
  watch_x_y.rerun(r);
  watch_z.rerun(s);
  ASSERT_TRUE(watch_x_y.changed_watched().has_value());
  EXPECT_EQ(names(watch_x_y), (std::set<std::string>{"y"}));  // from 0: y = not(0); x, z stay 0
  EXPECT_EQ(names(watch_z), (std::set<std::string>{}));
  r.state[a.index()] = s.state[a.index()] = 1;
  const VarId only_a[] = {a};
  watch_x_y.rerun(r, only_a);
  watch_z.rerun(s, only_a);
  EXPECT_EQ(names(watch_x_y), (std::set<std::string>{}));  // x = and(1, 0) stays 0
  EXPECT_EQ(names(watch_z), (std::set<std::string>{"z"}));
  r.state[b.index()] = s.state[b.index()] = 1;
  const VarId only_b[] = {b};
  watch_x_y.rerun(r, only_b);
  watch_z.rerun(s, only_b);
  EXPECT_EQ(names(watch_x_y), (std::set<std::string>{"x", "y"}));
  EXPECT_EQ(names(watch_z), (std::set<std::string>{}));

  test::SilentObserver silent;
  IterationOptions observed;
  observed.observer = &silent;
  Iterator dense(net, levelized(net), form(SweepForm::dense));
  Iterator buckets(net, levelized(net), observed);
  Iterator event(net, Trace::event(net));
  for (Iterator* other : {&dense, &buckets, &event}) {
    other->watch(z);
    IterationResult o;
    o.state = net.first_state();
    other->rerun(o);
    EXPECT_FALSE(other->lists_changes());
    EXPECT_FALSE(other->changed_watched().has_value());
  }
}

// The sweep (levelized_run.hpp: acyclic networks, no observer) against the buckets (forced by an
// observer that records nothing), in its adaptive and its dense form: equal state, steps,
// evaluations and change counts at every tact of random acyclic networks (tables, four-state
// gates and binary ones), incremental tacts included.
TEST(Levelized, SweepEqualsTheBucketsStepForStep) {
  std::mt19937_64 rng(11);
  test::RandomNetworkOptions opt = acyclic_options(10, 4);
  opt.min_inputs = 1;
  test::SilentObserver silent;
  int compared = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    Network net = test::random_network(rng, opt);
    if (test::has_feedback(net)) {
      EXPECT_FALSE(Iterator(net, levelized(net)).sweeps()) << test::to_native_text(net);
      continue;
    }
    IterationOptions observed;
    observed.observer = &silent;
    ASSERT_TRUE(Iterator(net, levelized(net)).sweeps());
    ASSERT_FALSE(Iterator(net, levelized(net), observed).sweeps());
    IterationOptions dense_form;
    dense_form.sweep = SweepForm::dense;
    Simulator sweep(net, levelized(net)), buckets(net, levelized(net), observed),
        dense(net, levelized(net), dense_form);
    for (int t = 0; t < 10; ++t) {
      const std::vector<Value> in = inputs_of(net, test::random_state(net, rng));
      const IterationResult& a = sweep.settle(in);
      const IterationResult& b = buckets.settle(in);
      ASSERT_EQ(a.status, IterationStatus::solved);
      ASSERT_EQ(b.status, IterationStatus::solved);
      EXPECT_EQ(a.state, b.state) << test::to_native_text(net);
      EXPECT_EQ(a.steps, b.steps) << test::to_native_text(net);
      EXPECT_EQ(a.evaluations, b.evaluations) << test::to_native_text(net);
      EXPECT_EQ(a.changes, b.changes) << test::to_native_text(net);
      const IterationResult& d = dense.settle(in);
      EXPECT_EQ(d.state, b.state) << test::to_native_text(net);
      EXPECT_EQ(d.steps, b.steps) << test::to_native_text(net);
      EXPECT_EQ(d.evaluations, b.evaluations) << test::to_native_text(net);
      EXPECT_EQ(d.changes, b.changes) << test::to_native_text(net);
      ASSERT_TRUE(sweep.clock() && buckets.clock() && dense.clock());
      ++compared;
    }
  }
  EXPECT_GT(compared, 500);
}

}  // namespace
}  // namespace mvl
