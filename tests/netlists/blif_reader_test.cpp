// The BLIF reader (netlists/FORMAT.md, "BLIF"): every construct in the hand-written files of
// netlists/examples/blif, evaluated exhaustively against the truth tables written out here
// (on-set and off-set covers, don't-cares, constants, '\' continuation, comments, CR LF), wide
// covers against a brute-force reading of their cubes, latches with each initial value tact by
// tact, a two-level .subckt hierarchy (a 2-bit adder of full adders of half adders) on all 32
// input vectors, combinational feedback solved by the iteration, and every error path with its
// exact message. With ../shared: the 13 smaller EPFL BLIFs load with the input, output and gate
// counts of their text and agree with an independent evaluator of the file on random vectors, and
// the small control circuits give their recorded outputs on 64 (the six large circuits are in
// blif_epfl_slow_test.cpp).
#include "netlists/blif/blif_reader.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "blif_testing.hpp"
#include "engine/network_builder.hpp"
#include "engine/structure/structure.hpp"
#include "netlists/netlist_reader.hpp"
#include "support/network_names.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

using blif_test::example_path;
using blif_test::settle_outputs;
using blif_test::slurp;

Network parse_blif(std::string_view text) { return test::parse_or_fail(text, "blif"); }

Network load_example(const std::string& name) { return parse_blif(slurp(example_path(name))); }

using test::names;

using test::var;

std::string errors_of(std::string_view text) { return test::errors_of(text, "t.blif"); }

// Input vector number `code` with the first input most significant.
std::vector<Value> bits_of(std::uint64_t code, std::size_t n) {
  std::vector<Value> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = (code >> (n - 1 - i)) & 1;
  return v;
}

using Fn3 = std::function<Value(Value, Value, Value)>;

const std::vector<std::pair<std::string, Fn3>>& cover_functions() {
  static const std::vector<std::pair<std::string, Fn3>> f = {
      {"and3", [](Value a, Value b, Value c) { return a & b & c; }},
      {"nor2", [](Value a, Value b, Value) { return 1 - (a | b); }},
      {"xor2", [](Value a, Value b, Value) { return a ^ b; }},
      {"maj", [](Value a, Value b, Value c) { return (a & b) | (a & c) | (b & c); }},
      {"off_maj", [](Value a, Value b, Value c) { return (a & b) | (a & c) | (b & c); }},
      {"mux", [](Value a, Value b, Value c) { return c ? b : a; }},
      {"c0", [](Value, Value, Value) { return Value{0}; }},
      {"c1", [](Value, Value, Value) { return Value{1}; }},
      {"c0_off", [](Value, Value, Value) { return Value{0}; }},
      {"buf_a", [](Value a, Value, Value) { return a; }},
      {"inv_a", [](Value a, Value, Value) { return 1 - a; }},
  };
  return f;
}

void expect_cover_functions(const Network& net) {
  ASSERT_EQ(net.outputs().size(), cover_functions().size());
  Simulator sim(net, Trace::event(net));
  for (std::uint64_t code = 0; code < 8; ++code) {
    const auto in = bits_of(code, 3);
    const auto out = settle_outputs(sim, in);
    for (std::size_t o = 0; o < out.size(); ++o) {
      const auto& [name, fn] = cover_functions()[o];
      EXPECT_EQ(net.name(net.outputs()[o]), name);
      EXPECT_EQ(out[o], fn(in[0], in[1], in[2])) << name << " at abc=" << in[0] << in[1] << in[2];
    }
  }
}

