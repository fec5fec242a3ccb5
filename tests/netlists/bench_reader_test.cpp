// The ISCAS .bench reader (netlists/FORMAT.md, "ISCAS .bench"): gate keywords in any case, ISCAS
// net names, comments, blank lines and CR LF, combinational feedback, the ISCAS-85 files c17 and
// c432 and the ISCAS-89 s27 (DFF: a register, next state buf(d), starting at 0), every error
// path with its exact message, and load_netlist on a mapped file, a pipe, an empty file and a
// directory.
#include "netlists/bench/bench_reader.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "netlists/netlist_reader.hpp"
#include "support/network_names.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

Network parse_bench(std::string_view text) { return test::parse_or_fail(text, "bench"); }

using test::names;

using test::var;

std::string errors_of(std::string_view text) { return test::errors_of(text, "t.bench"); }

// Every gate keyword in lower, upper and mixed case, each checked on all input combinations
// against its Boolean function written out here.
TEST(BenchReader, GateKeywordsInAnyCaseMapToTheirFunctions) {
  Network net = parse_bench(
      "INPUT(a)\nINPUT(b)\n"
      "g_and = AND(a, b)\ng_nand = nand(a, b)\ng_or = Or(a, b)\ng_nor = NOR(a, b)\n"
      "g_xor = xor(a, b)\ng_xnor = XNOR(a, b)\ng_not = not(a)\ng_buf = BUF(a)\ng_buff = BUFF(a)\n"
      "g_buff2 = buff(a)\n");
  const std::map<std::string, std::pair<std::string, int (*)(int, int)>> expected = {
      {"g_and", {"and", [](int x, int y) { return x & y; }}},
      {"g_nand", {"nand", [](int x, int y) { return 1 - (x & y); }}},
      {"g_or", {"or", [](int x, int y) { return x | y; }}},
      {"g_nor", {"nor", [](int x, int y) { return 1 - (x | y); }}},
      {"g_xor", {"xor", [](int x, int y) { return x ^ y; }}},
      {"g_xnor", {"xnor", [](int x, int y) { return 1 - (x ^ y); }}},
      {"g_not", {"not", [](int x, int) { return 1 - x; }}},
      {"g_buf", {"buf", [](int x, int) { return x; }}},
      {"g_buff", {"buf", [](int x, int) { return x; }}},
      {"g_buff2", {"buf", [](int x, int) { return x; }}},
  };
  ASSERT_EQ(net.nodes().size(), expected.size());
  const VarId a = var(net, "a"), b = var(net, "b");
  std::vector<Value> scratch(net.max_arity());
  for (const auto& [name, kind_fn] : expected) {
    const VarId n = var(net, name);
    EXPECT_EQ(net.block_kind(n), kind_fn.first) << name;
    for (int x = 0; x < 2; ++x)
      for (int y = 0; y < 2; ++y) {
        State s = net.first_state();
        s[a.index()] = static_cast<Value>(x);
        s[b.index()] = static_cast<Value>(y);
        EXPECT_EQ(net.eval(n, s, scratch), static_cast<Value>(kind_fn.second(x, y)))
            << name << " " << x << y;
      }
  }
  for (VarId v : net.inputs()) EXPECT_EQ(net.domain(v).name(), "bit");
  for (VarId v : net.nodes()) EXPECT_EQ(net.domain(v).name(), "bit");
}

TEST(BenchReader, IscasNamesSpacingCommentsAndCrLf) {
  Network net = parse_bench(
      "# header comment\r\n"
      "\r\n"
      "INPUT(1)\r\n"
      "INPUT ( G1gat )\r\n"
      "\tINPUT(N_12.3)   # trailing comment\r\n"
      "INPUT(a[3])\r\n"
      "input(x$y/z:w)\r\n"
      "OUTPUT(out-1)\r\n"
      "   \r\n"
      "out-1=NAND(1,G1gat , N_12.3,a[3],x$y/z:w)\r\n"
      "OUTPUT(1)");  // no final newline; an OUTPUT may name an input
  EXPECT_EQ(names(net, net.inputs()),
            (std::vector<std::string>{"1", "G1gat", "N_12.3", "a[3]", "x$y/z:w"}));
  EXPECT_EQ(names(net, net.nodes()), (std::vector<std::string>{"out-1"}));
  EXPECT_EQ(names(net, net.outputs()), (std::vector<std::string>{"out-1", "1"}));
  EXPECT_EQ(names(net, net.args(var(net, "out-1"))),
            (std::vector<std::string>{"1", "G1gat", "N_12.3", "a[3]", "x$y/z:w"}));
  EXPECT_EQ(net.loc(var(net, "N_12.3")).to_string(), "test.bench:5:8");
  EXPECT_EQ(net.loc(var(net, "out-1")).to_string(), "test.bench:10:1");
}

