// The oscillation report: the shortest cycle of the structural graph G' through the oscillating
// nodes (exact cases, and random networks against an independent Floyd-Warshall computation of
// the shortest cycle through each vertex, with the rule "inside the oscillating nodes first"), and
// the repeating states of a ring of inverters restricted to the nodes still changing.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <set>
#include <vector>

#include "engine/analysis/oscillation_report.hpp"
#include "engine/iterate/iterator.hpp"
#include "support/random_network.hpp"
#include "support/test_paths.hpp"

namespace mvl {
namespace {

std::vector<VarId> vars(const Network& net, std::initializer_list<const char*> names) {
  std::vector<VarId> out;
  for (const char* n : names) out.push_back(*net.find(n));
  return out;
}

// Two cycles through a: a -> b -> c -> a and a -> d -> e -> f -> a; x feeds a and is on none;
// s is a self-loop.
constexpr const char* kTwoRings = R"(input x
node a = and(c, f, x)
node b = not(a)
node c = not(b)
node d = not(a)
node e = not(d)
node f = not(e)
node s = xor(s, x)
)";

TEST(ShortestCycle, ExactCases) {
  Network net = test::parse_or_fail(kTwoRings);
  EXPECT_EQ(shortest_cycle_through(net, vars(net, {"a"})), vars(net, {"a", "b", "c"}));
  EXPECT_EQ(shortest_cycle_through(net, vars(net, {"e"})), vars(net, {"e", "f", "a", "d"}));
  // Nothing inside {d, a} is a cycle: the whole graph; a's cycle is the shorter.
  EXPECT_EQ(shortest_cycle_through(net, vars(net, {"d", "a"})), vars(net, {"a", "b", "c"}));
  // Inside {d, e, f, a} there is the 4-cycle, preferred to the 3-cycle outside.
  EXPECT_EQ(shortest_cycle_through(net, vars(net, {"d", "e", "f", "a"})),
            vars(net, {"d", "e", "f", "a"}));
  EXPECT_EQ(shortest_cycle_through(net, vars(net, {"b", "s"})), vars(net, {"s"}));
  EXPECT_TRUE(shortest_cycle_through(net, vars(net, {"x"})).empty());
  EXPECT_TRUE(shortest_cycle_through(net, {}).empty());
  EXPECT_TRUE(shortest_cycle_through(net, vars(net, {"a"}), 0).empty());  // no budget
}

constexpr int kInf = std::numeric_limits<int>::max() / 4;

// Length of the shortest cycle through s using only vertices with allowed[v] (by Floyd-Warshall
// over the argument lists of the nodes), or kInf.
std::vector<int> cycle_lengths(const Network& net, const std::vector<bool>& allowed) {
  const std::size_t n = net.var_count();
  std::vector<std::vector<int>> dist(n, std::vector<int>(n, kInf));
  std::vector<std::vector<bool>> edge(n, std::vector<bool>(n, false));
  for (VarId b : net.nodes())
    for (VarId a : net.args(b))
      if (net.is_node(a) && allowed[a.index()] && allowed[b.index()]) {
        edge[a.index()][b.index()] = true;
        dist[a.index()][b.index()] = 1;
      }
  for (std::size_t i = 0; i < n; ++i) dist[i][i] = std::min(dist[i][i], 0);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        dist[i][j] = std::min(dist[i][j], dist[i][k] + dist[k][j]);
  std::vector<int> len(n, kInf);
  for (std::size_t s = 0; s < n; ++s)
    for (std::size_t u = 0; u < n; ++u)
      if (edge[u][s] && dist[s][u] < kInf) len[s] = std::min(len[s], dist[s][u] + 1);
  return len;
}

TEST(ShortestCycle, RandomNetworksAgainstFloydWarshall) {
  std::mt19937_64 rng(20261212);
  test::RandomNetworkOptions options;
  options.min_nodes = 3;
  options.max_nodes = 12;
  int inside_cases = 0, outside_cases = 0, empty_cases = 0;
  for (int round = 0; round < 400; ++round) {
    Network net = test::random_network(rng, options);
    // A random subset of the nodes in a random order.
    std::vector<VarId> through;
    for (VarId v : net.nodes())
      if (rng() % 2) through.push_back(v);
    std::shuffle(through.begin(), through.end(), rng);
    std::vector<bool> in_set(net.var_count(), false), all(net.var_count(), true);
    for (VarId v : through) in_set[v.index()] = true;
    const auto inside = cycle_lengths(net, in_set);
    const auto anywhere = cycle_lengths(net, all);
    auto best_of = [&](const std::vector<int>& len) {
      int best = kInf;
      for (VarId v : through) best = std::min(best, len[v.index()]);
      return best;
    };
    const bool use_inside = best_of(inside) < kInf;
    const auto& len = use_inside ? inside : anywhere;
    const int best = best_of(len);
    const auto cycle = shortest_cycle_through(net, through);
    if (best == kInf) {
      EXPECT_TRUE(cycle.empty()) << round;
      ++empty_cases;
      continue;
    }
    (use_inside ? inside_cases : outside_cases)++;
    ASSERT_EQ(static_cast<int>(cycle.size()), best) << round;
    // v0 is the first vertex of `through` with a shortest cycle.
    VarId first;
    for (VarId v : through)
      if (len[v.index()] == best) {
        first = v;
        break;
      }
    EXPECT_EQ(cycle.front(), first) << round;
    // A real cycle: distinct nodes, every edge an argument, inside the set when it can be.
    EXPECT_EQ(std::set<VarId>(cycle.begin(), cycle.end()).size(), cycle.size()) << round;
    for (std::size_t i = 0; i < cycle.size(); ++i) {
      const VarId from = cycle[i], to = cycle[(i + 1) % cycle.size()];
      const auto args = net.args(to);
      EXPECT_NE(std::find(args.begin(), args.end(), from), args.end()) << round;
      if (use_inside) {
        EXPECT_TRUE(in_set[from.index()]) << round;
      }
    }
  }
  // The three cases all occurred.
  EXPECT_GT(inside_cases, 20);
  EXPECT_GT(outside_cases, 5);
  EXPECT_GT(empty_cases, 5);
}

TEST(OscillationReport, RingOfThreeInverters) {
  // A gated ring and y reading it: y oscillates too, but lies on no cycle.
  Network net = test::parse_or_fail(R"(input en, e
node a = nand(en, c)
node b = not(a)
node c = not(b)
node y = and(a, e)
)");
  State start = net.first_state();
  start[net.find("en")->index()] = 1;
  start[net.find("e")->index()] = 1;
  IterationOptions options;
  options.change_limit = 10;
  IterationResult r = Iterator(net, Trace::event(net), options).run(start);
  ASSERT_EQ(r.status, IterationStatus::oscillation);
  OscillationReport report = make_oscillation_report(net, r, options);
  EXPECT_EQ(report.limit, 10u);
  EXPECT_EQ(report.max_cycle, 64u);
  EXPECT_EQ(report.oscillating, vars(net, {"a", "b", "c", "y"}));
  EXPECT_EQ(report.structural_cycle, vars(net, {"a", "b", "c"}));
  // Simple iteration from 0 0 0 0 alternates between a b c y = 1 1 1 0 and 0 0 0 1.
  ASSERT_EQ(report.states.size(), 2u);
  std::set<std::vector<Value>> states(report.states.begin(), report.states.end());
  EXPECT_EQ(states, (std::set<std::vector<Value>>{{1, 1, 1, 0}, {0, 0, 0, 1}}));
  ASSERT_EQ(r.cycle.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t k = 0; k < 4; ++k)
      EXPECT_EQ(report.states[i][k], r.cycle[i][report.oscillating[k].index()]);
}

}  // namespace
}  // namespace mvl