TEST(BlifReader, CoversOfEveryShapeGiveTheirTruthTables) {
  Network net = load_example("covers.blif");
  EXPECT_EQ(names(net, net.inputs()), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(net.nodes().size(), 11u);
  EXPECT_TRUE(net.registers().empty());
  for (VarId n : net.nodes()) EXPECT_EQ(net.block_kind(n), "cover") << net.name(n);
  expect_cover_functions(net);
}

TEST(BlifReader, CrLfLineEndsReadLikeLf) {
  std::string text = slurp(example_path("covers.blif")), crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  expect_cover_functions(parse_blif(crlf));
}

TEST(BlifReader, ContinuationJoinsAnyLineAndCommentsEndLines) {
  // '\' in .inputs, inside .names (even before the output), in a row, and before a comment.
  Network net = parse_blif(
      ".model m # the model\n.inputs \\\n a \\\n b\n.outputs \\\ny\n"
      ".names a \\\n b \\\n  y\n11 \\\n1   # a row\n\n.end\n");
  EXPECT_EQ(names(net, net.inputs()), (std::vector<std::string>{"a", "b"}));
  Simulator sim(net, Trace::event(net));
  for (std::uint64_t code = 0; code < 4; ++code)
    EXPECT_EQ(settle_outputs(sim, bits_of(code, 2))[0], code == 3 ? 1u : 0u);
}

TEST(BlifReader, AFileWithoutModelLineIsOneUnnamedModel) {
  Network net = parse_blif(".inputs a\n.outputs y\n.names a y\n0 1\n");
  Simulator sim(net, Trace::event(net));
  EXPECT_EQ(settle_outputs(sim, {0})[0], 1u);
  EXPECT_EQ(settle_outputs(sim, {1})[0], 0u);
}

// A cover with more than 16 inputs (no dense table) against the cube semantics evaluated here:
// on 3000 random vectors and on the minterm of every cube, as an on-set and as an off-set.
TEST(BlifReader, WideCoversMatchTheirCubes) {
  constexpr std::size_t kWidth = 20;
  const std::vector<std::string> cubes = {"1-0-1-0-1-0-1-0-1-0-", "11111111111111111111",
                                          "0000000000----------", "-------------------1",
                                          "01010101010101010101"};
  for (const char value : {'1', '0'}) {
    std::string text = ".model wide\n.inputs";
    for (std::size_t i = 0; i < kWidth; ++i) text += " x" + std::to_string(i);
    text += "\n.outputs y\n.names";
    for (std::size_t i = 0; i < kWidth; ++i) text += " x" + std::to_string(i);
    text += " y\n";
    for (const auto& c : cubes) text += c + " " + value + "\n";
    Network net = parse_blif(text);
    Simulator sim(net, Trace::event(net));
    auto expected = [&](const std::vector<Value>& in) {
      for (const auto& c : cubes) {
        bool match = true;
        for (std::size_t i = 0; i < kWidth; ++i)
          if (c[i] != '-' && static_cast<Value>(c[i] - '0') != in[i]) match = false;
        if (match) return Value(value == '1' ? 1 : 0);
      }
      return Value(value == '1' ? 0 : 1);
    };
    blif_test::Rng rng{99};
    std::vector<std::vector<Value>> vectors;
    for (int i = 0; i < 3000; ++i) vectors.push_back(bits_of(rng.next(), kWidth));
    for (const auto& c : cubes) {
      std::vector<Value> v(kWidth);
      for (std::size_t i = 0; i < kWidth; ++i) v[i] = c[i] == '1' ? 1 : 0;
      vectors.push_back(v);
    }
    int ones = 0;
    for (const auto& v : vectors) {
      const Value got = settle_outputs(sim, v)[0];
      EXPECT_EQ(got, expected(v));
      ones += static_cast<int>(got);
    }
    // Both values occur, so neither a constant nor an inverted cover passes.
    EXPECT_GT(ones, 100);
    EXPECT_LT(ones, static_cast<int>(vectors.size()) - 100);
  }
}

TEST(BlifReader, LatchesHoldTheirInitialValueAndTakeTheirInputAtTheClock) {
  Diagnostics diags;
  auto loaded = parse_netlist(slurp(example_path("latches.blif")), "latches.blif", "", diags);
  ASSERT_TRUE(loaded) << diags.to_string();
  EXPECT_EQ(diags.to_string(),
            "latches.blif:9:1: warning[E011]: 3 latches start at 0: the netlist leaves their "
            "initial value unknown (init 2, 3 or none), and the domain bit has no X: 'q2', 'q3', "
            "'qn'\n"
            "  note: give the latch an initial value 0 or 1 (.latch IN OUT re clk 0) to silence "
            "this\n");
  const Network& net = *loaded;
  EXPECT_EQ(names(net, net.registers()),
            (std::vector<std::string>{"q0", "q1", "q2", "q3", "qn", "t"}));
  EXPECT_EQ(names(net, net.nodes()), (std::vector<std::string>{"nt"}));
  // init 0, 1, 2 (don't care -> 0), 3 (unknown -> 0), none (-> 0), 1.
  std::vector<Value> init;
  for (VarId r : net.registers()) init.push_back(net.initial_value(r));
  EXPECT_EQ(init, (std::vector<Value>{0, 1, 0, 0, 0, 1}));
  for (VarId r : net.registers()) EXPECT_EQ(net.block_kind(r), "buf");

  Simulator sim(net, Trace::event(net));
  const std::vector<Value> d = {1, 0, 0, 1, 1};
  Value prev_d = 99, t = 1;
  for (std::size_t tact = 0; tact < d.size(); ++tact) {
    const auto out = settle_outputs(sim, {d[tact], 0});  // outputs q0 q1 q2 q3 qn t
    if (tact == 0) {
      EXPECT_EQ(out, (std::vector<Value>{0, 1, 0, 0, 0, 1}));
    } else {
      EXPECT_EQ(out, (std::vector<Value>{prev_d, prev_d, prev_d, prev_d, prev_d, t}))
          << "tact " << tact;
    }
    sim.clock();
    prev_d = d[tact];
    t = 1 - t;
  }
}

// The warning names the flattened latches, the first eight of them, and counts them all; a file
// whose latches all have init 0 or 1 reads without it.
TEST(BlifReader, LatchesWithoutADefiniteStartAreNamedInOneWarning) {
  std::string sub = ".model cell\n.inputs d\n.outputs q\n.latch d q 3\n.end\n";
  std::string top = ".model top\n.inputs d\n.outputs y\n.latch d y 1\n";
  for (int k = 0; k < 9; ++k) top += ".subckt cell d=d\n";
  EXPECT_EQ(test::diagnostics_of(top + ".end\n" + sub, "t.blif"),
            "t.blif:18:1: warning[E011]: 9 latches start at 0: the netlist leaves their initial "
            "value unknown (init 2, 3 or none), and the domain bit has no X: 'cell_0/q', "
            "'cell_1/q', 'cell_2/q', 'cell_3/q', 'cell_4/q', 'cell_5/q', 'cell_6/q', 'cell_7/q', "
            "... (9 in all)\n"
            "  note: give the latch an initial value 0 or 1 (.latch IN OUT re clk 0) to silence "
            "this\n");
  EXPECT_EQ(test::diagnostics_of(".model m\n.inputs d\n.outputs q r\n.latch d q 0\n"
                                 ".latch d r re clk 1\n.end\n",
                                 "t.blif"),
            "");
}

// adder2 = 2 x full_adder = 2 x (2 x half_adder + an off-set OR): checked on every input vector
// against integer addition.
TEST(BlifReader, TwoLevelSubcktHierarchyIsAnAdder) {
  Network net = load_example("adder2.blif");
  EXPECT_EQ(names(net, net.inputs()), (std::vector<std::string>{"a0", "a1", "b0", "b1", "cin"}));
  EXPECT_EQ(names(net, net.outputs()), (std::vector<std::string>{"s0", "s1", "cout"}));
  // Instance paths: the half adders' nets are all ports, the full adders' p, g1, g2 are internal.
  EXPECT_EQ(names(net, net.nodes()),
            (std::vector<std::string>{"full_adder_0/p", "full_adder_0/g1", "s0", "full_adder_0/g2",
                                      "c1", "full_adder_1/p", "full_adder_1/g1", "s1",
                                      "full_adder_1/g2", "cout"}));
  Simulator sim(net, Trace::event(net));
  for (std::uint64_t code = 0; code < 32; ++code) {
    const auto in = bits_of(code, 5);  // a0 a1 b0 b1 cin
    const Value sum = in[0] + 2 * in[1] + in[2] + 2 * in[3] + in[4];
    const auto out = settle_outputs(sim, in);
    EXPECT_EQ(out, (std::vector<Value>{sum & 1, (sum >> 1) & 1, (sum >> 2) & 1})) << code;
  }
}

TEST(BlifReader, CnameNamesTheInstanceAndUnconnectedOutputsStayInside) {
  Network net = parse_blif(
      ".model top\n.inputs x\n.outputs y\n.subckt inv i=x o=y\n.cname u7\n"
      ".subckt inv i=x\n.end\n"
      ".model inv\n.inputs i\n.outputs o\n.names i t\n1 1\n.names t o\n0 1\n.end\n");
  EXPECT_EQ(names(net, net.nodes()), (std::vector<std::string>{"u7/t", "y", "inv_1/t", "inv_1/o"}));
  Simulator sim(net, Trace::event(net));
  EXPECT_EQ(settle_outputs(sim, {0})[0], 1u);
  EXPECT_EQ(settle_outputs(sim, {1})[0], 0u);
}

TEST(BlifReader, CombinationalFeedbackIsReportedAndSolvedByTheIteration) {
  Network net = load_example("sr_latch.blif");
  Structure s = Structure::compute(net);
  ASSERT_EQ(s.cyclic_components().size(), 1u);
  EXPECT_EQ(names(net, s.cyclic_components()[0]), (std::vector<std::string>{"q", "qn"}));
  Simulator sim(net, Trace::event(net));
  // set, hold, reset, hold: (s, r) -> (q, qn)
  EXPECT_EQ(settle_outputs(sim, {1, 0}), (std::vector<Value>{1, 0}));
  EXPECT_EQ(settle_outputs(sim, {0, 0}), (std::vector<Value>{1, 0}));
  EXPECT_EQ(settle_outputs(sim, {0, 1}), (std::vector<Value>{0, 1}));
  EXPECT_EQ(settle_outputs(sim, {0, 0}), (std::vector<Value>{0, 1}));
}

TEST(BlifReader, HarmlessCommandsAreSkippedAndExdcIgnoredWithANote) {
  Diagnostics diags;
  auto net = parse_netlist(
      ".model m\n.inputs a b\n.outputs y\n.default_input_arrival 0 0\n.input_arrival a 1 1\n"
      ".clock clk\n.area 10\n.wire_load_slope 0.1\n.names a b y\n11 1\n"
      ".exdc\n.inputs a b\n.outputs y\n.names a b y\n00 1\n.end\n",
      "t.blif", "blif", diags);
  ASSERT_TRUE(net.has_value()) << diags.to_string();
  EXPECT_EQ(diags.to_string(),
            "t.blif:11:1: note: the .exdc section (external don't-cares) is ignored: it does not "
            "change the function of the model\n");
  EXPECT_EQ(net->nodes().size(), 1u);
  Simulator sim(*net, Trace::event(*net));
  for (std::uint64_t code = 0; code < 4; ++code)
    EXPECT_EQ(settle_outputs(sim, bits_of(code, 2))[0], code == 3 ? 1u : 0u);
}

TEST(BlifReader, IsRegisteredForTheBlifExtension) {
  const NetlistReader* r = NetlistReaders::builtin().find_by_path("dir/x.blif");
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->name, "blif");
  Diagnostics diags;
  auto net = load_netlist(example_path("adder2.blif"), diags);
  ASSERT_TRUE(net.has_value()) << diags.to_string();
  EXPECT_EQ(net->loc(var(*net, "full_adder_0/p")).to_string(),
            example_path("adder2.blif") + ":26:12");
}

