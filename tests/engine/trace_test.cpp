// Traces (spec "Iteration methods"): the periods the factories build, Trace::parse of every form
// of --method with its E022 errors (exact messages), and describe() round trips.
#include "engine/iterate/trace.hpp"

#include <gtest/gtest.h>

#include "engine/structure/structure.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

// Figure 1 of the spec with an extra node nx6 = NOT x6; the inputs come first, so node VarIds
// start at 3.
constexpr const char* kFig1 = R"(
input x9, x10, x11
node x1 = and(x9, x10)
node x2 = not(x1)
node x3 = nand(x4, x11)
node x4 = nand(x1, x3, x5)
node x5 = nand(x4, nx6)
node x6 = or(x2, x5)
node x7 = xnor(x4, x6)
node x8 = xor(x2, x5)
node nx6 = not(x6)
)";

VarId id(const Network& net, const char* name) {
  auto v = net.find(name);
  EXPECT_TRUE(v.has_value()) << name;
  return v.value_or(VarId(0));
}

// The period as names: "{x1,x2}{x3}".
std::string names(const Network& net, const Trace& t) {
  std::string s;
  for (const auto& j : t.period()) {
    s += '{';
    for (std::size_t i = 0; i < j.size(); ++i) s.append(i ? "," : "").append(net.name(j[i]));
    s += '}';
  }
  return s;
}

struct Parsed {
  std::optional<Trace> trace;
  Diagnostics diags;
};

Parsed parse(const Network& net, std::string_view spec, const Structure* s = nullptr) {
  Parsed p;
  p.trace = Trace::parse(spec, net, s, p.diags);
  return p;
}

// The one error of a failed parse, as "E022: message".
std::string only_error(const Parsed& p) {
  EXPECT_FALSE(p.trace.has_value());
  EXPECT_EQ(p.diags.items().size(), 1u) << p.diags.to_string();
  if (p.diags.items().empty()) return "";
  const Diagnostic& d = p.diags.items()[0];
  EXPECT_EQ(d.severity, Severity::error);
  return d.code + ": " + d.message;
}

TEST(Trace, FactoriesBuildTheirPeriods) {
  Network net = test::parse_or_fail(kFig1);
  const std::string all = "{x1,x2,x3,x4,x5,x6,x7,x8,nx6}";
  Trace simple = Trace::simple(net);
  EXPECT_EQ(simple.kind(), TraceKind::simple);
  EXPECT_FALSE(simple.dynamic());
  EXPECT_EQ(names(net, simple), all);
  Trace event = Trace::event(net);
  EXPECT_EQ(event.kind(), TraceKind::event);
  EXPECT_TRUE(event.dynamic());
  EXPECT_EQ(names(net, event), all);
  Trace seidel = Trace::seidel(net);
  EXPECT_EQ(seidel.kind(), TraceKind::seidel);
  EXPECT_EQ(names(net, seidel), "{x1}{x2}{x3}{x4}{x5}{x6}{x7}{x8}{nx6}");
  Trace ordered = Trace::seidel({id(net, "x8"), id(net, "x1")});
  EXPECT_EQ(ordered.kind(), TraceKind::seidel);
  EXPECT_EQ(names(net, ordered), "{x8}{x1}");
  Trace steps = Trace::steps({{id(net, "x3")}, {id(net, "x4"), id(net, "x5")}});
  EXPECT_EQ(steps.kind(), TraceKind::explicit_steps);
  EXPECT_FALSE(steps.dynamic());
  EXPECT_EQ(names(net, steps), "{x3}{x4,x5}");
}

