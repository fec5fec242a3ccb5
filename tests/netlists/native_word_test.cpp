// Word domains in the native format (netlists/FORMAT.md, "Word domains"): `domain NAME =
// KIND(p, ...)` with the kinds word and word4, its errors (E001, E002, E013) with their exact
// messages and locations, constants written in a word's notations, word blocks in a netlist
// (slice and concat undo each other on every byte), a word register counter run by the tact
// simulator for 300 tacts (it wraps at 256), and a four-state tri-state bus of two words driven
// through mux with z, resolved by the domain's resolution.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/domain_library.hpp"
#include "engine/iterate/trace.hpp"
#include "engine/simulate/simulator.hpp"
#include "models/words/word_domain.hpp"
#include "netlists/netlist_reader.hpp"
#include "support/network_names.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

using test::parse_or_fail;

using test::var;

std::string errors_of(std::string_view text) { return test::errors_of(text, "t.mvl"); }

TEST(NativeWords, DeclaresWordDomains) {
  Network net = parse_or_fail(
      "domain byte = word(8)\n"
      "domain wide = word(64)\n"
      "domain bus4 = word4(4)\n"
      "domain q32 = word4( 032 )\n"
      "input a : byte; input w : wide; input q : bus4; input r : q32\n");
  const Domain& byte = net.domain(var(net, "a"));
  EXPECT_EQ(byte.name(), "byte");
  EXPECT_EQ(byte.size(), 256u);
  EXPECT_EQ(byte.unknown(), std::nullopt);
  EXPECT_EQ(net.domain(var(net, "w")).size(), 0u);
  const Domain& bus4 = net.domain(var(net, "q"));
  EXPECT_EQ(bus4.size(), 256u);
  EXPECT_EQ(bus4.format(*bus4.unknown()), "xxxx");
  ASSERT_NE(bus4.resolution(), nullptr);
  const auto* q32 = dynamic_cast<const words::WordDomain*>(&net.domain(var(net, "r")));
  ASSERT_NE(q32, nullptr);
  EXPECT_EQ(q32->width(), 32u);
  EXPECT_TRUE(q32->four_state());
}

TEST(NativeWords, ConstantsInEveryNotation) {
  Network net = parse_or_fail(
      "domain byte = word(8)\n"
      "domain bus = word4(4)\n"
      "node h : byte = const[0x2a]()\n"
      "node d : byte = const[42]()\n"
      "node b : byte = const[00101010]()\n"
      "node p : byte = const[0b101010]()\n"
      "node x : bus = const[x]()\n"
      "node z : bus = const[z]()\n"
      "node m : bus = const[1xz0]()\n");
  State s = net.first_state();
  std::vector<Value> scratch(1);
  for (const char* n : {"h", "d", "b", "p"}) EXPECT_EQ(net.eval(var(net, n), s, scratch), 42u) << n;
  const Domain& bus = net.domain(var(net, "x"));
  EXPECT_EQ(bus.format(net.eval(var(net, "x"), s, scratch)), "xxxx");
  EXPECT_EQ(bus.format(net.eval(var(net, "z"), s, scratch)), "zzzz");
  EXPECT_EQ(bus.format(net.eval(var(net, "m"), s, scratch)), "1xz0");
  // (val, unk) per bit, bit 3 first: 1 = (1,0), x = (0,1), z = (1,1), 0 = (0,0).
  EXPECT_EQ(net.eval(var(net, "m"), s, scratch), 0b1010u | 0b0110u << 4);
}

TEST(NativeWords, SliceAndConcatUndoEachOtherOnEveryByte) {
  Network net = parse_or_fail(
      "domain byte = word(8)\n"
      "domain nib = word(4)\n"
      "input x : byte\n"
      "node hi : nib = slice[4, 7](x)\n"
      "node lo : nib = slice[0, 3](x)\n"
      "node swapped : byte = concat(lo, hi)\n"
      "node back : byte = concat(hi, lo)\n"
      "node same = eq(back, x)\n"
      "node top = slice[7](x)\n"
      "output same\n");
  std::vector<Value> scratch(net.max_arity() + 1);
  for (Value x = 0; x < 256; ++x) {
    State s = net.first_state();
    s[var(net, "x").index()] = x;
    for (const char* n : {"hi", "lo", "swapped", "back", "same", "top"})
      s[var(net, n).index()] = net.eval(var(net, n), s, scratch);
    EXPECT_EQ(s[var(net, "hi").index()], x >> 4);
    EXPECT_EQ(s[var(net, "lo").index()], x & 15);
    EXPECT_EQ(s[var(net, "swapped").index()], ((x & 15) << 4) | (x >> 4));
    EXPECT_EQ(s[var(net, "back").index()], x);
    EXPECT_EQ(s[var(net, "same").index()], 1u);
    EXPECT_EQ(s[var(net, "top").index()], x >> 7);
  }
}

