// The compact storage of a Network: the names in one array, the flat name index, locations as file
// runs, register initial values by register, and blocks shared between nodes of one kind and
// domains, which compute what a block of their own computed; arguments resolved while names are
// added (a few arguments later) or at build(), whatever the order of the definitions, to the same
// network.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/name_index.hpp"
#include "engine/name_table.hpp"
#include "engine/network_builder.hpp"
#include "engine/source_positions.hpp"
#include "netlists/bench/bench_reader.hpp"
#include "support/strict_bus.hpp"

namespace mvl {
namespace {

EquationSpec eq(const char* kind, const std::vector<std::string>& args) {
  EquationSpec e;
  e.kind = kind;
  for (auto& a : args) e.args.push_back({a, {}});
  return e;
}

// `nodes` nodes n64... over 64 inputs n0..n63, each reading the one before it and one earlier
// (every tenth node the one before it twice).
Network generated(std::size_t nodes) {
  NetworkBuilder b;
  for (std::size_t i = 0; i < 64; ++i) b.add_input("n" + std::to_string(i), b.bit_domain(), {});
  const char* kinds[] = {"and", "nand", "or", "nor", "xor", "xnor"};
  for (std::size_t i = 64; i < 64 + nodes; ++i) {
    const std::size_t other = i % 10 == 0 ? i - 1 : i * 7919 % (i - 1);
    b.add_node("n" + std::to_string(i), b.bit_domain(),
               eq(kinds[i % 6], {"n" + std::to_string(i - 1), "n" + std::to_string(other)}), {});
  }
  Diagnostics diags;
  auto net = b.build(diags);
  EXPECT_TRUE(net) << diags.to_string();
  return std::move(*net);
}

// Filled to the count it was sized for (0.7 full, 16 slots at least), the ids' bits just below
// and at a power of two (where the hash bits kept above them shift), the index finds every name,
// no other, and keeps the first id of a name added twice.
TEST(NetworkStorage, NameIndexFilledToItsSize) {
  for (std::size_t count : {0, 1, 11, 12, 15, 16, 17, 255, 256, 257, 1433, 1434, 91750, 131072}) {
    std::vector<std::string> names(count);
    for (std::size_t i = 0; i < count; ++i) names[i] = "w" + std::to_string(i * 7);
    auto name_of = [&](std::uint32_t i) -> std::string_view { return names[i]; };
    NameIndex index;
    index.reset(count);
    for (std::size_t i = 0; i < count; ++i)
      ASSERT_EQ(index.insert(static_cast<std::uint32_t>(i), names[i], name_of), NameIndex::kNone);
    for (std::size_t i = 0; i < count; ++i) {
      EXPECT_EQ(index.find(names[i], name_of), std::optional<std::uint32_t>(i)) << count;
      EXPECT_FALSE(index.find("w" + std::to_string(i * 7 + 1), name_of)) << count;
    }
    if (count > 0) {
      EXPECT_EQ(index.insert(0, names[count - 1], name_of), count - 1);
    }
  }
}

// Names of every length (empty, within and past std::string's 15 inline characters) read back
// as added; suffixes given to the first, a middle and the last name change those alone; a table
// moved from is empty.
TEST(NetworkStorage, NameTableKeepsEveryName) {
  std::vector<std::string> names;
  for (std::size_t length : {0, 1, 7, 15, 16, 200, 3})
    for (char c : {'a', 'b'}) names.push_back(std::string(length, c));
  NameTable table;
  EXPECT_TRUE(table.empty());
  for (const auto& n : names) ASSERT_TRUE(table.push_back(n));
  ASSERT_EQ(table.size(), names.size());
  EXPECT_EQ(table.back(), names.back());
  std::size_t chars = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(table[i], names[i]) << i;
    chars += names[i].size();
  }
  EXPECT_EQ(table.chars(), chars);

