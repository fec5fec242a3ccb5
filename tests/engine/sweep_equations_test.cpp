// The deferred followers and merged gates of the levelized sweep
// (engine/iterate/sweep_equations.hpp), by hand: which buffers and inverters are deferred and
// which are kept, the roots and flips their readers read, a kept follower's operation turned by
// its chain, which gates merge into which hosts and over which leaves, the hosts' tables, and the
// values complete() writes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/compiled/eval_program.hpp"
#include "engine/iterate/sweep_equations.hpp"
#include "netlists/netlist_reader.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

using Op = EvalProgram::Op;

// n1 = NOT(g), n2 = NOT(n1), n3 = BUFF(n2): a chain off the gate g, read by z (a gate) and by the
// kept follower k; m = NOT(a) is read by the flip-flop q (which reads it through its root), o =
// NOT(c) is an output, w = NOT(a) is read by a gate of five arguments (no truth table), b = BUFF(c)
// and nb = NOT(b) a chain off an input read by y.
constexpr const char* kCircuit =
    "INPUT(a)\nINPUT(c)\nOUTPUT(z)\nOUTPUT(o)\nOUTPUT(k)\nOUTPUT(y)\nOUTPUT(f)\n"
    "g = AND(a, c)\nn1 = NOT(g)\nn2 = NOT(n1)\nn3 = BUFF(n2)\n"
    "z = OR(n1, n3, c)\nk = BUFF(n1)\n"
    "m = NOT(a)\nq = DFF(m)\no = NOT(c)\nw = NOT(a)\nf = AND(w, a, c, g, q)\n"
    "b = BUFF(c)\nnb = NOT(b)\ny = NAND(nb, a)\n";

struct Fixture {
  Network net = test::parse_or_fail(kCircuit, "bench");
  EvalProgram prog{net};
  std::uint32_t id(const char* name) const { return net.find(name)->index(); }
  std::vector<std::string> arg_names(const SweepEquations& eq, const char* name) const {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < eq.arity(id(name)); ++i)
      out.emplace_back(net.name(eq.arg(id(name), i)));
    return out;
  }
};

TEST(SweepEquations, DefersTheFollowersOnlyGatesRead) {
  Fixture f;
  const SweepEquations eq(f.net, f.prog, true);
  for (const char* name : {"n1", "n2", "n3", "b", "nb", "m"})
    EXPECT_TRUE(eq.deferred(f.id(name))) << name;
  // An output, read by a block of five arguments, an output again; and what is no follower.
  for (const char* name : {"o", "w", "k", "g", "z", "y", "f", "a", "q"})
    EXPECT_FALSE(eq.deferred(f.id(name))) << name;
  EXPECT_EQ(eq.deferred_count(), 6u);
  // The flip-flop reads m as a inverted; n3 is g itself.
  ASSERT_TRUE(eq.root(f.id("m")));
  EXPECT_EQ(eq.root(f.id("m"))->root.index(), f.id("a"));
  EXPECT_EQ(eq.root(f.id("m"))->flip, 1u);
  ASSERT_TRUE(eq.root(f.id("n3")));
  EXPECT_EQ(eq.root(f.id("n3"))->root.index(), f.id("g"));
  EXPECT_EQ(eq.root(f.id("n3"))->flip, 0u);
  EXPECT_FALSE(eq.root(f.id("k")));
  // z = OR(n1, n3, c) reads g inverted (n1), g itself (n3 = BUFF(NOT(NOT(g)))) and c.
  EXPECT_EQ(f.arg_names(eq, "z"), (std::vector<std::string>{"g", "g", "c"}));
  EXPECT_EQ(eq.flips(f.id("z")), 0b001u);
  EXPECT_EQ(eq.op(f.id("z")), Op::b_or);
  // y = NAND(nb, a): nb = NOT(BUFF(c)), so c inverted.
  EXPECT_EQ(f.arg_names(eq, "y"), (std::vector<std::string>{"c", "a"}));
  EXPECT_EQ(eq.flips(f.id("y")), 0b01u);
  // k = BUFF(n1), kept (an output), reads g: an inverter now, without a flip.
  EXPECT_EQ(f.arg_names(eq, "k"), (std::vector<std::string>{"g"}));
  EXPECT_EQ(eq.op(f.id("k")), Op::b_inv);
  EXPECT_EQ(eq.flips(f.id("k")), 0u);
  // Untouched: f reads w itself, and m its input.
  EXPECT_EQ(f.arg_names(eq, "f"), (std::vector<std::string>{"w", "a", "c", "g", "q"}));
  EXPECT_EQ(f.arg_names(eq, "m"), (std::vector<std::string>{"a"}));
  EXPECT_EQ(eq.op(f.id("m")), Op::b_inv);
}