TEST(Trace, ParsesEveryMethod) {
  Network net = test::parse_or_fail("node x1 = xnor(x1, x2)\nnode x2 = nand(x1, x2)\n");
  struct Expect {
    const char* spec;
    TraceKind kind;
    const char* period;
    const char* described;
  };
  for (const Expect& e : {
           Expect{"simple", TraceKind::simple, "{x1,x2}", "simple"},
           Expect{" event ", TraceKind::event, "{x1,x2}", "event"},
           Expect{"seidel", TraceKind::seidel, "{x1}{x2}", "seidel"},
           Expect{"seidel:x2,x1", TraceKind::seidel, "{x2}{x1}", "seidel:x2,x1"},
           Expect{"seidel : x1 , x2", TraceKind::seidel, "{x1}{x2}", "seidel"},
           Expect{"trace:{x1}{x2}", TraceKind::explicit_steps, "{x1}{x2}", "{x1}{x2}"},
           Expect{"{x2,x1}{x1}", TraceKind::explicit_steps, "{x2,x1}{x1}", "{x2,x1}{x1}"},
           Expect{"  trace :  { x1 , x2 }  { x2 }  ", TraceKind::explicit_steps, "{x1,x2}{x2}",
                  "{x1,x2}{x2}"},
       }) {
    SCOPED_TRACE(e.spec);
    Parsed p = parse(net, e.spec);
    ASSERT_TRUE(p.trace.has_value()) << p.diags.to_string();
    EXPECT_TRUE(p.diags.empty());
    EXPECT_EQ(p.trace->kind(), e.kind);
    EXPECT_EQ(names(net, *p.trace), e.period);
    EXPECT_EQ(p.trace->describe(net), e.described);
    // The description parses back to the same trace.
    Parsed again = parse(net, p.trace->describe(net));
    ASSERT_TRUE(again.trace.has_value()) << again.diags.to_string();
    EXPECT_EQ(names(net, *again.trace), e.period);
    EXPECT_EQ(again.trace->kind(), e.kind);
  }
}

TEST(Trace, RankedUsesTheRankSetsOfTheStructure) {
  Network net = test::parse_or_fail(kFig1);
  Structure s = Structure::compute(net);
  Parsed p = parse(net, "ranked", &s);
  ASSERT_TRUE(p.trace.has_value()) << p.diags.to_string();
  EXPECT_EQ(p.trace->kind(), TraceKind::ranked);
  EXPECT_EQ(p.trace->period(), s.rank_sets());
  EXPECT_EQ(p.trace->describe(net), "ranked");
  // x1 has rank 1 and x2 rank 2 whatever the cut: they lie before every cycle.
  EXPECT_EQ(s.rank(id(net, "x1")), 1u);
  EXPECT_EQ(s.rank(id(net, "x2")), 2u);
  ASSERT_GE(s.rank_sets().size(), 2u);
  EXPECT_EQ(s.rank_sets()[0].front(), id(net, "x1"));
  EXPECT_EQ(Trace::ranked(s).period(), s.rank_sets());

  EXPECT_EQ(only_error(parse(net, "ranked")),
            "E022: the ranked trace needs the structure of the network (none was computed)");
}

// The levelized trace: the nodes as its first step, their ranks by VarId; released once an
// Iterator holds them, its memory given back (capacity 0: clearing would keep it), the kind and
// description kept.
TEST(Trace, LevelizedReleasesItsSchedule) {
  Network net = test::parse_or_fail(kFig1);
  Structure s = Structure::compute(net);
  Trace t = Trace::levelized(net, s);
  ASSERT_EQ(t.period().size(), 1u);
  EXPECT_EQ(t.period()[0].size(), net.nodes().size());
  ASSERT_EQ(t.ranks().size(), net.var_count());
  EXPECT_EQ(t.ranks()[id(net, "x2").index()], s.rank(id(net, "x2")));
  EXPECT_EQ(t.ranks()[id(net, "x9").index()], 0u);
  t.release_levelized_schedule();
  EXPECT_EQ(t.period().capacity(), 0u);
  EXPECT_EQ(t.ranks().capacity(), 0u);
  EXPECT_EQ(t.kind(), TraceKind::levelized);
  EXPECT_EQ(t.describe(net), "levelized");
}

