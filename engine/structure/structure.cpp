// Structure of a network (spec "Structure"), in order:
//   1. the structural digraph G' over the nodes (node_graph.hpp: edge arg -> node for every
//      argument that is a node, or only those a filter keeps) as a Boost
//      compressed_sparse_row_graph, and its strongly connected components
//      (boost::strong_components);
//   2. the cyclic components (several vertices, or one with a self-loop); the core is their union;
//   3. output acyclic part = the other nodes reachable from the core, input acyclic part = the
//   rest;
//   4. the minimum-product feedback cut of the core (minimum_feedback_cut, sizes = domain sizes);
//   5. the ranks of the cut graph (ranks.cpp).
// The CSR graph is built reversed (node -> its arguments) because the network lists arguments by
// node, so the edges arrive sorted by source; reversing edges keeps every strongly connected
// component.
#include "engine/structure/structure.hpp"

#include <algorithm>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/strong_components.hpp>

#include "engine/structure/ranks.hpp"

namespace mvl {

Structure Structure::compute(const Network& net, const CutOptions& options) {
  return compute_over(net, options, {});
}

Structure Structure::compute_over(const Network& net, const CutOptions& options,
                                  const detail::ArgFilter& keep) {
  using detail::kNoNode;
  using Csr = boost::compressed_sparse_row_graph<boost::directedS>;
  const std::size_t n = net.var_count();
  const auto nodes = net.nodes();
  Structure s;

  // 1. G' (reversed) and its strongly connected components.
  const detail::NodeGraph g = detail::build_node_graph(net, keep);
  std::vector<std::uint32_t> comp(nodes.size(), 0);
  std::uint32_t count = 0;
  if (!nodes.empty()) {
    const Csr csr(boost::edges_are_sorted, g.edges.begin(), g.edges.end(), nodes.size());
    count = static_cast<std::uint32_t>(boost::strong_components(
        csr,
        boost::make_iterator_property_map(comp.begin(), boost::get(boost::vertex_index, csr))));
  }

  // 2. The cyclic components (several vertices, or one with a self-loop) form the core.
  std::vector<std::uint32_t> members(count, 0), cyclic_index(count, kNoNode);
  for (std::uint32_t i = 0; i < nodes.size(); ++i) ++members[comp[i]];
  s.parts_.assign(n, Part::input_acyclic);
  for (std::uint32_t i = 0; i < n; ++i) {
    const VarId v(i);
    if (!net.is_node(v)) {
      s.parts_[i] = net.is_input(v) ? Part::input : Part::state;
      continue;
    }
    const std::uint32_t c = comp[g.dense[i]];
    if (members[c] < 2 && !g.self_loop[i]) continue;
    // Components are numbered by their smallest VarId, as they are met in increasing order.
    if (cyclic_index[c] == kNoNode) {
      cyclic_index[c] = static_cast<std::uint32_t>(s.cyclic_components_.size());
      s.cyclic_components_.emplace_back();
    }
    s.cyclic_components_[cyclic_index[c]].push_back(v);
    s.parts_[i] = Part::core;
    s.core_.push_back(v);
  }

  // 3. Everything the core reaches is the output acyclic part.
  std::vector<std::uint32_t> stack;
  for (VarId v : s.core_) stack.push_back(g.dense[v.index()]);
  while (!stack.empty()) {
    const std::uint32_t u = stack.back();
    stack.pop_back();
    for (std::uint32_t e = g.out_begin[u]; e < g.out_begin[u + 1]; ++e) {
      const VarId w = nodes[g.out[e]];
      if (s.parts_[w.index()] != Part::input_acyclic) continue;
      s.parts_[w.index()] = Part::output_acyclic;
      stack.push_back(g.out[e]);
    }
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    if (s.parts_[i] == Part::input_acyclic) s.input_acyclic_.push_back(VarId(i));
    if (s.parts_[i] == Part::output_acyclic) s.output_acyclic_.push_back(VarId(i));
  }

  // 4. The feedback cut of the core, on the core's own digraph.
  std::vector<std::uint32_t> local(n, kNoNode);
  Digraph core{static_cast<std::uint32_t>(s.core_.size()), {}};
  std::vector<std::uint64_t> sizes;
  for (std::uint32_t i = 0; i < s.core_.size(); ++i) {
    local[s.core_[i].index()] = i;
    sizes.push_back(net.domain(s.core_[i]).size());
  }
  for (const auto& [reader, arg] : g.edges) {
    const std::uint32_t from = local[nodes[arg].index()], to = local[nodes[reader].index()];
    if (from != kNoNode && to != kNoNode) core.edges.emplace_back(from, to);
  }
  const CutResult cut = minimum_feedback_cut(core, sizes, options);
  s.is_cut_.assign(n, 0);
  for (std::uint32_t i : cut.vertices) {
    s.cut_.push_back(s.core_[i]);
    s.is_cut_[s.core_[i].index()] = 1;
  }
  s.cut_product_ = cut.product;
  s.cut_saturated_ = cut.saturated;
  s.cut_exact_ = cut.exact;

  // 5. Ranks of the cut graph.
  detail::RankTable ranks = detail::compute_ranks(net, g, s.is_cut_);
  s.ranks_ = std::move(ranks.ranks);
  s.rank_sets_ = std::move(ranks.sets);
  s.rank_order_ = std::move(ranks.order);
  return s;
}

}  // namespace mvl