// ---- errors ------------------------------------------------------------------------------------

const std::string kHead = ".model m\n.inputs a b\n.outputs y\n";

TEST(BlifReaderErrors, CoverRows) {
  EXPECT_EQ(errors_of(kHead + ".names a b y\n1 1\n"),
            "t.blif:5:1: error[E009]: the cover row '1' has 1 input value, but the .names of 'y' "
            "has 2 inputs\n");
  EXPECT_EQ(errors_of(kHead + ".names a b y\n101 1\n"),
            "t.blif:5:1: error[E009]: the cover row '101' has 3 input values, but the .names of "
            "'y' has 2 inputs\n");
  EXPECT_EQ(errors_of(kHead + ".names y\n1 1\n"),
            "t.blif:5:1: error[E009]: the cover row '1' has 1 input value, but the .names of 'y' "
            "has 0 inputs\n");
  EXPECT_EQ(errors_of(kHead + ".names a b y\n1x 1\n"),
            "t.blif:5:2: error[E001]: expected '0', '1' or '-' in the input plane of a cover row, "
            "found 'x'\n");
  EXPECT_EQ(errors_of(kHead + ".names a b y\n11\n"),
            "t.blif:5:3: error[E001]: expected the output value 0 or 1 after the input plane "
            "'11', found end of line\n");
  EXPECT_EQ(errors_of(kHead + ".names a b y\n11 2\n"),
            "t.blif:5:4: error[E001]: expected the output value 0 or 1, found '2'\n");
  EXPECT_EQ(errors_of(kHead + ".names a b y\n11 1 0\n"),
            "t.blif:5:6: error[E001]: expected end of line after the output value, found '0'\n");
  EXPECT_EQ(errors_of(kHead + ".names a b y\n11 1\n00 0\n"),
            "t.blif:6:4: error[E009]: the rows of the .names of 'y' mix the output values 1 and "
            "0\n  note: the first row, at t.blif:5:1, gives 1; a .names lists either its on-set "
            "(rows giving 1) or its off-set (rows giving 0)\n");
  EXPECT_EQ(errors_of(kHead + "10 1\n"),
            "t.blif:4:1: error[E001]: expected a command such as '.names' or '.latch' (a cover "
            "row follows a .names), found '10'\n");
  EXPECT_EQ(errors_of(kHead + ".names\n"),
            "t.blif:4:7: error[E001]: expected the output net after '.names', found end of "
            "line\n");
  // Every broken row is reported.
  EXPECT_EQ(errors_of(kHead + ".names a b y\n1 1\n2- 1\n11 1\n"),
            "t.blif:5:1: error[E009]: the cover row '1' has 1 input value, but the .names of 'y' "
            "has 2 inputs\n"
            "t.blif:6:1: error[E001]: expected '0', '1' or '-' in the input plane of a cover row, "
            "found '2'\n");
}

