#pragma once
// The active structure of a state (spec "Choice of method", point 3): a block may say that, for
// its present argument values, its output does not depend on some arguments (Block::active_args:
// a disabled tri-state driver's data, a multiplexer's unselected data). The active structural
// graph keeps only the edges from active arguments, so it changes with the state: a
// bidirectional transceiver makes the static graph cyclic (A -> B and B -> A), while in either
// direction the active graph is acyclic. ActiveStructure is the Structure (structure.hpp) of
// that graph: parts, cyclic core, feedback cut and ranks. ActiveStructureTracker recomputes it
// when the activity changes, for the Simulator's active-structure mode.
#include <cstdint>
#include <span>
#include <vector>

#include "engine/ids.hpp"
#include "engine/network.hpp"
#include "engine/structure/feedback_cut.hpp"
#include "engine/structure/structure.hpp"

namespace mvl {

// The activity of every argument of every node in one state: one flag per argument slot, the
// slots of the nodes in net.nodes() order, each node's arguments in order.
class Activity {
 public:
  explicit Activity(const Network& net);
  // The activity in `state` (all variables); true when it differs from the activity held before
  // on an argument that is a node, i.e. when the active structural graph changed (always on the
  // first call).
  bool update(std::span<const Value> state);
  bool active(VarId node, std::size_t arg) const {
    return flags_[slot_begin_[node.index()] + arg] != 0;
  }
  std::span<const std::uint8_t> flags() const { return flags_; }
  // The nodes whose blocks have conditional arguments (Block::conditional_args), by VarId.
  std::span<const VarId> conditional() const { return conditional_; }
  const Network& network() const { return net_; }

 private:
  const Network& net_;
  std::vector<std::uint32_t> slot_begin_;  // by VarId (nodes only)
  std::vector<VarId> conditional_;
  std::vector<std::uint32_t> watched_;  // slots of conditional nodes whose argument is a node
  std::vector<std::uint8_t> flags_, next_;
  std::vector<Value> scratch_;
  bool fresh_ = true;
};

// Structure's parts, core, cut and ranks over the edges whose argument is active (a rank is
// 1 + the largest rank of the node's active arguments), plus the edge counts.
class ActiveStructure : public Structure {
 public:
  ActiveStructure() = default;
  // With every argument active it is Structure::compute's.
  static ActiveStructure compute(const Activity& activity, const CutOptions& options = {});
  // Edges between nodes in the active graph (arguments that are inputs or registers left out),
  // and in the static graph.
  std::size_t active_edges() const { return active_edges_; }
  std::size_t static_edges() const { return static_edges_; }

 private:
  explicit ActiveStructure(Structure s) : Structure(std::move(s)) {}
  std::size_t active_edges_ = 0, static_edges_ = 0;
};

// Follows the activity from tact to tact and recomputes the active structure when it changes.
class ActiveStructureTracker {
 public:
  explicit ActiveStructureTracker(const Network& net, const CutOptions& options = {});
  // The activity of `state` (the state a tact starts from, its inputs applied); true when it
  // differs from that of the current structure, which is then recomputed (tact is recorded).
  bool update(std::span<const Value> state, std::uint64_t tact);
  bool has_structure() const { return has_structure_; }
  const ActiveStructure& structure() const { return structure_; }
  const Activity& activity() const { return activity_; }
  std::uint64_t recomputations() const { return recomputed_at_.size(); }
  // The tacts at which the structure was recomputed, in order.
  const std::vector<std::uint64_t>& recomputed_at() const { return recomputed_at_; }

 private:
  Activity activity_;
  CutOptions options_;
  ActiveStructure structure_;
  bool has_structure_ = false;
  std::vector<std::uint64_t> recomputed_at_;
};

}  // namespace mvl