TEST(NativeWords, RegisterCounterWrapsAt256) {
  Network net = parse_or_fail(
      "domain byte = word(8)\n"
      "node one : byte = const[1]()\n"
      "register c : byte = add(c, one) init 0\n"
      "node wrapped = eq(c, zero)\n"
      "node zero : byte = const[0]()\n"
      "output c, wrapped\n");
  Simulator sim(net, Trace::event(net));
  const VarId c = var(net, "c"), wrapped = var(net, "wrapped");
  std::vector<std::uint64_t> wraps;
  for (std::uint64_t t = 0; t < 300; ++t) {
    const IterationResult& r = sim.settle({});
    ASSERT_EQ(r.status, IterationStatus::solved) << "tact " << t;
    ASSERT_EQ(sim.state()[c.index()], t % 256) << "tact " << t;
    if (sim.state()[wrapped.index()] == 1) wraps.push_back(t);
    sim.clock();
  }
  EXPECT_EQ(wraps, (std::vector<std::uint64_t>{0, 256}));
  EXPECT_EQ(net.domain(c).format(sim.state()[c.index()]), "00101100");  // 300 mod 256 = 44
}

TEST(NativeWords, FourStateRegisterStartsAllX) {
  Network net = parse_or_fail(
      "domain bus = word4(4)\n"
      "node one : bus = const[1]()\n"
      "register c : bus = add(c, one)\n"
      "register d : bus = add(d, one) init 0x3\n");
  Simulator sim(net, Trace::event(net));
  const VarId c = var(net, "c"), d = var(net, "d");
  const Domain& bus = net.domain(c);
  for (int t = 0; t < 3; ++t) {
    sim.settle({});
    EXPECT_EQ(bus.format(sim.state()[c.index()]), "xxxx");  // x + 1 is x, for ever
    EXPECT_EQ(sim.state()[d.index()], Value(3 + t));
    sim.clock();
  }
}

TEST(NativeWords, TriStateBusOfTwoWords) {
  // Two bufif1-like drivers of an 8-bit four-state bus; the lead's multi-driver nodes will join
  // them on one node, here their values are resolved by the bus domain's resolution.
  Network net = parse_or_fail(
      "domain bus = word4(8)\n"
      "input en_a, en_b\n"
      "input a, b : bus\n"
      "node off : bus = const[z]()\n"
      "node da : bus = mux(en_a, off, a)\n"
      "node db : bus = mux(en_b, off, b)\n"
      "output da, db\n");
  const Domain& bus = net.domain(var(net, "da"));
  ASSERT_NE(bus.resolution(), nullptr);
  std::vector<Value> scratch(net.max_arity() + 1);
  struct Case {
    Value en_a, en_b;
    const char* a;
    const char* b;
    const char* bus;
  };
  const std::vector<Case> cases = {
      {0, 0, "0x0f", "0xf0", "zzzzzzzz"},          // nobody drives
      {1, 0, "0x0f", "0xf0", "00001111"},          // a drives
      {0, 1, "0x0f", "0xf0", "11110000"},          // b drives
      {1, 1, "0x0f", "0xf0", "xxxxxxxx"},          // contention on every bit
      {1, 1, "0x3c", "0x3f", "001111xx"},          // contention where they differ
      {1, 1, "0101zzzz", "zzzz1x10", "01011x10"},  // each drives a half
  };
  for (const Case& k : cases) {
    State s = net.first_state();
    s[var(net, "en_a").index()] = k.en_a;
    s[var(net, "en_b").index()] = k.en_b;
    s[var(net, "a").index()] = *bus.parse(k.a);
    s[var(net, "b").index()] = *bus.parse(k.b);
    s[var(net, "off").index()] = net.eval(var(net, "off"), s, scratch);
    const std::vector<Value> drivers = {net.eval(var(net, "da"), s, scratch),
                                        net.eval(var(net, "db"), s, scratch)};
    auto r = bus.resolution()->resolve(drivers);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(bus.format(*r), k.bus) << k.a << " " << k.b << " en " << k.en_a << k.en_b;
  }
}

TEST(NativeWords, TwoDriversOfOneWordNodeResolve) {
  // The same bus as one node defined twice (a node with several drivers): its value is the
  // word domain's resolution of both.
  Network net = parse_or_fail(
      "domain bus = word4(8)\n"
      "input en_a, en_b\n"
      "input a, b : bus\n"
      "node off : bus = const[z]()\n"
      "node y : bus = mux(en_a, off, a)\n"
      "node y : bus = mux(en_b, off, b)\n"
      "output y\n");
  const VarId y = var(net, "y");
  const Domain& bus = net.domain(y);
  Simulator sim(net, Trace::event(net));
  struct Case {
    Value en_a, en_b;
    const char* a;
    const char* b;
    const char* y;
  };
  for (const Case& k : std::vector<Case>{{0, 0, "0x3c", "0x3f", "zzzzzzzz"},
                                         {1, 0, "0x3c", "0x3f", "00111100"},
                                         {0, 1, "0x3c", "0x3f", "00111111"},
                                         {1, 1, "0x3c", "0x3f", "001111xx"},
                                         {1, 1, "0101zzzz", "zzzz1x10", "01011x10"}}) {
    const std::vector<Value> in = {k.en_a, k.en_b, *bus.parse(k.a), *bus.parse(k.b)};
    ASSERT_EQ(sim.settle(in).status, IterationStatus::solved);
    EXPECT_EQ(bus.format(sim.state()[y.index()]), k.y) << k.a << " " << k.b;
    sim.clock();
  }
}

