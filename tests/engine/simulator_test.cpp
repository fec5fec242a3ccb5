// The tact loop (spec "The simulation algorithm"): exact output sequences of DFF circuits worked
// out by hand (a 3-bit counter with enable, a Johnson counter, a register behind an inverter
// chain), k-valued registers built with NetworkBuilder::add_register (a swap, which shows that
// every register changes at once, a counter mod 3, the initial values), reset(), the evaluation
// count of every tact and the exact subsets the event trace evaluates after tact 0 (the fanout of
// the inputs and registers that changed), a ring of three inverters that oscillates in tact 0 and
// again in tact 1, force_unknown on a binary and on a Kleene domain, a latch solved by iteration
// that holds its value across tacts, and the clock of only the flip-flops whose source changed
// against the clock of every register on random circuits.
#include "engine/simulate/simulator.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "engine/network_builder.hpp"
#include "engine/structure/structure.hpp"
#include "netlists/netlist_reader.hpp"
#include "support/bench_counter.hpp"
#include "support/sweep_testing.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

Network bench(std::string_view text) { return test::parse_or_fail(text, "bench"); }

// The outputs in output order, one value name each, separated by nothing ("101") or by spaces
// when a name is longer than one character.
std::string outputs(const Network& net, const State& state) {
  std::string s;
  bool single = true;
  for (VarId o : net.outputs()) single = single && net.format(o, state[o.index()]).size() == 1;
  for (VarId o : net.outputs()) {
    if (!single && !s.empty()) s += ' ';
    s += net.format(o, state[o.index()]);
  }
  return s;
}

// One input vector per tact from 0/1 strings ("10" = first input 1, second 0).
std::vector<Value> bits(std::string_view s) {
  std::vector<Value> v;
  for (char c : s) v.push_back(static_cast<Value>(c - '0'));
  return v;
}

// Runs the tacts (settle, sample, clock) and returns the sampled outputs of each; every tact must
// be solved.
std::vector<std::string> run(Simulator& sim, const std::vector<std::string>& stimulus) {
  std::vector<std::string> out;
  for (const auto& line : stimulus) {
    const auto in = bits(line);
    const IterationResult& r = sim.settle(in);
    EXPECT_EQ(r.status, IterationStatus::solved) << "tact " << sim.tact() - 1;
    out.push_back(outputs(sim.network(), sim.state()));
    sim.clock();
  }
  return out;
}

std::vector<std::string> run_without_inputs(Simulator& sim, int tacts) {
  return run(sim, std::vector<std::string>(static_cast<std::size_t>(tacts), ""));
}

std::string names(const Network& net, std::span<const VarId> vars) {
  std::string s;
  for (VarId v : vars) s.append(s.empty() ? "" : " ").append(net.name(v));
  return s;
}

VarId var(const Network& net, std::string_view name) {
  auto v = net.find(name);
  EXPECT_TRUE(v.has_value()) << name;
  return *v;
}

constexpr const char* kCounter = test::kBenchCounter;

TEST(Simulator, BenchDffsAreRegistersStartingAtZero) {
  const Network net = bench(kCounter);
  EXPECT_EQ(names(net, net.registers()), "q0 q1 q2");
  EXPECT_EQ(names(net, net.nodes()), "d0 c0 d1 c1 d2");
  for (VarId r : net.registers()) {
    EXPECT_TRUE(net.is_register(r));
    EXPECT_EQ(net.initial_value(r), 0u);
    EXPECT_EQ(net.block_kind(r), "buf");
  }
}

TEST(Simulator, ThreeBitCounterWithEnable) {
  const Network net = bench(kCounter);
  Simulator sim(net, Trace::event(net));
  // en = 1 1 1 0 1 1 1 1 1 1: the count before each clock is 0 1 2 3 3 4 5 6 7 0 (wraps at 8),
  // written q0 q1 q2, least significant bit first.
  EXPECT_EQ(run(sim, {"1", "1", "1", "0", "1", "1", "1", "1", "1", "1"}),
            (std::vector<std::string>{"000", "100", "010", "110", "110", "001", "101", "011", "111",
                                      "000"}));
  EXPECT_EQ(sim.tact(), 10u);
  // After the last clock the count is 1.
  EXPECT_EQ(sim.state()[var(net, "q0").index()], 1u);
  EXPECT_EQ(sim.state()[var(net, "q1").index()], 0u);
}

