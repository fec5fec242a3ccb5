// The resolution clause of native domains (netlists/FORMAT.md, "Resolutions"): `resolve strict`,
// `resolve wire` and `resolve { rows }`, each checked on every driver list of one to three values
// against a definition written out here; the errors of the clause with their exact messages; and
// a strict bus through `mvlsim run`, whose disagreeing drivers stop the run with E031.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "netlists/netlist_reader.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

using Resolved = std::optional<Value>;  // nullopt: a conflict

// The resolution of the domain of input `input`.
const Resolution& resolution_of(const Network& net, const std::string& input = "a") {
  const Resolution* r = net.domain(*net.find(input)).resolution();
  if (r == nullptr) throw std::runtime_error("the domain has no resolution");
  return *r;
}

// Every list of 1 to 3 drivers over k values: resolve() against the fold of `pair` from the
// first driver (a conflict absorbs everything), written independently of the reader.
void expect_fold_of(const Resolution& r, Value k,
                    const std::function<Resolved(Value, Value)>& pair) {
  int lists = 0;
  for (Value a = 0; a < k; ++a) {
    const Value one[] = {a};
    EXPECT_EQ(r.resolve(one), Resolved(a)) << a;
    ++lists;
    for (Value b = 0; b < k; ++b) {
      const Value two[] = {a, b};
      EXPECT_EQ(r.resolve(two), pair(a, b)) << a << " " << b;
      for (Value c = 0; c < k; ++c) {
        const Value three[] = {a, b, c};
        const Resolved ab = pair(a, b);
        EXPECT_EQ(r.resolve(three), ab ? pair(*ab, c) : std::nullopt) << a << " " << b << " " << c;
        lists += 2;
      }
    }
  }
  EXPECT_EQ(lists, static_cast<int>(k + 2 * k * k * k));
}

TEST(NativeResolution, StrictAgreesOrConflictsAndZGivesWay) {
  const Network net =
      test::parse_or_fail("domain b3 = {0, 1, z} resolve strict\ninput a : b3\noutput a\n");
  const Value z = 2;
  expect_fold_of(resolution_of(net), 3, [&](Value a, Value b) -> Resolved {
    if (a == b) return a;
    if (a == z) return b;
    if (b == z) return a;
    return std::nullopt;
  });
}

TEST(NativeResolution, StrictWithoutZOnlyAcceptsEqualDrivers) {
  const Network net = test::parse_or_fail("domain k4 = 4 resolve strict\ninput a : k4\noutput a\n");
  expect_fold_of(resolution_of(net), 4,
                 [](Value a, Value b) -> Resolved { return a == b ? Resolved(a) : std::nullopt; });
}

TEST(NativeResolution, WireIsTheVerilogWireTableInAnyValueOrder) {
  // IEEE 1364-2005 Table 4-2 (wire and tri), rows and columns 0, 1, x, z.
  const char* const kWire[4] = {"0xx0", "x1x1", "xxxx", "01xz"};
  const std::string names = "01xz";
  // The same values in another order, and with upper-case X and Z.
  for (const char* decl : {"{0, 1, x, z}", "{z, x, 1, 0}", "{X, 0, Z, 1}"}) {
    const Network net = test::parse_or_fail(std::string("domain w = ") + decl +
                                            " resolve wire\ninput a : w\noutput a\n");
    const Domain& d = net.domain(*net.find("a"));
    auto index = [&](Value v) {
      return names.find(static_cast<char>(std::tolower(d.format(v)[0])));
    };
    expect_fold_of(resolution_of(net), 4, [&](Value a, Value b) -> Resolved {
      const char r = kWire[index(a)][index(b)];
      for (Value v = 0; v < 4; ++v)
        if (index(v) == names.find(r)) return v;
      return std::nullopt;
    });
  }
}

TEST(NativeResolution, TableRowsGiveBothOrdersAndUncoveredPairsConflict) {
  const Network net = test::parse_or_fail(
      "# wired AND with an off driver: lo dominates, off gives way\n"
      "domain od = {lo, hi, off} resolve {\n"
      "  lo - : lo                     # lo with anything, in either order\n"
      "  off off : off ; off hi : hi   # two rows on one line\n"
      "  hi hi : hi\n"
      "  hi off : lo                   # never used: 'off hi' gives this pair first\n"
      "}\n"
      "# a strict bus written out: lo with hi is on no row, so it conflicts\n"
      "domain sb = {lo, hi, off} resolve { off off : off; off lo : lo; off hi : hi; lo lo : lo; "
      "hi hi : hi }\n"
      "input a : od\ninput b : sb\noutput a, b\n");
  const Value lo = 0, off = 2;
  expect_fold_of(resolution_of(net, "a"), 3, [&](Value a, Value b) -> Resolved {
    if (a == lo || b == lo) return lo;
    if (a == off) return b;
    if (b == off) return a;
    return a;  // hi with hi
  });
  expect_fold_of(resolution_of(net, "b"), 3, [&](Value a, Value b) -> Resolved {
    if (a == off) return b;
    if (b == off) return a;
    return a == b ? Resolved(a) : std::nullopt;
  });
}

