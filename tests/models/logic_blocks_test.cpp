// Exhaustive truth tables of the built-in blocks, and every factory error with its message.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "engine/block_library.hpp"
#include "engine/network_builder.hpp"
#include "value_system_testing.hpp"

namespace mvl {
namespace {

using test::OneNode;

// Inputs a0..a{n-1} of the given sizes, node y of size out_k = kind[params](a0..).
OneNode build(const std::string& kind, std::vector<std::size_t> arg_sizes, std::size_t out_k,
              std::vector<std::string> params = {}, std::vector<TableRow> rows = {}) {
  NetworkBuilder b;
  OneNode r;
  auto domain_of = [&](std::size_t k) {
    std::string name = "k" + std::to_string(k);
    if (auto d = b.find_domain(name)) return *d;
    return b.add_domain(make_numbered_domain(name, k), {}, r.diags);
  };
  EquationSpec eq;
  eq.kind = kind;
  eq.loc = {"t.mvl", 1, 7};
  for (auto& p : params) eq.params.push_back({p, {}});
  eq.rows = std::move(rows);
  for (std::size_t i = 0; i < arg_sizes.size(); ++i) {
    std::string name = "a" + std::to_string(i);
    b.add_input(name, domain_of(arg_sizes[i]), {});
    eq.args.push_back({name, {}});
  }
  b.add_node("y", domain_of(out_k), std::move(eq), {"t.mvl", 1, 1});
  r.net = b.build(r.diags);
  return r;
}

// Calls f for every combination of arguments of the given sizes.
template <class F>
void for_all(const std::vector<std::size_t>& sizes, F f) {
  std::vector<Value> a(sizes.size(), 0);
  while (true) {
    f(a);
    std::size_t i = 0;
    for (; i < a.size(); ++i) {
      if (++a[i] < sizes[i]) break;
      a[i] = 0;
    }
    if (i == a.size()) return;
  }
}

TEST(BinaryGates, ExhaustiveUpToFourInputs) {
  struct Case {
    const char* kind;
    Value (*ref)(const std::vector<Value>&);
  };
  const Case cases[] = {
      {"and",
       [](const std::vector<Value>& a) -> Value {
         for (auto v : a)
           if (!v) return 0;
         return 1;
       }},
      {"nand",
       [](const std::vector<Value>& a) -> Value {
         for (auto v : a)
           if (!v) return 1;
         return 0;
       }},
      {"or",
       [](const std::vector<Value>& a) -> Value {
         for (auto v : a)
           if (v) return 1;
         return 0;
       }},
      {"nor",
       [](const std::vector<Value>& a) -> Value {
         for (auto v : a)
           if (v) return 0;
         return 1;
       }},
      {"xor",
       [](const std::vector<Value>& a) -> Value {
         Value p = 0;
         for (auto v : a) p ^= v;
         return p;
       }},
      {"xnor",
       [](const std::vector<Value>& a) -> Value {
         Value p = 1;
         for (auto v : a) p ^= v;
         return p;
       }},
  };
  for (const auto& c : cases) {
    for (std::size_t n = 1; n <= 4; ++n) {
      std::vector<std::size_t> sizes(n, 2);
      auto b = build(c.kind, sizes, 2);
      ASSERT_TRUE(b.net) << b.diags.to_string();
      for_all(sizes, [&](const std::vector<Value>& a) {
        EXPECT_EQ(b.eval(a), c.ref(a)) << c.kind << " arity " << n;
      });
    }
  }
}

TEST(BinaryGates, TwoInputTablesSpelledOut) {
  // Rows a0 a1 = 00 01 10 11 (a0 is argument 1).
  const std::vector<std::pair<const char*, std::vector<Value>>> tables = {
      {"and", {0, 0, 0, 1}}, {"or", {0, 1, 1, 1}},  {"nand", {1, 1, 1, 0}},
      {"nor", {1, 0, 0, 0}}, {"xor", {0, 1, 1, 0}}, {"xnor", {1, 0, 0, 1}}};
  for (const auto& [kind, expected] : tables) {
    auto b = build(kind, {2, 2}, 2);
    ASSERT_TRUE(b.net);
    EXPECT_EQ((std::vector<Value>{b.eval({0, 0}), b.eval({0, 1}), b.eval({1, 0}), b.eval({1, 1})}),
              expected)
        << kind;
  }
  auto buf = build("buf", {2}, 2), inv = build("not", {2}, 2);
  EXPECT_EQ(buf.eval({0}), 0u);
  EXPECT_EQ(buf.eval({1}), 1u);
  EXPECT_EQ(inv.eval({0}), 1u);
  EXPECT_EQ(inv.eval({1}), 0u);
}

TEST(KValued, MinMaxSuccNegExhaustive) {
  for (std::size_t k = 2; k <= 5; ++k) {
    auto mn = build("min", {k, k, k}, k), mx = build("max", {k, k, k}, k);
    ASSERT_TRUE(mn.net && mx.net);
    for_all({k, k, k}, [&](const std::vector<Value>& a) {
      EXPECT_EQ(mn.eval(a), std::min({a[0], a[1], a[2]}));
      EXPECT_EQ(mx.eval(a), std::max({a[0], a[1], a[2]}));
    });
    auto succ = build("succ", {k}, k), neg = build("neg", {k}, k);
    ASSERT_TRUE(succ.net && neg.net);
    for (Value x = 0; x < k; ++x) {
      EXPECT_EQ(succ.eval({x}), (x + 1) % k);
      EXPECT_EQ(neg.eval({x}), k - 1 - x);
    }
  }
}

TEST(KValued, LiteralAndConst) {
  for (std::size_t k = 2; k <= 5; ++k)
    for (Value a = 0; a < k; ++a) {
      auto lit = build("literal", {k}, k, {std::to_string(a)});
      ASSERT_TRUE(lit.net) << lit.diags.to_string();
      for (Value x = 0; x < k; ++x) EXPECT_EQ(lit.eval({x}), x == a ? k - 1 : 0);
      auto c = build("const", {}, k, {std::to_string(a)});
      ASSERT_TRUE(c.net);
      EXPECT_EQ(c.eval({}), a);
    }
  // The literal's output may be binary: J_2 of a 3-valued x as a bit.
  auto lit = build("literal", {3}, 2, {"2"});
  ASSERT_TRUE(lit.net);
  EXPECT_EQ(lit.eval({0}), 0u);
  EXPECT_EQ(lit.eval({1}), 0u);
  EXPECT_EQ(lit.eval({2}), 1u);
}

TEST(TruthTable, FirstMatchingRowWithWildcards) {
  // y(a0: k3, a1: k2) = 2 when a0 = 0; 1 when a1 = 1; else 0.
  std::vector<TableRow> rows = {
      {{"0", "-", "2"}, {}}, {{"-", "1", "1"}, {}}, {{"-", "-", "0"}, {}}};
  auto t = build("table", {3, 2}, 3, {}, rows);
  ASSERT_TRUE(t.net) << t.diags.to_string();
  const Value expected[3][2] = {{2, 2}, {0, 1}, {0, 1}};
  for (Value a = 0; a < 3; ++a)
    for (Value b = 0; b < 2; ++b) EXPECT_EQ(t.eval({a, b}), expected[a][b]) << a << b;
}

TEST(TruthTable, Errors) {
  auto incomplete = build("table", {2, 2}, 2, {}, {{{"0", "0", "1"}, {"t.mvl", 2, 3}}});
  EXPECT_FALSE(incomplete.net);
  EXPECT_EQ(incomplete.diags.to_string(),
            "t.mvl:1:7: error[E009]: the truth table of 'y' does not cover the arguments (0 1)\n"
            "  note: add a row for it, or a last row of '-' cells as the default\n");
  auto wide = build("table", {2}, 2, {}, {{{"0", "1", "1"}, {"t.mvl", 2, 3}}});
  EXPECT_EQ(wide.diags.to_string(),
            "t.mvl:2:3: error[E009]: a row of the truth table of 'y' needs 2 cells (1 argument "
            "and the output), this one has 3\n");
  auto bad_value = build("table", {2}, 2, {}, {{{"2", "1"}, {"t.mvl", 3, 3}}});
  EXPECT_EQ(bad_value.diags.to_string(),
            "t.mvl:3:3: error[E009]: '2' is not a value of domain 'k2' of argument 1 of 'y'\n");
  auto bad_out = build("table", {2}, 2, {}, {{{"-", "5"}, {"t.mvl", 3, 3}}});
  EXPECT_EQ(bad_out.diags.to_string(),
            "t.mvl:3:3: error[E009]: '5' is not a value of the output domain 'k2' of 'y'\n");
}

TEST(BlockErrors, DomainsParametersAndArity) {
  EXPECT_EQ(build("and", {2, 3}, 2).diags.to_string(),
            "t.mvl:1:7: error[E007]: 'and' needs 2-valued domains or the domains of one logic "
            "system (kleene3 (kleene3), std_logic (std_logic, std_ulogic), verilog4 (verilog4, "
            "tri, tri0, tri1, wand, wor)), but argument 2 of 'y' has domain 'k3' with 3 values\n");
  EXPECT_EQ(build("not", {2}, 3).diags.to_string(),
            "t.mvl:1:7: error[E007]: 'not' needs 2-valued domains or the domains of one logic "
            "system (kleene3 (kleene3), std_logic (std_logic, std_ulogic), verilog4 (verilog4, "
            "tri, tri0, tri1, wand, wor)), but node 'y' has domain 'k3' with 3 values\n");
  EXPECT_EQ(build("min", {3, 4}, 3).diags.to_string(),
            "t.mvl:1:7: error[E007]: 'min' needs arguments with as many values as its output: "
            "argument 2 of 'y' has domain 'k4' (4 values), the node has 'k3' (3 values)\n");
  EXPECT_EQ(build("const", {}, 3).diags.to_string(),
            "t.mvl:1:7: error[E008]: 'const' takes 1 parameter, 'y' gives it 0\n");
  EXPECT_EQ(build("const", {}, 3, {"7"}).diags.to_string(),
            "t.mvl:1:7: error[E010]: '7' is not a value of domain 'k3' (values: 0, 1, 2)\n");
  EXPECT_EQ(build("not", {2, 2}, 2).diags.to_string(),
            "t.mvl:1:7: error[E006]: 'not' takes 1 argument, 'y' gives it 2\n");
  EXPECT_EQ(build("and", {}, 2).diags.to_string(),
            "t.mvl:1:7: error[E006]: 'and' takes at least 1 argument, 'y' gives it 0\n");
  EXPECT_EQ(build("frob", {2}, 2).diags.to_string(),
            "t.mvl:1:7: error[E005]: unknown block 'frob' in the equation of 'y'\n");
}

TEST(BlockLibrary, ListsEveryBuiltinKind) {
  // Sorted by name: the logic gates and value-system blocks, words, memory, control blocks.
  std::vector<std::string> names;
  for (const BlockKind* k : BlockLibrary::builtin().kinds()) names.push_back(k->name);
  EXPECT_EQ(names, (std::vector<std::string>{"add",
                                             "add_carry",
                                             "and",
                                             "andnot",
                                             "buf",
                                             "bufif0",
                                             "bufif1",
                                             "cmp",
                                             "concat",
                                             "const",
                                             "cover",
                                             "deadband",
                                             "delay",
                                             "dffe",
                                             "dffr",
                                             "dffre",
                                             "eq",
                                             "gain",
                                             "gain_ovf",
                                             "ge",
                                             "gt",
                                             "integ",
                                             "integ_ovf",
                                             "le",
                                             "lincomb",
                                             "lincomb_ovf",
                                             "linsolve",
                                             "linsolve_ovf",
                                             "literal",
                                             "lt",
                                             "max",
                                             "min",
                                             "mux",
                                             "nand",
                                             "ne",
                                             "neg",
                                             "nor",
                                             "not",
                                             "notif0",
                                             "notif1",
                                             "num_add",
                                             "num_add_ovf",
                                             "num_mul",
                                             "num_mul_ovf",
                                             "num_sub",
                                             "num_sub_ovf",
                                             "or",
                                             "ornot",
                                             "ram",
                                             "rk4_x1",
                                             "rk4_x1_ovf",
                                             "rk4_x2",
                                             "rk4_x2_ovf",
                                             "rom",
                                             "sample_hold",
                                             "sat",
                                             "slice",
                                             "sr",
                                             "std_to_verilog",
                                             "sub",
                                             "succ",
                                             "table",
                                             "threshold",
                                             "to_ux01",
                                             "to_x01",
                                             "to_x01z",
                                             "verilog_to_std",
                                             "xnor",
                                             "xor"}));
  EXPECT_NE(BlockLibrary::builtin().find("NAND"), nullptr);  // .bench spells gates in capitals
}

}  // namespace
}  // namespace mvl