TEST(Simulator, CounterAgainstArithmeticOver100Tacts) {
  const Network net = bench(kCounter);
  Simulator sim(net, Trace::event(net));
  unsigned count = 0;
  for (int t = 0; t < 100; ++t) {
    const Value en = (t * 7 % 5) < 3 ? 1 : 0;
    const Value in[] = {en};
    ASSERT_EQ(sim.settle(in).status, IterationStatus::solved);
    std::string expected;
    for (int b = 0; b < 3; ++b) expected += ((count >> b) & 1u) ? '1' : '0';
    ASSERT_EQ(outputs(net, sim.state()), expected) << "tact " << t;
    sim.clock();
    count = (count + static_cast<unsigned>(en)) % 8;
  }
}

TEST(Simulator, JohnsonCounterRegistersChangeAtOnce) {
  // a takes b, b takes NOT a. All at once: 00 -> 01 -> 11 -> 10 -> 00. Had a been updated before
  // b read it, 01 would go to 10 (a = 1, then b = NOT 1 = 0).
  const Network net = bench("OUTPUT(a)\nOUTPUT(b)\na = DFF(b)\nb = DFF(na)\nna = NOT(a)\n");
  Simulator sim(net, Trace::event(net));
  EXPECT_EQ(run_without_inputs(sim, 9),
            (std::vector<std::string>{"00", "01", "11", "10", "00", "01", "11", "10", "00"}));
}

TEST(Simulator, RegistersSampleTheSettledState) {
  // d = NOT NOT NOT x: the register must see d after the whole chain settled, not a value from
  // the middle of the iteration. Outputs q d.
  const Network net =
      bench("INPUT(x)\nOUTPUT(q)\nOUTPUT(d)\nq = DFF(d)\nd = NOT(n2)\nn2 = NOT(n1)\nn1 = NOT(x)\n");
  Simulator sim(net, Trace::event(net));
  EXPECT_EQ(run(sim, {"1", "0", "0", "1", "1"}),
            (std::vector<std::string>{"00", "01", "11", "10", "00"}));
}

TEST(Simulator, FeedbackThroughARegisterIsNoOscillation) {
  // q = DFF(NOT q) toggles every tact; the node nq is solved in one step per tact.
  const Network net = bench("OUTPUT(q)\nq = DFF(nq)\nnq = NOT(q)\n");
  Simulator sim(net, Trace::event(net));
  EXPECT_EQ(run_without_inputs(sim, 5), (std::vector<std::string>{"0", "1", "0", "1", "0"}));
}

TEST(Simulator, IscasS27AgainstItsEquationsWrittenOut) {
  MVL_REQUIRE_SHARED();
  Diagnostics diags;
  auto loaded = load_netlist(test::shared_dir() + "/netlists/iscas89/s27.bench", diags);
  ASSERT_TRUE(loaded) << diags.to_string();
  const Network& net = *loaded;
  const Structure structure = Structure::compute(net);
  for (const Trace& trace : {Trace::event(net), Trace::ranked(structure), Trace::simple(net)}) {
    Simulator sim(net, trace);
    int g5 = 0, g6 = 0, g7 = 0;  // the DFFs, 0 before tact 0
    std::uint32_t seed = 12345;
    for (int t = 0; t < 300; ++t) {
      seed = seed * 1103515245u + 12345u;
      const int g0 = (seed >> 16) & 1, g1 = (seed >> 17) & 1, g2 = (seed >> 18) & 1,
                g3 = (seed >> 19) & 1;
      const Value in[] = {Value(g0), Value(g1), Value(g2), Value(g3)};
      ASSERT_EQ(sim.settle(in).status, IterationStatus::solved);
      // The file's gates in an order that computes each from computed ones.
      const int g14 = !g0, g12 = !(g1 | g7), g8 = g14 & g6, g15 = g12 | g8, g16 = g3 | g8,
                g9 = !(g16 & g15), g11 = !(g5 | g9), g10 = !(g14 | g11), g13 = !(g2 | g12),
                g17 = !g11;
      ASSERT_EQ(outputs(net, sim.state()), std::to_string(g17)) << "tact " << t;
      sim.clock();
      g5 = g10, g6 = g11, g7 = g13;
      ASSERT_EQ(sim.state()[var(net, "G5").index()], Value(g5)) << "tact " << t;
      ASSERT_EQ(sim.state()[var(net, "G6").index()], Value(g6)) << "tact " << t;
      ASSERT_EQ(sim.state()[var(net, "G7").index()], Value(g7)) << "tact " << t;
    }
  }
}

