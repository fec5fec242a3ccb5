// The AIGER reader (netlists/FORMAT.md, "AIGER"): hand-written aag circuits (a half adder, toggle
// flip-flops, constants, every latch reset form) evaluated exhaustively or over tacts with the
// Simulator; the same circuits in binary (hand-encoded bytes and the test's own encoder) give the
// same networks; the naming scheme and its clash rule; undefined literals up to the error cap;
// and the small EPFL circuits against a bit-parallel evaluator working from the file's literals.
// The messages of every other error are in aiger_errors_test.cpp.
#include "netlists/aiger/aiger_reader.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

#include "engine/iterate/trace.hpp"
#include "engine/simulate/simulator.hpp"
#include "netlists/netlist_reader.hpp"
#include "support/network_names.hpp"
#include "support/test_paths.hpp"

#include "aiger_testing.hpp"

namespace mvl {
namespace {

using Rows = std::vector<std::vector<Value>>;

Network load(std::string_view text, const std::string& file = "t.aag") {
  Diagnostics diags;
  auto net = parse_netlist(text, file, "", diags);
  EXPECT_TRUE(diags.empty()) << diags.to_string();
  if (!net) throw std::runtime_error("did not load:\n" + diags.to_string());
  return std::move(*net);
}

// Loads text that reads with exactly these diagnostics (warnings).
Network load_with(std::string_view text, const std::string& file, const std::string& expected) {
  Diagnostics diags;
  auto net = parse_netlist(text, file, "", diags);
  EXPECT_EQ(diags.to_string(), expected);
  if (!net) throw std::runtime_error("did not load:\n" + diags.to_string());
  return std::move(*net);
}

using test::names;

// Every variable with its kind, equation and initial value: equal strings, equal networks.
std::string describe(const Network& net) {
  std::string s;
  for (std::size_t i = 0; i < net.var_count(); ++i) {
    const VarId v(static_cast<std::uint32_t>(i));
    s += net.name(v);
    if (net.is_input(v)) {
      s += " input\n";
      continue;
    }
    s += (net.is_register(v) ? " register init " + std::to_string(net.initial_value(v)) : "") +
         " = " + net.block_kind(v) + "(";
    for (VarId a : net.args(v)) s.append(net.name(a)).append(",");
    s += ")\n";
  }
  s += "outputs:";
  for (VarId o : net.outputs()) s.append(" ").append(net.name(o));
  return s;
}

// The outputs after each tact settles (before the clock), one row of input values per tact.
Rows run_tacts(const Network& net, const Rows& inputs) {
  Simulator sim(net, Trace::event(net));
  Rows out;
  for (const auto& row : inputs) {
    const IterationResult& r = sim.settle(row);
    EXPECT_EQ(r.status, IterationStatus::solved);
    std::vector<Value> values;
    for (VarId o : net.outputs()) values.push_back(r.state[o.index()]);
    out.push_back(values);
    sim.clock();
  }
  return out;
}

// All 2^n input vectors, input 0 the most significant bit.
Rows all_vectors(std::size_t n) {
  Rows rows;
  for (std::size_t x = 0; x < (std::size_t{1} << n); ++x) {
    std::vector<Value> row;
    for (std::size_t k = 0; k < n; ++k) row.push_back((x >> (n - 1 - k)) & 1);
    rows.push_back(row);
  }
  return rows;
}

// The AIGER paper's half adder, its ANDs not in binary order.
constexpr std::string_view kHalfAdderDoc =
    "aag 7 2 0 2 3\n2\n4\n6\n12\n6 13 15\n12 2 4\n14 3 5\ni0 x\ni1 y\no0 s\no1 c\nc\nhalf adder\n";
// The same in binary order, and its binary form as the paper gives it.
constexpr std::string_view kHalfAdder =
    "aag 5 2 0 2 3\n2\n4\n10\n6\n6 4 2\n8 5 3\n10 9 7\ni0 x\ni1 y\no0 s\no1 c\nc\nhalf adder\n";
const std::string kHalfAdderBinary =
    "aig 5 2 0 2 3\n10\n6\n\x02\x02\x03\x02\x01\x02i0 x\ni1 y\no0 s\no1 c\nc\nhalf adder\n";

TEST(AigerReader, HalfAdderIsExhaustivelySumAndCarry) {
  for (std::string_view text : {kHalfAdderDoc, kHalfAdder}) {
    const Network net = load(text);
    EXPECT_EQ(names(net, net.inputs()), (std::vector<std::string>{"x", "y"}));
    EXPECT_EQ(names(net, net.outputs()), (std::vector<std::string>{"s", "c"}));
    const Rows out = run_tacts(net, all_vectors(2));
    EXPECT_EQ(out, (Rows{{0, 0}, {1, 0}, {1, 0}, {0, 1}})) << text;
  }
}

TEST(AigerReader, HalfAdderNamesAndEquations) {
  EXPECT_EQ(describe(load(kHalfAdderDoc)),
            "x input\ny input\n!x = not(x,)\n!y = not(y,)\nn6 = and(!n12,!n14,)\n"
            "n12 = and(x,y,)\n!n12 = not(n12,)\nn14 = and(!x,!y,)\n!n14 = not(n14,)\n"
            "s = buf(n6,)\nc = buf(n12,)\noutputs: s c");
  EXPECT_EQ(describe(load(kHalfAdder)),
            "x input\ny input\n!x = not(x,)\n!y = not(y,)\nn6 = and(y,x,)\n!n6 = not(n6,)\n"
            "n8 = and(!y,!x,)\n!n8 = not(n8,)\nn10 = and(!n8,!n6,)\ns = buf(n10,)\n"
            "c = buf(n6,)\noutputs: s c");
}

TEST(AigerReader, BinaryHalfAdderEqualsTheAsciiOne) {
  ASSERT_EQ(kHalfAdderBinary.size(), 58u);
  EXPECT_EQ(test::encode_binary(std::string(kHalfAdder)), kHalfAdderBinary);
  const Network bin = load(kHalfAdderBinary, "t.aig");
  EXPECT_EQ(describe(bin), describe(load(kHalfAdder)));
  EXPECT_EQ(run_tacts(bin, all_vectors(2)), (Rows{{0, 0}, {1, 0}, {1, 0}, {0, 1}}));
  // The AND gates' locations are their first bytes: line 4 holds the binary section.
  EXPECT_EQ(bin.loc(*bin.find("n6")).to_string(), "t.aig:4:1");
  EXPECT_EQ(bin.loc(*bin.find("n10")).to_string(), "t.aig:4:5");
  EXPECT_EQ(bin.loc(*bin.find("x")).to_string(), "t.aig:1:7");  // the header's I
}

// The paper's toggle flip-flop: latch 2 with next state 3, outputs 2 and 3.
TEST(AigerReader, ToggleFlipFlopAlternates) {
  const std::string text = "aag 1 0 1 2 0\n2 3\n2\n3\n";
  for (const std::string& t : {text, test::encode_binary(text)}) {
    const Network net = load(t, t[1] == 'i' ? "t.aig" : "t.aag");
    EXPECT_EQ(describe(net),
              "l0 register init 0 = not(l0,)\no0 = buf(l0,)\no1 = not(l0,)\n"
              "outputs: o0 o1");
    EXPECT_EQ(run_tacts(net, Rows(5)), (Rows{{0, 1}, {1, 0}, {0, 1}, {1, 0}, {0, 1}}));
  }
}

// q' = q xor en, built from three ANDs; the output symbol "q" wins over the latch symbol "q".
TEST(AigerReader, ToggleWithEnableOverTacts) {
  const std::string text = "aag 5 1 1 1 3\n2\n4 10\n4\n6 5 3\n8 4 2\n10 9 7\ni0 en\nl0 q\no0 q\n";
  const std::vector<Value> en = {1, 1, 0, 1, 0, 0, 1, 1, 1, 0, 1};
  Rows stimulus, expected;
  Value q = 0;
  for (Value e : en) {
    stimulus.push_back({e});
    expected.push_back({q});
    q ^= e;
  }
  const Network ascii = load(text);
  EXPECT_EQ(names(ascii, ascii.registers()), (std::vector<std::string>{"q~4"}));
  EXPECT_EQ(names(ascii, ascii.outputs()), (std::vector<std::string>{"q"}));
  EXPECT_EQ(run_tacts(ascii, stimulus), expected);
  const Network bin = load(test::encode_binary(text), "t.aig");
  EXPECT_EQ(describe(bin), describe(ascii));
  EXPECT_EQ(run_tacts(bin, stimulus), expected);
}

TEST(AigerReader, ConstantsBecomeConstBlocksWhenUsed) {
  const std::string text = "aag 3 1 0 4 2\n2\n0\n1\n4\n7\n4 2 1\n6 2 0\n";
  const Network net = load(text);
  EXPECT_EQ(describe(net),
            "i0 input\nconst0 = const()\nconst1 = const()\nn4 = and(i0,const1,)\n"
            "n6 = and(i0,const0,)\no0 = buf(const0,)\no1 = buf(const1,)\no2 = buf(n4,)\n"
            "o3 = not(n6,)\noutputs: o0 o1 o2 o3");
  EXPECT_EQ(run_tacts(net, all_vectors(1)), (Rows{{0, 1, 0, 1}, {0, 1, 1, 1}}));
  const Network bin = load(test::encode_binary(text), "t.aig");
  EXPECT_EQ(describe(bin), describe(net));
  EXPECT_EQ(run_tacts(bin, all_vectors(1)), (Rows{{0, 1, 0, 1}, {0, 1, 1, 1}}));
  // No constant is declared when none is used.
  EXPECT_EQ(describe(load("aag 1 1 0 1 0\n2\n3\n")), "i0 input\no0 = not(i0,)\noutputs: o0");
}

// Reset forms: none (0), explicit 0, 1, and the latch's own literal (uninitialized: 0, with a
// warning naming it at its line).
TEST(AigerReader, LatchResetForms) {
  const std::string ascii = "aag 5 1 4 4 0\n2\n4 2\n6 2 0\n8 2 1\n10 2 10\n4\n6\n8\n10\n";
  const std::string binary = "aig 5 1 4 4 0\n2\n2 0\n2 1\n2 10\n4\n6\n8\n10\n";
  const Rows stimulus = {{1}, {0}, {1}, {1}, {0}, {0}};
  const Rows expected = {{0, 0, 1, 0}, {1, 1, 1, 1}, {0, 0, 0, 0},
                         {1, 1, 1, 1}, {1, 1, 1, 1}, {0, 0, 0, 0}};
  const auto warning = [](const std::string& where) {
    return where +
           ": warning[E011]: 1 latch starts at 0: it is uninitialized (reset value = own "
           "literal), and the domain bit has no X: 'l3'\n"
           "  note: give the latch the reset value 0 or 1 to silence this\n";
  };
  const std::string ascii_warning = warning("t.aag:6:1"), binary_warning = warning("t.aig:5:1");
  for (const auto& [text, file, warned] :
       {std::tuple{ascii, "t.aag", ascii_warning}, std::tuple{binary, "t.aig", binary_warning}}) {
    const Network net = load_with(text, file, warned);
    std::vector<Value> init;
    for (VarId r : net.registers()) init.push_back(net.initial_value(r));
    EXPECT_EQ(init, (std::vector<Value>{0, 0, 1, 0})) << file;
    EXPECT_EQ(names(net, net.registers()), (std::vector<std::string>{"l0", "l1", "l2", "l3"}));
    EXPECT_EQ(run_tacts(net, stimulus), expected) << file;
  }
  EXPECT_EQ(describe(load_with(binary, "t.aig", binary_warning)),
            describe(load_with(ascii, "t.aag", ascii_warning)));
}

TEST(AigerReader, UninitializedLatchesAreNamedInOneWarning) {
  // Ten latches that read themselves, all uninitialized: the first eight names, then the count.
  std::string text = "aag 10 0 10 0 0\n";
  for (int k = 1; k <= 10; ++k) text += fmt::format("{} {} {}\n", 2 * k, 2 * k, 2 * k);
  text += "l0 first\n";
  const Network net = load_with(
      text, "t.aag",
      "t.aag:2:1: warning[E011]: 10 latches start at 0: they are uninitialized (reset value = "
      "own literal), and the domain bit has no X: 'first', 'l1', 'l2', 'l3', 'l4', 'l5', 'l6', "
      "'l7', ... (10 in all)\n"
      "  note: give the latch the reset value 0 or 1 to silence this\n");
  for (VarId r : net.registers()) EXPECT_EQ(net.initial_value(r), 0u);
  // Reset values 0 and 1, and none, are the latches' definite starts: no warning.
  EXPECT_EQ(describe(load_with("aag 2 0 2 0 0\n2 2 0\n4 4 1\n", "t.aag", "")),
            describe(load("aag 2 0 2 0 0\n2 2\n4 4 1\n")));
}

// Deltas of two and three 7-bit groups; the encoder writes the same bytes.
TEST(AigerReader, MultiByteVarints) {
  std::string encoded;
  test::put_varint(encoded, 19998);
  EXPECT_EQ(encoded, "\x9e\x9c\x01");
  std::string header = "aig 101 100 0 1 1\n202\n";
  const Network small = load(header + "\x02\xc6\x01", "t.aig");  // 202 = and(200, 2)
  EXPECT_EQ(names(small, small.args(*small.find("n202"))), (std::vector<std::string>{"i99", "i0"}));
  const Network big = load("aig 10001 10000 0 1 1\n20002\n\x02\x9e\x9c\x01", "t.aig");
  EXPECT_EQ(names(big, big.args(*big.find("n20002"))), (std::vector<std::string>{"i9999", "i0"}));
  EXPECT_EQ(big.inputs().size(), 10000u);
}

TEST(AigerReader, NameClashesGetATag) {
  // An output with an input's symbol, an output without a symbol beside an input called "o1", an
  // input named like an AND gate, and an input named like another input's not-node.
  const Network net = load("aag 4 3 0 3 1\n2\n4\n6\n2\n8\n8\n8 3 4\ni0 x\ni1 o1\ni2 n8\no0 x\n");
  EXPECT_EQ(names(net, net.inputs()), (std::vector<std::string>{"x", "o1", "n8"}));
  EXPECT_EQ(names(net, net.outputs()), (std::vector<std::string>{"x~o0", "o1~o1", "o2"}));
  EXPECT_EQ(describe(net),
            "x input\no1 input\nn8 input\n!x = not(x,)\nn8~8 = and(!x,o1,)\nx~o0 = buf(x,)\n"
            "o1~o1 = buf(n8~8,)\no2 = buf(n8~8,)\noutputs: x~o0 o1~o1 o2");
  const Network twice = load("aag 3 2 0 1 1\n2\n4\n6\n6 3 3\ni0 x\ni1 !x\n");
  EXPECT_EQ(describe(twice),
            "x input\n!x input\n!x~3 = not(x,)\nn6 = and(!x~3,!x~3,)\no0 = buf(n6,)\n"
            "outputs: o0");
  // A tagged name already taken gets a counter.
  const Network counted = load("aag 2 2 0 1 0\n2\n4\n2\ni0 x\ni1 x~o0\no0 x\n");
  EXPECT_EQ(names(counted, counted.outputs()), (std::vector<std::string>{"x~o0~2"}));
}

TEST(AigerReader, LenientSpacingCrLfAndComments) {
  const Network net = load(
      "aag 3 2 0 1 1 0 0 0 0\r\n2\r\n4 \r\n6\r\n6  2\t5\r\ni0 a b\r\no0 out\r\nc\r\n\x01\xff junk");
  EXPECT_EQ(describe(net),
            "a b input\ni1 input\n!i1 = not(i1,)\nn6 = and(a b,!i1,)\nout = buf(n6,)\n"
            "outputs: out");
  EXPECT_EQ(describe(load("aag 0 0 0 0 0")), "outputs:");
}

TEST(AigerReader, CombinationalCycleInAsciiIsFeedback) {
  const Network net = load("aag 3 1 0 1 2\n2\n4\n4 2 7\n6 2 5\n");
  EXPECT_EQ(names(net, net.fanout(*net.find("!n4"))), (std::vector<std::string>{"n6"}));
  EXPECT_EQ(names(net, net.fanout(*net.find("!n6"))), (std::vector<std::string>{"n4"}));
}

TEST(AigerReader, RegisteredForBothExtensions) {
  for (const char* path : {"x.aag", "dir/y.aig"}) {
    const NetlistReader* r = NetlistReaders::builtin().find_by_path(path);
    ASSERT_NE(r, nullptr) << path;
    EXPECT_EQ(r->name, "aiger");
  }
  // The header decides: binary bytes in a .aag file read as binary.
  EXPECT_EQ(describe(load(kHalfAdderBinary, "t.aag")), describe(load(kHalfAdder)));
}

// ---- EPFL ------------------------------------------------------------------------------------

TEST(AigerReader, EpflSmallCircuitsMatchTheirLiterals) {
  MVL_REQUIRE_SHARED();
  for (const char* name : {"adder", "arbiter", "bar", "cavlc", "ctrl", "dec", "i2c", "int2float",
                           "max", "priority", "router", "sin", "voter"})
    test::check_epfl(name, true);
}

TEST(AigerReader, EpflSymbolsNameTheVariables) {
  MVL_REQUIRE_SHARED();
  Diagnostics diags;
  auto net = load_netlist(test::shared_dir() + "/netlists/epfl/aiger/ctrl.aig", diags);
  ASSERT_TRUE(net.has_value()) << diags.to_string();
  EXPECT_EQ(net->name(net->outputs()[11]), "halt");  // "o11 halt" near the end of the file
  EXPECT_EQ(net->name(net->outputs()[25]), "sel_wb");
}

}  // namespace
}  // namespace mvl
