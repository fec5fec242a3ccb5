// The active structure (spec "Choice of method", point 3; "Structure" for the parts, the cut and
// the ranks), in the order of structure.cpp but over the active edges only:
//   0. the activity: Block::active_args of every node with conditional arguments, in the state;
//   1. the active digraph over the nodes (edge arg -> node when the argument is an active node),
//      its strongly connected components (boost::strong_components on the reversed CSR graph);
//   2. the cyclic components and the core; 3. the output acyclic part (reached from the core
//      along active edges) and the input acyclic part;
//   4. the minimum-product feedback cut of the core's active digraph (minimum_feedback_cut);
//   5. ranks: longest path in Kahn order over the active edges that do not leave a cut node.
// The tracker compares the activity flags of each tact with those of its structure, on the
// arguments that are nodes (an input or a register is in no structural graph), so it recomputes
// exactly when an edge of the graph turns active or inactive.
#include "engine/structure/active_structure.hpp"

#include <algorithm>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/strong_components.hpp>

namespace mvl {
namespace {

using Csr = boost::compressed_sparse_row_graph<boost::directedS>;
constexpr std::uint32_t kNone = UINT32_MAX;

}  // namespace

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
  const std::size_t n = net.var_count();
  const auto nodes = net.nodes();
  ActiveStructure s;

  // 1. The active digraph, node -> argument (reversed), by node.
  std::vector<std::uint32_t> dense(n, kNone);
  for (std::uint32_t i = 0; i < nodes.size(); ++i) dense[nodes[i].index()] = i;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  std::vector<std::uint8_t> self_loop(n, 0);
  for (std::uint32_t i = 0; i < nodes.size(); ++i) {
    const auto a = net.args(nodes[i]);
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (dense[a[k].index()] == kNone) continue;  // an input or a register
      ++s.static_edges_;
      if (!activity.active(nodes[i], k)) continue;
      if (a[k] == nodes[i]) self_loop[a[k].index()] = 1;
      edges.emplace_back(i, dense[a[k].index()]);
    }
  }
  s.active_edges_ = edges.size();
  std::vector<std::uint32_t> comp(nodes.size(), 0);
  std::uint32_t count = 0;
  if (!nodes.empty()) {
    const Csr g(boost::edges_are_sorted, edges.begin(), edges.end(), nodes.size());
    count = static_cast<std::uint32_t>(boost::strong_components(
        g, boost::make_iterator_property_map(comp.begin(), boost::get(boost::vertex_index, g))));
  }

  // 2. The cyclic components (numbered by their smallest VarId) form the core.
  std::vector<std::uint32_t> members(count, 0), cyclic_index(count, kNone);
  for (std::uint32_t i = 0; i < nodes.size(); ++i) ++members[comp[i]];
  s.parts_.assign(n, Part::input_acyclic);
  for (std::uint32_t i = 0; i < n; ++i) {
    const VarId v(i);
    if (!net.is_node(v)) {
      s.parts_[i] = net.is_input(v) ? Part::input : Part::state;
      continue;
    }
    const std::uint32_t c = comp[dense[i]];
    if (members[c] < 2 && !self_loop[i]) continue;
    if (cyclic_index[c] == kNone) {
      cyclic_index[c] = static_cast<std::uint32_t>(s.cyclic_components_.size());
      s.cyclic_components_.emplace_back();
    }
    s.cyclic_components_[cyclic_index[c]].push_back(v);
    s.parts_[i] = Part::core;
    s.core_.push_back(v);
  }

  // Active fanout (argument -> reader), CSR by dense node index; duplicates kept.
  std::vector<std::uint32_t> out_begin(nodes.size() + 1, 0), out(edges.size());
  for (const auto& [reader, arg] : edges) ++out_begin[arg + 1];
  for (std::size_t i = 0; i < nodes.size(); ++i) out_begin[i + 1] += out_begin[i];
  {
    std::vector<std::uint32_t> fill(out_begin.begin(), out_begin.end() - 1);
    for (const auto& [reader, arg] : edges) out[fill[arg]++] = reader;
  }

  // 3. What the core reaches along active edges is the output acyclic part.
  std::vector<std::uint32_t> stack;
  for (VarId v : s.core_) stack.push_back(dense[v.index()]);
  while (!stack.empty()) {
    const std::uint32_t u = stack.back();
    stack.pop_back();
    for (std::uint32_t e = out_begin[u]; e < out_begin[u + 1]; ++e) {
      const VarId w = nodes[out[e]];
      if (s.parts_[w.index()] != Part::input_acyclic) continue;
      s.parts_[w.index()] = Part::output_acyclic;
      stack.push_back(out[e]);
    }
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    if (s.parts_[i] == Part::input_acyclic) s.input_acyclic_.push_back(VarId(i));
    if (s.parts_[i] == Part::output_acyclic) s.output_acyclic_.push_back(VarId(i));
  }

  // 4. The feedback cut of the core's active digraph.
  std::vector<std::uint32_t> local(n, kNone);
  Digraph core{static_cast<std::uint32_t>(s.core_.size()), {}};
  std::vector<std::uint64_t> sizes;
  for (std::uint32_t i = 0; i < s.core_.size(); ++i) {
    local[s.core_[i].index()] = i;
    sizes.push_back(net.domain(s.core_[i]).size());
  }
  for (const auto& [reader, arg] : edges) {
    const std::uint32_t from = local[nodes[arg].index()], to = local[nodes[reader].index()];
    if (from != kNone && to != kNone) core.edges.emplace_back(from, to);
  }
  const CutResult cut = minimum_feedback_cut(core, sizes, options);
  s.is_cut_.assign(n, 0);
  for (std::uint32_t i : cut.vertices) {
    s.cut_.push_back(s.core_[i]);
    s.is_cut_[s.core_[i].index()] = 1;
  }
  s.cut_product_ = cut.product;
  s.cut_exact_ = cut.exact;

  // 5. Ranks over the active edges that survive the cut.
  s.ranks_.assign(n, 0);
  std::vector<std::uint32_t> pending(nodes.size(), 0);
  for (const auto& [reader, arg] : edges)
    if (!s.is_cut_[nodes[arg].index()]) ++pending[reader];
  std::vector<std::uint32_t> ready;
  ready.reserve(nodes.size());
  for (std::uint32_t i = 0; i < nodes.size(); ++i) {
    s.ranks_[nodes[i].index()] = 1;
    if (pending[i] == 0) ready.push_back(i);
  }
  for (std::size_t head = 0; head < ready.size(); ++head) {
    const std::uint32_t u = ready[head];
    if (s.is_cut_[nodes[u].index()]) continue;  // its readers see its rank-0 half
    const std::uint32_t next = s.ranks_[nodes[u].index()] + 1;
    for (std::uint32_t e = out_begin[u]; e < out_begin[u + 1]; ++e) {
      std::uint32_t& r = s.ranks_[nodes[out[e]].index()];
      r = std::max(r, next);
      if (--pending[out[e]] == 0) ready.push_back(out[e]);
    }
  }
  std::uint32_t levels = 0;
  for (VarId v : nodes) levels = std::max(levels, s.ranks_[v.index()]);
  s.rank_sets_.resize(levels);
  for (std::uint32_t i = 0; i < n; ++i)
    if (net.is_node(VarId(i))) s.rank_sets_[s.ranks_[i] - 1].push_back(VarId(i));
  for (const auto& set : s.rank_sets_)
    s.rank_order_.insert(s.rank_order_.end(), set.begin(), set.end());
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
