// Structure of networks built directly with NetworkBuilder: parts, cyclic components, the feedback
// cut and the ranks, on the spec's Figure 1 (two encodings of x5), system (10), chains, mixed
// domains and saturated products. Every rank table is also checked against the rank equation
// rank = 1 + max over arguments (inputs and cut vertices read as 0).
#include "engine/structure/structure.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "engine/domain.hpp"
#include "engine/network_builder.hpp"

namespace mvl {
namespace {

// A few lines per network: inputs, nodes with their block, build without any diagnostic.
class Net {
 public:
  DomainId bit() const { return b_.bit_domain(); }
  DomainId domain(const std::string& name, std::size_t k) {
    return b_.add_domain(make_numbered_domain(name, k), {}, diags_);
  }
  void input(const std::string& name, DomainId d) { b_.add_input(name, d, {}); }
  void input(const std::string& name) { input(name, bit()); }
  void node(const std::string& name, DomainId d, const std::string& kind,
            std::initializer_list<const char*> args,
            std::vector<std::vector<std::string>> rows = {}, std::vector<std::string> params = {}) {
    EquationSpec eq;
    eq.kind = kind;
    for (const char* a : args) eq.args.push_back(ArgRef{a, {}});
    for (auto& r : rows) eq.rows.push_back(TableRow{std::move(r), {}});
    for (auto& p : params) eq.params.push_back(BlockParam{std::move(p), {}});
    b_.add_node(name, d, std::move(eq), {});
  }
  void node(const std::string& name, const std::string& kind,
            std::initializer_list<const char*> args,
            std::vector<std::vector<std::string>> rows = {}) {
    node(name, bit(), kind, args, std::move(rows));
  }
  Network build() {
    auto net = b_.build(diags_);
    EXPECT_TRUE(net.has_value());
    for (const auto& d : diags_.items()) ADD_FAILURE() << d.to_string();
    return net ? std::move(*net) : Network{};
  }

