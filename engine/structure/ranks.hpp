#pragma once
// Private to engine/structure: ranks of the cut graph (see Structure::rank).
#include <cstdint>
#include <span>
#include <vector>

#include "engine/ids.hpp"
#include "engine/network.hpp"
#include "engine/structure/node_graph.hpp"

namespace mvl::detail {

struct RankTable {
  std::vector<std::uint32_t> ranks;      // by VarId; 0 for inputs
  std::vector<std::vector<VarId>> sets;  // R_1..R_L, each in increasing VarId order
  std::vector<VarId> order;              // nodes by rank, ties by VarId
};

// is_cut by VarId; the cut must leave the graph acyclic.
RankTable compute_ranks(const Network& net, const NodeGraph& g,
                        std::span<const std::uint8_t> is_cut);

}  // namespace mvl::detail
