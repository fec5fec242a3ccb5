// Ranks of the cut graph (spec "Structure", ranking): every cut vertex v is split into v1, which
// keeps v's incoming edges and carries v's equation, and v2, which keeps its outgoing edges and is
// a source like an input. rank(input) = rank(register) = rank(v2) = 0 and rank(node) = 1 + max over
// its arguments, so a node whose arguments are all inputs or cut vertices (or that has none) has
// rank 1.
//
// A longest-path pass in Kahn order over the edges that survive the cut (arg -> node with arg a
// node outside the cut): a node is ranked once all its surviving arguments are. pending[] counts
// edges, as the fanout lists release them (an argument read twice, twice).
// (boost::topological_sort is not used: it throws on cycles and gives no ranks.)
#include "engine/structure/ranks.hpp"

#include <algorithm>

namespace mvl::detail {

RankTable compute_ranks(const Network& net, const NodeGraph& g,
                        std::span<const std::uint8_t> is_cut) {
  const std::size_t n = net.var_count();
  const auto nodes = net.nodes();
  RankTable t;
  t.ranks.assign(n, 0);
  std::vector<std::uint32_t> pending(nodes.size(), 0);
  for (const auto& [reader, arg] : g.edges)
    if (!is_cut[nodes[arg].index()]) ++pending[reader];
  std::vector<std::uint32_t> ready;
  ready.reserve(nodes.size());
  for (std::uint32_t i = 0; i < nodes.size(); ++i) {
    t.ranks[nodes[i].index()] = 1;
    if (pending[i] == 0) ready.push_back(i);
  }
  for (std::size_t head = 0; head < ready.size(); ++head) {
    const std::uint32_t u = ready[head];
    if (is_cut[nodes[u].index()]) continue;  // its readers see its v2 half, of rank 0
    const std::uint32_t next = t.ranks[nodes[u].index()] + 1;
    for (std::uint32_t e = g.out_begin[u]; e < g.out_begin[u + 1]; ++e) {
      std::uint32_t& r = t.ranks[nodes[g.out[e]].index()];
      r = std::max(r, next);
      if (--pending[g.out[e]] == 0) ready.push_back(g.out[e]);
    }
  }
  // ready.size() == nodes.size() here because the cut leaves the graph acyclic.

  std::uint32_t levels = 0;
  for (VarId v : nodes) levels = std::max(levels, t.ranks[v.index()]);
  t.sets.resize(levels);
  for (std::uint32_t i = 0; i < n; ++i)
    if (net.is_node(VarId(i))) t.sets[t.ranks[i] - 1].push_back(VarId(i));
  t.order.reserve(nodes.size());
  for (const auto& set : t.sets) t.order.insert(t.order.end(), set.begin(), set.end());
  return t;
}

}  // namespace mvl::detail