TEST(SweepEquations, CompleteWritesEachDeferredFollowerFromItsRoot) {
  Fixture f;
  const SweepEquations eq(f.net, f.prog, true);
  for (const Value g : {Value{0}, Value{1}}) {
    for (const Value c : {Value{0}, Value{1}}) {
      State s(f.net.var_count(), 7);
      s[f.id("g")] = g;
      s[f.id("c")] = c;
      eq.complete(s.data());
      EXPECT_EQ(s[f.id("n1")], g ^ 1);
      EXPECT_EQ(s[f.id("n2")], g);
      EXPECT_EQ(s[f.id("n3")], g);
      EXPECT_EQ(s[f.id("b")], c);
      EXPECT_EQ(s[f.id("nb")], c ^ 1);
      // Nothing else is written.
      EXPECT_EQ(s[f.id("k")], 7u);
      EXPECT_EQ(s[f.id("o")], 7u);
    }
  }
}

// g1 merges into g2 and g2 into h (leaves d, c, a, b); x1, read through the inverter i1, into p
// (leaves c, a, e); of r's two gates only w1 fits (w2 would make five leaves); k1 is read by a
// flip-flop, so kept; u has no reader, so it is deferred with no host; t is read by v twice, once
// inverted (nt), so v = t | !t is 1 over the leaves a and b (padded to two).
constexpr const char* kMerges =
    "INPUT(a)\nINPUT(b)\nINPUT(c)\nINPUT(d)\nINPUT(e)\n"
    "OUTPUT(h)\nOUTPUT(p)\nOUTPUT(r)\nOUTPUT(s)\nOUTPUT(v)\n"
    "g1 = AND(a, b)\ng2 = OR(c, g1)\nh = NAND(g2, d)\n"
    "x1 = XOR(a, e)\ni1 = NOT(x1)\np = AND(i1, c)\n"
    "w1 = AND(a, b)\nw2 = AND(c, d)\nr = OR(w1, w2, e)\n"
    "k1 = AND(a, c)\nq = DFF(k1)\ns = OR(k1, q)\n"
    "u = NAND(a, b)\n"
    "t = AND(a, b)\nnt = NOT(t)\nv = OR(t, nt)\n";

