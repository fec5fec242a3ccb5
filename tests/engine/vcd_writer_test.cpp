// The VCD writer (IEEE 1364-2005 section 18): the exact text of a tiny network's VCD (header
// without $date, scopes from hierarchical names, string companions, vectors of words, only the
// changes), the quasi-timing diagram of --vcd-steps (the iteration steps of each tact, folded
// when a tact has more steps than time units), the identifier codes (bijective base 94 over
// '!'..'~'), the split of hierarchical names, the mapping of every kind of domain onto 0/1/x/z,
// and the E040 errors of a file that cannot be written or a bad timescale.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/simulate/simulator.hpp"
#include "engine/waveform/vcd_encoding.hpp"
#include "engine/waveform/vcd_scopes.hpp"
#include "engine/waveform/vcd_writer.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("mvlsim-vcd-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The file without its first section ($date, whose text is the time of the run).
std::string without_date(const std::string& text) {
  EXPECT_EQ(text.rfind("$date\n\t", 0), 0u) << text;
  const std::size_t end = text.find("$end\n");
  return end == std::string::npos ? text : text.substr(end + 5);
}

// a and s are inputs; u1.n and u1.sub.m nest in scopes; c is a 4-bit register counting up.
constexpr const char* kTiny = R"(domain k3 = {lo, mid, hi}
domain nib = word(4)
input a
input s : k3
node u1.n = not(a)
node d = not(u1.n)
node u1.sub.m : k3 = max(s)
register c : nib = add(c, one) init 0
node one : nib = const[1]()
output d
)";

constexpr const char* kTinyHeader = R"($version
	mvlsim
$end
$timescale
	1ns
$end
$scope module top $end
$var wire 1 ! a $end
$var wire 1 " s $end
$var string 1 # s_value $end
$var wire 1 % d $end
$var reg 4 ( c $end
$var wire 4 ) one $end
$scope module u1 $end
$var wire 1 $ n $end
$scope module sub $end
$var wire 1 & m $end
$var string 1 ' m_value $end
$upscope $end
$upscope $end
$upscope $end
$enddefinitions $end
)";

// Runs kTiny for the tacts (a, s) = (0, lo), (1, hi), (1, mid) and returns the VCD.
std::string tiny_vcd(VcdOptions options, const std::string& file) {
  Network net = test::parse_or_fail(kTiny);
  Diagnostics diags;
  const std::string path = temp_path(file);
  auto vcd = VcdWriter::create(path, net, options, diags);
  EXPECT_TRUE(vcd) << diags.to_string();
  if (!vcd) return "";
  IterationOptions it;
  it.observer = vcd->step_observer();
  EXPECT_EQ(it.observer != nullptr, options.steps);
  Simulator sim(net, Trace::event(net), it);
  const std::vector<std::vector<Value>> tacts = {{0, 0}, {1, 2}, {1, 1}};
  for (std::uint64_t t = 0; t < tacts.size(); ++t) {
    EXPECT_EQ(sim.settle(tacts[t]).status, IterationStatus::solved);
    vcd->sample(t, sim.state());
    EXPECT_TRUE(sim.clock());
  }
  vcd->close();
  EXPECT_TRUE(vcd->good());
  std::string text = read_all(path);
  std::filesystem::remove(path);
  return without_date(text);
}