TEST(BenchReader, AcceptsCombinationalFeedbackInAnyOrder) {
  Network net = parse_bench("OUTPUT(q)\nq = NOR(s, qn)\nqn = NOR(r, q)\nINPUT(s)\nINPUT(r)\n");
  EXPECT_EQ(names(net, net.inputs()), (std::vector<std::string>{"s", "r"}));
  EXPECT_EQ(names(net, net.nodes()), (std::vector<std::string>{"q", "qn"}));
  EXPECT_EQ(names(net, net.fanout(var(net, "q"))), (std::vector<std::string>{"qn"}));
  EXPECT_EQ(names(net, net.fanout(var(net, "qn"))), (std::vector<std::string>{"q"}));
}

TEST(BenchReader, RegisteredByNameAndExtension) {
  const NetlistReader* r = NetlistReaders::builtin().find_by_path("c17.bench");
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->name, "bench");
}

struct ErrorCase {
  const char* text;
  const char* expected;
};

TEST(BenchReader, SyntaxErrorsSayWhatWasExpectedAndWhere) {
  const ErrorCase cases[] = {
      {"INPUT a", "t.bench:1:7: error[E001]: expected '(' after 'INPUT', found 'a'\n"},
      {"output\n", "t.bench:1:7: error[E001]: expected '(' after 'output', found end of line\n"},
      {"INPUT()", "t.bench:1:7: error[E001]: expected a net name after '(', found ')'\n"},
      {"INPUT(a", "t.bench:1:8: error[E001]: expected ')' after the net name, found end of file\n"},
      {"INPUT(a, b)", "t.bench:1:8: error[E001]: expected ')' after the net name, found ','\n"},
      {"INPUT(a\x01)",
       "t.bench:1:8: error[E001]: expected ')' after the net name, found byte 0x01\n"},
      {"INPUT(a) x", "t.bench:1:10: error[E001]: expected end of line after ')', found 'x'\n"},
      {"x AND(a)", "t.bench:1:3: error[E001]: expected '=' after the net name 'x', found 'AND'\n"},
      {"= AND(a)",
       "t.bench:1:1: error[E001]: expected INPUT(name), OUTPUT(name) or 'name = GATE(...)', "
       "found '='\n"},
      {"x = ", "t.bench:1:5: error[E001]: expected a gate name after '=', found end of file\n"},
      {"x = AND a", "t.bench:1:9: error[E001]: expected '(' after the gate name, found 'a'\n"},
      {"x = AND(a b)",
       "t.bench:1:11: error[E001]: expected ',' or ')' after a net name, found 'b'\n"},
      {"x = AND(a,)", "t.bench:1:11: error[E001]: expected a net name, found ')'\n"},
      {"x = AND(a,\nb)",
       "t.bench:1:11: error[E001]: expected a net name, found end of line\n"
       "t.bench:2:2: error[E001]: expected '=' after the net name 'b', found ')'\n"},
      {"x = AND(a)(b)", "t.bench:1:11: error[E001]: expected end of line after ')', found '('\n"},
  };
  for (const auto& c : cases) EXPECT_EQ(errors_of(c.text), c.expected) << c.text;
}

TEST(BenchReader, ReportsEveryBrokenLineAndGoesOn) {
  EXPECT_EQ(errors_of("INPUT(a)\n"
                      "x = AND(a b)\n"
                      "y = NOT(q)       # fine: names are not resolved after syntax errors\n"
                      "INPUT b\r\n"
                      "z = DFF(a b)\n"
                      "w = DFF(a)       # fine\n"
                      "OUTPUT(y))\n"),
            "t.bench:2:11: error[E001]: expected ',' or ')' after a net name, found 'b'\n"
            "t.bench:4:7: error[E001]: expected '(' after 'INPUT', found 'b'\n"
            "t.bench:5:11: error[E001]: expected ',' or ')' after a net name, found 'b'\n"
            "t.bench:7:10: error[E001]: expected end of line after ')', found ')'\n");
}