TEST(BlifReaderErrors, NamesThatAreNotDriven) {
  EXPECT_EQ(errors_of(kHead + ".names a q y\n11 1\n"),
            "t.blif:4:10: error[E004]: 'q' is used by 'y' but never defined\n");
  EXPECT_EQ(errors_of(".model m\n.inputs a\n.outputs z\n.names a y\n1 1\n"),
            "t.blif:3:10: error[E014]: output 'z' names no input or node\n");
  // (The builder may add notes of its own after the first one.)
  EXPECT_EQ(errors_of(kHead + ".names a y\n1 1\n.names b y\n1 1\n")
                .rfind("t.blif:6:10: error[E003]: 'y' is defined twice\n  note: first defined at "
                       "t.blif:4:10\n",
                       0),
            0u);
  // Inside an instance: the net's instance path, the location in the model's text.
  EXPECT_EQ(errors_of(".model top\n.inputs a\n.outputs y\n.subckt sub i=a o=y\n.end\n"
                      ".model sub\n.inputs i\n.outputs o\n.names i w o\n11 1\n.end\n"),
            "t.blif:9:10: error[E004]: 'sub_0/w' is used by 'y' but never defined\n");
}

TEST(BlifReaderErrors, Latches) {
  EXPECT_EQ(errors_of(kHead + ".latch\n"),
            "t.blif:4:7: error[E001]: expected the input and output nets after '.latch', found "
            "end of line\n");
  EXPECT_EQ(errors_of(kHead + ".latch a\n"),
            "t.blif:4:9: error[E001]: expected the output net after the latch input, found end "
            "of line\n");
  EXPECT_EQ(errors_of(kHead + ".latch a y 5\n"),
            "t.blif:4:12: error[E001]: expected the initial value 0, 1, 2 or 3 of the latch, "
            "found '5'\n");
  EXPECT_EQ(errors_of(kHead + ".latch a y re\n"),
            "t.blif:4:14: error[E001]: expected the control net after the latch type 're', found "
            "end of line\n");
  EXPECT_EQ(errors_of(kHead + ".latch a y up clk 0\n"),
            "t.blif:4:12: error[E001]: expected a latch type (fe, re, ah, al or as), found 'up'\n");
  EXPECT_EQ(errors_of(kHead + ".latch a y re clk 0 1\n"),
            "t.blif:4:21: error[E001]: expected end of line after the initial value, found '1'\n");
  EXPECT_EQ(errors_of(kHead + ".latch a y re clk 7\n"),
            "t.blif:4:19: error[E001]: expected the initial value 0, 1, 2 or 3 of the latch, "
            "found '7'\n");
}

