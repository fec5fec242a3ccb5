// REPL commands on the structure and the solutions (spec "Structure", Theorem 2): ranks, cut,
// scc from the network's Structure (computed on first use), and solutions: every solution of
// the system of the current tact, for the inputs and register values the state shows, found
// through the feedback cut.
#include <fmt/format.h>

#include "apps/repl_session.hpp"
#include "engine/analysis/solutions.hpp"

namespace mvl::cli {
namespace {

constexpr std::size_t kNamesShown = 32;  // names listed per line

void cmd_ranks(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  if (!a.words.empty()) return r.fail("usage: ranks");
  const Network& net = s.net();
  const Structure& st = s.structure();
  r.line(fmt::format("ranks: {}", st.rank_count()));
  Json sets = Json::array();
  for (std::size_t l = 0; l < st.rank_sets().size(); ++l) {
    r.line(fmt::format("rank {}: {}", l + 1, short_list(net, st.rank_sets()[l], kNamesShown)));
    sets.push_back(names_json(net, st.rank_sets()[l]));
  }
  r.json()["rank_count"] = st.rank_count();
  r.json()["rank_sets"] = std::move(sets);
}

void cmd_cut(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  if (!a.words.empty()) return r.fail("usage: cut");
  const Network& net = s.net();
  const Structure& st = s.structure();
  r.line(fmt::format("cut: {} (product {}{}, {})", short_list(net, st.cut(), kNamesShown),
                     st.cut_product(), st.cut_product_saturated() ? ", saturated" : "",
                     st.cut_exact() ? "exact" : "heuristic"));
  r.json()["cut"] = names_json(net, st.cut());
  r.json()["cut_product"] = st.cut_product();
  r.json()["cut_method"] = st.cut_exact() ? "exact" : "heuristic";
}

void cmd_scc(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  if (!a.words.empty()) return r.fail("usage: scc");
  const Network& net = s.net();
  const Structure& st = s.structure();
  const auto& comps = st.cyclic_components();
  if (comps.empty()) r.line("no cycles: the network is acyclic within a tact");
  Json list = Json::array();
  for (std::size_t i = 0; i < comps.size(); ++i) {
    r.line(fmt::format("component {}: {}", i + 1, short_list(net, comps[i], kNamesShown)));
    list.push_back(names_json(net, comps[i]));
  }
  r.json()["components"] = std::move(list);
  r.json()["core"] = names_json(net, st.core());
}

void cmd_solutions(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  if (!a.words.empty()) return r.fail("usage: solutions");
  const Network& net = s.net();
  const Structure& st = s.structure();
  const State state = s.view();
  Diagnostics diags;
  auto set = find_solutions(net, st, state, SolutionOptions{}, diags);
  if (!set || diags.has_errors())
    return r.fail(diags.empty() ? "no solutions computed" : diags.items().front().message);
  r.line(fmt::format("count: {}", set->count));
  r.line(fmt::format("cut: {} (product {})", short_list(net, st.cut(), kNamesShown),
                     st.cut_product()));
  // Which solution the simulation is in, if it is in one.
  Json current;
  Json list = Json::array();
  for (std::size_t i = 0; i < set->solutions.size(); ++i) {
    const State& sol = set->solutions[i];
    bool same = true;
    for (VarId v : net.nodes()) same = same && sol[v.index()] == state[v.index()];
    if (same) current = i + 1;
    r.line(fmt::format("solution {}: {}{}", i + 1, join_values(net, net.nodes(), sol),
                       same ? " (the current state)" : ""));
    list.push_back(values_json(net, net.nodes(), sol));
  }
  if (!set->complete_list)
    r.line(fmt::format("listed: the first {} of {}", set->solutions.size(), set->count));
  r.json()["count"] = set->count;
  r.json()["solutions"] = std::move(list);
  r.json()["complete"] = set->complete_list;
  r.json()["current"] = current;
  r.json()["cut"] = names_json(net, st.cut());
  r.json()["assignments"] = set->assignments;
}

const ReplRegistrar ranks_command({"ranks",
                                   {},
                                   "ranks",
                                   "The ranks R_1..R_L of the cut graph",
                                   "",
                                   ReplCompletion::none,
                                   cmd_ranks});
const ReplRegistrar cut_command({"cut",
                                 {},
                                 "cut",
                                 "The feedback cut of the cyclic core, its product, exact or not",
                                 "",
                                 ReplCompletion::none,
                                 cmd_cut});
const ReplRegistrar scc_command({"scc",
                                 {"components"},
                                 "scc",
                                 "The strongly connected components of the cyclic core",
                                 "",
                                 ReplCompletion::none,
                                 cmd_scc});
const ReplRegistrar solutions_command(
    {"solutions",
     {"sol"},
     "solutions",
     "Every solution for the current inputs and register values (Theorem 2)",
     "Inputs and registers as print shows them; the solution the simulation is in is marked\n"
     "'(the current state)'. At most 1000 are listed; the count is exact.",
     ReplCompletion::none,
     cmd_solutions});

}  // namespace
}  // namespace mvl::cli
