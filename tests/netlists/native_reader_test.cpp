// The native reader (netlists/FORMAT.md): what a netlist reads as (inputs, nodes, outputs,
// domains, arity, block kinds, exact truth tables) and every error path with its exact message,
// file:line:column included.
#include "netlists/native/native_reader.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "models/control/fixed_point/real_domain.hpp"
#include "netlists/netlist_reader.hpp"
#include "support/network_names.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

using test::parse_or_fail;

using test::names;

using test::var;

using control::real_code;
using control::real_value;

// Reads text that must fail and returns every diagnostic, one per line.
std::string errors_of(std::string_view text) { return test::errors_of(text, "t.mvl"); }

// Evaluates node `n` with the given values of its arguments.
Value eval_with(const Network& net, VarId n, std::vector<std::pair<VarId, Value>> values) {
  State s = net.first_state();
  for (auto [v, x] : values) s[v.index()] = x;
  std::vector<Value> scratch(net.max_arity() + 1);
  return net.eval(n, s, scratch);
}

constexpr const char* kSample = R"(# the sample of the common brief
domain k3 = {lo, mid, hi}        # named values, in this order (code 0 = lo)
domain k4 = 4                    # values named 0..3
input a, b : k3                  # ": domain" optional, default bit = {0,1}
input c
node x1 = and(c, x2)             # domain defaults to bit; forward references allowed
node x2 = not(x1)
node y : k3 = max(a, b)
node z : k3 = literal[hi](a)     # parameters in [ ]
node w : k3 = const[mid]()
node t : k3 = table(a, c) {
  lo  0 : hi
  -   - : lo                     # rows end at a newline or ';'
}
output y, z
)";