const std::string kSub = ".model sub\n.inputs i\n.outputs o\n.names i o\n1 1\n.end\n";

TEST(BlifReaderErrors, Subckts) {
  EXPECT_EQ(errors_of(kHead + ".subckt\n.end\n" + kSub),
            "t.blif:4:8: error[E001]: expected a model name after '.subckt', found end of line\n");
  EXPECT_EQ(errors_of(kHead + ".subckt sub i=a o\n.end\n" + kSub),
            "t.blif:4:17: error[E001]: expected formal=actual (a port of the model and a net), "
            "found 'o'\n");
  EXPECT_EQ(errors_of(kHead + ".subckt sub i= o=y\n.end\n" + kSub),
            "t.blif:4:13: error[E001]: expected formal=actual (a port of the model and a net), "
            "found 'i='\n");
  EXPECT_EQ(errors_of(kHead + ".subckt nosuch i=a o=y\n.end\n" + kSub),
            "t.blif:4:9: error[E005]: unknown model 'nosuch' in .subckt\n  note: the models of "
            "this file: m, sub\n");
  EXPECT_EQ(errors_of(kHead + ".subckt sub i=a q=b o=y\n.end\n" + kSub),
            "t.blif:4:17: error[E004]: 'q' is not an input or output of model 'sub'\n  note: "
            "its inputs: i; its outputs: o\n");
  EXPECT_EQ(errors_of(kHead + ".subckt sub i=a i=b o=y\n.end\n" + kSub),
            "t.blif:4:17: error[E003]: port 'i' of model 'sub' is connected twice\n  note: first "
            "connected at t.blif:4:13\n");
  EXPECT_EQ(errors_of(kHead + ".names a b y\n11 1\n.end\n" + kSub + kSub),
            "t.blif:13:8: error[E003]: model 'sub' is defined twice\n  note: first defined at "
            "t.blif:7:8\n");
  EXPECT_EQ(errors_of(kHead + ".subckt bb i=a o=y\n.end\n"
                              ".model bb\n.inputs i\n.outputs o\n.blackbox\n.end\n"),
            "t.blif:4:9: error[E011]: model 'bb' is a .blackbox: its function is unknown, so it "
            "cannot be simulated\n");
}

