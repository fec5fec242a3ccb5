// The active structure (spec "Choice of method", point 3): the activity (Block::active_args of
// every node with conditional arguments, in the state), and Structure's computation over the
// edges whose argument is active.
// The tracker compares the activity flags of each tact with those of its structure, on the
// arguments that are nodes (an input or a register is in no structural graph), so it recomputes
// exactly when an edge of the graph turns active or inactive.
#include "engine/structure/active_structure.hpp"

#include <algorithm>

namespace mvl {

Activity::Activity(const Network& net) : net_(net) {
  slot_begin_.assign(net.var_count(), 0);
  std::uint32_t slots = 0;
  for (VarId v : net.nodes()) {
    slot_begin_[v.index()] = slots;
    slots += static_cast<std::uint32_t>(net.args(v).size());
    if (!net.block(v).conditional_args()) continue;
    conditional_.push_back(v);
    const auto a = net.args(v);
    for (std::size_t k = 0; k < a.size(); ++k)
      if (net.is_node(a[k]))
        watched_.push_back(slot_begin_[v.index()] + static_cast<std::uint32_t>(k));
  }
  flags_.assign(slots, 1);
  next_.assign(slots, 1);
  scratch_.resize(std::max<std::size_t>(net.max_arity(), 1));
}

bool Activity::update(std::span<const Value> state) {
  for (VarId v : conditional_) {
    const auto a = net_.args(v);
    for (std::size_t k = 0; k < a.size(); ++k) scratch_[k] = state[a[k].index()];
    net_.block(v).active_args(
        std::span<const Value>(scratch_.data(), a.size()),
        std::span<std::uint8_t>(next_.data() + slot_begin_[v.index()], a.size()));
  }
  bool changed = fresh_;
  for (std::size_t i = 0; i < watched_.size() && !changed; ++i)
    changed = next_[watched_[i]] != flags_[watched_[i]];
  fresh_ = false;
  // next_ keeps the flags of unconditional nodes at 1, and every update rewrites the others.
  flags_.swap(next_);
  return changed;
}

ActiveStructure ActiveStructure::compute(const Activity& activity, const CutOptions& options) {
  const Network& net = activity.network();
  ActiveStructure s(compute_over(net, options, [&activity](VarId node, std::size_t arg) {
    return activity.active(node, arg);
  }));
  for (VarId v : net.nodes()) {
    const auto a = net.args(v);
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (!net.is_node(a[k])) continue;
      ++s.static_edges_;
      s.active_edges_ += activity.active(v, k) ? 1 : 0;
    }
  }
  return s;
}

ActiveStructureTracker::ActiveStructureTracker(const Network& net, const CutOptions& options)
    : activity_(net), options_(options) {}

bool ActiveStructureTracker::update(std::span<const Value> state, std::uint64_t tact) {
  if (!activity_.update(state) && has_structure_) return false;
  structure_ = ActiveStructure::compute(activity_, options_);
  has_structure_ = true;
  recomputed_at_.push_back(tact);
  return true;
}

}  // namespace mvl