TEST(NativeWords, KindErrors) {
  struct Case {
    const char* text;
    const char* expected;
  };
  // The note lists every kind the models register (word and word4 here, others elsewhere).
  std::string kinds;
  for (const DomainKind* k : DomainLibrary::builtin().kinds())
    kinds += (kinds.empty() ? "" : ", ") + k->signature;
  EXPECT_NE(kinds.find("word(WIDTH)"), std::string::npos) << kinds;
  EXPECT_NE(kinds.find("word4(WIDTH)"), std::string::npos) << kinds;
  EXPECT_EQ(errors_of("domain byte = wrd(8)"),
            "t.mvl:1:15: error[E002]: unknown domain kind 'wrd'\n"
            "  note: known domain kinds: " +
                kinds + "\n");
  const std::vector<Case> cases = {
      {"domain bus = word4(33)",
       "t.mvl:1:20: error[E013]: a four-state word has 1 to 32 bits, 'bus' has 33: each bit "
       "takes two bits of the 64-bit value code (a value plane and an unknown plane)\n"},
      {"domain w = word(65)",
       "t.mvl:1:17: error[E013]: a binary word has 1 to 64 bits, 'w' has 65\n"},
      {"domain w = word(0)",
       "t.mvl:1:17: error[E013]: a binary word has 1 to 64 bits, 'w' has 0\n"},
      {"domain w = word4(0000)",
       "t.mvl:1:18: error[E013]: a four-state word has 1 to 32 bits, 'w' has 0: each bit takes "
       "two bits of the 64-bit value code (a value plane and an unknown plane)\n"},
      {"domain w = word(99999999999999999999)",
       "t.mvl:1:17: error[E013]: a binary word has 1 to 64 bits, 'w' has 99999999999999999999\n"},
      {"domain w = word(eight)",
       "t.mvl:1:17: error[E013]: the width of 'w' is a number of bits, not 'eight'\n"},
      {"domain w = word()",
       "t.mvl:1:12: error[E013]: domain kind 'word' takes 1 parameter, the width in bits "
       "(word(WIDTH)); 'w' gives it 0\n"},
      {"domain w = word4(8, 2)",
       "t.mvl:1:12: error[E013]: domain kind 'word4' takes 1 parameter, the width in bits "
       "(word4(WIDTH)); 'w' gives it 2\n"},
      {"domain w = word 8",
       "t.mvl:1:17: error[E001]: expected '(' after the domain kind 'word', found '8'\n"
       "  note: write word(WIDTH)\n"},
      {"domain w = word(8",
       "t.mvl:1:18: error[E001]: expected ',' or ')' after a parameter of the domain kind, found "
       "end of file\n"},
      {"domain w = word(,)",
       "t.mvl:1:17: error[E001]: expected a parameter of the domain kind, found ','\n"},
      {"domain w = word(8) 9",
       "t.mvl:1:20: error[E001]: expected end of line or ';' after the domain, found '9'\n"},
      {"domain k = a",  // no kind and no '(': read as before kinds existed
       "t.mvl:1:12: error[E001]: expected '{' or a number of values after '=', found 'a'\n"},
      {"domain w = word(8)\ndomain w = word4(8)",
       "t.mvl:2:8: error[E003]: domain 'w' is defined twice\n  note: first defined at t.mvl:1:8\n"},
      // A domain that failed is unknown afterwards.
      {"domain w = word(65)\ninput a : w",
       "t.mvl:1:17: error[E013]: a binary word has 1 to 64 bits, 'w' has 65\n"
       "t.mvl:2:11: error[E002]: unknown domain 'w'\n  note: known domains: bit\n"},
  };
  for (const Case& c : cases) EXPECT_EQ(errors_of(c.text), c.expected) << c.text;
}

TEST(NativeWords, RegisterInitMustBeAWordValue) {
  EXPECT_EQ(errors_of("domain byte = word(8)\n"
                      "node one : byte = const[1]()\n"
                      "register c : byte = add(c, one) init 0x100\n"),
            "t.mvl:3:38: error[E010]: initial value '0x100' of register 'c' is not a value of "
            "domain 'byte'\n");
}

}  // namespace
}  // namespace mvl