TEST(BlifReaderErrors, RecursiveHierarchy) {
  EXPECT_EQ(errors_of(kHead + ".subckt p i=a o=y\n.end\n"
                              ".model p\n.inputs i\n.outputs o\n.subckt q i=i o=o\n.end\n"
                              ".model q\n.inputs i\n.outputs o\n.subckt p i=i o=o\n.end\n"),
            "t.blif:14:9: error[E001]: model 'p' instantiates itself: p -> q -> p\n  note: a "
            ".subckt hierarchy must not be recursive\n");
  EXPECT_EQ(errors_of(".model m\n.inputs a\n.outputs y\n.subckt m a=a y=y\n.end\n"),
            "t.blif:4:9: error[E001]: model 'm' instantiates itself: m -> m\n  note: a .subckt "
            "hierarchy must not be recursive\n");
}

TEST(BlifReaderErrors, HierarchyThatDoublesAtEveryLevelIsRefused) {
  // 30 levels, each instantiating the next twice: 2^30 covers.
  std::string text;
  for (int level = 0; level < 30; ++level)
    text += ".model l" + std::to_string(level) + "\n.inputs i\n.outputs o\n.subckt l" +
            std::to_string(level + 1) + " i=i\n.subckt l" + std::to_string(level + 1) +
            " i=i o=o\n.end\n";
  text += ".model l30\n.inputs i\n.outputs o\n.names i o\n1 1\n.end\n";
  EXPECT_EQ(errors_of(text),
            "t.blif:1:8: error[E011]: the flattened model 'l0' would have more than 16777216 "
            "gates and latches\n");
}

TEST(BlifReaderErrors, CommandsAndBytes) {
  EXPECT_EQ(errors_of(kHead + ".gate and2 A=a B=b O=y\n.end\n"),
            "t.blif:4:1: error[E011]: '.gate' is not supported\n  note: it names a cell of a gate "
            "library; write the netlist with .names covers and .latch instead (ABC: unmap; "
            "write_blif)\n");
  // The body of an unsupported command is skipped with it.
  EXPECT_EQ(errors_of(kHead + ".start_kiss\n.i 1\n0 s0 s1 1\n.end_kiss\n.names a b y\n11 1\n"),
            "t.blif:4:1: error[E011]: '.start_kiss' is not supported\n  note: the commands read "
            "are .model .inputs .outputs .names .latch .subckt .cname .blackbox .exdc .end\n");
  EXPECT_EQ(errors_of(kHead + ".search lib.blif\n"),
            "t.blif:4:1: error[E011]: '.search' is not supported\n  note: give the included "
            "file's models in the same file\n");
  EXPECT_EQ(errors_of(".model m extra\n.end\n"),
            "t.blif:1:10: error[E001]: expected end of line after the model name, found "
            "'extra'\n");
  EXPECT_EQ(errors_of(".model m\n.end now\n"),
            "t.blif:2:6: error[E001]: expected end of line after '.end', found 'now'\n");
  EXPECT_EQ(errors_of(".model m\n.end\n.names y\n1\n"),
            "t.blif:3:1: error[E001]: expected '.model' after '.end', found '.names'\n");
  EXPECT_EQ(errors_of(".model m\n.inputs a\x01 b\n.end\n"),
            "t.blif:2:10: error[E001]: expected a command, a net name or a cover row, found byte "
            "0x01\n");
  EXPECT_EQ(errors_of(""), "t.blif:1:1: error[E001]: expected '.model', found end of file\n");
  EXPECT_EQ(errors_of("# only a comment\n\n"),
            "t.blif:3:1: error[E001]: expected '.model', found end of file\n");
  // A model that is a .blackbox itself cannot be the top.
  EXPECT_EQ(errors_of(".model bb\n.inputs i\n.outputs o\n.blackbox\n.end\n"),
            "t.blif:1:8: error[E011]: the top model 'bb' is a .blackbox: its function is "
            "unknown\n");
}

