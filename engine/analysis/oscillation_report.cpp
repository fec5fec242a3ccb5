// The oscillation report (spec "The simulation algorithm", step 4). The structural cycle is found
// by breadth-first search on the fanout graph G' from every oscillating node s in turn: the first
// time s itself turns up as a successor, the BFS tree path s -> ... -> u plus the edge u -> s is a
// shortest cycle through s. The overall shortest over all sources is kept; a search stops
// expanding at depth best - 1 (nothing deeper can beat the best), and all searches share one
// budget of edge visits, so the report stays cheap on large circuits. The searches first stay
// inside the oscillating nodes (where a cycle must exist when the iterator named them from a
// cycle of states), then, if that found nothing, range over every node.
#include "engine/analysis/oscillation_report.hpp"

#include <algorithm>

namespace mvl {
namespace {

class CycleSearch {
 public:
  CycleSearch(const Network& net, std::uint64_t budget)
      : net_(net),
        budget_(budget),
        stamp_(net.var_count(), 0),
        parent_(net.var_count()),
        depth_(net.var_count(), 0) {}

  // The shortest cycle through a source, with every vertex in `allowed` (by VarId; empty = all).
  std::vector<VarId> run(std::span<const VarId> sources, const std::vector<std::uint8_t>& allowed) {
    best_.clear();
    for (VarId s : sources) {
      if (!net_.is_node(s) || (!allowed.empty() && !allowed[s.index()])) continue;
      if (best_.size() == 1 || exhausted()) break;  // nothing is shorter than a self-loop
      search_from(s, allowed);
    }
    return best_;
  }

 private:
  bool exhausted() const { return visits_ >= budget_; }

  void search_from(VarId s, const std::vector<std::uint8_t>& allowed) {
    ++epoch_;
    queue_.clear();
    queue_.push_back(s);
    stamp_[s.index()] = epoch_;
    depth_[s.index()] = 0;
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const VarId u = queue_[head];
      const std::uint32_t d = depth_[u.index()];
      // A cycle closed from u has d + 1 vertices: only shorter ones improve on the best.
      if (!best_.empty() && d + 1 >= best_.size()) return;
      for (VarId w : net_.fanout(u)) {
        if (++visits_ > budget_) return;
        if (w == s) {
          record(s, u);
          return;
        }
        if (!allowed.empty() && !allowed[w.index()]) continue;
        if (stamp_[w.index()] == epoch_) continue;
        stamp_[w.index()] = epoch_;
        depth_[w.index()] = d + 1;
        parent_[w.index()] = u;
        queue_.push_back(w);
      }
    }
  }

  // The cycle s -> ... -> u -> s from the BFS tree.
  void record(VarId s, VarId u) {
    best_.clear();
    for (VarId v = u; v != s; v = parent_[v.index()]) best_.push_back(v);
    best_.push_back(s);
    std::reverse(best_.begin(), best_.end());
  }

  const Network& net_;
  const std::uint64_t budget_;
  std::uint64_t visits_ = 0;
  std::uint32_t epoch_ = 0;
  std::vector<std::uint32_t> stamp_;  // by VarId: == epoch_ when reached by the current search
  std::vector<VarId> parent_;         // by VarId: the BFS tree
  std::vector<std::uint32_t> depth_;  // by VarId: edges from the source
  std::vector<VarId> queue_;
  std::vector<VarId> best_;
};

}  // namespace

std::vector<VarId> shortest_cycle_through(const Network& net, std::span<const VarId> through,
                                          std::uint64_t budget) {
  if (through.empty()) return {};
  CycleSearch search(net, budget);
  std::vector<std::uint8_t> inside(net.var_count(), 0);
  for (VarId v : through) inside[v.index()] = 1;
  auto cycle = search.run(through, inside);
  if (cycle.empty()) cycle = search.run(through, {});
  return cycle;
}

OscillationReport make_oscillation_report(const Network& net, const IterationResult& result,
                                          const IterationOptions& options) {
  OscillationReport report;
  report.limit = options.change_limit;
  report.max_cycle = options.max_cycle;
  report.oscillating = result.oscillating;
  report.structural_cycle = shortest_cycle_through(net, result.oscillating);
  report.states.reserve(result.cycle.size());
  for (const State& state : result.cycle) {
    std::vector<Value> values;
    values.reserve(result.oscillating.size());
    for (VarId v : result.oscillating) values.push_back(state[v.index()]);
    report.states.push_back(std::move(values));
  }
  return report;
}

}  // namespace mvl
