#pragma once
// Private to engine/structure: the structural digraph G' over the nodes (edge arg -> node for
// every argument that is a node; inputs and registers are left out), restricted to the argument
// slots an optional filter keeps (the active structure). Nodes are numbered densely in
// net.nodes() order; an argument read twice gives two edges.
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "engine/ids.hpp"
#include "engine/network.hpp"

namespace mvl::detail {

inline constexpr std::uint32_t kNoNode = UINT32_MAX;

// Whether argument slot `arg` of `node` is an edge of the graph; empty: every slot.
using ArgFilter = std::function<bool(VarId node, std::size_t arg)>;

struct NodeGraph {
  std::vector<std::uint32_t> dense;  // by VarId: the node's dense number, kNoNode otherwise
  // (reader, argument) in dense numbers, sorted by reader: the reversed graph, as Boost's
  // compressed_sparse_row_graph wants its edges.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  std::vector<std::uint8_t> self_loop;  // by VarId
  // Fanout (argument -> readers) by dense number, CSR.
  std::vector<std::uint32_t> out_begin, out;
};

NodeGraph build_node_graph(const Network& net, const ArgFilter& keep);

}  // namespace mvl::detail
