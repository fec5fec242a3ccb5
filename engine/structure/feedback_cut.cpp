// Minimum-product feedback cut (a minimum-weight directed feedback vertex set, spec "Structure"):
// a vertex set whose outgoing edges, removed, leave the digraph acyclic, with the product of the
// vertices' sizes as small as possible.
//
// Cycles never cross strongly connected components, so the digraph is split by
// boost::strong_components and every component holding a cycle (several vertices or a self-loop)
// is cut on its own; the minimum product is the product of the components' minima.
//   - A component of at most min(options.exact_max_component, 64) vertices is solved exactly by
//     branch and bound over 64-bit vertex sets (cut_exact.cpp), started from the greedy cut. It
//     stays exact unless it needs more than options.exact_budget search nodes; then the best cut
//     found so far is kept and the result is marked not exact.
//   - A larger component is cut by the greedy heuristic (cut_greedy.cpp): reductions (self-loop =>
//     cut, no in- or out-edge left => drop), then cut the vertex maximizing
//     indeg * outdeg / log2(size) (ties: smaller vertex number), repeated; finally cut vertices,
//     largest size first, are released while the graph stays acyclic (cut_release.cpp; that check
//     has visit limits, so on components of many thousands of vertices some redundant vertices may
//     stay cut). Always a valid cut; marked not exact.
//   The exact search is also started from the greedy cut and replaces it only by a strictly
//   smaller product, so ties between optimal cuts are settled by the greedy order.
// Products are compared as exact integers with saturation at UINT64_MAX (a size of 0 means 2^64
// and counts as saturated); `saturated` says the final product did not fit in 64 bits.
// Edges naming a vertex >= vertex_count are ignored; is_feedback_cut() rejects such cut vertices.
#include "engine/structure/feedback_cut.hpp"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>

#include "engine/csr.hpp"
#include "engine/structure/component_cut.hpp"

namespace mvl {
namespace {

using BoostGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;

// The strongly connected components of g that hold a cycle, as local graphs, with the global
// number of each local vertex.
struct Components {
  std::vector<detail::ComponentGraph> graphs;
  std::vector<std::vector<std::uint32_t>> members;  // sorted
};

Components cyclic_components(const Digraph& g, const std::vector<std::uint64_t>& sizes) {
  const std::uint32_t n = g.vertex_count;
  BoostGraph bg(n);
  std::vector<std::uint8_t> self_loop(n, 0);
  for (auto [a, b] : g.edges) {
    if (a >= n || b >= n) continue;
    if (a == b) self_loop[a] = 1;
    boost::add_edge(a, b, bg);
  }
  std::vector<std::uint32_t> comp(n);
  const std::uint32_t count = n == 0 ? 0 : boost::strong_components(bg, comp.data());
  std::vector<std::vector<std::uint32_t>> members(count);
  for (std::uint32_t v = 0; v < n; ++v) members[comp[v]].push_back(v);

  Components result;
  std::vector<std::uint32_t> index(count, UINT32_MAX), local(n, 0);
  for (std::uint32_t c = 0; c < count; ++c) {
    auto& m = members[c];
    if (m.size() == 1 && !self_loop[m.front()]) continue;
    index[c] = static_cast<std::uint32_t>(result.graphs.size());
    detail::ComponentGraph cg;
    cg.n = static_cast<std::uint32_t>(m.size());
    cg.out.resize(cg.n);
    cg.in.resize(cg.n);
    for (std::uint32_t i = 0; i < cg.n; ++i) {
      local[m[i]] = i;
      cg.self_loop.push_back(self_loop[m[i]]);
      cg.size.push_back(detail::search_size(sizes[m[i]]));
    }
    result.graphs.push_back(std::move(cg));
    result.members.push_back(std::move(m));
  }
  // Only the edges inside a component lie on its cycles.
  for (auto [a, b] : g.edges) {
    if (a >= n || b >= n || a == b || comp[a] != comp[b] || index[comp[a]] == UINT32_MAX) continue;
    auto& cg = result.graphs[index[comp[a]]];
    cg.out[local[a]].push_back(local[b]);
    cg.in[local[b]].push_back(local[a]);
  }
  for (auto& cg : result.graphs) {
    for (auto* lists : {&cg.out, &cg.in}) {
      for (auto& l : *lists) {
        std::sort(l.begin(), l.end());
        l.erase(std::unique(l.begin(), l.end()), l.end());
      }
    }
  }
  return result;
}

}  // namespace

CutResult minimum_feedback_cut(const Digraph& g, const std::vector<std::uint64_t>& sizes,
                               const CutOptions& options) {
  CutResult result;
  const Components comps = cyclic_components(g, sizes);
  const std::uint32_t exact_limit = std::min<std::uint32_t>(options.exact_max_component, 64);
  for (std::size_t c = 0; c < comps.graphs.size(); ++c) {
    const detail::ComponentGraph& cg = comps.graphs[c];
    detail::ComponentCut cut = detail::greedy_component_cut(cg);
    if (cg.n <= exact_limit) cut = detail::exact_component_cut(cg, cut, options.exact_budget);
    result.exact = result.exact && cut.exact;
    for (std::uint32_t v : cut.vertices) result.vertices.push_back(comps.members[c][v]);
  }
  std::sort(result.vertices.begin(), result.vertices.end());
  for (std::uint32_t v : result.vertices) {
    std::uint64_t p = 0;
    if (sizes[v] == 0 || __builtin_mul_overflow(result.product, sizes[v], &p)) {
      result.saturated = true;
      result.product = detail::kSaturated;
    } else if (!result.saturated) {
      result.product = p;
    }
  }
  return result;
}

bool is_feedback_cut(const Digraph& g, const std::vector<std::uint32_t>& cut) {
  std::vector<std::uint8_t> in_cut(g.vertex_count, 0);
  for (std::uint32_t v : cut) {
    if (v >= g.vertex_count) return false;
    in_cut[v] = 1;
  }
  // Kahn's algorithm over the edges that survive the cut: acyclic iff every vertex gets ordered.
  std::vector<std::uint32_t> indeg(g.vertex_count, 0), begin, targets;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> kept;
  for (auto [a, b] : g.edges) {
    if (a >= g.vertex_count || b >= g.vertex_count || in_cut[a]) continue;
    kept.emplace_back(a, b);
    ++indeg[b];
  }
  build_csr(
      g.vertex_count, kept, [](const auto& e) { return e.first; },
      [](const auto& e) { return e.second; }, begin, targets);
  std::vector<std::uint32_t> ready;
  for (std::uint32_t v = 0; v < g.vertex_count; ++v) {
    if (indeg[v] == 0) ready.push_back(v);
  }
  std::uint32_t ordered = 0;
  while (!ready.empty()) {
    const std::uint32_t v = ready.back();
    ready.pop_back();
    ++ordered;
    for (std::uint32_t i = begin[v]; i < begin[v + 1]; ++i) {
      if (--indeg[targets[i]] == 0) ready.push_back(targets[i]);
    }
  }
  return ordered == g.vertex_count;
}

}  // namespace mvl