TEST(NativeReader, ReadsTheSampleOfTheBrief) {
  Network net = parse_or_fail(kSample);
  EXPECT_EQ(names(net, net.inputs()), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(names(net, net.nodes()), (std::vector<std::string>{"x1", "x2", "y", "z", "w", "t"}));
  EXPECT_EQ(names(net, net.outputs()), (std::vector<std::string>{"y", "z"}));
  ASSERT_EQ(net.domain_count(), 3u);
  EXPECT_EQ(net.domain_at(DomainId(1)).name(), "k3");
  EXPECT_EQ(net.domain_at(DomainId(2)).name(), "k4");
  EXPECT_EQ(net.domain_at(DomainId(2)).size(), 4u);
  EXPECT_EQ(net.domain_at(DomainId(2)).format(3), "3");
  const Domain& k3 = net.domain(var(net, "a"));
  EXPECT_EQ(k3.name(), "k3");
  EXPECT_EQ(k3.size(), 3u);
  EXPECT_EQ(k3.format(0), "lo");
  EXPECT_EQ(k3.format(2), "hi");
  EXPECT_EQ(net.domain(var(net, "c")).name(), "bit");
  EXPECT_EQ(net.domain(var(net, "x1")).name(), "bit");
  EXPECT_EQ(net.domain(var(net, "t")).name(), "k3");

  const std::vector<std::pair<std::string, std::vector<std::string>>> equations = {
      {"and", {"c", "x2"}}, {"not", {"x1"}}, {"max", {"a", "b"}},
      {"literal", {"a"}},   {"const", {}},   {"table", {"a", "c"}}};
  for (std::size_t i = 0; i < equations.size(); ++i) {
    VarId n = net.nodes()[i];
    EXPECT_EQ(net.block_kind(n), equations[i].first) << net.name(n);
    EXPECT_EQ(names(net, net.args(n)), equations[i].second) << net.name(n);
  }
  EXPECT_EQ(net.max_arity(), 2u);
  EXPECT_EQ(net.loc(var(net, "y")).to_string(), "test.native:8:6");

  const VarId a = var(net, "a"), c = var(net, "c");
  for (Value x = 0; x < 3; ++x) {
    EXPECT_EQ(eval_with(net, var(net, "z"), {{a, x}}), x == 2 ? 2u : 0u);
    EXPECT_EQ(eval_with(net, var(net, "w"), {{a, x}}), 1u);
    for (Value y = 0; y < 2; ++y)
      EXPECT_EQ(eval_with(net, var(net, "t"), {{a, x}, {c, y}}), x == 0 && y == 0 ? 2u : 0u);
  }
}

// A table over three domains of sizes 3, 2 and 4 with wildcard rows, checked on all 24
// combinations against the rule "first matching row wins" computed here independently.
TEST(NativeReader, TruthTableWithWildcardsEvaluatesExactly) {
  Network net = parse_or_fail(R"(
domain k3 = {lo, mid, hi}
domain k4 = 4
input p : k3
input q
input r : k4
node f : k3 = table(p, q, r) {
  lo - 0 : hi
  -  1 - : mid
  hi 0 3 : mid; mid 0 - : hi
  -  - - : lo
}
)");
  const VarId p = var(net, "p"), q = var(net, "q"), r = var(net, "r"), f = var(net, "f");
  auto expected = [](Value vp, Value vq, Value vr) -> Value {
    if (vp == 0 && vr == 0) return 2;
    if (vq == 1) return 1;
    if (vp == 2 && vq == 0 && vr == 3) return 1;
    if (vp == 1 && vq == 0) return 2;
    return 0;
  };
  int checked = 0;
  for (Value vp = 0; vp < 3; ++vp)
    for (Value vq = 0; vq < 2; ++vq)
      for (Value vr = 0; vr < 4; ++vr, ++checked)
        EXPECT_EQ(eval_with(net, f, {{p, vp}, {q, vq}, {r, vr}}), expected(vp, vq, vr))
            << vp << " " << vq << " " << vr;
  EXPECT_EQ(checked, 24);
}

TEST(NativeReader, AcceptsSemicolonsCrLfCommentsAndOddNames) {
  Network net = parse_or_fail(
      "input a.b, c$d, _e;  node y = OR(a.b, c$d, _e); output y\r\n"
      "domain v = {0, 1, X, Z}\r\n"
      "input s : v # comment\r\n"
      "node j : v = literal[X](s)\r\n"
      "node k : v = TABLE(s) { 0 : 1; 1 : 0; - : X }\r\n"
      ";;\r\n"
      "domain two = 0002\r\n"
      "node d : two = table() { : 1 }");  // no final newline
  EXPECT_EQ(names(net, net.inputs()), (std::vector<std::string>{"a.b", "c$d", "_e", "s"}));
  EXPECT_EQ(names(net, net.nodes()), (std::vector<std::string>{"y", "j", "k", "d"}));
  EXPECT_EQ(net.block_kind(var(net, "y")), "or");
  EXPECT_EQ(net.block_kind(var(net, "k")), "table");
  EXPECT_EQ(net.domain(var(net, "s")).format(3), "Z");
  EXPECT_EQ(net.domain(var(net, "d")).size(), 2u);
  const VarId s = var(net, "s");
  const Value j_expected[] = {0, 0, 3, 0}, k_expected[] = {1, 0, 2, 2};
  for (Value x = 0; x < 4; ++x) {
    EXPECT_EQ(eval_with(net, var(net, "j"), {{s, x}}), j_expected[x]);
    EXPECT_EQ(eval_with(net, var(net, "k"), {{s, x}}), k_expected[x]);
  }
  EXPECT_EQ(eval_with(net, var(net, "d"), {}), 1u);
  // Locations count lines from 1 and columns in bytes from 1, CR LF or not.
  EXPECT_EQ(net.loc(var(net, "c$d")).to_string(), "test.native:1:12");
  EXPECT_EQ(net.loc(var(net, "j")).to_string(), "test.native:4:6");
}

TEST(NativeReader, FeedbackAndForwardReferences) {
  Network net = parse_or_fail("output x1\nnode x1 = xnor(x1, x2)\nnode x2 = nand(x1, x2)\n");
  EXPECT_TRUE(net.inputs().empty());
  EXPECT_EQ(names(net, net.nodes()), (std::vector<std::string>{"x1", "x2"}));
  EXPECT_EQ(names(net, net.args(var(net, "x2"))), (std::vector<std::string>{"x1", "x2"}));
  EXPECT_EQ(names(net, net.fanout(var(net, "x1"))), (std::vector<std::string>{"x1", "x2"}));
}

TEST(NativeReader, RegisteredByNameAndExtension) {
  const NetlistReader* r = NetlistReaders::builtin().find_by_path("dir/x.mvl");
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->name, "native");
  EXPECT_EQ(NetlistReaders::builtin().find_by_name("native"), r);
}

