// The Yosys JSON reader on wrong and unusual input: each error with its exact message and its
// line:column in the JSON; the naming of bits (ports, visible names, offsets, upto ranges),
// aliases and constants on output ports, undriven nets (z, with a warning), the choice of the top
// module; and a fuzz test: truncated, byte-mutated and structurally mutated copies of the
// committed example never crash the reader (CI runs it under ASan+UBSan), fail exactly when an
// error is reported, and locate every diagnostic inside the text.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/iterate/trace.hpp"
#include "engine/simulate/simulator.hpp"
#include "netlists/netlist_reader.hpp"
#include "support/network_names.hpp"
#include "support/reader_fuzz.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

std::string diagnostics_of(const std::string& text) { return test::diagnostics_of(text, "t.json"); }

// A module "m" with the given ports, cells and netnames (JSON object bodies), one per line.
std::string module(const std::string& ports, const std::string& cells,
                   const std::string& netnames = "") {
  return "{\n\"modules\": {\n\"m\": {\n\"ports\": {\n" + ports + "\n},\n\"cells\": {\n" + cells +
         "\n},\n\"netnames\": {\n" + netnames + "\n}\n}\n}\n}\n";
}

TEST(YosysJsonErrors, MalformedJsonIsE001AtItsLineAndColumn) {
  EXPECT_EQ(diagnostics_of("{\"modules\": {"),
            "t.json:1:14: error[E001]: malformed JSON: syntax error while parsing object key - "
            "unexpected end of input; expected string literal\n");
  EXPECT_EQ(diagnostics_of("{\n  \"modules\": {\n    \"m\": tru\n  }\n}\n"),
            "t.json:3:13: error[E001]: malformed JSON: syntax error while parsing value - invalid "
            "literal; last read: '\"m\": tru<U+000A>'\n");
  EXPECT_EQ(diagnostics_of("{\"modules\": {}, \"modules\": {}}"),
            "t.json:1:17: error[E001]: duplicate key \"modules\" in an object\n");
  EXPECT_EQ(diagnostics_of(std::string(300, '[') + std::string(300, ']')),
            "t.json:1:257: error[E001]: malformed JSON: nested deeper than 256 levels\n");
  EXPECT_EQ(diagnostics_of(""),
            "t.json:1:1: error[E001]: malformed JSON: syntax error while parsing value - "
            "unexpected end of input; expected '[', '{', or a literal\n");
}

TEST(YosysJsonErrors, WrongStructureIsE001WithItsJsonPath) {
  EXPECT_EQ(diagnostics_of("{\"creator\": \"me\"}"),
            "t.json:1:1: error[E001]: a Yosys JSON netlist is an object with the member "
            "\"modules\" (written by `write_json`)\n");
  EXPECT_EQ(diagnostics_of("{\"modules\": [1]}"),
            "t.json:1:13: error[E001]: \"modules\" must be an object of modules, found an array\n");
  EXPECT_EQ(diagnostics_of(module("\"a\": {\"direction\": \"input\", \"bits\": [2, \"q\"]}", "")),
            "t.json:5:37: error[E001]: modules.m.ports.a.bits[1]: a bit is a bit number or one of "
            "\"0\", \"1\", \"x\", \"z\", found the string \"q\"\n");
  EXPECT_EQ(diagnostics_of(module("\"a\": {\"direction\": \"sideways\", \"bits\": [2]}", "")),
            "t.json:5:20: error[E001]: modules.m.ports.a.direction: a port's \"direction\" is "
            "\"input\", \"output\" or \"inout\", found the string \"sideways\"\n");
  EXPECT_EQ(diagnostics_of(module("", "\"c\": {\"type\": 7, \"connections\": {}}")),
            "t.json:8:15: error[E001]: modules.m.cells.c.type: a cell's \"type\" must be a "
            "string, found the number 7\n");
  EXPECT_EQ(diagnostics_of(module("", "",
                                  "\"n\": {\"bits\": [2], \"attributes\": {\"init\": "
                                  "\"01q\"}}")),
            "t.json:11:43: error[E001]: modules.m.netnames.n.attributes.init: an \"init\" "
            "attribute is a string of 0, 1, x and z, found the string \"01q\"\n");
}