TEST(BlifReaderErrors, StopsAfterFiftyErrors) {
  std::string text = kHead + ".names a b y\n";
  for (int i = 0; i < 80; ++i) text += "1 1\n";
  Diagnostics diags;
  EXPECT_FALSE(parse_netlist(text, "t.blif", "blif", diags).has_value());
  EXPECT_EQ(diags.error_count(), 50u);
  EXPECT_EQ(diags.items().back().to_string(), "t.blif:55:1: note: stopped reading after 50 errors");
}

// The cover block on its own (NetworkBuilder, as any reader would use it): rows of one cell per
// argument or of the whole plane, and its checks.
struct CoverCase {
  std::size_t arity;
  std::string param;
  std::vector<std::vector<std::string>> rows;
};

std::optional<Network> build_cover(const CoverCase& c, Diagnostics& diags) {
  NetworkBuilder b;
  EquationSpec eq;
  eq.kind = "cover";
  eq.params.push_back(BlockParam{c.param, SourceLoc{"t.x", 1, 7}});
  eq.loc = SourceLoc{"t.x", 1, 1};
  for (std::size_t i = 0; i < c.arity; ++i) {
    b.add_input("a" + std::to_string(i), b.bit_domain(), {});
    eq.args.push_back(ArgRef{"a" + std::to_string(i), {}});
  }
  for (std::size_t r = 0; r < c.rows.size(); ++r)
    eq.rows.push_back(TableRow{c.rows[r], SourceLoc{"t.x", static_cast<std::uint32_t>(r + 2), 3}});
  b.add_node("y", b.bit_domain(), std::move(eq), SourceLoc{"t.x", 1, 1});
  b.add_output("y", {});
  return b.build(diags);
}

std::string cover_errors(const CoverCase& c) {
  Diagnostics diags;
  EXPECT_FALSE(build_cover(c, diags).has_value());
  return diags.to_string();
}

TEST(CoverBlock, RowsOfCellsOrPlanesAndItsErrors) {
  // y = a0 & !a2 | !a0 & a1 & a2, once per cell and once as planes; then its off-set reading.
  for (const bool planes : {false, true}) {
    for (const char* value : {"1", "0"}) {
      CoverCase c{3, value, {}};
      if (planes)
        c.rows = {{"1-0", value}, {"011", value}};
      else
        c.rows = {{"1", "-", "0", value}, {"0", "1", "1", value}};
      Diagnostics diags;
      auto net = build_cover(c, diags);
      ASSERT_TRUE(net.has_value()) << diags.to_string();
      Simulator sim(*net, Trace::event(*net));
      for (std::uint64_t code = 0; code < 8; ++code) {
        const auto in = bits_of(code, 3);
        const Value cube = (in[0] && !in[2]) || (!in[0] && in[1] && in[2]);
        EXPECT_EQ(settle_outputs(sim, in)[0], value[0] == '1' ? cube : 1 - cube) << code;
      }
    }
  }
  EXPECT_EQ(cover_errors({2, "1", {{"1", "1"}}}),
            "t.x:2:3: error[E009]: the cover row '1' of 'y' has 1 input value, the cover has 2 "
            "arguments\n");
  EXPECT_EQ(cover_errors({2, "1", {{"1", "0", "0"}}}),
            "t.x:2:3: error[E009]: the cover row '10' of 'y' gives the output '0', but the cover "
            "is an on-set (every row gives 1)\n");
  EXPECT_EQ(cover_errors({2, "0", {{"11", "1"}}}),
            "t.x:2:3: error[E009]: the cover row '11' of 'y' gives the output '1', but the cover "
            "is an off-set (every row gives 0)\n");
  EXPECT_EQ(cover_errors({2, "1", {{"1x", "1"}}}),
            "t.x:2:3: error[E009]: the cover row '1x' of 'y' may hold only '0', '1' and '-'\n");
  EXPECT_EQ(cover_errors({2, "1", {{"10", "1", "1"}}}),
            "t.x:2:3: error[E009]: a cell of a cover row of 'y' is '0', '1' or '-', not '10'\n");
  EXPECT_EQ(cover_errors({2, "1", {{"1", "0", "1", "1"}}}),
            "t.x:2:3: error[E009]: a cover row of 'y' is the input plane (or 2 cells) and the "
            "output, this one has 4 cells\n");
  EXPECT_EQ(cover_errors({1, "on", {}}),
            "t.x:1:7: error[E008]: the parameter of 'cover' is 1 (the rows are the on-set) or 0 "
            "(the off-set), 'y' gives it 'on'\n");
}