TEST(BenchReader, DffIsARegisterStartingAtZero) {
  // DFF in any case; its next state is buf(d); the register is declared where its name is.
  Network net = parse_bench(
      "INPUT(a)\nOUTPUT(q)\nOUTPUT(n)\nq = dff(a)\nr = DFF(n)\nn = NOT(q)\ns = Dff(s)\n");
  EXPECT_EQ(names(net, net.inputs()), (std::vector<std::string>{"a"}));
  EXPECT_EQ(names(net, net.registers()), (std::vector<std::string>{"q", "r", "s"}));
  EXPECT_EQ(names(net, net.nodes()), (std::vector<std::string>{"n"}));
  EXPECT_EQ(names(net, net.outputs()), (std::vector<std::string>{"q", "n"}));
  const VarId q = var(net, "q"), r = var(net, "r"), s = var(net, "s"), n = var(net, "n"),
              a = var(net, "a");
  for (VarId reg : {q, r, s}) {
    EXPECT_TRUE(net.is_register(reg));
    EXPECT_FALSE(net.is_node(reg));
    EXPECT_EQ(net.initial_value(reg), 0u);
    EXPECT_EQ(net.block_kind(reg), "buf");
    EXPECT_EQ(net.domain_id(reg), net.domain_id(a));
  }
  EXPECT_EQ(names(net, net.args(q)), (std::vector<std::string>{"a"}));
  EXPECT_EQ(names(net, net.args(r)), (std::vector<std::string>{"n"}));
  EXPECT_EQ(names(net, net.args(s)), (std::vector<std::string>{"s"}));  // a DFF of itself
  EXPECT_EQ(net.loc(q).to_string(), "test.bench:4:1");
  // Registers read by nodes are in their fanout; the registers' own equations are in none.
  EXPECT_EQ(names(net, net.fanout(q)), (std::vector<std::string>{"n"}));
  EXPECT_TRUE(net.fanout(a).empty());
  EXPECT_TRUE(net.fanout(n).empty());
  EXPECT_TRUE(net.fanout(s).empty());
  // The next-state equation is buf: it copies d.
  std::vector<Value> scratch(net.max_arity());
  for (Value d : {0, 1}) {
    State st = net.first_state();
    st[n.index()] = d;
    EXPECT_EQ(net.eval(r, st, scratch), d);
  }
  EXPECT_EQ(net.first_state()[q.index()], 0u);
}

TEST(BenchReader, DffTakesOneArgument) {
  EXPECT_EQ(errors_of("INPUT(a)\nq = DFF(a, a)\nr = dff()\nOUTPUT(q)\n"),
            "t.bench:2:5: error[E006]: 'DFF' takes 1 argument, 'q' gives it 2\n"
            "t.bench:3:5: error[E006]: 'DFF' takes 1 argument, 'r' gives it 0\n");
  EXPECT_EQ(errors_of("INPUT(a)\nq = DFF(b)\n"),
            "t.bench:2:9: error[E004]: 'b' is used by 'q' but never defined\n");
  EXPECT_EQ(
      errors_of("INPUT(a)\na = DFF(a)\n"),
      "t.bench:2:1: error[E003]: 'a' is defined twice\n  note: first defined at t.bench:1:7\n");
}

TEST(BenchReader, NameAndGateErrorsFromTheBuilder) {
  const ErrorCase cases[] = {
      {"INPUT(a)\ny = FROB(a, a)",
       "t.bench:2:5: error[E005]: unknown block 'FROB' in the equation of 'y'\n"},
      {"INPUT(a)\ny = AND(a, b)",
       "t.bench:2:12: error[E004]: 'b' is used by 'y' but never defined\n"},
      {"INPUT(a)\nINPUT(a)",
       "t.bench:2:7: error[E003]: 'a' is defined twice\n  note: first defined at t.bench:1:7\n"},
      {"INPUT(a)\na = NOT(a)",
       "t.bench:2:1: error[E003]: 'a' is defined twice\n  note: first defined at t.bench:1:7\n"},
      {"INPUT(a)\ny = NOT(a, a)",
       "t.bench:2:5: error[E006]: 'not' takes 1 argument, 'y' gives it 2\n"},
      {"INPUT(a)\nOUTPUT(z)", "t.bench:2:8: error[E014]: output 'z' names no input or node\n"},
  };
  for (const auto& c : cases) EXPECT_EQ(errors_of(c.text), c.expected) << c.text;
}