TEST(YosysJsonErrors, TheTopModuleIsMarkedOrTheOnlyUninstantiatedOne) {
  const std::string two = "{\"modules\": {\"p\": {}, \"q\": {}}}";
  EXPECT_EQ(diagnostics_of(two),
            "t.json:1:13: error[E001]: which module is the top? 'p', 'q' are all uninstantiated; "
            "give one the attribute (* top *) or run `hierarchy -top NAME`\n");
  // Marked by the attribute Yosys writes.
  Diagnostics diags;
  auto net = parse_netlist(
      "{\"modules\": {\"p\": {\"ports\": {\"a\": {\"direction\": \"input\", \"bits\": [2]}}}, "
      "\"q\": {\"attributes\": {\"top\": \"00000000000000000000000000000001\"}, \"ports\": "
      "{\"b\": {\"direction\": \"input\", \"bits\": [2]}}}}}",
      "t.json", "yosys", diags);
  ASSERT_TRUE(net) << diags.to_string();
  EXPECT_EQ(net->name(net->inputs()[0]), "b");
  // A blackbox and an instantiated module are not candidates; the instance itself is E011.
  EXPECT_EQ(diagnostics_of("{\"modules\": {\"bb\": {\"attributes\": {\"blackbox\": 1}}, \"leaf\": "
                           "{}, \"top\": {\"cells\": {\"u\": {\"type\": \"leaf\", \"connections\": "
                           "{}}}}}}"),
            "t.json:1:97: error[E011]: modules.top.cells.u.type: cell 'u' of type 'leaf': an "
            "instance of a module: flatten the design (`synth -flatten`)\n");
}

TEST(YosysJsonErrors, UnsupportedCellsAreE011AtTheirType) {
  const std::string cells =
      "\"c1\": {\"type\": \"$_FOO_\", \"connections\": {}},\n"
      "\"c2\": {\"type\": \"$_DFF_PP0_\", \"connections\": {}},\n"
      "\"c3\": {\"type\": \"$_DFFSR_PPP_\", \"connections\": {}},\n"
      "\"c4\": {\"type\": \"$_DLATCH_P_\", \"connections\": {}},\n"
      "\"c5\": {\"type\": \"$add\", \"connections\": {}},\n"
      "\"c6\": {\"type\": \"$_DFFE_PP0P_\", \"connections\": {}},\n"
      "\"c7\": {\"type\": \"$scopeinfo\", \"connections\": {}}";
  EXPECT_EQ(diagnostics_of(module("", cells)),
            "t.json:8:16: error[E011]: modules.m.cells.c1.type: cell 'c1' of type '$_FOO_': this "
            "gate-level cell is not supported: map the design to $_AND_, $_OR_, ... with `abc -g "
            "AND,NAND,OR,NOR,XOR,XNOR,ANDNOT,ORNOT,MUX`\n"
            "t.json:9:16: error[E011]: modules.m.cells.c2.type: cell 'c2' of type '$_DFF_PP0_': "
            "a flip-flop with an asynchronous reset is not supported yet\n"
            "t.json:10:16: error[E011]: modules.m.cells.c3.type: cell 'c3' of type "
            "'$_DFFSR_PPP_': a flip-flop with an asynchronous set, reset or load is not "
            "supported yet\n"
            "t.json:11:16: error[E011]: modules.m.cells.c4.type: cell 'c4' of type "
            "'$_DLATCH_P_': latches are not supported yet\n"
            "t.json:12:16: error[E011]: modules.m.cells.c5.type: cell 'c5' of type '$add': a "
            "word-level cell: run `synth` so that only gate-level cells remain\n"
            "t.json:13:16: error[E011]: modules.m.cells.c6.type: cell 'c6' of type "
            "'$_DFFE_PP0P_': a flip-flop with an asynchronous reset is not supported yet\n");
  EXPECT_EQ(diagnostics_of(module("\"a\": {\"direction\": \"inout\", \"bits\": [2]}", "")),
            "t.json:5:6: error[E011]: modules.m.ports.a: inout port 'a' is not supported yet: "
            "make it an input and an output\n");
  EXPECT_EQ(diagnostics_of("{\"modules\": {\"m\": {\"memories\": {\"mem\": {}}}}}"),
            "t.json:1:32: error[E011]: modules.m.memories: memories are not supported yet: map "
            "them to flip-flops (`memory -nomap; memory_map`, which `synth` runs)\n");
}