// k-valued registers r1, r2 in k3 = {lo, mid, hi}: r1 takes r2 and r2 takes r1 (max of one
// argument is the identity), starting at lo and hi; c counts mod 3 from mid (no init: the first
// value would be lo), u in kleene3 starts at X.
Network swap_network() {
  NetworkBuilder b;
  Diagnostics diags;
  std::string why;
  DomainId k3 = b.add_domain(make_enum_domain("k3", {"lo", "mid", "hi"}, &why), {}, diags);
  auto eq = [](std::string kind, std::vector<std::string> args) {
    EquationSpec e;
    e.kind = std::move(kind);
    for (auto& a : args) e.args.push_back(ArgRef{std::move(a), {}});
    return e;
  };
  b.add_register("r1", k3, eq("max", {"r2"}), BlockParam{"lo", {}}, {});
  b.add_register("r2", k3, eq("max", {"r1"}), BlockParam{"hi", {}}, {});
  b.add_register("c", k3, eq("succ", {"c"}), BlockParam{"mid", {}}, {});
  b.add_register("z", k3, eq("succ", {"z"}), std::nullopt, {});
  b.add_node("m", k3, eq("max", {"r1", "c"}), {});
  b.add_output("r1", {});
  b.add_output("r2", {});
  b.add_output("c", {});
  b.add_output("z", {});
  b.add_output("m", {});
  auto net = b.build(diags);
  EXPECT_TRUE(diags.empty()) << diags.to_string();
  if (!net) throw std::runtime_error(diags.to_string());
  return std::move(*net);
}

TEST(Simulator, KValuedRegistersSwapAllAtOnce) {
  const Network net = swap_network();
  EXPECT_EQ(names(net, net.registers()), "r1 r2 c z");
  EXPECT_EQ(net.initial_value(var(net, "r1")), 0u);
  EXPECT_EQ(net.initial_value(var(net, "r2")), 2u);
  EXPECT_EQ(net.initial_value(var(net, "c")), 1u);
  EXPECT_EQ(net.initial_value(var(net, "z")), 0u);  // k3 has no X: the first value
  EXPECT_TRUE(net.fanout(var(net, "r1")).size() == 1 &&
              net.fanout(var(net, "r1"))[0] == var(net, "m"));  // not r2
  EXPECT_TRUE(net.fanout(var(net, "r2")).empty());              // read by the register r1 only

  Simulator sim(net, Trace::event(net));
  // r1 r2 swap every tact (updated one after the other they would both become hi); c and z count
  // mod 3; m = max(r1, c).
  EXPECT_EQ(run_without_inputs(sim, 4),
            (std::vector<std::string>{"lo hi mid lo mid", "hi lo hi mid hi", "lo hi lo hi lo",
                                      "hi lo mid lo hi"}));
}

TEST(Simulator, RegisterWithoutInitialValueStartsAtX) {
  NetworkBuilder b;
  Diagnostics diags;
  auto kleene = b.find_domain("kleene3");
  ASSERT_TRUE(kleene.has_value());
  EquationSpec next;
  next.kind = "not";
  next.args.push_back(ArgRef{"u", {}});
  b.add_register("u", *kleene, next, std::nullopt, {});
  b.add_register("v", *kleene, next, BlockParam{"1", {}}, {});
  b.add_output("u", {});
  b.add_output("v", {});
  auto net = b.build(diags);
  ASSERT_TRUE(net) << diags.to_string();
  Simulator sim(*net, Trace::event(*net));
  // u = NOT u stays X; v = NOT u is X from tact 1 on.
  EXPECT_EQ(run_without_inputs(sim, 3), (std::vector<std::string>{"X1", "XX", "XX"}));
}