TEST(Trace, RejectsNamesThatAreNoNodes) {
  Network net = test::parse_or_fail(kFig1);
  EXPECT_EQ(only_error(parse(net, "{x1,x2,x3,x4,x5,x6,x7,x8,nx6}{q}")),
            "E022: trace names 'q', which is not a variable of the network");
  EXPECT_EQ(only_error(parse(net, "trace:{x1,x2,x3,x4,x5,x6,x7,x8,nx6}{x9}")),
            "E022: trace names 'x9', which is an input: only node equations can be recomputed");
  EXPECT_EQ(only_error(parse(net, "seidel:x1,x2,x3,x4,x5,x6,x7,x8,nx6,x10")),
            "E022: trace names 'x10', which is an input: only node equations can be recomputed");
  // Every bad name is reported, then the parse fails once; coverage is not judged on top.
  Parsed two = parse(net, "{x1,a}{b}");
  EXPECT_FALSE(two.trace.has_value());
  ASSERT_EQ(two.diags.items().size(), 2u);
  EXPECT_EQ(two.diags.items()[0].message,
            "trace names 'a', which is not a variable of the network");
  EXPECT_EQ(two.diags.items()[1].message,
            "trace names 'b', which is not a variable of the network");
  EXPECT_EQ(two.diags.items()[0].notes, std::vector<std::string>{"in trace '{x1,a}{b}'"});
  EXPECT_EQ(two.diags.items()[0].to_string(),
            "error[E022]: trace names 'a', which is not a variable of the network\n"
            "  note: in trace '{x1,a}{b}'");
}

TEST(Trace, StaticTracesMustCoverEveryNode) {
  Network net = test::parse_or_fail(kFig1);
  EXPECT_EQ(only_error(parse(net, "{x1}{x2,x3}{x4,x5,x6,x7}")),
            "E022: trace does not recompute every node; 2 never recomputed: x8, nx6");
  EXPECT_EQ(only_error(parse(net, "seidel:x1,x2,x3,x4,x5,x6,x7,x8")),
            "E022: trace does not recompute every node; 1 never recomputed: nx6");

  // Up to ten uncovered names are listed.
  std::string text;
  for (int i = 1; i <= 13; ++i)
    text += "node y" + std::to_string(i) + " = not(y" + std::to_string(i % 13 + 1) + ")\n";
  Network ring = test::parse_or_fail(text);
  EXPECT_EQ(only_error(parse(ring, "{y2}")),
            "E022: trace does not recompute every node; 12 never recomputed: y1, y3, y4, y5, y6, "
            "y7, y8, y9, y10, y11 and 2 more");
}

TEST(Trace, RejectsMalformedSpecifications) {
  Network net = test::parse_or_fail("node x1 = xnor(x1, x2)\nnode x2 = nand(x1, x2)\n");
  EXPECT_EQ(only_error(parse(net, "jacobi")),
            "E022: unknown iteration method 'jacobi': expected simple, event, seidel, "
            "seidel:ORDER, ranked or trace:{x1,...}{...}");
  EXPECT_EQ(only_error(parse(net, "")),
            "E022: unknown iteration method '': expected simple, event, seidel, seidel:ORDER, "
            "ranked or trace:{x1,...}{...}");
  EXPECT_EQ(only_error(parse(net, "seidel:x1,x2,x1")),
            "E022: seidel order lists 'x1' more than once");
  EXPECT_EQ(only_error(parse(net, "seidel:x1,,x2")), "E022: empty name in trace");
  EXPECT_EQ(only_error(parse(net, "{x1,x1}{x2}")), "E022: trace step lists 'x1' more than once");
  EXPECT_EQ(only_error(parse(net, "{x1}{}{x2}")), "E022: empty step '{}' in trace");
  EXPECT_EQ(only_error(parse(net, "trace:")), "E022: trace has no steps: expected '{name, ...}'");
  EXPECT_EQ(only_error(parse(net, "{x1}x2")),
            "E022: expected '{' at column 5 of the step list, found 'x'");
  EXPECT_EQ(only_error(parse(net, "{x1}{x2")),
            "E022: step opened at column 5 of the step list has no '}'");
  EXPECT_EQ(only_error(parse(net, "{x1{x2}")),
            "E022: step opened at column 1 of the step list has no '}'");
  // A node may occur in several steps of one period.
  Parsed twice = parse(net, "{x1}{x2}{x1}");
  ASSERT_TRUE(twice.trace.has_value()) << twice.diags.to_string();
  EXPECT_EQ(twice.trace->period().size(), 3u);
}

}  // namespace
}  // namespace mvl