TEST(YosysJsonErrors, StopsAfterFiftyErrors) {
  std::string cells;
  for (int i = 0; i < 60; ++i)
    cells += (i ? ",\n\"c" : "\"c") + std::to_string(100 + i) +
             "\": {\"type\": \"$_FOO_\", \"connections\": {}}";
  Diagnostics diags;
  EXPECT_FALSE(parse_netlist(module("", cells), "t.json", "yosys", diags));
  EXPECT_EQ(diags.error_count(), 50u);
  EXPECT_EQ(diags.items().back().to_string(), "t.json: note: stopped reading after 50 errors");
  std::string ports;
  for (int i = 0; i < 60; ++i)
    ports += (i ? ",\n\"p" : "\"p") + std::to_string(100 + i) + "\": {\"bits\": [2]}";
  Diagnostics more;
  EXPECT_FALSE(parse_netlist(module(ports, ""), "t.json", "yosys", more));
  EXPECT_EQ(more.error_count(), 50u);
  EXPECT_EQ(more.items().back().to_string(), "t.json: note: stopped reading after 50 errors");
}

TEST(YosysJsonErrors, PinsAreCheckedAgainstTheCellType) {
  const std::string cells =
      "\"g\": {\"type\": \"$_AND_\", \"connections\": {\"A\": [2], \"B\": [2, 3], \"C\": [2]}},\n"
      "\"n\": {\"type\": \"$_NOT_\", \"connections\": {\"A\": [2], \"Y\": [\"1\"]}},\n"
      "\"f\": {\"type\": \"$_DFF_P_\", \"connections\": {\"D\": [2], \"Q\": [5]}}";
  EXPECT_EQ(diagnostics_of(module("", cells)),
            // In the order of the cell names (nlohmann sorts the members of an object).
            "t.json:10:6: error[E006]: modules.m.cells.f.connections: cell 'f' of type '$_DFF_P_' "
            "has no connection C\n"
            "t.json:8:56: error[E006]: modules.m.cells.g.connections.B: pin B of a $_AND_ cell "
            "connects one bit, cell 'g' connects 2\n"
            "t.json:8:6: error[E006]: modules.m.cells.g.connections: cell 'g' of type '$_AND_' "
            "has no connection Y\n"
            "t.json:8:69: error[E006]: modules.m.cells.g.connections.C: a $_AND_ cell has no pin "
            "C\n"
            "t.json:9:56: error[E001]: modules.m.cells.n.connections.Y: the output of cell 'n' is "
            "the constant 1\n");
}

TEST(YosysJsonErrors, ANetDrivenByAFlipFlopAndAGateIsDefinedTwice) {
  const std::string ports = "\"a\": {\"direction\": \"input\", \"bits\": [2]}";
  const std::string cells =
      "\"f\": {\"type\": \"$_DFF_P_\", \"connections\": {\"C\": [2], \"D\": [2], \"Q\": [3]}},\n"
      "\"g\": {\"type\": \"$_NOT_\", \"connections\": {\"A\": [2], \"Y\": [3]}}";
  EXPECT_EQ(diagnostics_of(module(ports, cells, "\"q\": {\"hide_name\": 0, \"bits\": [3]}")),
            "t.json:9:6: error[E003]: 'q' is defined twice\n"
            "  note: first defined at t.json:8:6\n");
  const std::string init =
      "\"q\": {\"bits\": [3], \"attributes\": {\"init\": \"1\"}},\n"
      "\"r\": {\"bits\": [3], \"attributes\": {\"init\": \"0\"}}";
  EXPECT_EQ(
      diagnostics_of(module(ports, cells.substr(0, cells.find(",\n")), init)),
      "t.json:12:6: error[E003]: modules.m.netnames.r.attributes.init: bit 0 of 'r' is given the "
      "initial value 0, another net name gives it 1\n");
}