 private:
  NetworkBuilder b_;
  Diagnostics diags_;
};

std::vector<std::string> names(const Network& net, const std::vector<VarId>& vars) {
  std::vector<std::string> out;
  for (VarId v : vars) out.emplace_back(net.name(v));
  return out;
}

std::map<std::string, std::uint32_t> rank_table(const Network& net, const Structure& s) {
  std::map<std::string, std::uint32_t> out;
  for (VarId v : net.nodes()) out[std::string(net.name(v))] = s.rank(v);
  return out;
}

using Names = std::vector<std::string>;
using Ranks = std::map<std::string, std::uint32_t>;

// The rank equation, the rank sets and the rank order, recomputed independently; also the cut's
// validity on the core's digraph and the parts of every variable.
void check_consistency(const Network& net, const Structure& s) {
  for (VarId v : net.inputs()) {
    EXPECT_EQ(s.part(v), Part::input);
    EXPECT_EQ(s.rank(v), 0u);
    EXPECT_FALSE(s.is_cut(v));
  }
  std::uint32_t levels = 0;
  for (VarId v : net.nodes()) {
    std::uint32_t expected = 1;
    for (VarId a : net.args(v)) {
      const std::uint32_t r = net.is_input(a) || s.is_cut(a) ? 0 : s.rank(a);
      expected = std::max(expected, r + 1);
    }
    EXPECT_EQ(s.rank(v), expected) << net.name(v);
    levels = std::max(levels, s.rank(v));
  }
  ASSERT_EQ(s.rank_count(), levels);
  std::vector<VarId> order;
  for (std::uint32_t l = 1; l <= levels; ++l) {
    const auto& set = s.rank_sets()[l - 1];
    EXPECT_FALSE(set.empty());
    EXPECT_TRUE(std::is_sorted(set.begin(), set.end()));
    for (VarId v : set) EXPECT_EQ(s.rank(v), l);
    order.insert(order.end(), set.begin(), set.end());
  }
  EXPECT_EQ(order, s.rank_order());
  EXPECT_EQ(order.size(), net.nodes().size());

  // The cut lies in the core and breaks every cycle of the core.
  std::vector<std::uint32_t> local(net.var_count(), UINT32_MAX);
  for (std::uint32_t i = 0; i < s.core().size(); ++i) local[s.core()[i].index()] = i;
  Digraph g{static_cast<std::uint32_t>(s.core().size()), {}};
  for (VarId v : s.core()) {
    for (VarId a : net.args(v)) {
      if (local[a.index()] != UINT32_MAX) g.edges.emplace_back(local[a.index()], local[v.index()]);
    }
  }
  std::vector<std::uint32_t> cut;
  std::uint64_t product = 1;
  for (VarId v : s.cut()) {
    ASSERT_NE(local[v.index()], UINT32_MAX) << net.name(v) << " is cut but not in the core";
    EXPECT_TRUE(s.is_cut(v));
    cut.push_back(local[v.index()]);
    product *= net.domain(v).size();
  }
  EXPECT_TRUE(is_feedback_cut(g, cut));
  if (!s.cut_product_saturated()) {
    EXPECT_EQ(s.cut_product(), product);
  }
  std::size_t cut_count = 0;
  for (std::uint32_t i = 0; i < net.var_count(); ++i) cut_count += s.is_cut(VarId(i));
  EXPECT_EQ(cut_count, s.cut().size());

  // Parts partition the nodes, and each list matches part().
  for (auto [list, part] :
       {std::pair{&s.input_acyclic(), Part::input_acyclic}, std::pair{&s.core(), Part::core},
        std::pair{&s.output_acyclic(), Part::output_acyclic}}) {
    EXPECT_TRUE(std::is_sorted(list->begin(), list->end()));
    for (VarId v : *list) EXPECT_EQ(s.part(v), part) << net.name(v);
  }
  EXPECT_EQ(s.input_acyclic().size() + s.core().size() + s.output_acyclic().size(),
            net.nodes().size());
}

// Figure 1 with x5 = NOT(x4 AND NOT x6) as a two-input truth table; nodes before inputs.
Network figure1_table() {
  Net n;
  n.node("x1", "and", {"x9", "x10"});
  n.node("x2", "not", {"x1"});
  n.node("x3", "nand", {"x4", "x11"});
  n.node("x4", "nand", {"x1", "x3", "x5"});
  n.node("x5", "table", {"x4", "x6"}, {{"1", "0", "0"}, {"-", "-", "1"}});
  n.node("x6", "or", {"x2", "x5"});
  n.node("x7", "xnor", {"x4", "x6"});
  n.node("x8", "xor", {"x2", "x5"});
  n.input("x9");
  n.input("x10");
  n.input("x11");
  return n.build();
}

// Figure 1 with an extra node nx6 = NOT x6 and x5 = NAND(x4, nx6).
Network figure1_nand() {
  Net n;
  n.input("x9");
  n.input("x10");
  n.input("x11");
  n.node("x1", "and", {"x9", "x10"});
  n.node("x2", "not", {"x1"});
  n.node("x3", "nand", {"x4", "x11"});
  n.node("x4", "nand", {"x1", "x3", "x5"});
  n.node("x5", "nand", {"x4", "nx6"});
  n.node("x6", "or", {"x2", "x5"});
  n.node("x7", "xnor", {"x4", "x6"});
  n.node("x8", "xor", {"x2", "x5"});
  n.node("nx6", "not", {"x6"});
  return n.build();
}

TEST(Structure, Figure1WithTruthTable) {
  const Network net = figure1_table();
  const Structure s = Structure::compute(net);
  check_consistency(net, s);
  EXPECT_EQ(names(net, s.input_acyclic()), (Names{"x1", "x2"}));
  EXPECT_EQ(names(net, s.core()), (Names{"x3", "x4", "x5", "x6"}));
  EXPECT_EQ(names(net, s.output_acyclic()), (Names{"x7", "x8"}));
  ASSERT_EQ(s.cyclic_components().size(), 1u);
  EXPECT_EQ(names(net, s.cyclic_components()[0]), (Names{"x3", "x4", "x5", "x6"}));
  EXPECT_EQ(s.cut_product(), 4u);
  EXPECT_FALSE(s.cut_product_saturated());
  EXPECT_TRUE(s.cut_exact());
  EXPECT_EQ(names(net, s.cut()), (Names{"x4", "x5"}));
  // x3 reads x4 (cut) and x11; x6 reads x2 (2) and x5 (cut); x5 reads x4 (cut) and x6 (3).
  EXPECT_EQ(
      rank_table(net, s),
      (Ranks{
          {"x1", 1}, {"x2", 2}, {"x3", 1}, {"x4", 2}, {"x5", 4}, {"x6", 3}, {"x7", 4}, {"x8", 3}}));
  ASSERT_EQ(s.rank_count(), 4u);
  EXPECT_EQ(names(net, s.rank_sets()[0]), (Names{"x1", "x3"}));
  EXPECT_EQ(names(net, s.rank_sets()[1]), (Names{"x2", "x4"}));
  EXPECT_EQ(names(net, s.rank_sets()[2]), (Names{"x6", "x8"}));
  EXPECT_EQ(names(net, s.rank_sets()[3]), (Names{"x5", "x7"}));
  EXPECT_EQ(names(net, s.rank_order()), (Names{"x1", "x3", "x2", "x4", "x6", "x8", "x5", "x7"}));
  for (const char* in : {"x9", "x10", "x11"}) EXPECT_EQ(s.part(*net.find(in)), Part::input);
}

TEST(Structure, Figure1WithNandAndInverter) {
  const Network net = figure1_nand();
  const Structure s = Structure::compute(net);
  check_consistency(net, s);
  EXPECT_EQ(names(net, s.input_acyclic()), (Names{"x1", "x2"}));
  EXPECT_EQ(names(net, s.core()), (Names{"x3", "x4", "x5", "x6", "nx6"}));
  EXPECT_EQ(names(net, s.output_acyclic()), (Names{"x7", "x8"}));
  ASSERT_EQ(s.cyclic_components().size(), 1u);
  EXPECT_EQ(s.cut_product(), 4u);
  EXPECT_TRUE(s.cut_exact());
  EXPECT_EQ(names(net, s.cut()), (Names{"x4", "x5"}));
  EXPECT_EQ(rank_table(net, s), (Ranks{{"x1", 1},
                                       {"x2", 2},
                                       {"x3", 1},
                                       {"x4", 2},
                                       {"x5", 5},
                                       {"x6", 3},
                                       {"nx6", 4},
                                       {"x7", 4},
                                       {"x8", 3}}));
  EXPECT_EQ(s.rank_count(), 5u);
}

TEST(Structure, Figure1ByHeuristicStillHasAValidCut) {
  const Network net = figure1_table();
  CutOptions heuristic;
  heuristic.exact_max_component = 2;
  const Structure s = Structure::compute(net, heuristic);
  check_consistency(net, s);
  EXPECT_FALSE(s.cut_exact());
  EXPECT_GE(s.cut_product(), 4u);
  EXPECT_EQ(names(net, s.core()), (Names{"x3", "x4", "x5", "x6"}));
}

// x1 = XNOR(x1, x2), x2 = NAND(x1, x2): both read themselves, so both self-loops must be cut.
TEST(Structure, System10) {
  Net n;
  n.node("x1", "xnor", {"x1", "x2"});
  n.node("x2", "nand", {"x1", "x2"});
  const Network net = n.build();
  const Structure s = Structure::compute(net);
  check_consistency(net, s);
  EXPECT_TRUE(s.input_acyclic().empty());
  EXPECT_TRUE(s.output_acyclic().empty());
  EXPECT_EQ(names(net, s.core()), (Names{"x1", "x2"}));
  ASSERT_EQ(s.cyclic_components().size(), 1u);
  EXPECT_EQ(names(net, s.cut()), (Names{"x1", "x2"}));
  EXPECT_EQ(s.cut_product(), 4u);
  EXPECT_TRUE(s.cut_exact());
  EXPECT_EQ(rank_table(net, s), (Ranks{{"x1", 1}, {"x2", 1}}));
}

// Without the self-loops the two-cycle x1 <-> x2 needs one cut vertex: product 2.
TEST(Structure, TwoCycleWithoutSelfLoops) {
  Net n;
  n.input("a");
  n.node("x1", "nand", {"a", "x2"});
  n.node("x2", "nand", {"a", "x1"});
  const Network net = n.build();
  const Structure s = Structure::compute(net);
  check_consistency(net, s);
  EXPECT_EQ(names(net, s.core()), (Names{"x1", "x2"}));
  EXPECT_EQ(s.cut().size(), 1u);
  EXPECT_EQ(s.cut_product(), 2u);
  EXPECT_EQ(s.rank_count(), 2u);
}

TEST(Structure, AcyclicChainRanksOneToN) {
  Net n;
  n.input("a");
  n.node("c1", "not", {"a"});
  const int length = 12;
  std::vector<std::string> nodes{"c1"};
  for (int i = 2; i <= length; ++i) {
    nodes.push_back("c" + std::to_string(i));
    n.node(nodes.back(), "buf", {nodes[nodes.size() - 2].c_str()});
  }
  const Network net = n.build();
  const Structure s = Structure::compute(net);
  check_consistency(net, s);
  EXPECT_TRUE(s.core().empty());
  EXPECT_TRUE(s.cyclic_components().empty());
  EXPECT_TRUE(s.output_acyclic().empty());
  EXPECT_EQ(names(net, s.input_acyclic()), nodes);
  EXPECT_TRUE(s.cut().empty());
  EXPECT_EQ(s.cut_product(), 1u);
  EXPECT_TRUE(s.cut_exact());
  ASSERT_EQ(s.rank_count(), static_cast<std::uint32_t>(length));
  for (int i = 1; i <= length; ++i) {
    EXPECT_EQ(s.rank(*net.find("c" + std::to_string(i))), static_cast<std::uint32_t>(i));
  }
  EXPECT_EQ(names(net, s.rank_order()), nodes);
}

TEST(Structure, EmptyAndInputOnlyNetworks) {
  Net n;
  n.input("a");
  const Network net = n.build();
  const Structure s = Structure::compute(net);
  EXPECT_EQ(s.rank_count(), 0u);
  EXPECT_TRUE(s.rank_order().empty());
  EXPECT_EQ(s.part(VarId(0)), Part::input);
  EXPECT_EQ(s.cut_product(), 1u);
}

// A self-loop is a cyclic component of one vertex; a node without arguments has rank 1; nodes
// reading the core through several steps are output acyclic.
TEST(Structure, SelfLoopConstantAndOutputChain) {
  Net n;
  const DomainId k3 = n.domain("k3", 3);
  n.input("a");
  n.node("hold", "or", {"a", "hold"});
  n.node("k", k3, "const", {}, {}, {"2"});
  n.node("m", k3, "succ", {"k"});
  n.node("o1", "not", {"hold"});
  n.node("o2", "and", {"o1", "a"});
  const Network net = n.build();
  const Structure s = Structure::compute(net);
  check_consistency(net, s);
  EXPECT_EQ(names(net, s.core()), (Names{"hold"}));
  ASSERT_EQ(s.cyclic_components().size(), 1u);
  EXPECT_EQ(names(net, s.cyclic_components()[0]), (Names{"hold"}));
  EXPECT_EQ(names(net, s.cut()), (Names{"hold"}));
  EXPECT_EQ(names(net, s.input_acyclic()), (Names{"k", "m"}));
  EXPECT_EQ(names(net, s.output_acyclic()), (Names{"o1", "o2"}));
  EXPECT_EQ(rank_table(net, s), (Ranks{{"hold", 1}, {"k", 1}, {"m", 2}, {"o1", 1}, {"o2", 2}}));
}

// Domain sizes decide the cut: a 2-cycle between a 3-valued and a 2-valued node is cut at the
// 2-valued one; two separate cycles give two cyclic components, ordered by their first node.
TEST(Structure, MixedDomainsChooseTheSmallerVertex) {
  Net n;
  const DomainId k3 = n.domain("k3", 3);
  const DomainId k4 = n.domain("k4", 4);
  n.node("z", k3, "table", {"y"}, {{"0", "2"}, {"1", "0"}});
  n.node("p", k4, "succ", {"q"});
  n.node("y", "table", {"z"}, {{"0", "1"}, {"-", "0"}});
  n.node("q", k4, "neg", {"p"});
  n.node("w", "table", {"z", "y"}, {{"-", "-", "1"}});
  const Network net = n.build();
  const Structure s = Structure::compute(net);
  check_consistency(net, s);
  ASSERT_EQ(s.cyclic_components().size(), 2u);
  EXPECT_EQ(names(net, s.cyclic_components()[0]), (Names{"z", "y"}));
  EXPECT_EQ(names(net, s.cyclic_components()[1]), (Names{"p", "q"}));
  EXPECT_EQ(names(net, s.core()), (Names{"z", "p", "y", "q"}));
  EXPECT_EQ(names(net, s.output_acyclic()), (Names{"w"}));
  EXPECT_EQ(names(net, s.cut()), (Names{"p", "y"}));
  EXPECT_EQ(s.cut_product(), 8u);
  EXPECT_TRUE(s.cut_exact());
  EXPECT_EQ(rank_table(net, s), (Ranks{{"z", 1}, {"p", 2}, {"y", 2}, {"q", 1}, {"w", 2}}));
}

// Nine self-looped 256-valued nodes: 2^72 does not fit in 64 bits.
TEST(Structure, HugeCutProductSaturates) {
  Net n;
  const DomainId byte = n.domain("byte", 256);
  std::vector<std::string> nodes;
  for (int i = 0; i < 9; ++i) nodes.push_back("r" + std::to_string(i));
  for (const auto& r : nodes) n.node(r, byte, "succ", {r.c_str()});
  const Network net = n.build();
  const Structure s = Structure::compute(net);
  check_consistency(net, s);
  EXPECT_EQ(names(net, s.cut()), nodes);
  EXPECT_TRUE(s.cut_product_saturated());
  EXPECT_EQ(s.cut_product(), UINT64_MAX);
  EXPECT_EQ(s.cyclic_components().size(), 9u);
}

}  // namespace
}  // namespace mvl
