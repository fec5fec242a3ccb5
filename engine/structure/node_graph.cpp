#include "engine/structure/node_graph.hpp"

#include "engine/csr.hpp"

namespace mvl::detail {

NodeGraph build_node_graph(const Network& net, const ArgFilter& keep) {
  const auto nodes = net.nodes();
  NodeGraph g;
  g.dense.assign(net.var_count(), kNoNode);
  for (std::uint32_t i = 0; i < nodes.size(); ++i) g.dense[nodes[i].index()] = i;
  g.self_loop.assign(net.var_count(), 0);
  for (std::uint32_t i = 0; i < nodes.size(); ++i) {
    const auto a = net.args(nodes[i]);
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (g.dense[a[k].index()] == kNoNode) continue;  // an input or a register
      if (keep && !keep(nodes[i], k)) continue;
      if (a[k] == nodes[i]) g.self_loop[a[k].index()] = 1;
      g.edges.emplace_back(i, g.dense[a[k].index()]);
    }
  }
  // Edges are (reader, argument); out lists each argument's readers.
  build_csr(
      nodes.size(), g.edges, [](const auto& e) { return e.second; },
      [](const auto& e) { return e.first; }, g.out_begin, g.out);
  return g;
}

}  // namespace mvl::detail