Network load_text(const std::string& text, Diagnostics& diags) {
  auto net = parse_netlist(text, "t.json", "yosys", diags);
  if (!net) throw std::runtime_error(diags.to_string());
  return std::move(*net);
}

using test::names;

TEST(YosysJsonErrors, BitsAreNamedByPortsThenVisibleNamesWithOffsetsAndRanges) {
  // in: [5:4] (offset 4), dn: [0:1] (upto); o = {w, 1'bx, 1'b1, in[4]} (bits lsb first:
  // in[4], 1, x, w), where w = in[5] & dn[1] has a visible and a hidden name.
  const std::string ports =
      "\"in\": {\"direction\": \"input\", \"bits\": [2, 3], \"offset\": 4},\n"
      "\"dn\": {\"direction\": \"input\", \"bits\": [4, 5], \"upto\": 1},\n"
      "\"o\": {\"direction\": \"output\", \"bits\": [2, \"1\", \"x\", 6]}";
  const std::string cells =
      "\"g\": {\"type\": \"$_AND_\", \"connections\": {\"A\": [3], \"B\": [4], \"Y\": [6]}}";
  const std::string netnames =
      "\"$abc$1$w\": {\"hide_name\": 1, \"bits\": [6]},\n"
      "\"w\": {\"hide_name\": 0, \"bits\": [6]}";
  Diagnostics diags;
  const Network net = load_text(module(ports, cells, netnames), diags);
  EXPECT_TRUE(diags.empty()) << diags.to_string();
  // Most significant bit first: in[5] is bit 3; dn is [0:1], so bit 4 (the lsb) is dn[1].
  EXPECT_EQ(names(net, net.inputs()),
            (std::vector<std::string>{"in[5]", "in[4]", "dn[0]", "dn[1]"}));
  EXPECT_EQ(names(net, net.outputs()), (std::vector<std::string>{"o[3]", "o[2]", "o[1]", "o[0]"}));
  EXPECT_EQ(net.block_kind(*net.find("o[0]")), "table");  // a wire from in[4]
  EXPECT_EQ(net.args(*net.find("o[0]"))[0], *net.find("in[4]"));
  EXPECT_EQ(net.block_kind(*net.find("o[1]")), "const");
  EXPECT_EQ(net.block_kind(*net.find("o[2]")), "const");
  // The output port names bit 6 before its net names w and $abc$1$w do.
  EXPECT_EQ(net.block_kind(*net.find("o[3]")), "and");
  EXPECT_EQ(names(net, net.args(*net.find("o[3]"))), (std::vector<std::string>{"in[5]", "dn[1]"}));
  EXPECT_FALSE(net.find("w"));
  Simulator sim(net, Trace::event(net));
  sim.reset();
  const std::vector<Value> in = {1, 1, 3, 1};  // in = 11, dn[0] = z, dn[1] = 1
  ASSERT_EQ(sim.settle(in).status, IterationStatus::solved);
  std::string out;
  for (VarId o : net.outputs()) out += net.format(o, sim.state()[o.index()]);
  EXPECT_EQ(out, "1x11");  // w = in[5] & dn[1] = 1; x and 1 constant; o[0] = in[4]
}

TEST(YosysJsonErrors, AnUndrivenNetIsZWithAWarning) {
  const std::string ports =
      "\"a\": {\"direction\": \"input\", \"bits\": [2]},\n"
      "\"y\": {\"direction\": \"output\", \"bits\": [3, 4]}";
  const std::string cells =
      "\"g\": {\"type\": \"$_AND_\", \"connections\": {\"A\": [2], \"B\": [7], \"Y\": [3]}}";
  Diagnostics diags;
  const Network net = load_text(module(ports, cells), diags);
  EXPECT_EQ(diags.to_string(),
            "t.json: warning[E004]: 2 nets of module 'm' are read but driven by nothing, so they "
            "are z: 'y[1]', '$bit7'\n");
  Simulator sim(net, Trace::event(net));
  sim.reset();
  ASSERT_EQ(sim.settle(std::vector<Value>{1}).status, IterationStatus::solved);
  EXPECT_EQ(net.format(*net.find("y[1]"), sim.state()[net.find("y[1]")->index()]), "z");
  EXPECT_EQ(net.format(*net.find("y[0]"), sim.state()[net.find("y[0]")->index()]), "x");  // 1 & z
}

