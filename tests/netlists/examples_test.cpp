// The example netlists of netlists/examples: they load, have the inputs, nodes and outputs their
// headers describe, and their solutions, found here by brute force over every state of the nodes
// (independently of the engine's analyses), are the ones the spec and the headers state.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "netlists/netlist_reader.hpp"
#include "support/network_names.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

Network load(const std::string& relative) {
  Diagnostics diags;
  auto net = load_netlist(test::example(relative), diags);
  EXPECT_TRUE(diags.empty()) << diags.to_string();
  if (!net) throw std::runtime_error(relative + " did not load:\n" + diags.to_string());
  return std::move(*net);
}

using test::names;

using test::var;

// Every state of the nodes (inputs fixed) in which every equation holds: the solutions of (2).
std::vector<State> brute_force_solutions(const Network& net, const std::vector<Value>& inputs) {
  State s = net.first_state();
  for (std::size_t i = 0; i < inputs.size(); ++i) s[net.inputs()[i].index()] = inputs[i];
  const auto nodes = net.nodes();
  std::vector<Value> scratch(std::max<std::size_t>(net.max_arity(), 1));
  std::vector<State> out;
  for (;;) {
    bool solution = true;
    for (VarId n : nodes) solution = solution && net.eval(n, s, scratch) == s[n.index()];
    if (solution) out.push_back(s);
    std::size_t i = 0;
    for (; i < nodes.size(); ++i) {
      Value& digit = s[nodes[i].index()];
      if (++digit < net.domain(nodes[i]).size()) break;
      digit = 0;
    }
    if (i == nodes.size()) return out;
  }
}

// The values of the named variables in each state, as digit strings "10010000".
std::set<std::string> project(const Network& net, const std::vector<State>& states,
                              const std::vector<std::string>& vars) {
  std::set<std::string> out;
  for (const State& s : states) {
    std::string row;
    for (const auto& v : vars) row += net.format(var(net, v), s[var(net, v).index()]);
    out.insert(row);
  }
  return out;
}

// Nodes on a cycle of the structural graph without the inputs, by transitive closure (the cyclic
// core of the spec for these examples, which have no node between two cycles off a cycle).
std::set<std::string> nodes_on_cycles(const Network& net) {
  const std::size_t n = net.var_count();
  std::vector<std::vector<char>> reach(n, std::vector<char>(n, 0));
  for (VarId v : net.nodes())
    for (VarId a : net.args(v))
      if (!net.is_input(a)) reach[a.index()][v.index()] = 1;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      if (reach[i][k])
        for (std::size_t j = 0; j < n; ++j) reach[i][j] |= reach[k][j];
  std::set<std::string> out;
  for (VarId v : net.nodes())
    if (reach[v.index()][v.index()]) out.emplace(net.name(v));
  return out;
}

const std::vector<std::string> kX1toX8 = {"x1", "x2", "x3", "x4", "x5", "x6", "x7", "x8"};

TEST(Examples, Fig1BenchHasTheNodesOfTheSpec) {
  Network net = load("paper/fig1.bench");
  EXPECT_EQ(names(net, net.inputs()), (std::vector<std::string>{"x9", "x10", "x11"}));
  std::vector<std::string> nodes = kX1toX8;
  nodes.push_back("nx6");
  EXPECT_EQ(names(net, net.nodes()), nodes);
  EXPECT_EQ(names(net, net.outputs()), (std::vector<std::string>{"x7", "x8"}));
  std::vector<std::string> kinds;
  for (VarId v : net.nodes()) kinds.push_back(net.block_kind(v));
  EXPECT_EQ(kinds, (std::vector<std::string>{"and", "not", "nand", "nand", "nand", "or", "xnor",
                                             "xor", "not"}));
  EXPECT_EQ(names(net, net.args(var(net, "x5"))), (std::vector<std::string>{"x4", "nx6"}));
  EXPECT_EQ(names(net, net.args(var(net, "x4"))), (std::vector<std::string>{"x1", "x3", "x5"}));
  EXPECT_EQ(nodes_on_cycles(net), (std::set<std::string>{"x3", "x4", "x5", "x6", "nx6"}));
}

TEST(Examples, Fig1MvlHasTheNodesOfTheSpec) {
  Network net = load("paper/fig1.mvl");
  EXPECT_EQ(names(net, net.inputs()), (std::vector<std::string>{"x9", "x10", "x11"}));
  EXPECT_EQ(names(net, net.nodes()), kX1toX8);
  EXPECT_EQ(names(net, net.outputs()), (std::vector<std::string>{"x7", "x8"}));
  EXPECT_EQ(net.block_kind(var(net, "x5")), "table");
  EXPECT_EQ(names(net, net.args(var(net, "x5"))), (std::vector<std::string>{"x4", "x6"}));
  EXPECT_EQ(nodes_on_cycles(net), (std::set<std::string>{"x3", "x4", "x5", "x6"}));
}