struct ErrorCase {
  const char* text;
  const char* expected;
};

// Every syntax error of the grammar, one statement each.
TEST(NativeReader, SyntaxErrorsSayWhatWasExpectedAndWhere) {
  const ErrorCase cases[] = {
      {"nod x = not(a)",
       "t.mvl:1:1: error[E001]: expected a statement (domain, input, node, register or output), "
       "found "
       "'nod'\n"},
      {"(",
       "t.mvl:1:1: error[E001]: expected a statement (domain, input, node, register or output), "
       "found "
       "'('\n"},
      {"input 3x",
       "t.mvl:1:7: error[E001]: expected an input name, found '3x'\n"
       "  note: names start with a letter or '_'\n"},
      {"input @", "t.mvl:1:7: error[E001]: expected an input name, found '@'\n"},
      {"input a b",
       "t.mvl:1:9: error[E001]: expected ',', ':', end of line or ';' after an input name, found "
       "'b'\n"},
      {"input a\x01",
       "t.mvl:1:8: error[E001]: expected ',', ':', end of line or ';' after an input name, found "
       "byte 0x01\n"},
      {"input a,", "t.mvl:1:9: error[E001]: expected an input name, found end of file\n"},
      {"input a :",
       "t.mvl:1:10: error[E001]: expected a domain name after ':', found end of file\n"},
      {"input a : bit x",
       "t.mvl:1:15: error[E001]: expected end of line or ';' after the input's domain, found "
       "'x'\n"},
      {"output\n", "t.mvl:1:7: error[E001]: expected an output name, found end of line\n"},
      {"output y z",
       "t.mvl:1:10: error[E001]: expected ',', end of line or ';' after an output name, found "
       "'z'\n"},
      {"domain",
       "t.mvl:1:7: error[E001]: expected a domain name after 'domain', found end of "
       "file\n"},
      {"domain k {a}", "t.mvl:1:10: error[E001]: expected '=' after the domain name, found '{'\n"},
      {"domain k = a",
       "t.mvl:1:12: error[E001]: expected '{' or a number of values after '=', found 'a'\n"},
      {"domain k = {a b}",
       "t.mvl:1:15: error[E001]: expected ',' or '}' after a value name, found 'b'\n"},
      {"domain k = {a, }", "t.mvl:1:16: error[E001]: expected a value name, found '}'\n"},
      {"domain k = {a,\nb}",
       "t.mvl:1:15: error[E001]: expected a value name, found end of line\n"
       "t.mvl:2:1: error[E001]: expected a statement (domain, input, node, register or output), "
       "found "
       "'b'\n"},
      {"domain k = {a, b} c",
       "t.mvl:1:19: error[E001]: expected end of line or ';' after the domain, found 'c'\n"},
      {"node", "t.mvl:1:5: error[E001]: expected a node name after 'node', found end of file\n"},
      {"node y not(a)",
       "t.mvl:1:8: error[E001]: expected ':' or '=' after the node name, found 'not'\n"},
      {"node y : bit not(a)",
       "t.mvl:1:14: error[E001]: expected '=' after the node's domain, found 'not'\n"},
      {"node y = (a)", "t.mvl:1:10: error[E001]: expected a block name after '=', found '('\n"},
      {"node y = not a",
       "t.mvl:1:14: error[E001]: expected '(' or '[' after the block name, found 'a'\n"},
      {"node y = literal[(a)", "t.mvl:1:18: error[E001]: expected a parameter, found '('\n"},
      {"node y = literal[1 2](a)",
       "t.mvl:1:20: error[E001]: expected ',' or ']' after a parameter, found '2'\n"},
      {"node y = literal[1] a",
       "t.mvl:1:21: error[E001]: expected '(' after the parameters, found 'a'\n"},
      {"node y = and(a, b;",
       "t.mvl:1:18: error[E001]: expected ',' or ')' after an argument, found ';'\n"},
      {"node y = and(a,)", "t.mvl:1:16: error[E001]: expected an argument name, found ')'\n"},
      {"node y = and(a, 0)",
       "t.mvl:1:17: error[E001]: expected an argument name, found '0'\n"
       "  note: names start with a letter or '_'\n"},
      {"node y = and(a) b",
       "t.mvl:1:17: error[E001]: expected end of line or ';' after the arguments, found 'b'\n"},
      {"node y = and(a) { 1 : 1 }",
       "t.mvl:1:17: error[E001]: expected end of line or ';' after the arguments, found '{'\n"
       "  note: only 'table' takes a '{ rows }' body\n"},
      {"node y = table(a)\n",
       "t.mvl:1:18: error[E001]: expected '{' and the rows of the table, found end of line\n"},
      {"node y = table(a) {\n  0 1\n  1 : 0\n}",
       "t.mvl:2:6: error[E001]: expected a value name, '-' or ':' in a table row, found end of "
       "line\n"},
      {"node y = table(a) {\n  0 : -\n}",
       "t.mvl:2:7: error[E001]: expected the output value after ':', found '-'\n"},
      {"node y = table(a) {\n  0 : 1 1\n}",
       "t.mvl:2:9: error[E001]: expected end of the row (end of line, ';' or '}') after the "
       "output value, found '1'\n"},
      {"node y = table(a) {\n  0 : 1\n",
       "t.mvl:3:1: error[E001]: expected '}' to close the table opened at 1:19, found end of "
       "file\n"},
      {"node y = table(a) { 0 : 1 } x",
       "t.mvl:1:29: error[E001]: expected end of line or ';' after the table, found 'x'\n"},
      {"input a\r\nnode y = not(a))\r\n",
       "t.mvl:2:16: error[E001]: expected end of line or ';' after the arguments, found ')'\n"},
      {"input aaaaaaaaaabbbbbbbbbbccccccccccddddddddddeeeeeeeeee x",
       "t.mvl:1:58: error[E001]: expected ',', ':', end of line or ';' after an input name, found "
       "'x'\n"},
      {"input x aaaaaaaaaabbbbbbbbbbccccccccccddddddddddeeeeeeeeee",
       "t.mvl:1:9: error[E001]: expected ',', ':', end of line or ';' after an input name, found "
       "'aaaaaaaaaabbbbbbbbbbccccccccccdddddddddd...'\n"},
  };
  for (const auto& c : cases) EXPECT_EQ(errors_of(c.text), c.expected) << c.text;
}