TEST(YosysJsonErrors, SeveralClocksAreOneTactClockWithAWarning) {
  const std::string ports =
      "\"c1\": {\"direction\": \"input\", \"bits\": [2]},\n"
      "\"c2\": {\"direction\": \"input\", \"bits\": [3]}";
  const std::string cells =
      "\"f\": {\"type\": \"$_DFF_P_\", \"connections\": {\"C\": [2], \"D\": [3], \"Q\": [4]}},\n"
      "\"g\": {\"type\": \"$_DFF_N_\", \"connections\": {\"C\": [3], \"D\": [2], \"Q\": [5]}}";
  Diagnostics diags;
  const Network net = load_text(module(ports, cells), diags);
  EXPECT_EQ(diags.to_string(),
            "t.json: warning[E011]: the flip-flops of module 'm' have 2 different clock nets; all "
            "of them are clocked at the tact boundary\n");
  EXPECT_EQ(net.registers().size(), 2u);
}

// --- fuzz -------------------------------------------------------------------------------------

using test::Rng;

const test::Mutations kByteMutations{.bytes = "{}[],:\"\\ \n0123456789xz$_-.eE",
                                     .words = {},
                                     .max_edits = 4,
                                     .max_erase = 16,
                                     .overwrite_with_bytes = false,
                                     .nudge = false,
                                     .max_copy = 0,
                                     .lines = false};

// Valid JSON, wrong netlist: a random value replaced by another kind of value, a member removed,
// a cell type or a bit changed, so that the module and network stages are reached.
void mutate_structure(nlohmann::json& j, Rng& rng, int depth = 0) {
  if (!j.is_structured() || j.empty() || depth > 8) {
    const nlohmann::json kinds[] = {nullptr,
                                    7,
                                    -1,
                                    "x",
                                    "q",
                                    "$_DFF_PP0_",
                                    "$_TBUF_",
                                    "$_SDFFE_PP1P_",
                                    nlohmann::json::array({2, 3}),
                                    nlohmann::json::object(),
                                    "input",
                                    "inout",
                                    4000000000ull};
    j = kinds[rng.below(std::size(kinds))];
    return;
  }
  auto it = j.begin();
  std::advance(it, static_cast<std::ptrdiff_t>(rng.below(j.size())));
  if (j.is_object() && rng.below(6) == 0) {
    j.erase(it);
    return;
  }
  mutate_structure(*it, rng, depth + 1);
}

// Loads text; true when a network came out, which is then simulated for a tact. Fails the test
// on an inconsistent result or a location outside the text.
bool check_one(const std::string& text, Rng& inputs) {
  test::FuzzOutcome outcome;
  return test::read_checked(text, "f.json", "yosys", outcome, &inputs).has_value();
}

TEST(YosysJsonErrors, DamagedCopiesOfTheExampleNeverCrash) {
  const std::string text = test::slurp_file(test::example("yosys/bus_counters.json"));
  ASSERT_FALSE(text.empty());
  const auto original = nlohmann::json::parse(text);
  Rng rng{0x5eed}, inputs{2};
  for (std::size_t cut = 0; cut < text.size(); cut += 1 + rng.below(160))
    check_one(text.substr(0, cut), inputs);
  for (int i = 0; i < 400; ++i) check_one(test::mutate(text, rng, kByteMutations), inputs);
  std::size_t loaded = 0;
  for (int i = 0; i < 600; ++i) {
    nlohmann::json j = original;
    for (std::size_t k = 1 + rng.below(3); k > 0; --k) mutate_structure(j, rng);
    const std::string t = j.dump(rng.below(2) ? 2 : -1);
    loaded += check_one(t, inputs);
  }
  // Some mutations (an attribute, a src string) leave a working netlist, most do not.
  EXPECT_GT(loaded, 10u);
  EXPECT_LT(loaded, 590u);
}

}  // namespace
}  // namespace mvl
