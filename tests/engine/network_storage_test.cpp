// The compact storage of a Network: the flat name index, locations as file runs, register initial
// values by register, and blocks shared between nodes of one kind and domains, which compute what
// a block of their own computed.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/network_builder.hpp"
#include "netlists/bench/bench_reader.hpp"

namespace mvl {
namespace {

EquationSpec eq(const char* kind, std::vector<std::string> args) {
  EquationSpec e;
  e.kind = kind;
  for (auto& a : args) e.args.push_back({a, {}});
  return e;
}

// `nodes` nodes n64... over 64 inputs n0..n63, each reading the one before it and one earlier
// (every tenth node the one before it twice).
Network generated(std::size_t nodes) {
  NetworkBuilder b;
  for (std::size_t i = 0; i < 64; ++i) b.add_input("n" + std::to_string(i), b.bit_domain(), {});
  const char* kinds[] = {"and", "nand", "or", "nor", "xor", "xnor"};
  for (std::size_t i = 64; i < 64 + nodes; ++i) {
    const std::size_t other = i % 10 == 0 ? i - 1 : i * 7919 % (i - 1);
    b.add_node("n" + std::to_string(i), b.bit_domain(),
               eq(kinds[i % 6], {"n" + std::to_string(i - 1), "n" + std::to_string(other)}), {});
  }
  Diagnostics diags;
  auto net = b.build(diags);
  EXPECT_TRUE(net) << diags.to_string();
  return std::move(*net);
}

TEST(NetworkStorage, NameIndexFindsEveryNameAndNoOther) {
  const Network net = generated(20000);
  ASSERT_EQ(net.var_count(), 20064u);
  for (std::size_t i = 0; i < net.var_count(); ++i) {
    const VarId v(static_cast<std::uint32_t>(i));
    EXPECT_EQ(net.name(v), "n" + std::to_string(i));
    auto found = net.find(net.name(v));
    ASSERT_TRUE(found) << net.name(v);
    EXPECT_EQ(*found, v);
  }
  for (const char* absent : {"n20064", "n-1", "N1", "", "n01", "n1 ", "m5"})
    EXPECT_FALSE(net.find(absent)) << absent;
  EXPECT_FALSE(Network().find("n0"));
}

TEST(NetworkStorage, FanoutsAreTheReadersOnceInOrder) {
  const Network net = generated(3000);
  std::vector<std::vector<VarId>> expected(net.var_count());
  std::size_t twice = 0;  // nodes that read one variable twice
  for (VarId node : net.nodes()) {
    for (VarId a : net.args(node)) {
      auto& f = expected[a.index()];
      if (f.empty() || f.back() != node)
        f.push_back(node);
      else
        ++twice;
    }
  }
  EXPECT_GT(twice, 0u);
  for (std::size_t i = 0; i < net.var_count(); ++i) {
    auto f = net.fanout(VarId(static_cast<std::uint32_t>(i)));
    EXPECT_EQ(std::vector<VarId>(f.begin(), f.end()), expected[i]) << i;
  }
}

TEST(NetworkStorage, SharedBlocksComputeEveryTruthTable) {
  NetworkBuilder b;
  for (const char* in : {"a", "b", "c"}) b.add_input(in, b.bit_domain(), {});
  struct Gate {
    const char* kind;
    unsigned (*f)(unsigned, unsigned, unsigned);
  };
  const Gate gates[] = {
      {"and", [](unsigned a, unsigned b, unsigned c) { return a & b & c; }},
      {"nand", [](unsigned a, unsigned b, unsigned c) { return 1 ^ (a & b & c); }},
      {"or", [](unsigned a, unsigned b, unsigned c) { return a | b | c; }},
      {"nor", [](unsigned a, unsigned b, unsigned c) { return 1 ^ (a | b | c); }},
      {"xor", [](unsigned a, unsigned b, unsigned c) { return a ^ b ^ c; }},
      {"xnor", [](unsigned a, unsigned b, unsigned c) { return 1 ^ a ^ b ^ c; }},
  };
  // Each kind three times over (a, b, c) and once over (c, a, b): four nodes, one block.
  for (const Gate& g : gates)
    for (int k = 0; k < 4; ++k)
      b.add_node(std::string(g.kind) + std::to_string(k), b.bit_domain(),
                 k < 3 ? eq(g.kind, {"a", "b", "c"}) : eq(g.kind, {"c", "a", "b"}), {});
  b.add_node("not0", b.bit_domain(), eq("not", {"a"}), {});
  b.add_node("not1", b.bit_domain(), eq("not", {"b"}), {});
  Diagnostics diags;
  auto net = b.build(diags);
  ASSERT_TRUE(net) << diags.to_string();
  std::vector<Value> scratch(net->max_arity());
  for (const Gate& g : gates) {
    const std::string kind = g.kind;
    const VarId first = *net->find(kind + "0");
    for (int k = 1; k < 4; ++k)
      EXPECT_EQ(&net->block(*net->find(kind + std::to_string(k))), &net->block(first)) << kind;
    for (const Gate& other : gates) {
      if (&other != &g) {
        EXPECT_NE(&net->block(*net->find(std::string(other.kind) + "0")), &net->block(first));
      }
    }
    for (unsigned bits = 0; bits < 8; ++bits) {
      State s = net->first_state();
      const unsigned a = bits & 1, bb = (bits >> 1) & 1, c = bits >> 2;
      s[net->find("a")->index()] = a;
      s[net->find("b")->index()] = bb;
      s[net->find("c")->index()] = c;
      for (int k = 0; k < 4; ++k) {
        const VarId v = *net->find(kind + std::to_string(k));
        EXPECT_EQ(net->eval(v, s, scratch), g.f(a, bb, c)) << kind << k << " bits " << bits;
        EXPECT_EQ(net->block_kind(v), kind);
      }
      EXPECT_EQ(net->eval(*net->find("not0"), s, scratch), 1 ^ a);
      EXPECT_EQ(net->eval(*net->find("not1"), s, scratch), 1 ^ bb);
    }
  }
  EXPECT_EQ(&net->block(*net->find("not0")), &net->block(*net->find("not1")));
  EXPECT_EQ(net->block_kind(*net->find("a")), "");
}

TEST(NetworkStorage, LocationsKeepTheirFiles) {
  NetworkBuilder b;
  b.add_input("a", b.bit_domain(), {"one.mvl", 1, 7});
  b.add_input("b", b.bit_domain(), {"two.mvl", 2, 3});
  b.add_node("x", b.bit_domain(), eq("and", {"a", "b"}), {"two.mvl", 5, 1});
  b.add_node("y", b.bit_domain(), eq("not", {"x"}), {"one.mvl", 9, 4});
  b.add_node("z", b.bit_domain(), eq("not", {"y"}), {});
  Diagnostics diags;
  auto net = b.build(diags);
  ASSERT_TRUE(net) << diags.to_string();
  EXPECT_EQ(net->loc(*net->find("a")).to_string(), "one.mvl:1:7");
  EXPECT_EQ(net->loc(*net->find("b")).to_string(), "two.mvl:2:3");
  EXPECT_EQ(net->loc(*net->find("x")).to_string(), "two.mvl:5:1");
  EXPECT_EQ(net->loc(*net->find("y")).to_string(), "one.mvl:9:4");
  EXPECT_EQ(net->loc(*net->find("z")).to_string(), "");
}

TEST(NetworkStorage, InitialValuesByRegister) {
  const std::string text =
      "INPUT(a)\nq1 = DFF(a)\nx = NOT(q1)\nq2 = DFF(x)\nq3 = DFF(q2)\nOUTPUT(q3)\n";
  Diagnostics diags;
  auto net = read_bench(text, "t.bench", diags);
  ASSERT_TRUE(net) << diags.to_string();
  ASSERT_EQ(net->registers().size(), 3u);
  for (VarId r : net->registers()) {
    EXPECT_EQ(net->initial_value(r), 0u);
    EXPECT_TRUE(net->initial_given(r));
  }
  // Not registers: nothing given.
  EXPECT_FALSE(net->initial_given(*net->find("a")));
  EXPECT_FALSE(net->initial_given(*net->find("x")));
  EXPECT_EQ(net->initial_value(*net->find("x")), 0u);
  EXPECT_EQ(net->loc(*net->find("q2")).to_string(), "t.bench:4:1");
}

}  // namespace
}  // namespace mvl