TEST(SweepEquations, MergesTheGatesThatOneGateReads) {
  Fixture f{test::parse_or_fail(kMerges, "bench")};
  const SweepEquations eq(f.net, f.prog, true);
  for (const char* name : {"g1", "g2", "x1", "i1", "w1", "u", "t", "nt"})
    EXPECT_TRUE(eq.deferred(f.id(name))) << name;
  for (const char* name : {"h", "p", "r", "w2", "k1", "s", "v"})
    EXPECT_FALSE(eq.deferred(f.id(name))) << name;
  EXPECT_EQ(eq.deferred_count(), 8u);
  EXPECT_EQ(f.arg_names(eq, "h"), (std::vector<std::string>{"d", "c", "a", "b"}));
  EXPECT_EQ(f.arg_names(eq, "p"), (std::vector<std::string>{"c", "a", "e"}));
  EXPECT_EQ(f.arg_names(eq, "r"), (std::vector<std::string>{"w2", "e", "a", "b"}));
  EXPECT_EQ(f.arg_names(eq, "v"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(f.arg_names(eq, "s"), (std::vector<std::string>{"k1", "q"}));
  for (const char* name : {"h", "p", "r", "v"}) {
    EXPECT_TRUE(eq.hosts(f.id(name))) << name;
    EXPECT_TRUE(eq.needs_table(f.id(name))) << name;
  }
  EXPECT_FALSE(eq.hosts(f.id("s")));
  EXPECT_FALSE(eq.needs_table(f.id("s")));
  EXPECT_FALSE(eq.root(f.id("g1")));  // a merged gate is no follower
  // The tables over the leaves, bit sum(leaf_i << i), written out (index bits past the leaves
  // repeat the first: their values there are those with the first leaf's).
  auto bit = [](unsigned index, unsigned i) { return (index >> i) & 1u; };
  for (unsigned index = 0; index < 16; ++index) {
    const unsigned d = bit(index, 0), c = bit(index, 1), a = bit(index, 2), b = bit(index, 3);
    EXPECT_EQ((*eq.table(f.id("h")) >> index) & 1, ((c | (a & b)) & d) ^ 1) << index;
    const unsigned pc = bit(index, 0), pa = bit(index, 1), pe = bit(index, 2);
    EXPECT_EQ((*eq.table(f.id("p")) >> index) & 1, ((pa ^ pe) ^ 1) & pc) << index;
    const unsigned rw2 = bit(index, 0), re = bit(index, 1), ra = bit(index, 2), rb = bit(index, 3);
    EXPECT_EQ((*eq.table(f.id("r")) >> index) & 1, (ra & rb) | rw2 | re) << index;
    EXPECT_EQ((*eq.table(f.id("v")) >> index) & 1, 1u) << index;
  }
}

// From every assignment of the inputs and the register, the state every node's equation gives;
// complete() writes each deferred node's value there from the others' (g2 after g1, nt after t).
TEST(SweepEquations, CompleteWritesTheMergedGates) {
  Fixture f{test::parse_or_fail(kMerges, "bench")};
  const SweepEquations eq(f.net, f.prog, true);
  std::vector<VarId> free(f.net.inputs().begin(), f.net.inputs().end());
  free.push_back(*f.net.find("q"));
  for (unsigned bits = 0; bits < (1u << free.size()); ++bits) {
    State want(f.net.var_count(), 0);
    for (std::size_t i = 0; i < free.size(); ++i) want[free[i].index()] = (bits >> i) & 1u;
    // Acyclic: as many passes as nodes settle it.
    for (std::size_t pass = 0; pass < f.net.nodes().size(); ++pass)
      for (VarId v : f.net.nodes()) want[v.index()] = f.prog.eval(v.index(), want.data(), nullptr);
    State got = want;
    for (VarId v : f.net.nodes())
      if (eq.deferred(v.index())) got[v.index()] = 7;
    eq.complete(got.data());
    EXPECT_EQ(got, want) << bits;
  }
}

// What the deferral leaves out of the sweep on three ISCAS-89 circuits (the figures that
// sweep_equations.hpp and README quote): the followers deferred, and the gates merged or without
// readers, of those that are no deferred follower.
TEST(SweepEquations, DefersOnTheIscasCircuits) {
  MVL_REQUIRE_SHARED();
  struct Count {
    const char* circuit;
    std::size_t nodes, followers, merged;
  };
  for (const Count& c : {Count{"s9234", 5597, 3548, 1045}, Count{"s13207", 7951, 5257, 1112},
                         Count{"s15850", 9772, 6237, 1848}}) {
    Diagnostics diags;
    const auto net =
        load_netlist(test::shared_dir() + "/netlists/iscas89/" + c.circuit + ".bench", diags);
    ASSERT_TRUE(net) << diags.to_string();
    const EvalProgram prog(*net);
    const SweepEquations eq(*net, prog, true);
    std::size_t followers = 0;
    for (VarId v : net->nodes()) followers += eq.root(v.index()) ? 1 : 0;
    EXPECT_EQ(net->nodes().size(), c.nodes) << c.circuit;
    EXPECT_EQ(followers, c.followers) << c.circuit;
    EXPECT_EQ(eq.deferred_count() - followers, c.merged) << c.circuit;
  }
}

// A register that does more than copy its argument reads it as the Network has it: kept.
TEST(SweepEquations, OnlyACopyRegisterReadsThroughARoot) {
  const Network net = test::parse_or_fail(
      "input a, c\nnode n = not(a)\nnode k = not(c)\nnode z = and(n, k)\n"
      "register q = buf(n)\nregister p = and(k, a)\noutput z\n");
  const EvalProgram prog(net);
  const SweepEquations eq(net, prog, true);
  EXPECT_TRUE(eq.deferred(net.find("n")->index()));
  EXPECT_FALSE(eq.deferred(net.find("k")->index()));
}

TEST(SweepEquations, WithoutDeferralTheyAreTheNetworks) {
  Fixture f;
  const SweepEquations eq(f.net, f.prog, false);
  EXPECT_EQ(eq.deferred_count(), 0u);
  for (VarId v : f.net.nodes()) {
    EXPECT_FALSE(eq.deferred(v.index()));
    EXPECT_EQ(eq.op(v.index()), f.prog.op(v.index()));
    EXPECT_EQ(eq.flips(v.index()), 0u);
    ASSERT_EQ(eq.arity(v.index()), f.net.args(v).size());
    for (std::size_t i = 0; i < f.net.args(v).size(); ++i)
      EXPECT_EQ(eq.arg(v.index(), i), f.net.args(v)[i]);
  }
}

// Bit sum(arg_i << i) of the table of NAND(!a0, a1), at every index (the slots past the arity
// repeat the first, so they do not count).
TEST(SweepEquations, TruthTableTakesTheFlips) {
  const auto t = SweepEquations::truth_table(Op::b_nand, 2, 0b01);
  ASSERT_TRUE(t);
  for (unsigned index = 0; index < 16; ++index) {
    const unsigned a0 = index & 1, a1 = (index >> 1) & 1;
    EXPECT_EQ((*t >> index) & 1, ((a0 ^ 1) & a1) ^ 1) << index;
  }
  EXPECT_FALSE(SweepEquations::truth_table(Op::b_and, 5));
  EXPECT_FALSE(SweepEquations::truth_table(Op::q_and, 2));
}

}  // namespace
}  // namespace mvl
