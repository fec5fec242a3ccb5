// OutputSampler (engine/simulate/output_sampler.hpp): the text of the sampled outputs against an
// independent formatting of every output by Network::format, and fold() against
// OutputChecksum::add() of that text, over every state of small networks: 70 binary outputs (two
// chunks, the last padded), a 3-valued domain with one-character names ('x' counts as 0), and
// one with longer names (not foldable: names separated by spaces).
#include "engine/simulate/output_sampler.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/support/test_paths.hpp"

namespace mvl {
namespace {

using test::parse_or_fail;

// The text as the spec's run prints it, formatted value by value.
std::string reference_text(const Network& net, const State& state) {
  bool single = true;
  for (VarId o : net.outputs()) single = single && net.format(o, state[o.index()]).size() == 1;
  std::string s;
  for (VarId o : net.outputs()) {
    if (!single && !s.empty()) s += ' ';
    s += net.format(o, state[o.index()]);
  }
  return s;
}

// A deterministic pseudo-random state with every output at a code of its domain.
State random_state(const Network& net, std::uint64_t& seed) {
  State s = net.first_state();
  for (VarId o : net.outputs()) {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    s[o.index()] = (seed >> 33) % net.domain(o).size();
  }
  return s;
}

TEST(OutputSampler, SeventyBinaryOutputsFoldAsTheirText) {
  std::string text = "input a\n";
  for (int i = 0; i < 70; ++i) text += "node n" + std::to_string(i) + " = buf(a)\n";
  text += "output ";
  for (int i = 0; i < 70; ++i) text += (i ? ", n" : "n") + std::to_string(i);
  text += "\n";
  const Network net = parse_or_fail(text);
  OutputSampler sampler(net);
  ASSERT_TRUE(sampler.foldable());
  std::uint64_t seed = 7;
  OutputChecksum by_text, by_fold;
  for (int t = 0; t < 200; ++t) {
    const State s = random_state(net, seed);
    const std::string ref = reference_text(net, s);
    ASSERT_EQ(ref.size(), 70u);
    EXPECT_EQ(sampler.sample(s), ref);
    by_text.add(ref);
    sampler.fold(s, by_fold);
    ASSERT_EQ(by_fold.value(), by_text.value()) << "tact " << t;
  }
  EXPECT_NE(by_fold.value(), OutputChecksum{}.value());
}

// Every assignment of the outputs, each over its domain: the text is the reference's, and fold()
// folds what the text's checksum folds.
void expect_fold_is_the_texts(const Network& net) {
  OutputSampler sampler(net);
  ASSERT_TRUE(sampler.foldable());
  State s = net.first_state();
  OutputChecksum by_text, by_fold;
  const auto outs = net.outputs();
  std::vector<Value> at(outs.size(), 0);
  for (std::size_t carry = 0; carry < outs.size();) {
    for (std::size_t i = 0; i < outs.size(); ++i) s[outs[i].index()] = at[i];
    const std::string ref = reference_text(net, s);
    EXPECT_EQ(sampler.sample(s), ref);
    by_text.add(ref);
    sampler.fold(s, by_fold);
    ASSERT_EQ(by_fold.value(), by_text.value()) << ref;
    for (carry = 0; carry < outs.size() && ++at[carry] == net.domain(outs[carry]).size(); ++carry)
      at[carry] = 0;
  }
}

// The sampled text with the outputs at these values.
std::string text_at(const Network& net, const std::vector<Value>& values) {
  OutputSampler sampler(net);
  State s = net.first_state();
  for (std::size_t i = 0; i < values.size(); ++i) s[net.outputs()[i].index()] = values[i];
  return sampler.sample(s);
}

TEST(OutputSampler, OneCharacterNamesOfThreeValues) {
  const Network net = parse_or_fail(
      "domain d3 = {0, 1, x}\n"
      "input a, b : d3\n"
      "node y : d3 = max(a, b)\n"
      "output y, a, b\n");
  expect_fold_is_the_texts(net);
  EXPECT_EQ(text_at(net, {1, 2, 0}), "1x0");  // only the '1' is a one bit
}

// Two values whose names are "1" and "0" in that order: the bit is the name's, not the value.
TEST(OutputSampler, ABinaryDomainNamedTheOtherWayFoldsByItsNames) {
  const Network net = parse_or_fail(
      "domain swapped = {1, 0}\n"
      "input a, b : swapped\n"
      "output a, b\n");
  expect_fold_is_the_texts(net);
  EXPECT_EQ(text_at(net, {0, 1}), "10");
}

TEST(OutputSampler, LongerNamesAreSeparatedAndNotFoldable) {
  const Network net = parse_or_fail(
      "domain k3 = {lo, mid, hi}\n"
      "input a : k3\n"
      "input c\n"
      "output a, c\n");
  OutputSampler sampler(net);
  EXPECT_FALSE(sampler.foldable());
  State s = net.first_state();
  s[net.outputs()[0].index()] = 2;
  s[net.outputs()[1].index()] = 1;
  EXPECT_EQ(sampler.sample(s), "hi 1");
  EXPECT_EQ(sampler.sample(s), reference_text(net, s));
}

}  // namespace
}  // namespace mvl