  const std::vector<std::pair<std::uint32_t, std::string>> suffixes{
      {0, "#1"}, {5, "#2"}, {static_cast<std::uint32_t>(names.size() - 1), "#3"}};
  ASSERT_TRUE(table.append_suffixes(suffixes));
  for (const auto& [i, suffix] : suffixes) names[i] += suffix;
  ASSERT_EQ(table.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(table[i], names[i]) << i;

  NameTable moved = std::move(table);
  EXPECT_EQ(moved[5], names[5]);
  EXPECT_EQ(table.size(), 0u);  // NOLINT(bugprone-use-after-move): a moved-from table is empty
}

TEST(NetworkStorage, NameIndexFindsEveryNameAndNoOther) {
  const Network net = generated(20000);
  ASSERT_EQ(net.var_count(), 20064u);
  for (std::size_t i = 0; i < net.var_count(); ++i) {
    const VarId v(static_cast<std::uint32_t>(i));
    EXPECT_EQ(net.name(v), "n" + std::to_string(i));
    auto found = net.find(net.name(v));
    ASSERT_TRUE(found) << net.name(v);
    EXPECT_EQ(*found, v);
  }
  for (const char* absent : {"n20064", "n-1", "N1", "", "n01", "n1 ", "m5"})
    EXPECT_FALSE(net.find(absent)) << absent;
  EXPECT_FALSE(Network().find("n0"));
}

TEST(NetworkStorage, FanoutsAreTheReadersOnceInOrder) {
  const Network net = generated(3000);
  std::vector<std::vector<VarId>> expected(net.var_count());
  std::size_t twice = 0;  // nodes that read one variable twice
  for (VarId node : net.nodes()) {
    for (VarId a : net.args(node)) {
      auto& f = expected[a.index()];
      if (f.empty() || f.back() != node)
        f.push_back(node);
      else
        ++twice;
    }
  }
  EXPECT_GT(twice, 0u);
  for (std::size_t i = 0; i < net.var_count(); ++i) {
    auto f = net.fanout(VarId(static_cast<std::uint32_t>(i)));
    EXPECT_EQ(std::vector<VarId>(f.begin(), f.end()), expected[i]) << i;
  }
}

TEST(NetworkStorage, SharedBlocksComputeEveryTruthTable) {
  NetworkBuilder b;
  for (const char* in : {"a", "b", "c"}) b.add_input(in, b.bit_domain(), {});
  struct Gate {
    const char* kind;
    unsigned (*f)(unsigned, unsigned, unsigned);
  };
  const Gate gates[] = {
      {"and", [](unsigned a, unsigned b, unsigned c) { return a & b & c; }},
      {"nand", [](unsigned a, unsigned b, unsigned c) { return 1 ^ (a & b & c); }},
      {"or", [](unsigned a, unsigned b, unsigned c) { return a | b | c; }},
      {"nor", [](unsigned a, unsigned b, unsigned c) { return 1 ^ (a | b | c); }},
      {"xor", [](unsigned a, unsigned b, unsigned c) { return a ^ b ^ c; }},
      {"xnor", [](unsigned a, unsigned b, unsigned c) { return 1 ^ a ^ b ^ c; }},
  };
  // Each kind three times over (a, b, c) and once over (c, a, b): four nodes, one block.
  for (const Gate& g : gates)
    for (int k = 0; k < 4; ++k)
      b.add_node(std::string(g.kind) + std::to_string(k), b.bit_domain(),
                 k < 3 ? eq(g.kind, {"a", "b", "c"}) : eq(g.kind, {"c", "a", "b"}), {});
  b.add_node("not0", b.bit_domain(), eq("not", {"a"}), {});
  b.add_node("not1", b.bit_domain(), eq("not", {"b"}), {});
  Diagnostics diags;
  auto net = b.build(diags);
  ASSERT_TRUE(net) << diags.to_string();
  std::vector<Value> scratch(net->max_arity());
  for (const Gate& g : gates) {
    const std::string kind = g.kind;
    const VarId first = *net->find(kind + "0");
    for (int k = 1; k < 4; ++k)
      EXPECT_EQ(&net->block(*net->find(kind + std::to_string(k))), &net->block(first)) << kind;
    for (const Gate& other : gates) {
      if (&other != &g) {
        EXPECT_NE(&net->block(*net->find(std::string(other.kind) + "0")), &net->block(first));
      }
    }
    for (unsigned bits = 0; bits < 8; ++bits) {
      State s = net->first_state();
      const unsigned a = bits & 1, bb = (bits >> 1) & 1, c = bits >> 2;
      s[net->find("a")->index()] = a;
      s[net->find("b")->index()] = bb;
      s[net->find("c")->index()] = c;
      for (int k = 0; k < 4; ++k) {
        const VarId v = *net->find(kind + std::to_string(k));
        EXPECT_EQ(net->eval(v, s, scratch), g.f(a, bb, c)) << kind << k << " bits " << bits;
        EXPECT_EQ(net->block_kind(v), kind);
      }
      EXPECT_EQ(net->eval(*net->find("not0"), s, scratch), 1 ^ a);
      EXPECT_EQ(net->eval(*net->find("not1"), s, scratch), 1 ^ bb);
    }
  }
  EXPECT_EQ(&net->block(*net->find("not0")), &net->block(*net->find("not1")));
  EXPECT_EQ(net->block_kind(*net->find("a")), "");
}

TEST(NetworkStorage, LocationsKeepTheirFiles) {
  NetworkBuilder b;
  b.add_input("a", b.bit_domain(), {"one.mvl", 1, 7});
  b.add_input("b", b.bit_domain(), {"two.mvl", 2, 3});
  b.add_node("x", b.bit_domain(), eq("and", {"a", "b"}), {"two.mvl", 5, 1});
  b.add_node("y", b.bit_domain(), eq("not", {"x"}), {"one.mvl", 9, 4});
  b.add_node("z", b.bit_domain(), eq("not", {"y"}), {});
  Diagnostics diags;
  auto net = b.build(diags);
  ASSERT_TRUE(net) << diags.to_string();
  EXPECT_EQ(net->loc(*net->find("a")).to_string(), "one.mvl:1:7");
  EXPECT_EQ(net->loc(*net->find("b")).to_string(), "two.mvl:2:3");
  EXPECT_EQ(net->loc(*net->find("x")).to_string(), "two.mvl:5:1");
  EXPECT_EQ(net->loc(*net->find("y")).to_string(), "one.mvl:9:4");
  EXPECT_EQ(net->loc(*net->find("z")).to_string(), "");
}

TEST(NetworkStorage, InitialValuesByRegister) {
  const std::string text =
      "INPUT(a)\nq1 = DFF(a)\nx = NOT(q1)\nq2 = DFF(x)\nq3 = DFF(q2)\nOUTPUT(q3)\n";
  Diagnostics diags;
  auto net = read_bench(text, "t.bench", diags);
  ASSERT_TRUE(net) << diags.to_string();
  ASSERT_EQ(net->registers().size(), 3u);
  for (VarId r : net->registers()) {
    EXPECT_EQ(net->initial_value(r), 0u);
    EXPECT_TRUE(net->initial_given(r));
  }
  // Not registers: nothing given.
  EXPECT_FALSE(net->initial_given(*net->find("a")));
  EXPECT_FALSE(net->initial_given(*net->find("x")));
  EXPECT_EQ(net->initial_value(*net->find("x")), 0u);
  EXPECT_EQ(net->loc(*net->find("q2")).to_string(), "t.bench:4:1");
}

// What a network is, by name: per variable its kind, block kind, argument names in order, the
// names of its readers and its location, so that networks whose ids differ compare.
std::map<std::string, std::string> by_name(const Network& net) {
  std::map<std::string, std::string> shape;
  for (std::size_t i = 0; i < net.var_count(); ++i) {
    const VarId v(static_cast<std::uint32_t>(i));
    std::string s = std::to_string(static_cast<int>(net.kind(v))) + " " + net.block_kind(v) + "(";
    if (!net.is_input(v))
      for (VarId a : net.args(v)) s.append(net.name(a)).append(",");
    std::set<std::string> readers;
    for (VarId r : net.fanout(v)) readers.emplace(net.name(r));
    s += ") read by";
    for (const auto& r : readers) s += " " + r;
    shape[std::string(net.name(v))] = s;
  }
  return shape;
}

// Line (1-based) of the definition of every net in a .bench text; inputs as INPUT(name).
std::map<std::string, std::uint32_t> definition_lines(const std::string& text) {
  std::map<std::string, std::uint32_t> lines;
  std::istringstream in(text);
  std::string line;
  for (std::uint32_t n = 1; std::getline(in, line); ++n) {
    if (line.rfind("INPUT(", 0) == 0)
      lines[line.substr(6, line.find(')') - 6)] = n;
    else if (auto eq = line.find(" = "); eq != std::string::npos)
      lines[line.substr(0, eq)] = n;
  }
  return lines;
}

// Backward references (resolved against the names added before them, the gate just before
// included, which is indexed only with the next one), forward references (resolved by build()), a
// self loop and a loop of two: the file in order, reversed and interleaved gives the same network
// by name, and every variable is at the line and column where it is defined.
TEST(NetworkStorage, ArgumentsResolveTheSameInAnyOrder) {
  const std::vector<std::string> gates = {
      "g1 = NAND(a, b)", "g2 = NOT(g1)",        "g3 = AND(g2, g1, a)", "s = OR(s, g3)",
      "p = NOT(q)",      "q = NAND(p, g2)",     "g4 = XOR(g3, g3)",    "g5 = NOR(g4, later)",
      "later = BUF(g2)", "g6 = XNOR(g5, g5, b)"};
  auto text_of = [&](const std::vector<std::size_t>& order) {
    std::string text = "INPUT(a)\nINPUT(b)\n";
    for (std::size_t i : order) text += gates[i] + "\n";
    return text + "OUTPUT(g6)\n";
  };
  std::vector<std::size_t> in_order(gates.size()), reversed, interleaved;
  for (std::size_t i = 0; i < gates.size(); ++i) in_order[i] = i;
  reversed.assign(in_order.rbegin(), in_order.rend());
  for (std::size_t i = 0; i < gates.size(); i += 2) interleaved.push_back(i);
  for (std::size_t i = gates.size() - 1; i < gates.size(); i -= 2) interleaved.push_back(i);

  std::map<std::string, std::string> first;
  for (const auto* order : {&in_order, &reversed, &interleaved}) {
    const std::string text = text_of(*order);
    Diagnostics diags;
    auto net = read_bench(text, "t.bench", diags);
    ASSERT_TRUE(net) << diags.to_string() << text;
    const auto shape = by_name(*net);
    if (first.empty()) first = shape;
    EXPECT_EQ(shape, first) << text;
    for (const auto& [name, line] : definition_lines(text)) {
      const SourceLoc loc = net->loc(*net->find(name));
      EXPECT_EQ(loc.to_string(),
                "t.bench:" + std::to_string(line) + ":" + (name == "a" || name == "b" ? "7" : "1"))
          << name << "\n"
          << text;
    }
  }
  EXPECT_EQ(first.at("g3"), "1 and(g2,g1,a,) read by g4 s");
  EXPECT_EQ(first.at("s"), "1 or(s,g3,) read by s");
  EXPECT_EQ(first.at("p"), "1 not(q,) read by q");
  EXPECT_EQ(first.at("g4"), "1 xor(g3,g3,) read by g5");
  EXPECT_EQ(first.at("g2"), "1 not(g1,) read by g3 later q");
  EXPECT_EQ(first.at("a"), "0 () read by g1 g3");
}

// Arguments never defined are reported at their own line and column, in order, between
// arguments that name what was defined before them and one resolved by build().
TEST(NetworkStorage, UndefinedArgumentsKeepTheirLocations) {
  const std::string text =
      "INPUT(a)\n"
      "x = AND(a, later, nowhere, a)\n"
      "later = NOT(a)\n"
      "y = OR(x,   gone)\n"
      "  z = NAND(nowhere, y)\n";
  Diagnostics diags;
  EXPECT_FALSE(read_bench(text, "t.bench", diags));
  EXPECT_EQ(diags.to_string(),
            "t.bench:2:19: error[E004]: 'nowhere' is used by 'x' but never defined\n"
            "t.bench:4:13: error[E004]: 'gone' is used by 'y' but never defined\n"
            "t.bench:5:12: error[E004]: 'nowhere' is used by 'z' but never defined\n");
}

// More arguments than the builder looks ahead over (NetworkBuilder::kLookahead), so that most
// are resolved while names are still being added: backward, to the gate being added (indexed only
// with the next one), forward within and past the look-ahead (resolved by build()), and to
// itself, each to the variable it names; names never defined reported in order, each at its own
// line and column.
TEST(NetworkStorage, ArgumentsResolvedAheadNameTheirVariables) {
  const int gates = 300;
  auto v = [&](int i) { return i < 0 || i >= gates ? std::string("a") : "v" + std::to_string(i); };
  std::string text = "INPUT(a)\n";
  for (int i = 0; i < gates; ++i)
    text += v(i) + " = AND(" + v(i - 1) + ", " + v(i + 1) + ", " + v(i + 40) + ", " + v(i) + ", " +
            v(i + 3) + ")\n";
  Diagnostics diags;
  auto net = read_bench(text, "t.bench", diags);
  ASSERT_TRUE(net) << diags.to_string();
  for (int i = 0; i < gates; ++i) {
    const auto id = net->find(v(i));
    ASSERT_TRUE(id) << i;
    std::vector<std::string> names;
    for (VarId arg : net->args(*id)) names.emplace_back(net->name(arg));
    EXPECT_EQ(names, (std::vector<std::string>{v(i - 1), v(i + 1), v(i + 40), v(i), v(i + 3)}))
        << i;
  }

  std::string wrong = "INPUT(a)\n";
  std::string expected;
  for (int i = 0; i < gates; ++i) {
    const std::string head = v(i) + " = AND(" + v(i - 1) + ", ";
    if (i % 13 == 0) {
      wrong += head + "none" + std::to_string(i) + ", " + v(i + 2) + ")\n";
      expected += "t.bench:" + std::to_string(i + 2) + ":" + std::to_string(head.size() + 1) +
                  ": error[E004]: 'none" + std::to_string(i) + "' is used by '" + v(i) +
                  "' but never defined\n";
    } else {
      wrong += head + v(i + 2) + ")\n";
    }
  }
  Diagnostics errors;
  EXPECT_FALSE(read_bench(wrong, "t.bench", errors));
  EXPECT_EQ(errors.to_string(), expected);
}

// Columns past what 16 bits hold are kept aside and read back exactly, by the network too.
TEST(NetworkStorage, SourcePositionsKeepWideColumns) {
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> at{
      {1, 1}, {2, 65534}, {3, 65535}, {4, 70000}, {5, 7}, {6, UINT32_MAX}, {UINT32_MAX, 65536}};
  SourcePositions positions;
  for (const auto& [line, column] : at) positions.push_back(line, column);
  ASSERT_EQ(positions.size(), at.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    EXPECT_EQ(positions.line(i), at[i].first) << i;
    EXPECT_EQ(positions.column(i), at[i].second) << i;
  }
  const std::string text =
      "INPUT(a)\n" + std::string(70000, ' ') + "x = NOT(a)\n   y = NOT(x)\nOUTPUT(y)\n";
  Diagnostics diags;
  auto net = read_bench(text, "t.bench", diags);
  ASSERT_TRUE(net) << diags.to_string();
  EXPECT_EQ(net->loc(*net->find("x")).to_string(), "t.bench:2:70001");
  EXPECT_EQ(net->loc(*net->find("y")).to_string(), "t.bench:3:4");
}

using test::strict_bus;

// A node defined twice becomes the resolution of drivers bus#1 and bus#2: the readers added
// before the first definition (resolved by build()), between the two (resolved to the first
// driver when looked up) and after it all read the resolution.
TEST(NetworkStorage, ReadersOfANodeWithTwoDriversReadItsResolution) {
  NetworkBuilder b;
  Diagnostics diags;
  const DomainId bus = b.add_domain(strict_bus(), {}, diags);
  for (const char* in : {"a", "en1", "en2"}) b.add_input(in, b.bit_domain(), {});
  auto reader = [&](const char* name) {
    EquationSpec e;
    e.kind = "table";
    e.args = {{"bus", {}}};
    e.rows = {{{"0", "0"}, {}}, {{"1", "1"}, {}}, {{"Z", "0"}, {}}};
    b.add_node(name, b.bit_domain(), std::move(e), {});
  };
  auto driver = [&](const char* en, std::uint32_t line) {
    EquationSpec e;
    e.kind = "table";
    e.args = {{"a", {}}, {en, {}}};
    e.rows = {{{"-", "0", "Z"}, {}}, {{"0", "1", "0"}, {}}, {{"1", "1", "1"}, {}}};
    b.add_node("bus", bus, std::move(e), {"t.mvl", line, 1});
  };
  reader("before");
  driver("en1", 5);
  reader("between");
  driver("en2", 6);
  reader("after");
  auto net = b.build(diags);
  ASSERT_TRUE(net) << diags.to_string();
  const VarId resolved = *net->find("bus"), d1 = *net->find("bus#1"), d2 = *net->find("bus#2");
  EXPECT_EQ(net->block_kind(resolved), "resolve");
  EXPECT_EQ(std::vector<VarId>(net->args(resolved).begin(), net->args(resolved).end()),
            (std::vector<VarId>{d1, d2}));
  EXPECT_EQ(net->loc(resolved).to_string(), "t.mvl:5:1");
  for (const char* r : {"before", "between", "after"}) {
    auto args = net->args(*net->find(r));
    ASSERT_EQ(args.size(), 1u) << r;
    EXPECT_EQ(args[0], resolved) << r;
  }
  EXPECT_EQ(net->fanout(d1).size(), 1u);
  EXPECT_EQ(net->fanout(resolved).size(), 3u);
  // The resolution is what the readers see: en1 drives a = 1, en2 is off (Z).
  State s = net->first_state();
  s[net->find("a")->index()] = 1;
  s[net->find("en1")->index()] = 1;
  std::vector<Value> scratch(net->max_arity());
  s[d1.index()] = net->eval(d1, s, scratch);
  s[d2.index()] = net->eval(d2, s, scratch);
  s[resolved.index()] = net->eval(resolved, s, scratch);
  EXPECT_EQ(net->format(resolved, s[resolved.index()]), "1");
  EXPECT_EQ(net->eval(*net->find("between"), s, scratch), 1u);
}

// Without reserve() the index grows as names come; reserve() after some names, smaller or larger
// than what comes, keeps them: every name is found, every argument resolved.
TEST(NetworkStorage, NameIndexGrowsAsNamesCome) {
  for (std::size_t reserve_at : {std::size_t{0}, std::size_t{10}, std::size_t{3000}}) {
    NetworkBuilder b;
    const std::size_t count = 5000;
    for (std::size_t i = 0; i < count; ++i) {
      if (reserve_at != 0 && i == reserve_at) b.reserve(reserve_at == 10 ? 100 : 6000, 0, 0);
      if (i < 2) {
        b.add_input("v" + std::to_string(i), b.bit_domain(), {});
        continue;
      }
      b.add_node("v" + std::to_string(i), b.bit_domain(),
                 eq("and", {"v" + std::to_string(i - 1), "v" + std::to_string(i / 2)}), {});
    }
    Diagnostics diags;
    auto net = b.build(diags);
    ASSERT_TRUE(net) << diags.to_string();
    for (std::size_t i = 0; i < count; ++i) {
      const auto v = net->find("v" + std::to_string(i));
      ASSERT_TRUE(v) << i;
      EXPECT_EQ(v->index(), i);
      if (i >= 2) {
        EXPECT_EQ(net->name(net->args(*v)[0]), "v" + std::to_string(i - 1));
        EXPECT_EQ(net->name(net->args(*v)[1]), "v" + std::to_string(i / 2));
      }
    }
    EXPECT_FALSE(net->find("v5000"));
  }
}

}  // namespace
}  // namespace mvl