TEST(NativeReader, CollectsOneErrorPerBrokenStatementAndGoesOn) {
  EXPECT_EQ(errors_of("input a\n"
                      "node x = and(a b)   # 1\n"
                      "node y = nor(a, a   # 2\n"
                      "node z = not(q)     # fine: names are not resolved after syntax errors\n"
                      "node t = table(a b) {\n"
                      "  0 : 1             # skipped with its broken statement\n"
                      "  - : x y\n"
                      "}\n"
                      "node u = table(a) {\n"
                      "  0 : 1 1           # 3\n"
                      "  (                 # 4\n"
                      "  1 : 0\n"
                      "}\n"
                      "output w w          # 5\n"),
            "t.mvl:2:16: error[E001]: expected ',' or ')' after an argument, found 'b'\n"
            "t.mvl:3:24: error[E001]: expected ',' or ')' after an argument, found end of line\n"
            "t.mvl:5:18: error[E001]: expected ',' or ')' after an argument, found 'b'\n"
            "t.mvl:10:9: error[E001]: expected end of the row (end of line, ';' or '}') after the "
            "output value, found '1'\n"
            "t.mvl:11:3: error[E001]: expected a value name, '-' or ':' in a table row, found "
            "'('\n"
            "t.mvl:14:10: error[E001]: expected ',', end of line or ';' after an output name, "
            "found 'w'\n");
}