TEST(VcdWriter, ExactTextOfATinyNetwork) {
  EXPECT_EQ(tiny_vcd({}, "tiny.vcd"), std::string(kTinyHeader) + R"(#0
$dumpvars
0!
0"
slo #
1$
0%
0&
slo '
b0000 (
b0001 )
$end
#100
1!
1"
shi #
0$
1%
1&
shi '
b0001 (
#200
x"
smid #
x&
smid '
b0010 (
#300
)");
}

TEST(VcdWriter, StepsAreTheQuasiTimingDiagram) {
  VcdOptions options;
  options.steps = true;
  options.tact_time = 10;
  // Tact 0 starts with the nodes at their first values; event-driven iteration then evaluates
  // every node (step 1: n, d and one change) and the fanout of what changed (step 2: d again).
  // In tact 1 the new a and s reach n and m in step 1 and d in step 2.
  EXPECT_EQ(tiny_vcd(options, "steps.vcd"), std::string(kTinyHeader) + R"(#0
$dumpvars
0!
0"
slo #
0$
0%
0&
slo '
b0000 (
b0000 )
$end
#1
1$
1%
b0001 )
#2
0%
#10
1!
1"
shi #
b0001 (
#11
0$
1&
shi '
#12
1%
#20
x"
smid #
b0010 (
#21
x&
smid '
#30
)");
}

// A chain of four inverters: event-driven iteration needs four steps per tact after the first.
constexpr const char* kChain = R"(input a
node b = not(a)
node c = not(b)
node d = not(c)
node e = not(d)
output e
)";

TEST(VcdWriter, StepsBeyondTheTactTimeFoldIntoItsLastUnit) {
  Network net = test::parse_or_fail(kChain);
  Diagnostics diags;
  const std::string path = temp_path("fold.vcd");
  VcdOptions options;
  options.steps = true;
  options.tact_time = 3;  // room for steps at +1 and +2 only
  auto vcd = VcdWriter::create(path, net, options, diags);
  ASSERT_TRUE(vcd) << diags.to_string();
  IterationOptions it;
  it.observer = vcd->step_observer();
  Simulator sim(net, Trace::event(net), it);
  for (std::uint64_t t = 0; t < 2; ++t) {
    const Value a[] = {t};
    ASSERT_EQ(sim.settle(a).status, IterationStatus::solved);
    vcd->sample(t, sim.state());
    ASSERT_TRUE(sim.clock());
  }
  vcd.reset();  // the destructor closes
  const std::string text = without_date(read_all(path));
  std::filesystem::remove(path);
  const std::string changes = text.substr(text.find("$enddefinitions $end\n") + 21);
  // Tact 0 from all 0: step 1 evaluates every node from the start (b = c = d = e = 1), step 2
  // their fanout (c = d = e = 0); steps 3 and 4 (d = 1, then e = 0) fold into #2 with the settled
  // state. Tact 1: a = 1 reaches b in step 1 (#4), c in step 2 and d, e later (all at #5).
  EXPECT_EQ(changes, R"(#0
$dumpvars
0!
0"
0#
0$
0%
$end
#1
1"
1#
1$
1%
#2
0#
0%
#3
1!
#4
0"
#5
1#
0$
1%
#6
)");
}

TEST(VcdWriter, SamplesNeverGoBackInTime) {
  Network net = test::parse_or_fail("input a\nnode b = not(a)\n");
  Diagnostics diags;
  const std::string path = temp_path("back.vcd");
  auto vcd = VcdWriter::create(path, net, {}, diags);
  ASSERT_TRUE(vcd);
  vcd->sample(2, State{0, 1});
  vcd->sample(1, State{1, 0});  // before #200: written at #200 too
  vcd->sample(2, State{1, 0});  // nothing changed: nothing written
  vcd->sample(3, State{0, 0});  // b kept as given: only a changes
  vcd->close();
  vcd->close();  // idempotent
  const std::string text = without_date(read_all(path));
  std::filesystem::remove(path);
  EXPECT_EQ(text.substr(text.find("$enddefinitions $end\n") + 21),
            "#200\n$dumpvars\n0!\n1\"\n$end\n1!\n0\"\n#300\n0!\n#400\n");
}

TEST(VcdWriter, UnwritablePathIsE040) {
  Network net = test::parse_or_fail("input a\n");
  Diagnostics diags;
  EXPECT_EQ(VcdWriter::create("/nonexistent-mvlsim-dir/x.vcd", net, {}, diags), nullptr);
  EXPECT_EQ(diags.to_string(),
            "/nonexistent-mvlsim-dir/x.vcd: error[E040]: cannot write VCD file: No such file or "
            "directory\n");
}

TEST(VcdWriter, BadOptionsAreE040) {
  Network net = test::parse_or_fail("input a\n");
  for (const char* bad : {"2ns", "1xs", "", "1000ps", "ns", "10 "}) {
    Diagnostics diags;
    VcdOptions options;
    options.timescale = bad;
    EXPECT_EQ(VcdWriter::create(temp_path("bad.vcd"), net, options, diags), nullptr) << bad;
    EXPECT_EQ(diags.to_string(), "error[E040]: bad VCD timescale '" + std::string(bad) +
                                     "': expected 1, 10 or 100 followed by s, ms, us, ns, ps or "
                                     "fs\n");
  }
  for (const char* good : {"1s", "10ms", "100us", "1ns", "10ps", "100fs", "1 ns"}) {
    Diagnostics diags;
    VcdOptions options;
    options.timescale = good;
    const std::string path = temp_path("good.vcd");
    EXPECT_NE(VcdWriter::create(path, net, options, diags), nullptr) << good;
    EXPECT_NE(read_all(path).find("$timescale\n\t" + std::string(good) + "\n$end\n"),
              std::string::npos);
    std::filesystem::remove(path);
  }
  Diagnostics diags;
  VcdOptions zero;
  zero.tact_time = 0;
  EXPECT_EQ(VcdWriter::create(temp_path("zero.vcd"), net, zero, diags), nullptr);
  EXPECT_EQ(diags.to_string(), "error[E040]: the VCD time of a tact must be at least 1\n");
}

TEST(VcdIdentifiers, BijectiveBase94) {
  EXPECT_EQ(vcd::identifier(0), "!");
  EXPECT_EQ(vcd::identifier(1), "\"");
  EXPECT_EQ(vcd::identifier(93), "~");
  EXPECT_EQ(vcd::identifier(94), "!!");
  EXPECT_EQ(vcd::identifier(95), "\"!");
  EXPECT_EQ(vcd::identifier(94 + 93), "~!");
  EXPECT_EQ(vcd::identifier(94 + 94), "!\"");
  EXPECT_EQ(vcd::identifier(94 + 94 * 94 - 1), "~~");
  EXPECT_EQ(vcd::identifier(94 + 94 * 94), "!!!");
  EXPECT_EQ(vcd::identifier(94 + 94 * 94 + 94 * 94 * 94), "!!!!");
  // Every code of up to two characters exactly once, and the first three-character ones; each
  // character printable.
  std::set<std::string> seen;
  for (std::uint64_t i = 0; i < 94 + 94 * 94 + 2000; ++i) {
    std::string id = vcd::identifier(i);
    ASSERT_EQ(id.size(), i < 94 ? 1u : i < 94 + 94 * 94 ? 2u : 3u) << i;
    for (char c : id) ASSERT_TRUE(c >= '!' && c <= '~') << i;
    ASSERT_TRUE(seen.insert(std::move(id)).second) << i;
  }
}

TEST(VcdScopes, HierarchicalNames) {
  using Parts = std::vector<std::string_view>;
  EXPECT_EQ(vcd::split_name("q"), (Parts{"q"}));
  EXPECT_EQ(vcd::split_name("u1.q"), (Parts{"u1", "q"}));
  EXPECT_EQ(vcd::split_name("inst/net"), (Parts{"inst", "net"}));
  EXPECT_EQ(vcd::split_name("a.b/c[3]"), (Parts{"a", "b", "c[3]"}));
  EXPECT_EQ(vcd::split_name("bus[0]#1"), (Parts{"bus[0]#1"}));
  EXPECT_EQ(vcd::split_name("$abc$12$auto$blifparse.cc:396"),
            (Parts{"$abc$12$auto$blifparse.cc:396"}));
  EXPECT_EQ(vcd::split_name("a..b"), (Parts{"a..b"}));
  EXPECT_EQ(vcd::split_name(".x"), (Parts{".x"}));
  EXPECT_EQ(vcd::split_name("x/"), (Parts{"x/"}));
}

TEST(VcdScopes, LeafNamesStayUniqueInAScope) {
  vcd::ScopeTree tree("top");
  const std::string_view u1[] = {"u1"};
  const std::size_t s = tree.scope(u1);
  EXPECT_EQ(tree.scope(u1), s);
  EXPECT_EQ(tree.take_leaf(s, "q_value"), "q_value");
  EXPECT_EQ(tree.take_leaf(s, "q_value"), "q_value_1");
  EXPECT_EQ(tree.take_leaf(s, "q_value"), "q_value_2");
  EXPECT_EQ(tree.take_leaf(0, "q_value"), "q_value");
  tree.declare(s, "$var wire 1 ! q $end");
  std::string out;
  tree.write(out);
  EXPECT_EQ(out,
            "$scope module top $end\n$scope module u1 $end\n$var wire 1 ! q $end\n"
            "$upscope $end\n$upscope $end\n");
  EXPECT_EQ(vcd::escape_token("a b\\c"), "a\\x20b\\x5cc");
}

// The encoding of the domain of the first input of a one-line network.
vcd::DomainEncoding encoding(const std::string& declarations) {
  Network net = test::parse_or_fail(declarations);
  return vcd::encode_domain(net.domain(net.inputs()[0]));
}

std::string chars(const vcd::DomainEncoding& e) {
  return std::string(e.chars.begin(), e.chars.end());
}

TEST(VcdEncoding, EveryKindOfDomain) {
  using Kind = vcd::DomainEncoding::Kind;
  struct Case {
    std::string net, chars;
    bool text;
  };
  const Case cases[] = {
      {"input a\n", "01", false},
      {"input a : verilog4\n", "01xz", false},
      {"input a : wand\n", "01xz", false},
      {"input a : kleene3\n", "01x", false},
      {"domain b3 = {0, 1, Z}\ninput a : b3\n", "01z", false},
      {"domain onoff = {off, on}\ninput a : onoff\n", "01", true},
      {"input a : std_logic\n", "xx01zx01x", true},  // U X 0 1 Z W L H -
      {"domain k4 = 4\ninput a : k4\n", "01xx", true},
      {"domain k3 = {lo, mid, hi}\ninput a : k3\n", "0x1", true},
      {"domain k5 = {a, b, c, d, e}\ninput a : k5\n", "0xxx1", true},
  };
  for (const auto& c : cases) {
    auto e = encoding(c.net);
    EXPECT_EQ(e.kind, Kind::scalar) << c.net;
    EXPECT_EQ(e.width, 1u) << c.net;
    EXPECT_EQ(chars(e), c.chars) << c.net;
    EXPECT_EQ(e.text, c.text) << c.net;
    EXPECT_EQ(e.names.size(), c.text ? c.chars.size() : 0u) << c.net;
  }
  EXPECT_EQ(encoding("input a : std_logic\n").names,
            (std::vector<std::string>{"U", "X", "0", "1", "Z", "W", "L", "H", "-"}));
  for (const char* word : {"word(8)", "word4(8)", "word(64)", "word4(32)", "word(1)"}) {
    auto e = encoding("domain w = " + std::string(word) + "\ninput a : w\n");
    EXPECT_EQ(e.kind, Kind::vector) << word;
    EXPECT_FALSE(e.text) << word;
  }
  EXPECT_EQ(encoding("domain w = word(8)\ninput a : w\n").width, 8u);
  EXPECT_EQ(encoding("domain w = word4(3)\ninput a : w\n").width, 3u);
  EXPECT_EQ(encoding("domain w = word(64)\ninput a : w\n").width, 64u);
  EXPECT_EQ(encoding("domain w = word4(32)\ninput a : w\n").width, 32u);
}

TEST(VcdWriter, FourStateWordsAndStdLogic) {
  Network net = test::parse_or_fail(
      "domain w = word4(4)\ndomain b = word(1)\ninput a : w\ninput s : std_logic\ninput o : b\n");
  Diagnostics diags;
  const std::string path = temp_path("words.vcd");
  auto vcd = VcdWriter::create(path, net, {}, diags);
  ASSERT_TRUE(vcd);
  const Value a0 = *net.domain(net.inputs()[0]).parse("01xz");
  const Value a1 = *net.domain(net.inputs()[0]).parse("1100");
  vcd->sample(0, State{a0, 0, 0});  // s = U
  vcd->sample(1, State{a1, 1, 1});  // s = X: the wire stays x, only the name changes
  vcd->sample(2, State{a1, 6, 1});  // s = L
  vcd->close();
  const std::string text = without_date(read_all(path));
  std::filesystem::remove(path);
  EXPECT_NE(text.find("$var wire 4 ! a $end\n$var wire 1 \" s $end\n$var string 1 # s_value "
                      "$end\n$var wire 1 $ o $end\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.substr(text.find("$enddefinitions $end\n") + 21),
            "#0\n$dumpvars\nb01xz !\nx\"\nsU #\n0$\n$end\n#100\nb1100 !\nsX #\n1$\n"
            "#200\n0\"\nsL #\n#300\n");
}

}  // namespace
}  // namespace mvl