TEST(Examples, Fig1HasTheThreeSolutionsOfThePaper) {
  const std::set<std::string> paper = {"10010000", "10011111", "10101101"};
  Network mvl = load("paper/fig1.mvl");
  EXPECT_EQ(project(mvl, brute_force_solutions(mvl, {1, 1, 1}), kX1toX8), paper);
  Network bench = load("paper/fig1.bench");
  auto bench_solutions = brute_force_solutions(bench, {1, 1, 1});
  EXPECT_EQ(project(bench, bench_solutions, kX1toX8), paper);
  for (const State& s : bench_solutions)
    EXPECT_EQ(s[var(bench, "nx6").index()], 1 - s[var(bench, "x6").index()]);
  // Both files are the same system for every input vector.
  for (Value in = 0; in < 8; ++in) {
    std::vector<Value> inputs = {in & 1, (in >> 1) & 1, (in >> 2) & 1};
    EXPECT_EQ(project(mvl, brute_force_solutions(mvl, inputs), kX1toX8),
              project(bench, brute_force_solutions(bench, inputs), kX1toX8))
        << in;
  }
}

// One step of simple iteration: every equation at once on the previous state.
State jacobi_step(const Network& net, const State& s) {
  State next = s;
  std::vector<Value> scratch(net.max_arity());
  for (VarId n : net.nodes()) next[n.index()] = net.eval(n, s, scratch);
  return next;
}

TEST(Examples, System10HasOneSolutionAndTheChainOfThePaper) {
  for (const char* file : {"paper/system10.bench", "paper/system10.mvl"}) {
    Network net = load(file);
    EXPECT_TRUE(net.inputs().empty()) << file;
    EXPECT_EQ(names(net, net.nodes()), (std::vector<std::string>{"x1", "x2"})) << file;
    EXPECT_EQ(names(net, net.outputs()), (std::vector<std::string>{"x1", "x2"})) << file;
    EXPECT_EQ(net.block_kind(var(net, "x1")), "xnor") << file;
    EXPECT_EQ(net.block_kind(var(net, "x2")), "nand") << file;
    EXPECT_EQ(project(net, brute_force_solutions(net, {}), {"x1", "x2"}),
              (std::set<std::string>{"01"}))
        << file;
    // 00 -> 11 -> 10 -> 01 -> 01
    State s = net.first_state();
    std::vector<std::string> chain;
    for (int i = 0; i < 5; ++i, s = jacobi_step(net, s))
      chain.push_back(*project(net, {s}, {"x1", "x2"}).begin());
    EXPECT_EQ(chain, (std::vector<std::string>{"00", "11", "10", "01", "01"})) << file;
  }
}

TEST(Examples, Window3HasTheSolutionsItsHeaderStates) {
  Network net = load("mvl/window3.mvl");
  EXPECT_EQ(names(net, net.inputs()), (std::vector<std::string>{"a", "b", "en"}));
  EXPECT_EQ(names(net, net.nodes()),
            (std::vector<std::string>{"m", "h", "q", "top", "up", "down"}));
  EXPECT_EQ(names(net, net.outputs()), (std::vector<std::string>{"q", "top", "up", "down"}));
  std::vector<std::string> kinds;
  for (VarId v : net.nodes()) kinds.push_back(net.block_kind(v));
  EXPECT_EQ(kinds, (std::vector<std::string>{"min", "table", "max", "literal", "succ", "neg"}));
  EXPECT_EQ(net.domain(var(net, "a")).name(), "k3");
  EXPECT_EQ(net.domain(var(net, "en")).name(), "bit");
  EXPECT_EQ(nodes_on_cycles(net), (std::set<std::string>{"m", "h", "q"}));

  std::size_t total = 0;
  for (Value a = 0; a < 3; ++a)
    for (Value b = 0; b < 3; ++b)
      for (Value en = 0; en < 2; ++en) {
        auto solutions = brute_force_solutions(net, {a, b, en});
        const std::size_t expected = en == 1 && a <= b ? b - a + 1 : 1;
        EXPECT_EQ(solutions.size(), expected) << a << b << en;
        total += solutions.size();
        std::set<Value> qs;
        for (const State& s : solutions) {
          const Value q = s[var(net, "q").index()];
          qs.insert(q);
          EXPECT_EQ(s[var(net, "top").index()], q == 2 ? 2u : 0u);
          EXPECT_EQ(s[var(net, "up").index()], (q + 1) % 3);
          EXPECT_EQ(s[var(net, "down").index()], 2 - q);
        }
        std::set<Value> expected_q;
        if (en == 1 && a <= b)
          for (Value q = a; q <= b; ++q) expected_q.insert(q);
        else
          expected_q.insert(a);
        EXPECT_EQ(qs, expected_q) << a << b << en;
      }
  EXPECT_EQ(total, 22u);
}

TEST(Examples, EveryExampleOpensWithAHeaderComment) {
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(test::example(""))) {
    const auto ext = entry.path().extension();
    if (ext != ".mvl" && ext != ".bench") continue;
    ++files;
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    EXPECT_TRUE(first.size() > 2 && first[0] == '#') << entry.path();
    Diagnostics diags;
    EXPECT_TRUE(load_netlist(entry.path().string(), diags)) << diags.to_string();
  }
  EXPECT_GE(files, 5);
}

}  // namespace
}  // namespace mvl