TEST(Simulator, BadInitialValueIsAnError) {
  NetworkBuilder b;
  Diagnostics diags;
  EquationSpec next;
  next.kind = "buf";
  next.args.push_back(ArgRef{"q", {}});
  b.add_register("q", b.bit_domain(), next, BlockParam{"2", {"t.mvl", 3, 9}}, {"t.mvl", 3, 1});
  EXPECT_FALSE(b.build(diags));
  EXPECT_EQ(diags.to_string(),
            "t.mvl:3:9: error[E010]: initial value '2' of register 'q' is not a value of domain "
            "'bit'\n");
}

// Outputs y = NOT a AND q, z = NOT b OR q, with the register q taking NOT a.
constexpr const char* kSmall = R"(INPUT(a)
INPUT(b)
OUTPUT(y)
OUTPUT(z)
n1 = NOT(a)
n2 = NOT(b)
y = AND(n1, q)
z = OR(n2, q)
q = DFF(n1)
)";

// Records the names of the nodes of every step.
class StepLog final : public StepObserver {
 public:
  explicit StepLog(const Network& net) : net_(net) {}
  void on_step(std::uint64_t, std::span<const VarId> evaluated, std::span<const VarId>,
               std::span<const Value>) override {
    steps.push_back(names(net_, evaluated));
  }
  std::vector<std::string> take() { return std::exchange(steps, {}); }
  std::vector<std::string> steps;

 private:
  const Network& net_;
};

TEST(Simulator, EventTraceAfterTactZeroEvaluatesOnlyTheFanoutOfWhatChanged) {
  const Network net = bench(kSmall);
  StepLog log(net);
  IterationOptions options;
  options.observer = &log;
  Simulator sim(net, Trace::event(net), options);
  struct Tact {
    const char* inputs;
    std::vector<std::string> steps;  // nodes evaluated by each step
    std::uint64_t evaluations;       // by settle()
    const char* outputs;             // y z
  };
  // Tact 0 evaluates every node, then the fanout of n1 and n2. Tact 1: only q changed (to 1):
  // its fanout y, z. Tact 2: a rose: n1, then y. Tact 3: b rose and q fell: n2, y, z, then z.
  // Tact 4: nothing changed: nothing evaluated.
  const Tact tacts[] = {
      {"00", {"n1 n2 y z", "y z"}, 6, "01"}, {"00", {"y z"}, 2, "11"}, {"10", {"n1", "y"}, 2, "01"},
      {"11", {"n2 y z", "z"}, 4, "00"},      {"11", {}, 0, "00"},
  };
  std::uint64_t total = 0;
  for (const Tact& t : tacts) {
    const auto in = bits(t.inputs);
    const IterationResult& r = sim.settle(in);
    ASSERT_EQ(r.status, IterationStatus::solved);
    EXPECT_EQ(log.take(), t.steps) << "tact " << sim.tact() - 1;
    EXPECT_EQ(r.evaluations, t.evaluations) << "tact " << sim.tact() - 1;
    EXPECT_EQ(r.steps, t.steps.size());
    EXPECT_EQ(outputs(net, sim.state()), t.outputs) << "tact " << sim.tact() - 1;
    total += t.evaluations;
    EXPECT_EQ(sim.evaluations(), total);
    sim.clock();
    ++total;  // the next-state equation of q
    EXPECT_EQ(sim.evaluations(), total);
  }
  EXPECT_EQ(sim.evaluations(), 19u);
  EXPECT_EQ(sim.steps(), 7u);
}

TEST(Simulator, StaticTracesEvaluateTheirWholePeriodEveryTact) {
  // Seidel in definition order n1 n2 y z: one period computes everything (4 evaluations), a
  // second period proves nothing changes (4 more), in every tact.
  const Network net = bench(kSmall);
  Simulator sim(net, Trace::seidel(net));
  std::vector<std::string> out;
  for (const char* in : {"00", "00", "10", "11", "11"}) {
    const auto v = bits(in);
    const IterationResult& r = sim.settle(v);
    ASSERT_EQ(r.status, IterationStatus::solved);
    EXPECT_GE(r.evaluations, 4u);
    out.push_back(outputs(net, sim.state()));
    sim.clock();
  }
  EXPECT_EQ(out, (std::vector<std::string>{"01", "11", "01", "00", "00"}));
}

