// Stimulus files (netlists/FORMAT.md, "Stimulus files"): the one-string form of gen_stim.py and
// the whitespace-separated form, comments, blank lines and CR LF, k-valued value names, every
// error with its exact message and file:line:column (a wrong number of values, a value outside
// its input's domain, the error limit), and networks with one input and with none.
#include "engine/simulate/stimulus.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/test_paths.hpp"

namespace mvl {
namespace {

constexpr const char* kBits3 = "input a, b, c\nnode y = and(a, b, c)\noutput y\n";
constexpr const char* kMixed =
    "domain k3 = {lo, mid, hi}\n"
    "domain k4 = 4\n"
    "input a, b : k3\n"
    "input c\n"
    "input p : k4\n"
    "node y : k3 = max(a, b)\n"
    "output y\n";

std::vector<Value> all_values(const Stimulus& s) {
  std::vector<Value> all;
  for (std::size_t t = 0; t < s.tacts(); ++t)
    for (std::size_t i = 0; i < s.width(); ++i) all.push_back(s.value(t, i));
  return all;
}

// Parses text that must be accepted.
Stimulus parse_ok(const Network& net, std::string_view text) {
  Diagnostics diags;
  auto stim = parse_stimulus(text, "t.stim", net, diags);
  EXPECT_TRUE(diags.empty()) << diags.to_string();
  if (!stim) throw std::runtime_error("stimulus did not parse:\n" + diags.to_string());
  return *stim;
}

// Parses text that must be rejected; the diagnostics as text.
std::string errors_of(const Network& net, std::string_view text) {
  Diagnostics diags;
  auto stim = parse_stimulus(text, "t.stim", net, diags);
  EXPECT_FALSE(stim.has_value()) << text;
  return diags.to_string();
}

TEST(Stimulus, OneStringPerLineAsGenStimWritesIt) {
  const Network net = test::parse_or_fail(kBits3);
  const Stimulus s = parse_ok(net, "101\n000\n111\n");
  EXPECT_EQ(s.width(), 3u);
  ASSERT_EQ(s.tacts(), 3u);
  EXPECT_EQ(all_values(s), (std::vector<Value>{1, 0, 1, 0, 0, 0, 1, 1, 1}));
  EXPECT_EQ(std::vector<Value>(s.tact(0).begin(), s.tact(0).end()), (std::vector<Value>{1, 0, 1}));
  EXPECT_EQ(std::vector<Value>(s.tact(2).begin(), s.tact(2).end()), (std::vector<Value>{1, 1, 1}));
}

TEST(Stimulus, ValuesSeparatedBySpacesAndTabs) {
  const Network net = test::parse_or_fail(kBits3);
  const Stimulus s = parse_ok(net, "1 0 1\n  0\t1   1  \n");
  ASSERT_EQ(s.tacts(), 2u);
  EXPECT_EQ(all_values(s), (std::vector<Value>{1, 0, 1, 0, 1, 1}));
}

// A one-string line with blanks around it is still one character per input.
TEST(Stimulus, OneStringWithBlanksAround) {
  const Network net = test::parse_or_fail(kBits3);
  EXPECT_EQ(all_values(parse_ok(net, "  101 \n\t011\n")), (std::vector<Value>{1, 0, 1, 0, 1, 1}));
}

// Domains of more than 256 values are stored as Values, the others as bytes: the same values.
TEST(Stimulus, WideDomainsKeepTheirValues) {
  const Network wide =
      test::parse_or_fail("domain big = word(12)\ninput a : big\ninput b\noutput a\n");
  EXPECT_FALSE(Stimulus::fits_bytes(wide));
  const Stimulus s = parse_ok(wide, "299 1\n256 0\n");
  EXPECT_EQ(all_values(s), (std::vector<Value>{299, 1, 256, 0}));
  EXPECT_EQ(s.tact(1)[0], 256u);
  const Network narrow = test::parse_or_fail(kMixed);
  EXPECT_TRUE(Stimulus::fits_bytes(narrow));
  // word(64) has 2^64 values: its size() is 0.
  EXPECT_FALSE(
      Stimulus::fits_bytes(test::parse_or_fail("domain w = word(64)\ninput a : w\noutput a\n")));
}

TEST(Stimulus, BothFormsMixInOneFile) {
  const Network net = test::parse_or_fail(kBits3);
  EXPECT_EQ(all_values(parse_ok(net, "110\n0 0 1\n")), (std::vector<Value>{1, 1, 0, 0, 0, 1}));
}

TEST(Stimulus, CommentsBlankLinesAndCrLf) {
  const Network net = test::parse_or_fail(kBits3);
  const Stimulus s = parse_ok(net,
                              "# a header comment\r\n"
                              "\r\n"
                              "101\r\n"
                              "   \t\n"
                              "  # an indented comment\n"
                              "#010 a commented-out line\n"
                              "0 1 1\r\n"
                              "\n"
                              "110");  // no newline at the end
  ASSERT_EQ(s.tacts(), 3u);
  EXPECT_EQ(all_values(s), (std::vector<Value>{1, 0, 1, 0, 1, 1, 1, 1, 0}));
}

TEST(Stimulus, EmptyTextHasNoTacts) {
  const Network net = test::parse_or_fail(kBits3);
  EXPECT_EQ(parse_ok(net, "").tacts(), 0u);
  EXPECT_EQ(parse_ok(net, "\n\n# only comments\n").tacts(), 0u);
}

TEST(Stimulus, KValuedNamesByTheirInputsDomains) {
  const Network net = test::parse_or_fail(kMixed);
  // a, b : k3 = {lo, mid, hi}; c : bit; p : k4 = {0, 1, 2, 3}.
  const Stimulus s = parse_ok(net, "lo hi 1 3\nmid mid 0 0\nhi lo 1 2\n");
  ASSERT_EQ(s.tacts(), 3u);
  EXPECT_EQ(all_values(s), (std::vector<Value>{0, 2, 1, 3, 1, 1, 0, 0, 2, 0, 1, 2}));
}

TEST(Stimulus, OneCharacterValueNamesInOneString) {
  const Network net = test::parse_or_fail("domain k4 = 4\ninput p, q : k4\ninput c\n");
  EXPECT_EQ(all_values(parse_ok(net, "301\n2 1 0\n")), (std::vector<Value>{3, 0, 1, 2, 1, 0}));
}

TEST(Stimulus, WrongNumberOfValues) {
  const Network net = test::parse_or_fail(kBits3);
  const std::string expected3 =
      "expected 3 input values (one per input, or one string of 3 characters), found ";
  EXPECT_EQ(errors_of(net, "101\n10\n"), "t.stim:2:1: error[E001]: " + expected3 + "1\n");
  EXPECT_EQ(errors_of(net, "1 0\n"), "t.stim:1:1: error[E001]: " + expected3 + "2\n");
  EXPECT_EQ(errors_of(net, "\n# c\n  1 0 1 1\n"), "t.stim:3:3: error[E001]: " + expected3 + "4\n");
  EXPECT_EQ(errors_of(net, "1011\n"), "t.stim:1:1: error[E001]: " + expected3 + "1\n");
  EXPECT_EQ(errors_of(net, "10 1\n"), "t.stim:1:1: error[E001]: " + expected3 + "2\n");
  // A comment after the values is not a comment: only whole lines are.
  EXPECT_EQ(errors_of(net, "1 0 1 # x\n"), "t.stim:1:1: error[E001]: " + expected3 + "5\n");

  const Network one = test::parse_or_fail("input a\noutput a\n");
  EXPECT_EQ(errors_of(one, "0 1\n"), "t.stim:1:1: error[E001]: expected 1 input value, found 2\n");
}

TEST(Stimulus, ValueOutsideItsInputsDomain) {
  const Network net = test::parse_or_fail(kBits3);
  EXPECT_EQ(errors_of(net, "000\n1x1\n"),
            "t.stim:2:2: error[E010]: 'x' is not a value of domain 'bit' of input 'b'\n");
  EXPECT_EQ(errors_of(net, "\t 1 0 2\n"),
            "t.stim:1:7: error[E010]: '2' is not a value of domain 'bit' of input 'c'\n");
  const Network mixed = test::parse_or_fail(kMixed);
  EXPECT_EQ(errors_of(mixed, "lo top 1 0\n"),
            "t.stim:1:4: error[E010]: 'top' is not a value of domain 'k3' of input 'b'\n");
  EXPECT_EQ(errors_of(mixed, "lo hi 1 4\n"),
            "t.stim:1:9: error[E010]: '4' is not a value of domain 'k4' of input 'p'\n");
  // Value names are case-sensitive.
  EXPECT_EQ(errors_of(mixed, "LO hi 1 0\n"),
            "t.stim:1:1: error[E010]: 'LO' is not a value of domain 'k3' of input 'a'\n");
  // The only input: a one-token line is one value name, even when longer than one character.
  const Network one = test::parse_or_fail("input a\noutput a\n");
  EXPECT_EQ(errors_of(one, "1\n10\n"),
            "t.stim:2:1: error[E010]: '10' is not a value of domain 'bit' of input 'a'\n");
}

TEST(Stimulus, EveryBadLineIsReportedOnceInOrder) {
  const Network net = test::parse_or_fail(kBits3);
  EXPECT_EQ(errors_of(net, "1x0\n111\n0 0\n22 2\n1 1 1\n"),
            "t.stim:1:2: error[E010]: 'x' is not a value of domain 'bit' of input 'b'\n"
            "t.stim:3:1: error[E001]: expected 3 input values (one per input, or one string of 3 "
            "characters), found 2\n"
            "t.stim:4:1: error[E001]: expected 3 input values (one per input, or one string of 3 "
            "characters), found 2\n");
}

TEST(Stimulus, StopsAfterTwentyErrors) {
  const Network net = test::parse_or_fail(kBits3);
  std::string text;
  for (int i = 0; i < 30; ++i) text += "1x1\n";
  Diagnostics diags;
  EXPECT_FALSE(parse_stimulus(text, "t.stim", net, diags));
  EXPECT_EQ(diags.error_count(), 20u);
  ASSERT_EQ(diags.items().size(), 21u);
  EXPECT_EQ(diags.items()[19].to_string(),
            "t.stim:20:2: error[E010]: 'x' is not a value of domain 'bit' of input 'b'");
  EXPECT_EQ(diags.items()[20].to_string(), "t.stim:21:1: note: stopped reading after 20 errors");
  // Twenty bad lines and nothing after them: every line was read, no note.
  Diagnostics exactly;
  EXPECT_FALSE(parse_stimulus(text.substr(0, 20 * 4), "t.stim", net, exactly));
  EXPECT_EQ(exactly.error_count(), 20u);
  EXPECT_EQ(exactly.items().size(), 20u);
}

TEST(Stimulus, ErrorsAlreadyInDiagnosticsDoNotCount) {
  // The limit and the result count only this file's errors.
  const Network net = test::parse_or_fail(kBits3);
  Diagnostics diags;
  diags.error("E012", {"other"}, "an earlier error");
  auto stim = parse_stimulus("101\n", "t.stim", net, diags);
  ASSERT_TRUE(stim.has_value());
  EXPECT_EQ(stim->tacts(), 1u);
  EXPECT_EQ(diags.error_count(), 1u);
}

TEST(Stimulus, NetworkWithoutInputs) {
  const Network net = test::parse_or_fail("node x = not(y)\nnode y = buf(x)\noutput x\n");
  const Stimulus s = parse_ok(net, "\n# nothing to give\n\r\n");
  EXPECT_EQ(s.width(), 0u);
  EXPECT_EQ(s.tacts(), 0u);
  EXPECT_TRUE(s.tact(0).empty());
  EXPECT_EQ(errors_of(net, "\n0\n"),
            "t.stim:2:1: error[E001]: the network has no inputs: a stimulus line must be empty, "
            "found 1 value\n");
}

}  // namespace
}  // namespace mvl
