// Block::bool_form: a gate that declares a Boolean function must compute exactly that function,
// since fast evaluators (compiled tables, bit-parallel words) use the declaration instead of the
// block. Checked exhaustively, arities 1 to 3, against an independent definition: the binary
// function on 0/1, and for the four-state encoding its Kleene extension (the result is known when
// every 0/1 completion of the x and z arguments gives the same value, else x).
#include <gtest/gtest.h>

#include <functional>

#include "value_system_testing.hpp"

namespace mvl {
namespace {

using test::build_node;

Value boolean(BoolOp op, const std::vector<Value>& a) {
  Value all = 1, any = 0, parity = 0;
  for (Value v : a) {
    all &= v;
    any |= v;
    parity ^= v;
  }
  switch (op) {
    case BoolOp::buf:
      return a[0];
    case BoolOp::inv:
      return a[0] ^ 1;
    case BoolOp::and_:
      return all;
    case BoolOp::nand:
      return all ^ 1;
    case BoolOp::or_:
      return any;
    case BoolOp::nor:
      return any ^ 1;
    case BoolOp::xor_:
      return parity;
    case BoolOp::xnor:
      return parity ^ 1;
    case BoolOp::none:
      break;
  }
  ADD_FAILURE() << "no Boolean function";
  return 0;
}

// Kleene extension over codes 0, 1, 2 = x, 3 = z (read as x).
Value kleene(BoolOp op, const std::vector<Value>& a) {
  std::vector<std::size_t> unknown;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] >= 2) unknown.push_back(i);
  std::vector<Value> c = a;
  Value first = 0;
  for (std::size_t m = 0; m < (std::size_t{1} << unknown.size()); ++m) {
    for (std::size_t k = 0; k < unknown.size(); ++k) c[unknown[k]] = (m >> k) & 1;
    const Value r = boolean(op, c);
    if (m == 0) first = r;
    if (r != first) return 2;
  }
  return first;
}

struct Gate {
  const char* kind;
  BoolOp op;
  std::size_t max_arity;
};
const Gate kGates[] = {{"buf", BoolOp::buf, 1},  {"not", BoolOp::inv, 1},
                       {"and", BoolOp::and_, 3}, {"nand", BoolOp::nand, 3},
                       {"or", BoolOp::or_, 3},   {"nor", BoolOp::nor, 3},
                       {"xor", BoolOp::xor_, 3}, {"xnor", BoolOp::xnor, 3}};

void check(const std::string& domain, Value k, BoolEncoding encoding) {
  for (const Gate& g : kGates)
    for (std::size_t n = 1; n <= g.max_arity; ++n) {
      auto node = build_node(g.kind, std::vector<std::string>(n, domain), domain);
      ASSERT_TRUE(node.net) << node.diags.to_string();
      const BoolForm form = node.net->block(*node.net->find("y")).bool_form();
      ASSERT_EQ(form.op, g.op) << g.kind << " over " << domain;
      ASSERT_EQ(form.encoding, encoding) << g.kind << " over " << domain;
      std::vector<Value> a(n, 0);
      for (Value m = 0; m <
                        [&] {
                          Value p = 1;
                          for (std::size_t i = 0; i < n; ++i) p *= k;
                          return p;
                        }();
           ++m) {
        Value rest = m;
        for (std::size_t i = 0; i < n; ++i, rest /= k) a[i] = rest % k;
        const Value want = encoding == BoolEncoding::binary ? boolean(g.op, a) : kleene(g.op, a);
        EXPECT_EQ(node.eval(a), want) << g.kind << " over " << domain << " code " << m;
      }
    }
}

TEST(BoolForm, BinaryGatesComputeTheirFunction) { check("bit", 2, BoolEncoding::binary); }

TEST(BoolForm, Verilog4GatesAreTheKleeneExtension) {
  check("verilog4", 4, BoolEncoding::four_state);
}

TEST(BoolForm, OtherSystemsDeclareNone) {
  auto g = build_node("and", {"kleene3", "kleene3"}, "kleene3");
  ASSERT_TRUE(g.net) << g.diags.to_string();
  EXPECT_EQ(g.net->block(*g.net->find("y")).bool_form().op, BoolOp::none);
  auto s = build_node("and", {"std_logic", "std_logic"}, "std_logic");
  ASSERT_TRUE(s.net) << s.diags.to_string();
  EXPECT_EQ(s.net->block(*s.net->find("y")).bool_form().op, BoolOp::none);
}

}  // namespace
}  // namespace mvl