TEST(Simulator, ResetStartsOver) {
  const Network net = bench(kCounter);
  Simulator sim(net, Trace::event(net));
  const auto first = run(sim, {"1", "1", "0", "1", "1"});
  EXPECT_EQ(sim.tact(), 5u);
  EXPECT_GT(sim.evaluations(), 0u);
  sim.reset();
  EXPECT_EQ(sim.tact(), 0u);
  EXPECT_EQ(sim.evaluations(), 0u);
  EXPECT_EQ(sim.steps(), 0u);
  EXPECT_EQ(sim.state(), net.first_state());
  EXPECT_EQ(run(sim, {"1", "1", "0", "1", "1"}), first);
  EXPECT_EQ(first, (std::vector<std::string>{"000", "100", "010", "010", "110"}));
}

TEST(Simulator, ResetAfterAnInputChangeStillEvaluatesEveryNode) {
  // reset() forgets what changed: tact 0 evaluates every node again (a fresh start is not a
  // solution of anything), here 6 evaluations as in the first run.
  const Network net = bench(kSmall);
  Simulator sim(net, Trace::event(net));
  const Value v11[] = {1, 1};
  sim.settle(v11);
  sim.clock();
  sim.reset();
  const Value v00[] = {0, 0};
  EXPECT_EQ(sim.settle(v00).evaluations, 6u);
  EXPECT_EQ(outputs(net, sim.state()), "01");
}

constexpr const char* kRing3 = "OUTPUT(a)\na = NOT(c)\nb = NOT(a)\nc = NOT(b)\n";

TEST(Simulator, RingOfThreeInvertersOscillatesInTactZero) {
  const Network net = bench(kRing3);
  IterationOptions options;
  options.change_limit = 10;
  Simulator sim(net, Trace::event(net), options);
  const IterationResult& r = sim.settle({});
  EXPECT_EQ(r.status, IterationStatus::oscillation);
  EXPECT_EQ(names(net, r.oscillating), "a b c");
  // Simple iteration from 000: 111, 000, ... a cycle of two states.
  ASSERT_EQ(r.cycle.size(), 2u);
  EXPECT_GT(r.changes[var(net, "a").index()], 10u);
  EXPECT_EQ(sim.tact(), 1u);
  sim.clock();
  // The state it stopped in is no solution: the next tact oscillates again, although no input
  // and no register changed.
  const IterationResult& again = sim.settle({});
  EXPECT_EQ(again.status, IterationStatus::oscillation);
  EXPECT_EQ(names(net, again.oscillating), "a b c");
}

TEST(Simulator, ForceUnknownFailsOnABinaryDomain) {
  const Network net = bench(kRing3);
  IterationOptions options;
  options.change_limit = 10;
  Simulator sim(net, Trace::event(net), options);
  const IterationResult& r = sim.settle({});
  ASSERT_EQ(r.status, IterationStatus::oscillation);
  const std::vector<VarId> oscillating = r.oscillating;
  const State before = sim.state();
  EXPECT_FALSE(sim.force_unknown(oscillating));
  EXPECT_EQ(sim.state(), before);
}

TEST(Simulator, ForceUnknownPutsKleeneNodesAtXAndTheTactSettles) {
  // The ring in Kleene logic, and y = a AND e read from it: after forcing a b c to X, settling
  // the tact again gives X everywhere the ring reaches, and it stays solved afterwards.
  const Network net = test::parse_or_fail(
      "input e : kleene3\n"
      "node a : kleene3 = not(c)\nnode b : kleene3 = not(a)\nnode c : kleene3 = not(b)\n"
      "node y : kleene3 = and(a, e)\noutput a, b, c, y\n");
  IterationOptions options;
  options.change_limit = 10;
  Simulator sim(net, Trace::event(net), options);
  const Value one[] = {1};  // kleene3 codes: 0, 1, X
  const IterationResult& r = sim.settle(one);
  ASSERT_EQ(r.status, IterationStatus::oscillation);
  EXPECT_EQ(names(net, r.oscillating), "a b c y");
  const std::vector<VarId> oscillating = r.oscillating;
  ASSERT_TRUE(sim.force_unknown(oscillating));
  EXPECT_EQ(outputs(net, sim.state()), "XXXX");
  const IterationResult& settled = sim.resettle();
  EXPECT_EQ(settled.status, IterationStatus::solved);
  EXPECT_EQ(outputs(net, sim.state()), "XXXX");
  EXPECT_EQ(sim.tact(), 1u);  // still tact 0
  sim.clock();
  // e = 0 forces y to 0 in Kleene logic; the ring stays X.
  const Value zero[] = {0};
  EXPECT_EQ(sim.settle(zero).status, IterationStatus::solved);
  EXPECT_EQ(outputs(net, sim.state()), "XXX0");
}