TEST(BenchReader, StopsAfterFiftyErrors) {
  std::string text;
  for (int i = 0; i < 70; ++i) text += "q = AND(a b)\n";
  Diagnostics diags;
  EXPECT_FALSE(parse_netlist(text, "t.bench", "bench", diags));
  EXPECT_EQ(diags.error_count(), 50u);
  ASSERT_EQ(diags.items().size(), 51u);
  EXPECT_EQ(diags.items()[50].to_string(), "t.bench:51:1: note: stopped reading after 50 errors");
}

std::string shared_bench(const std::string& relative) {
  return test::shared_dir() + "/netlists/" + relative;
}

std::map<std::string, int> kind_counts(const Network& net) {
  std::map<std::string, int> counts;
  for (VarId n : net.nodes()) ++counts[net.block_kind(n)];
  return counts;
}

TEST(BenchReader, IscasC17) {
  MVL_REQUIRE_SHARED();
  Diagnostics diags;
  auto net = load_netlist(shared_bench("iscas85/c17.bench"), diags);
  ASSERT_TRUE(net) << diags.to_string();
  EXPECT_TRUE(diags.empty());
  EXPECT_EQ(names(*net, net->inputs()),
            (std::vector<std::string>{"G1gat", "G2gat", "G3gat", "G6gat", "G7gat"}));
  EXPECT_EQ(names(*net, net->outputs()), (std::vector<std::string>{"G22gat", "G23gat"}));
  EXPECT_EQ(net->nodes().size(), 6u);
  EXPECT_EQ(kind_counts(*net), (std::map<std::string, int>{{"nand", 6}}));
  // Every input vector against c17's equations written out: the file is in topological order,
  // so one Seidel pass over the nodes computes them.
  auto nand = [](int x, int y) { return 1 - (x & y); };
  std::vector<Value> scratch(net->max_arity());
  for (int bits = 0; bits < 32; ++bits) {
    State s = net->first_state();
    int in[5];
    for (int i = 0; i < 5; ++i) s[net->inputs()[i].index()] = in[i] = (bits >> i) & 1;
    for (VarId n : net->nodes()) s[n.index()] = net->eval(n, s, scratch);
    const int g10 = nand(in[0], in[2]), g11 = nand(in[2], in[3]), g16 = nand(in[1], g11),
              g19 = nand(g11, in[4]);
    EXPECT_EQ(s[var(*net, "G22gat").index()], static_cast<Value>(nand(g10, g16))) << bits;
    EXPECT_EQ(s[var(*net, "G23gat").index()], static_cast<Value>(nand(g16, g19))) << bits;
  }
}

TEST(BenchReader, IscasC432) {
  MVL_REQUIRE_SHARED();
  Diagnostics diags;
  auto net = load_netlist(shared_bench("iscas85/c432.bench"), diags);
  ASSERT_TRUE(net) << diags.to_string();
  EXPECT_EQ(net->inputs().size(), 36u);
  EXPECT_EQ(net->outputs().size(), 7u);
  EXPECT_EQ(net->nodes().size(), 160u);
  // Count the gate lines of the file independently: lines "x = gate(...)".
  std::ifstream in(shared_bench("iscas85/c432.bench"));
  std::map<std::string, int> from_file;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    auto eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    std::string gate = line.substr(eq + 3, line.find('(') - eq - 3);
    for (char& c : gate) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    ++from_file[gate];
  }
  EXPECT_EQ(kind_counts(*net), from_file);
}

TEST(BenchReader, IscasS27WithItsThreeDffs) {
  MVL_REQUIRE_SHARED();
  Diagnostics diags;
  auto net = load_netlist(shared_bench("iscas89/s27.bench"), diags);
  ASSERT_TRUE(net) << diags.to_string();
  EXPECT_TRUE(diags.empty());
  EXPECT_EQ(names(*net, net->inputs()), (std::vector<std::string>{"G0", "G1", "G2", "G3"}));
  EXPECT_EQ(names(*net, net->outputs()), (std::vector<std::string>{"G17"}));
  EXPECT_EQ(names(*net, net->registers()), (std::vector<std::string>{"G5", "G6", "G7"}));
  // The file's header: 2 inverters, 1 AND, 1 NAND, 2 ORs, 4 NORs.
  EXPECT_EQ(kind_counts(*net), (std::map<std::string, int>{
                                   {"not", 2}, {"and", 1}, {"nand", 1}, {"or", 2}, {"nor", 4}}));
  const std::pair<const char*, const char*> next_state[] = {
      {"G5", "G10"}, {"G6", "G11"}, {"G7", "G13"}};
  for (const auto& [reg, d] : next_state) {
    const VarId r = var(*net, reg);
    EXPECT_EQ(names(*net, net->args(r)), (std::vector<std::string>{d})) << reg;
    EXPECT_EQ(net->initial_value(r), 0u) << reg;
  }
  EXPECT_EQ(net->loc(var(*net, "G5")).to_string(), shared_bench("iscas89/s27.bench") + ":14:1");
  EXPECT_EQ(names(*net, net->fanout(var(*net, "G5"))), (std::vector<std::string>{"G11"}));
  EXPECT_EQ(names(*net, net->fanout(var(*net, "G7"))), (std::vector<std::string>{"G12"}));
  EXPECT_TRUE(net->fanout(var(*net, "G13")).empty());  // read by the register G7 only
}