TEST(NativeReader, StopsAfterFiftyErrors) {
  std::string text;
  for (int i = 0; i < 80; ++i) text += "@\n";
  Diagnostics diags;
  EXPECT_FALSE(parse_netlist(text, "t.mvl", "native", diags));
  EXPECT_EQ(diags.error_count(), 50u);
  ASSERT_EQ(diags.items().size(), 51u);
  EXPECT_EQ(diags.items()[49].to_string(),
            "t.mvl:50:1: error[E001]: expected a statement (domain, input, node, register or "
            "output), found "
            "'@'");
  EXPECT_EQ(diags.items()[50].to_string(), "t.mvl:51:1: note: stopped reading after 50 errors");
}

TEST(NativeReader, DomainErrors) {
  const ErrorCase cases[] = {
      {"input a : k9",
       "t.mvl:1:11: error[E002]: unknown domain 'k9'\n  note: known domains: bit\n"},
      {"domain k3 = 3\ndomain k4 = {a, b, c, d}\nnode y : k5 = not(a)",
       "t.mvl:3:10: error[E002]: unknown domain 'k5'\n  note: known domains: bit, k3, k4\n"},
      {"domain k = 1", "t.mvl:1:12: error[E013]: a domain has 2 to 256 values, 'k' has 1\n"},
      {"domain k = 257", "t.mvl:1:12: error[E013]: a domain has 2 to 256 values, 'k' has 257\n"},
      {"domain k = 000", "t.mvl:1:12: error[E013]: a domain has 2 to 256 values, 'k' has 000\n"},
      {"domain k = 99999999999999999999999",
       "t.mvl:1:12: error[E013]: a domain has 2 to 256 values, 'k' has "
       "99999999999999999999999\n"},
      {"domain k = {a}", "t.mvl:1:8: error[E013]: a domain has 2 to 256 values, 'k' has 1\n"},
      {"domain k = {}", "t.mvl:1:8: error[E013]: a domain has 2 to 256 values, 'k' has 0\n"},
      {"domain k = {a, b, a}", "t.mvl:1:19: error[E013]: value 'a' appears twice in domain 'k'\n"},
      {"domain k = 3\ndomain k = {a, b}",
       "t.mvl:2:8: error[E003]: domain 'k' is defined twice\n  note: first defined at t.mvl:1:8\n"},
      {"domain bit = 2",
       "t.mvl:1:8: error[E003]: domain 'bit' is defined twice\n"
       "  note: 'bit' is predefined as {0, 1}\n"},
  };
  for (const auto& c : cases) EXPECT_EQ(errors_of(c.text), c.expected) << c.text;

  std::string values;
  for (int i = 0; i < 257; ++i) values += (i ? ", v" : "v") + std::to_string(i);
  EXPECT_EQ(errors_of("domain big = {" + values + "}"),
            "t.mvl:1:8: error[E013]: a domain has 2 to 256 values, 'big' has 257\n");
  Network net = parse_or_fail("domain k = 256\ninput a : k\n");
  EXPECT_EQ(net.domain(var(net, "a")).size(), 256u);
}