// The level-sensitive latch q = en AND d OR NOT en AND q, solved by iteration. Outputs q.
constexpr const char* kLatch = R"(INPUT(en)
INPUT(d)
OUTPUT(q)
ne = NOT(en)
t1 = AND(en, d)
t2 = AND(ne, q)
q = OR(t1, t2)
)";

// en d per tact: transparent (q = d) while en = 1, holding while en = 0.
const std::vector<std::string> latch_stimulus = {"11", "01", "00", "01", "10",
                                                 "00", "01", "11", "01"};
const std::vector<std::string> latch_outputs = {"1", "1", "1", "1", "0", "0", "0", "1", "1"};

TEST(Simulator, LatchHoldsItsValueUnderSeidel) {
  const Network net = bench(kLatch);
  Simulator sim(net, Trace::seidel(net));
  EXPECT_EQ(run(sim, latch_stimulus), latch_outputs);
}

VarId node(const Network& net, std::string_view name) { return var(net, name); }

TEST(Simulator, WhichHoldValueTheTraceFindsDependsOnTheCut) {
  // With en = 0 the latch has two solutions (q = t2 = 0 and q = t2 = 1): the trace picks one.
  // The order of the ranked trace with q cut, {ne t1}{t2}{q}, reads the held q and keeps it;
  // with t2 cut, {ne t1}{q}{t2}, q is computed from the t2 of the transparent phase (0) first,
  // and the latch forgets its 1 as soon as en falls.
  const Network net = bench(kLatch);
  const VarId ne = node(net, "ne"), t1 = node(net, "t1"), t2 = node(net, "t2"), q = node(net, "q");
  Simulator cut_q(net, Trace::steps({{ne, t1}, {t2}, {q}}));
  EXPECT_EQ(run(cut_q, latch_stimulus), latch_outputs);
  Simulator cut_t2(net, Trace::steps({{ne, t1}, {q}, {t2}}));
  EXPECT_EQ(run(cut_t2, latch_stimulus),
            (std::vector<std::string>{"1", "0", "0", "0", "0", "0", "0", "1", "0"}));
}

TEST(Simulator, LatchWithAHazardOscillatesUnderSimpleIteration) {
  // Simple (event-driven) iteration recomputes t1 and t2 from the same old state: when en falls,
  // t1 falls one step before t2 rises, q drops, and q and t2 then chase each other forever
  // (the static hazard of the latch, as a unit-delay model shows it).
  const Network net = bench(kLatch);
  IterationOptions options;
  options.change_limit = 20;
  Simulator sim(net, Trace::event(net), options);
  const Value v11[] = {1, 1}, v01[] = {0, 1};
  ASSERT_EQ(sim.settle(v11).status, IterationStatus::solved);
  EXPECT_EQ(outputs(net, sim.state()), "1");
  sim.clock();
  const IterationResult& r = sim.settle(v01);
  EXPECT_EQ(r.status, IterationStatus::oscillation);
  EXPECT_EQ(names(net, r.oscillating), "t2 q");
}

TEST(Simulator, HazardFreeLatchHoldsUnderSimpleIteration) {
  // With the consensus term d AND q the latch holds under the event trace too, as long as d does
  // not change in the tact in which en falls.
  const Network latch = bench(R"(INPUT(en)
INPUT(d)
OUTPUT(q)
ne = NOT(en)
t1 = AND(en, d)
t2 = AND(ne, q)
t3 = AND(d, q)
q = OR(t1, t2, t3)
)");
  Simulator sim(latch, Trace::event(latch));
  EXPECT_EQ(run(sim, {"11", "01", "00", "01", "10", "00", "01", "11", "01"}), latch_outputs);
}