TEST(CoverBlock, ParametersAndDomainsFromTheNativeFormat) {
  auto native_errors = [](std::string_view text) {
    Diagnostics diags;
    EXPECT_FALSE(parse_netlist(text, "t.mvl", "native", diags).has_value());
    return diags.to_string();
  };
  EXPECT_EQ(native_errors("input a\nnode y = cover(a)\n"),
            "t.mvl:2:10: error[E008]: 'cover' takes 1 parameter, 'y' gives it 0\n");
  EXPECT_EQ(native_errors("domain k3 = 3\ninput a : k3\nnode y = cover[1](a)\n"),
            "t.mvl:3:10: error[E007]: 'cover' needs 2-valued domains, but argument 1 of 'y' has "
            "domain 'k3' with 3 values\n");
  // Without rows: the constant 1 - v.
  Network net =
      test::parse_or_fail("input a\nnode y = cover[1](a)\nnode z = cover[0](a)\noutput y, z\n");
  Simulator sim(net, Trace::event(net));
  EXPECT_EQ(settle_outputs(sim, {0}), (std::vector<Value>{0, 1}));
  EXPECT_EQ(settle_outputs(sim, {1}), (std::vector<Value>{0, 1}));
}

// ---- EPFL --------------------------------------------------------------------------------------

// The 13 smaller EPFL circuits (up to 14k gates); the six large ones are in
// blif_epfl_slow_test.cpp, which also checks that the folder holds exactly these 19.
TEST(BlifEpfl, SmallerFilesLoadWithTheCountsOfTheirTextAndAgreeWithTheReference) {
  MVL_REQUIRE_SHARED();
  for (const char* name : blif_test::kEpflSmaller) {
    SCOPED_TRACE(name);
    blif_test::check_epfl_blif(name, 8);
  }
}

// The small control circuits: 64 random vectors agree with the reference evaluator, and their
// outputs are the ones recorded here (FNV-1a of the output bits, vector after vector).
TEST(BlifEpfl, SmallCircuitsAgreeWithTheReferenceOnRandomVectors) {
  MVL_REQUIRE_SHARED();
  const std::map<std::string, std::uint64_t> recorded = {
      {"cavlc", 0xfced1e341e028480ull},     {"ctrl", 0x936941ac0da333d7ull},
      {"dec", 0x58603165f0ebeac5ull},       {"i2c", 0x0022e77affe7df1aull},
      {"int2float", 0x1e3004261d6fd191ull}, {"priority", 0xec54ac6987481dc0ull},
      {"router", 0x3a6a5729e45bb7a5ull},
  };
  for (const auto& [name, hash] : recorded) {
    SCOPED_TRACE(name);
    const std::string text = slurp(blif_test::epfl_blif_dir() + "/" + name + ".blif");
    Network net = parse_blif(text);
    const blif_test::EpflRun run = blif_test::run_epfl(net, blif_test::read_ref_blif(text), 1234);
    EXPECT_EQ(run.mismatches, 0);
    EXPECT_GE(run.distinct.size(), 2u);  // the outputs are not constant on these vectors
    EXPECT_EQ(run.hash, hash) << std::hex << "0x" << run.hash;
  }
}

}  // namespace
}  // namespace mvl
