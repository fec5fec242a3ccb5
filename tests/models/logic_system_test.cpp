// The logic-system registry: the domain library lists exactly the registered value systems, each
// domain maps to its system by identity and by name, the registry's tables are those the gates
// compute, and the E007 messages for gates whose domains are neither binary nor of one system.
#include "models/logic/logic_system.hpp"

#include <gtest/gtest.h>

#include "engine/domain_library.hpp"
#include "value_system_testing.hpp"

namespace mvl {
namespace {

using logic::LogicSystem;
using logic::LogicSystems;
using test::build_node;

TEST(LogicSystems, DomainLibraryListsExactlyTheValueSystems) {
  std::vector<std::string> names;
  for (const DomainEntry* e : DomainLibrary::builtin().entries()) {
    names.push_back(e->domain->name());
    EXPECT_FALSE(e->summary.empty()) << e->domain->name();
    // Every built-in domain but the numeric ones of models/control is a domain of a logic
    // system, and that very object is registered.
    const bool numeric = e->domain->name() == "real" || e->domain->name() == "qstatus";
    EXPECT_EQ(LogicSystems::builtin().find(e->domain.get()) != nullptr, !numeric)
        << e->domain->name();
  }
  EXPECT_EQ(names,
            (std::vector<std::string>{"kleene3", "qstatus", "real", "std_logic", "std_ulogic",
                                      "tri", "tri0", "tri1", "verilog4", "wand", "wor"}));
}

TEST(LogicSystems, SystemsAndTheirDomains) {
  const LogicSystems& reg = LogicSystems::builtin();
  std::vector<std::string> systems;
  for (const LogicSystem* s : reg.systems()) systems.push_back(s->name());
  EXPECT_EQ(systems, (std::vector<std::string>{"kleene3", "std_logic", "verilog4"}));
  EXPECT_EQ(reg.describe(),
            "kleene3 (kleene3), std_logic (std_logic, std_ulogic), verilog4 (verilog4, tri, tri0, "
            "tri1, wand, wor)");
  const LogicSystem* v = reg.find("verilog4");
  ASSERT_NE(v, nullptr);
  for (const char* net : {"tri", "wand", "wor", "tri0", "tri1"}) EXPECT_EQ(reg.find(net), v);
  EXPECT_EQ(reg.find("std_ulogic"), reg.find("std_logic"));
  EXPECT_NE(reg.find("std_logic"), v);
  EXPECT_EQ(reg.find("bit"), nullptr);
  // By identity: a domain with the same name and values is not the registered one.
  auto lookalike = make_numbered_domain("verilog4", 4);
  EXPECT_EQ(reg.find(lookalike.get()), nullptr);
  EXPECT_EQ(reg.find(DomainLibrary::builtin().find("wor").get()), v);
}

TEST(LogicSystems, RegistryTablesAreWhatTheGatesCompute) {
  const std::pair<const char*, logic::LogicOp> ops[] = {
      {"and", logic::LogicOp::and_}, {"or", logic::LogicOp::or_}, {"xor", logic::LogicOp::xor_}};
  for (const LogicSystem* s : LogicSystems::builtin().systems()) {
    const std::uint32_t k = s->size();
    ASSERT_EQ(s->not_table().size(), k);
    for (const auto& [kind, op] : ops) {
      auto g = build_node(kind, {s->name(), s->name()}, s->name());
      ASSERT_TRUE(g.net) << g.diags.to_string();
      const auto t = s->table(op);
      ASSERT_EQ(t.size(), std::size_t{k} * k);
      for (Value a = 0; a < k; ++a)
        for (Value b = 0; b < k; ++b) EXPECT_EQ(g.eval({a, b}), t[a * k + b]) << s->name();
      // The identity is one: op(identity, x) = x for the values the gate can output.
      for (Value x = 0; x < k; ++x) {
        const Value once = t[s->identity(op) * k + x];
        EXPECT_EQ(t[s->identity(op) * k + once], once) << s->name() << " " << kind;
      }
    }
    auto inv = build_node("not", {s->name()}, s->name());
    ASSERT_TRUE(inv.net);
    for (Value a = 0; a < k; ++a) EXPECT_EQ(inv.eval({a}), s->not_table()[a]);
  }
}

constexpr const char* kNeeds =
    "needs 2-valued domains or the domains of one logic system (kleene3 (kleene3), std_logic "
    "(std_logic, std_ulogic), verilog4 (verilog4, tri, tri0, tri1, wand, wor))";

TEST(LogicSystems, GateDomainErrors) {
  // No logic system involved: measured against 2 values, as before.
  EXPECT_EQ(build_node("and", {"bit", "k3"}, "bit").diags.to_string(),
            std::string("t.mvl:1:7: error[E007]: 'and' ") + kNeeds +
                ", but argument 2 of 'y' has domain 'k3' with 3 values\n");
  // Mixing two systems: measured against the output's system.
  EXPECT_EQ(build_node("and", {"verilog4", "std_logic"}, "verilog4").diags.to_string(),
            std::string("t.mvl:1:7: error[E007]: 'and' ") + kNeeds +
                ", but argument 2 of 'y' has domain 'std_logic' and node 'y' has domain "
                "'verilog4' of logic system 'verilog4'\n");
  // A binary argument is not a Verilog one.
  EXPECT_EQ(build_node("or", {"bit", "tri"}, "wand").diags.to_string(),
            std::string("t.mvl:1:7: error[E007]: 'or' ") + kNeeds +
                ", but argument 1 of 'y' has domain 'bit' and node 'y' has domain 'wand' of "
                "logic system 'verilog4'\n");
  // The output outside any system: measured against the first argument's system.
  EXPECT_EQ(build_node("xnor", {"kleene3", "kleene3"}, "k3").diags.to_string(),
            std::string("t.mvl:1:7: error[E007]: 'xnor' ") + kNeeds +
                ", but node 'y' has domain 'k3' and argument 1 of 'y' has domain 'kleene3' of "
                "logic system 'kleene3'\n");
  // One diagnostic per offending domain.
  EXPECT_EQ(build_node("not", {"std_ulogic"}, "kleene3").diags.items().size(), 1u);
  EXPECT_EQ(build_node("nand", {"bit", "k2", "std_logic"}, "verilog4").diags.items().size(), 3u);
}

TEST(LogicSystems, UserDomainNamedLikeASystemIsNotOne) {
  // A declared domain shadows the built-in one, and the gates then see a plain 4-valued domain.
  NetworkBuilder b;
  Diagnostics diags;
  DomainId d = b.add_domain(make_numbered_domain("verilog4", 4), {"t.mvl", 1, 1}, diags);
  EXPECT_EQ(b.find_domain("verilog4"), d);
  b.add_input("a", d, {});
  b.add_node("y", d, EquationSpec{"and", {}, {{"a", {}}}, {}, {"t.mvl", 2, 7}}, {"t.mvl", 2, 1});
  EXPECT_FALSE(b.build(diags));
  EXPECT_EQ(diags.to_string(), std::string("t.mvl:2:7: error[E007]: 'and' ") + kNeeds +
                                   ", but node 'y' has domain 'verilog4' with 4 values\n"
                                   "t.mvl:2:7: error[E007]: 'and' " +
                                   kNeeds +
                                   ", but argument 1 of 'y' has domain 'verilog4' with 4 values\n");
}

TEST(LogicSystems, TableFromRows) {
  EXPECT_EQ(logic::table_from_rows("01xz", {"0z", "x1"}), (std::vector<std::uint8_t>{0, 3, 2, 1}));
}

}  // namespace
}  // namespace mvl