TEST(NativeResolution, ErrorsOfTheClause) {
  EXPECT_EQ(test::errors_of("domain v = {0, 1} resolve wire\n", "t.mvl"),
            "t.mvl:1:27: error[E013]: 'resolve wire' needs the values x and z, but domain 'v' "
            "has 0, 1\n"
            "  note: a wire gives x for two different drivers and takes z for no driver; 'resolve "
            "strict' needs neither\n");
  EXPECT_EQ(test::errors_of("domain v = {0, 1} resolve maybe\n", "t.mvl"),
            "t.mvl:1:27: error[E001]: expected 'strict', 'wire' or '{' and the rows of the "
            "resolution after 'resolve', found 'maybe'\n");
  EXPECT_EQ(test::errors_of("domain v = {0, 1} resolve {\n 0 q : 1\n 0 : 1; 1 1 : 2\n}\n", "t.mvl"),
            "t.mvl:2:4: error[E010]: 'q' is not a value of domain 'v' (values: 0, 1)\n"
            "t.mvl:3:2: error[E009]: a row of the resolution of 'v' has 2 cells, one per driver, "
            "then ':' and the resolved value; this one has 1 cell\n"
            "t.mvl:3:15: error[E010]: '2' is not a value of domain 'v' (values: 0, 1)\n");
  EXPECT_EQ(test::errors_of("domain v = {a, b, c} resolve { a b : c; - - : a }\n", "t.mvl"),
            "t.mvl:1:22: error[E009]: the resolution of 'v' is not associative: (a a) b gives "
            "'c', but a (a b) gives 'a'\n"
            "  note: the drivers of a node are folded in the order of their definitions, so the "
            "node's value would depend on that order\n");
  EXPECT_EQ(test::errors_of("domain v = {0, 1} resolve { 0 0 : 0 ; 1 : \n}\n", "t.mvl"),
            "t.mvl:1:43: error[E001]: expected the resolved value after ':', found end of line\n");
  EXPECT_EQ(test::errors_of("domain v = {0, 1} resolve {\n 0 0 : 0\n", "t.mvl"),
            "t.mvl:3:1: error[E001]: expected '}' to close the resolution opened at 1:27, found "
            "end of file\n");
  EXPECT_EQ(test::errors_of("domain w = word4(4) resolve strict\n", "t.mvl"),
            "t.mvl:1:21: error[E001]: expected end of line or ';' after the domain, found "
            "'resolve'\n"
            "  note: 'resolve' follows the values or the count of a domain; a kind brings its own "
            "resolution (word4 resolves as a wire)\n");
  // A domain whose resolution is wrong is not declared: its uses are E002, and nothing more.
  EXPECT_EQ(test::errors_of("domain v = {0, 1} resolve wire\ninput a : v\n", "t.mvl"),
            "t.mvl:1:27: error[E013]: 'resolve wire' needs the values x and z, but domain 'v' "
            "has 0, 1\n"
            "  note: a wire gives x for two different drivers and takes z for no driver; 'resolve "
            "strict' needs neither\n"
            "t.mvl:2:11: error[E002]: unknown domain 'v'\n"
            "  note: known domains: bit\n");
}

// A netlist and a stimulus in a fresh directory, for `mvlsim run`.
struct RunFiles {
  std::filesystem::path dir;
  RunFiles(const std::string& netlist, const std::string& stimulus) {
    dir = std::filesystem::temp_directory_path() /
          ("mvlsim-resolution-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "bus.mvl") << netlist;
    std::ofstream(dir / "bus.stim") << stimulus;
  }
  ~RunFiles() { std::filesystem::remove_all(dir); }
  std::string args() const {
    return "run " + (dir / "bus.mvl").string() + " --stimulus " + (dir / "bus.stim").string();
  }
};

// bus = ea ? a : z and bus = eb ? b : z on a strict bus.
const char* const kStrictBus =
    "domain b3 = {0, 1, z} resolve strict\n"
    "input a, ea, b, eb\n"
    "node bus : b3 = table(a, ea) { - 0 : z; 0 1 : 0; 1 1 : 1 }\n"
    "node bus : b3 = table(b, eb) { - 0 : z; 0 1 : 0; 1 1 : 1 }\n"
    "output bus\n";

TEST(NativeResolution, StrictBusDriversThatAgreeGiveTheirValue) {
  // a ea b eb: one driver, both agreeing on 1 and on 0, none.
  RunFiles files(kStrictBus, "1100\n0011\n1111\n0101\n0000\n");
  const auto r = test::run_mvlsim(files.args());
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, "0 1\n1 1\n2 1\n3 0\n4 z\n");
  EXPECT_EQ(r.exit_code, 0);
}

TEST(NativeResolution, StrictBusDriversThatDisagreeStopTheRunWithE031) {
  RunFiles files(kStrictBus, "1100\n0000\n0111\n1111\n");
  const auto r = test::run_mvlsim(files.args());
  EXPECT_EQ(r.out, "0 1\n1 z\n");
  EXPECT_EQ(r.err, files.dir.string() +
                       "/bus.mvl:3:6: error[E031]: tact 2: node 'bus': its drivers conflict "
                       "and domain 'b3' cannot resolve them\n"
                       "  note: drivers: bus#1=0 (table), bus#2=1 (table)\n"
                       "  note: bus#1 = table(a=0, ea=1)\n"
                       "  note: bus#2 = table(b=1, eb=1)\n");
  EXPECT_EQ(r.exit_code, 1);
}

}  // namespace
}  // namespace mvl
