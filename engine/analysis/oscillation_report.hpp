#pragma once
// What an oscillation report says beyond "no solution" (spec "The simulation algorithm", step 4:
// the limit, the tact, the variables still changing): the cycle of the structural graph those
// variables lie on, and the short repeating sequence of their states when the iterator found one.
#include <cstdint>
#include <span>
#include <vector>

#include "engine/ids.hpp"
#include "engine/iterate/iterator.hpp"
#include "engine/network.hpp"
#include "engine/value.hpp"

namespace mvl {

// Edge visits after which shortest_cycle_through() keeps the shortest cycle found so far.
inline constexpr std::uint64_t kCycleSearchBudget = std::uint64_t{1} << 24;

// A shortest directed cycle of G' (the nodes; an edge a -> b when a is an argument of b's
// equation, as Network::fanout lists them) through at least one variable of `through`, as its
// vertices v0 v1 ... v(k-1): edges v(i) -> v(i+1) and v(k-1) -> v0, v0 being the first variable of
// `through` (in its order) that lies on a shortest cycle; a self-loop is the one vertex v0.
// Cycles inside the subgraph induced by `through` come first (variables that keep changing do so
// because some argument of theirs keeps changing, so the oscillating nodes contain a cycle); only
// when that subgraph has none is the whole of G' searched. One breadth-first search per source,
// pruned at the best length so far; after `budget` edge visits the best cycle found is returned.
// Empty when no variable of `through` lies on a cycle.
std::vector<VarId> shortest_cycle_through(const Network& net, std::span<const VarId> through,
                                          std::uint64_t budget = kCycleSearchBudget);

struct OscillationReport {
  std::uint32_t limit = 0;              // the per-variable change limit that was passed
  std::uint32_t max_cycle = 0;          // the longest cycle of states the iterator looks for
  std::vector<VarId> oscillating;       // the variables still changing, as the iterator names them
  std::vector<VarId> structural_cycle;  // shortest_cycle_through(oscillating)
  // The repeating sequence of states restricted to `oscillating`, in the order visited:
  // states[i][j] is the value of oscillating[j] in the i-th state. Empty when the iterator found
  // no cycle of at most max_cycle states.
  std::vector<std::vector<Value>> states;
};

// The report of a run that ended in IterationStatus::oscillation.
OscillationReport make_oscillation_report(const Network& net, const IterationResult& result,
                                          const IterationOptions& options);

}  // namespace mvl
