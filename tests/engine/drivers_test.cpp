// Nodes with several drivers (spec algorithm step 5) and blocks that refuse their arguments
// (step 3): the resolution of the drivers, the conflict a domain cannot resolve, a forbidden
// combination, each stopping the iteration with the node, its block and its arguments.
#include <gtest/gtest.h>

#include "engine/iterate/iterator.hpp"
#include "engine/network_builder.hpp"
#include "engine/simulate/simulator.hpp"
#include "support/strict_bus.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

IterationResult solve(const Network& net, std::vector<std::pair<std::string, Value>> inputs) {
  State s = net.first_state();
  for (auto& [name, v] : inputs) s[net.find(name)->index()] = v;
  return Iterator(net, Trace::event(net)).run(std::move(s));
}

Value value(const Network& net, const IterationResult& r, const std::string& name) {
  return r.state[net.find(name)->index()];
}

using test::strict_bus;

// bus = en1 ? a : Z and bus = en2 ? b : Z, as two truth tables driving one node.
Network two_drivers() {
  NetworkBuilder b;
  Diagnostics diags;
  DomainId bus = b.add_domain(strict_bus(), {}, diags);
  for (const char* in : {"a", "b", "en1", "en2"}) b.add_input(in, b.bit_domain(), {});
  auto driver = [&](const char* data, const char* en, std::uint32_t line) {
    EquationSpec eq;
    eq.kind = "table";
    eq.args = {{data, {}}, {en, {}}};
    eq.rows = {{{"-", "0", "Z"}, {}}, {{"0", "1", "0"}, {}}, {{"1", "1", "1"}, {}}};
    eq.loc = {"bus.mvl", line, 10};
    b.add_node("bus", bus, std::move(eq), {"bus.mvl", line, 6});
  };
  driver("a", "en1", 5);
  driver("b", "en2", 6);
  b.add_output("bus", {});
  auto net = b.build(diags);
  EXPECT_TRUE(net) << diags.to_string();
  return std::move(*net);
}

TEST(Drivers, EachDefinitionBecomesADriverOfTheResolvedNode) {
  Network net = two_drivers();
  ASSERT_TRUE(net.find("bus#1") && net.find("bus#2") && net.find("bus"));
  VarId bus = *net.find("bus");
  EXPECT_EQ(net.block_kind(bus), "resolve");
  EXPECT_TRUE(net.may_fail(bus));
  EXPECT_FALSE(net.may_fail(*net.find("bus#1")));
  ASSERT_EQ(net.args(bus).size(), 2u);
  EXPECT_EQ(net.name(net.args(bus)[0]), "bus#1");
  EXPECT_EQ(net.name(net.args(bus)[1]), "bus#2");
  EXPECT_EQ(net.outputs()[0], bus);
}

TEST(Drivers, ResolvesEveryCombinationWithoutConflict) {
  Network net = two_drivers();
  // (a, b, en1, en2) -> bus; Z = 2.
  struct Case {
    Value a, b, en1, en2, bus;
  };
  const Case cases[] = {{0, 0, 0, 0, 2}, {1, 0, 1, 0, 1}, {0, 1, 0, 1, 1},
                        {1, 1, 1, 1, 1}, {0, 0, 1, 1, 0}, {1, 0, 0, 0, 2}};
  for (const auto& c : cases) {
    auto r = solve(net, {{"a", c.a}, {"b", c.b}, {"en1", c.en1}, {"en2", c.en2}});
    EXPECT_EQ(r.status, IterationStatus::solved);
    EXPECT_EQ(value(net, r, "bus"), c.bus) << c.a << c.b << c.en1 << c.en2;
  }
}

TEST(Drivers, ContentionStopsWithTheNodeAndItsDrivers) {
  Network net = two_drivers();
  auto r = solve(net, {{"a", 0}, {"b", 1}, {"en1", 1}, {"en2", 1}});
  ASSERT_EQ(r.status, IterationStatus::failure);
  EXPECT_EQ(net.name(r.failed), "bus");
  EXPECT_EQ(r.failure, "its drivers conflict and domain 'bus3' cannot resolve them");
  // Nothing of the refused step was committed: the drivers show the conflicting values.
  EXPECT_EQ(value(net, r, "bus#1"), 0u);
  EXPECT_EQ(value(net, r, "bus#2"), 1u);
}

TEST(Drivers, DomainWithoutResolutionKeepsOneDriver) {
  NetworkBuilder b;
  Diagnostics diags;
  b.add_input("a", b.bit_domain(), {});
  EquationSpec eq;
  eq.kind = "not";
  eq.args = {{"a", {}}};
  b.add_node("y", b.bit_domain(), eq, {"t.mvl", 2, 6});
  b.add_node("y", b.bit_domain(), eq, {"t.mvl", 3, 6});
  EXPECT_FALSE(b.build(diags));
  EXPECT_EQ(diags.to_string(),
            "t.mvl:3:6: error[E003]: 'y' is defined twice\n"
            "  note: first defined at t.mvl:2:6\n"
            "  note: domain 'bit' has no resolution, so a node in it has one driver (nodes with "
            "several drivers need a domain such as verilog4 or std_logic)\n");
}

TEST(Drivers, VerilogWireResolvesContentionToX) {
  Network net = test::parse_or_fail(
      "input a, b, e1, e2 : verilog4\n"
      "node w : verilog4 = bufif1(a, e1)\n"
      "node w : verilog4 = bufif1(b, e2)\n"
      "output w\n");
  // Codes of verilog4: 0, 1, x, z.
  EXPECT_EQ(value(net, solve(net, {{"a", 0}, {"b", 1}, {"e1", 1}, {"e2", 1}}), "w"), 2u);
  EXPECT_EQ(value(net, solve(net, {{"a", 0}, {"b", 1}, {"e1", 1}, {"e2", 0}}), "w"), 0u);
  EXPECT_EQ(value(net, solve(net, {{"a", 0}, {"b", 1}, {"e1", 0}, {"e2", 0}}), "w"), 3u);
}

TEST(ForbiddenCombination, SrLatchRefusesSAndRTogether) {
  Network net = test::parse_or_fail("input s, r\nnode q = sr(s, r, q)\noutput q\n");
  Simulator sim(net, Trace::event(net));
  const Value set[] = {1, 0}, hold[] = {0, 0}, reset[] = {0, 1}, both[] = {1, 1};
  EXPECT_EQ(sim.settle(set).state[net.find("q")->index()], 1u);
  sim.clock();
  EXPECT_EQ(sim.settle(hold).state[net.find("q")->index()], 1u);
  sim.clock();
  EXPECT_EQ(sim.settle(reset).state[net.find("q")->index()], 0u);
  sim.clock();
  const IterationResult& r = sim.settle(both);
  ASSERT_EQ(r.status, IterationStatus::failure);
  EXPECT_EQ(net.name(r.failed), "q");
  EXPECT_EQ(r.failure, "S and R are both 1");
  EXPECT_EQ(sim.tact(), 4u);
}

}  // namespace
}  // namespace mvl