// The checks of NetworkBuilder and the block factories, as they reach a native file's author.
TEST(NativeReader, NameArityAndDomainErrors) {
  const ErrorCase cases[] = {
      {"input a\ninput a",
       "t.mvl:2:7: error[E003]: 'a' is defined twice\n  note: first defined at t.mvl:1:7\n"},
      {"input a\nnode a = not(a)",
       "t.mvl:2:6: error[E003]: 'a' is defined twice\n  note: first defined at t.mvl:1:7\n"},
      {"node y = not(q)", "t.mvl:1:14: error[E004]: 'q' is used by 'y' but never defined\n"},
      {"input a\nnode y = nit(a)",
       "t.mvl:2:10: error[E005]: unknown block 'nit' in the equation of 'y'\n"},
      {"input a\nnode y = not(a, a)",
       "t.mvl:2:10: error[E006]: 'not' takes 1 argument, 'y' gives it 2\n"},
      {"domain k3 = 3\ninput a : k3\nnode y = not(a)",
       "t.mvl:3:10: error[E007]: 'not' needs 2-valued domains or the domains of one logic "
       "system (kleene3 (kleene3), std_logic (std_logic, std_ulogic), verilog4 (verilog4, tri, "
       "tri0, tri1, wand, wor)), but argument 1 of 'y' has domain 'k3' with 3 values\n"},
      {"domain k3 = 3\ninput a : k3\nnode y : k3 = literal(a)",
       "t.mvl:3:15: error[E008]: 'literal' takes 1 parameter, 'y' gives it 0\n"},
      {"domain k3 = {lo, mid, hi}\ninput a : k3\nnode y : k3 = literal[top](a)",
       "t.mvl:3:23: error[E010]: 'top' is not a value of domain 'k3' (values: lo, mid, hi)\n"},
      {"input a\nnode y = table(a) {\n  0 : 1\n}",
       "t.mvl:2:10: error[E009]: the truth table of 'y' does not cover the arguments (1)\n"
       "  note: add a row for it, or a last row of '-' cells as the default\n"},
      {"input a, b\nnode y = table(a, b) {\n  0 1 : 1\n  2 - : 0\n  0 1 0 : 1\n  - - : 1\n}",
       "t.mvl:4:3: error[E009]: '2' is not a value of domain 'bit' of argument 1 of 'y'\n"
       "t.mvl:5:3: error[E009]: a row of the truth table of 'y' needs 3 cells (2 arguments and "
       "the output), this one has 4\n"},
      {"output nothing", "t.mvl:1:8: error[E014]: output 'nothing' names no input or node\n"},
  };
  for (const auto& c : cases) EXPECT_EQ(errors_of(c.text), c.expected) << c.text;
}

TEST(NativeReader, MissingFileAndUnknownFormat) {
  Diagnostics diags;
  EXPECT_FALSE(load_netlist("/nonexistent/x.mvl", diags));
  EXPECT_EQ(diags.to_string(),
            "/nonexistent/x.mvl: error[E012]: cannot open netlist: No such file or directory\n");
  Diagnostics unknown;
  EXPECT_FALSE(parse_netlist("input a", "t.mvl", "verilog", unknown));
  ASSERT_EQ(unknown.items().size(), 1u);
  EXPECT_EQ(unknown.items()[0].code, "E024");
  EXPECT_EQ(unknown.items()[0].message, "unknown netlist format 'verilog'");
}

// '-' is punctuation, yet a parameter or an initial value written with '-' and no space reads as
// one value (FORMAT.md, "Tokens"): -0.5, 1e-3, -2e-3.
TEST(NativeReader, NegativeParametersAndInitialValues) {
  auto net = parse_or_fail(R"(input a : real
node y : real = lincomb[-0.5,1e-3](a, r)
node g : real = gain[-2e-3](a)
register r : real = delay(y) init -1.25
output y, g
)",
                           "native");
  State s = net.first_state();
  s[var(net, "a").index()] = real_code(4);
  s[var(net, "r").index()] = real_code(-1.25);
  std::vector<Value> scratch(net.max_arity() + 1);
  EXPECT_EQ(real_value(net.eval(var(net, "y"), s, scratch)), -0.5 * 4 + 1e-3 * -1.25);
  EXPECT_EQ(real_value(net.eval(var(net, "g"), s, scratch)), -2e-3 * 4);
  EXPECT_EQ(real_value(net.initial_value(var(net, "r"))), -1.25);
  EXPECT_TRUE(net.initial_given(var(net, "r")));
}

TEST(NativeReader, ADashWithASpaceIsAnError) {
  EXPECT_EQ(errors_of("input a : real\nnode g : real = gain[- 2](a)"),
            "t.mvl:2:24: error[E001]: expected a number right after '-' (a negative value is "
            "written without a space: -0.5), found '2'\n");
  EXPECT_EQ(errors_of("input a : real\nnode g : real = gain[1e- 3](a)"),
            "t.mvl:2:26: error[E001]: expected a number right after '-' (a negative value is "
            "written without a space: -0.5), found '3'\n");
  EXPECT_EQ(errors_of("input a : real\nnode g : real = gain[2 -3](a)"),
            "t.mvl:2:24: error[E001]: expected ',' or ']' after a parameter, found '-'\n");
}

}  // namespace
}  // namespace mvl