// Inputs i0.., flip-flops q0.. and gates g0.. reading any earlier signal; flip-flop d reads a gate
// (d % 4 == 0 or 3), an input (1) or the next flip-flop (2: chains, and swaps when there are two).
std::string random_sequential_bench(std::mt19937_64& rng, int inputs, int dffs, int gates) {
  static constexpr const char* kKinds[] = {"AND", "NAND", "OR", "NOR", "XOR", "NOT", "BUFF"};
  std::string text;
  std::vector<std::string> signals;
  for (int i = 0; i < inputs; ++i) {
    text += "INPUT(i" + std::to_string(i) + ")\n";
    signals.push_back("i" + std::to_string(i));
  }
  for (int d = 0; d < dffs; ++d) signals.push_back("q" + std::to_string(d));
  for (int g = 0; g < gates; ++g) {
    const std::string kind = kKinds[rng() % 7];
    const int arity = kind == "NOT" || kind == "BUFF" ? 1 : 2 + static_cast<int>(rng() % 2);
    std::string line = "g" + std::to_string(g) + " = " + kind + "(";
    for (int a = 0; a < arity; ++a) line += (a ? ", " : "") + signals[rng() % signals.size()];
    text += line + ")\n";
    signals.push_back("g" + std::to_string(g));
  }
  for (int d = 0; d < dffs; ++d) {
    const std::string source = d % 4 == 1   ? "i" + std::to_string(rng() % inputs)
                               : d % 4 == 2 ? "q" + std::to_string((d + 1) % dffs)
                                            : "g" + std::to_string(rng() % gates);
    text += "q" + std::to_string(d) + " = DFF(" + source + ")\n";
  }
  text += "OUTPUT(g" + std::to_string(gates - 1) + ")\n";
  return text;
}

// 1 to 6 inputs, 2 to 9 flip-flops, 10 to 49 gates.
Network random_sequential(std::mt19937_64& rng) {
  const int inputs = 1 + static_cast<int>(rng() % 6);
  const int dffs = 2 + static_cast<int>(rng() % 8);
  return bench(random_sequential_bench(rng, inputs, dffs, 10 + static_cast<int>(rng() % 40)));
}

// Tact t of ten: busy (every input drawn), quiet (one flipped) or unchanged.
void draw_inputs(std::vector<Value>& in, int t, std::mt19937_64& rng) {
  if (t % 10 < 3) {
    for (Value& v : in) v = rng() % 2;
  } else if (t % 10 < 7) {
    in[rng() % in.size()] ^= 1;
  }
}

// The sparse sweep's simulator clocks only the copies whose source changed (simulator.hpp,
// clean_); the buckets' (an observer turns the sweep off) clocks every register. Every state after
// each settle and each clock must agree, through tacts that change one input or all, a register
// set by hand, a second settle before the clock, and a reset.
TEST(Simulator, CopiesClockedFromWhatChangedEqualEveryRegisterClocked) {
  std::mt19937_64 rng(20261213);
  test::SilentObserver silent;
  IterationOptions observed;
  observed.observer = &silent;
  IterationOptions sparse;
  sparse.sweep = SweepForm::sparse;
  for (int trial = 0; trial < 30; ++trial) {
    const Network net = random_sequential(rng);
    const std::size_t inputs = net.inputs().size();
    Simulator every(net, test::levelized(net), observed);
    Simulator changed(net, test::levelized(net), sparse);
    std::vector<Value> in(inputs, 0);
    for (int t = 0; t < 50; ++t) {
      draw_inputs(in, t, rng);
      ASSERT_EQ(every.settle(in).status, IterationStatus::solved);
      ASSERT_EQ(changed.settle(in).status, IterationStatus::solved);
      if (t == 23) {
        ASSERT_EQ(every.resettle().status, IterationStatus::solved);
        ASSERT_EQ(changed.resettle().status, IterationStatus::solved);
      }
      ASSERT_EQ(changed.state(), every.state()) << "trial " << trial << " tact " << t;
      if (t == 17) {
        const VarId q = net.registers()[rng() % net.registers().size()];
        const Value flipped = every.state()[q.index()] ^ 1;
        every.set_register(q, flipped);
        changed.set_register(q, flipped);
      }
      ASSERT_TRUE(every.clock());
      ASSERT_TRUE(changed.clock());
      ASSERT_EQ(changed.state(), every.state()) << "trial " << trial << " clock " << t;
      if (t == 37) {
        every.reset();
        changed.reset();
      }
    }
  }
}

