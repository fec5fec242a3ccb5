#pragma once
// The structure of a network (spec "Structure"): the structural digraph G, its strongly connected
// components, the input acyclic part, the output acyclic part, the cyclic core, the feedback cut of
// the core and the ranks of the cut graph. Computed once per network (Boost.Graph stays inside
// engine/structure).
#include <cstdint>
#include <span>
#include <vector>

#include "engine/ids.hpp"
#include "engine/network.hpp"
#include "engine/structure/feedback_cut.hpp"
#include "engine/structure/node_graph.hpp"

namespace mvl {

enum class Part : std::uint8_t {
  input,           // an input variable
  state,           // a register: fixed within a tact, like an input
  input_acyclic,   // on no cycle, depends on no cycle: follows from the inputs alone
  core,            // on a cycle of G'
  output_acyclic,  // on no cycle, depends on a cycle
};

class Structure {
 public:
  static Structure compute(const Network& net, const CutOptions& options = {});

  Part part(VarId v) const { return parts_[v.index()]; }
  // Node lists in increasing VarId order.
  const std::vector<VarId>& input_acyclic() const { return input_acyclic_; }
  const std::vector<VarId>& core() const { return core_; }
  const std::vector<VarId>& output_acyclic() const { return output_acyclic_; }
  // The strongly connected components of G' that hold a cycle, each in increasing VarId order.
  const std::vector<std::vector<VarId>>& cyclic_components() const { return cyclic_components_; }

  // The feedback cut of the core.
  const std::vector<VarId>& cut() const { return cut_; }
  bool is_cut(VarId v) const { return is_cut_[v.index()] != 0; }
  std::uint64_t cut_product() const { return cut_product_; }
  bool cut_product_saturated() const { return cut_saturated_; }
  bool cut_exact() const { return cut_exact_; }

  // Ranks in the cut graph (each cut vertex v split into v1, keeping v's incoming edges, and v2,
  // keeping its outgoing edges): inputs, registers and every v2 have rank 0, a node has rank 1 +
  // the largest rank of its arguments. The node's equation has its v1 rank.
  std::uint32_t rank(VarId v) const { return ranks_[v.index()]; }
  std::uint32_t rank_count() const { return static_cast<std::uint32_t>(rank_sets_.size()); }
  // R_1..R_L: the nodes of each rank, in increasing VarId order (rank_sets()[l-1] is R_l).
  const std::vector<std::vector<VarId>>& rank_sets() const { return rank_sets_; }
  // All nodes by increasing rank (ties by VarId): a topological order of the cut graph.
  const std::vector<VarId>& rank_order() const { return rank_order_; }

 protected:
  // The structure of the graph of the argument slots `keep` holds (all when empty).
  static Structure compute_over(const Network& net, const CutOptions& options,
                                const detail::ArgFilter& keep);

 private:
  std::vector<Part> parts_;
  std::vector<VarId> input_acyclic_, core_, output_acyclic_;
  std::vector<std::vector<VarId>> cyclic_components_;
  std::vector<VarId> cut_;
  std::vector<std::uint8_t> is_cut_;
  std::uint64_t cut_product_ = 1;
  bool cut_saturated_ = false;
  bool cut_exact_ = true;
  std::vector<std::uint32_t> ranks_;
  std::vector<std::vector<VarId>> rank_sets_;
  std::vector<VarId> rank_order_;
};

}  // namespace mvl