// A scratch directory of its own, removed with its scope.
struct ScratchDir {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("mvlsim-bench-load-" + std::to_string(::getpid()));
  ScratchDir() { std::filesystem::create_directories(path); }
  ~ScratchDir() { std::filesystem::remove_all(path); }
  std::string file(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return (path / name).string();
  }
};

// A chain of `gates` NOT gates, over 100 kB of text: more than one read of the pipe fallback.
std::string chain_text(std::size_t gates) {
  std::string text = "INPUT(n0)\n";
  for (std::size_t i = 1; i <= gates; ++i)
    text += "n" + std::to_string(i) + " = NOT(n" + std::to_string(i - 1) + ")\n";
  return text + "OUTPUT(n" + std::to_string(gates) + ")\n";
}

// load_netlist maps a regular file and reads a named pipe: the same network, and the same
// file:line:column in a diagnostic on the last line, either way.
TEST(BenchReader, LoadsAMappedFileAndAPipeAlike) {
  const ScratchDir dir;
  const std::string good = chain_text(8000), bad = good + "oops = NOT(n8000\n";
  ASSERT_GT(good.size(), 100000u);
  auto through_pipe = [&](const std::string& text, Diagnostics& diags) {
    const std::string fifo = (dir.path / "pipe.bench").string();
    std::filesystem::remove(fifo);
    EXPECT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::thread writer([&] { std::ofstream(fifo, std::ios::binary) << text; });
    auto net = load_netlist(fifo, diags);
    writer.join();
    std::filesystem::remove(fifo);  // the next dir.file writes a regular file there
    return net;
  };
  for (const std::string* text : {&good, &bad}) {
    Diagnostics from_file, from_pipe;
    auto a = load_netlist(dir.file("pipe.bench", *text), from_file);
    auto b = through_pipe(*text, from_pipe);
    ASSERT_EQ(a.has_value(), text == &good) << from_file.to_string();
    ASSERT_EQ(b.has_value(), text == &good) << from_pipe.to_string();
    const std::string where = (dir.path / "pipe.bench").string();
    if (text == &bad) {
      EXPECT_EQ(from_file.to_string(),
                where +
                    ":8003:17: error[E001]: expected ',' or ')' after a net name, found end "
                    "of line\n");
      EXPECT_EQ(from_pipe.to_string(), from_file.to_string());
      continue;
    }
    ASSERT_EQ(a->var_count(), 8001u);
    ASSERT_EQ(b->var_count(), 8001u);
    for (const char* name : {"n0", "n1", "n4096", "n8000"}) {
      EXPECT_EQ(a->loc(var(*a, name)).to_string(), b->loc(var(*b, name)).to_string());
      EXPECT_EQ(names(*a, a->fanout(var(*a, name))), names(*b, b->fanout(var(*b, name))));
    }
    EXPECT_EQ(a->loc(var(*a, "n8000")).to_string(), where + ":8001:1");
    EXPECT_EQ(names(*a, a->args(var(*a, "n4096"))), (std::vector<std::string>{"n4095"}));
  }
}

TEST(BenchReader, LoadsAnEmptyFileAndRefusesADirectory) {
  const ScratchDir dir;
  Diagnostics empty;
  auto net = load_netlist(dir.file("empty.bench", ""), empty);
  ASSERT_TRUE(net) << empty.to_string();
  EXPECT_EQ(net->var_count(), 0u);
  Diagnostics directory;
  std::filesystem::create_directories(dir.path / "d.bench");
  EXPECT_FALSE(load_netlist((dir.path / "d.bench").string(), directory));
  EXPECT_EQ(directory.to_string(), (dir.path / "d.bench").string() +
                                       ": error[E012]: cannot read netlist: Is a directory\n");
}

}  // namespace
}  // namespace mvl