// With deferred followers and merged gates (IterationOptions::defer_internal) the outputs and the
// registers are exact after every settle and clock, without completing the state (the flip-flops
// reading deferred followers through their roots); completed, the state is the buckets'. Through
// the events of the test above, a switch to the event trace (which reads every variable, so the
// simulator completes the state first) and back, and active-structure tacts.
TEST(Simulator, DeferredNodesLeaveOutputsAndRegistersExact) {
  std::mt19937_64 rng(20261214);
  test::SilentObserver silent;
  IterationOptions observed;
  observed.observer = &silent;
  std::size_t deferred_seen = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Network net = random_sequential(rng);
    const std::size_t inputs = net.inputs().size();
    Simulator every(net, test::levelized(net), observed);
    std::vector<Simulator> deferring;
    IterationOptions o;
    o.defer_internal = true;
    for (SweepForm form : {SweepForm::sparse, SweepForm::adaptive}) {
      o.sweep = form;
      deferring.emplace_back(net, test::levelized(net), o);
    }
    // Built on the event trace, which defers nothing: its flip-flops read their own arguments
    // until the levelized trace comes at tact 3.
    deferring.emplace_back(net, Trace::event(net), o);
    // The flip-flops read a deferred follower through its root: their arguments may be stale.
    std::vector<VarId> exact(net.outputs().begin(), net.outputs().end());
    exact.insert(exact.end(), net.registers().begin(), net.registers().end());
    auto expect_exact = [&](Simulator& s, const char* when, int t) {
      for (VarId v : exact)
        ASSERT_EQ(s.state()[v.index()], every.state()[v.index()])
            << net.name(v) << ", trial " << trial << ", " << when << " " << t;
    };
    std::vector<Value> in(inputs, 0);
    for (int t = 0; t < 50; ++t) {
      draw_inputs(in, t, rng);
      if (t == 3) deferring.back().set_trace(test::levelized(net));
      if (t == 30 || t == 40) {
        every.set_trace(t == 30 ? Trace::event(net) : test::levelized(net));
        for (Simulator& s : deferring)
          s.set_trace(t == 30 ? Trace::event(net) : test::levelized(net));
      }
      if (t == 44 || t == 47) {
        every.set_active_structure(t == 44);
        for (Simulator& s : deferring) s.set_active_structure(t == 44);
      }
      ASSERT_EQ(every.settle(in).status, IterationStatus::solved);
      for (Simulator& s : deferring) {
        ASSERT_EQ(s.settle(in).status, IterationStatus::solved);
        if (t == 23) {
          ASSERT_EQ(s.resettle().status, IterationStatus::solved);
        }
        expect_exact(s, "tact", t);
        if (t % 7 == 0) {
          s.complete_state();
          ASSERT_EQ(s.state(), every.state()) << "trial " << trial << " tact " << t;
        }
      }
      if (t == 23) {
        ASSERT_EQ(every.resettle().status, IterationStatus::solved);
      }
      if (t == 17) {
        const VarId q = net.registers()[rng() % net.registers().size()];
        const Value flipped = every.state()[q.index()] ^ 1;
        every.set_register(q, flipped);
        for (Simulator& s : deferring) s.set_register(q, flipped);
      }
      ASSERT_TRUE(every.clock());
      for (Simulator& s : deferring) {
        ASSERT_TRUE(s.clock());
        expect_exact(s, "clock", t);
      }
      if (t == 37) {
        every.reset();
        for (Simulator& s : deferring) s.reset();
      }
    }
    deferred_seen += every.evaluations() > deferring[0].evaluations() ? 1 : 0;
  }
  // The circuits are a third followers: most trials defer some.
  EXPECT_GE(deferred_seen, 20u);
}

}  // namespace
}  // namespace mvl
