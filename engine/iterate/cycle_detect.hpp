#pragma once
// Private to engine/iterate: what an iteration does once a variable has passed the change limit.
// Cycle detection (spec "Iteration methods", step 4 of the simulation algorithm: report the
// variables still changing). A run is deterministic in (state, position in its trace, and whatever
// else the trace keeps: the levelized trace's pending set), so after aligning to a period start
// the map F = "one period" acts on (state, mark) alone. Brent's algorithm on F finds the cycle
// length lambda with O(1) stored states: tortoise at powers of two, hare running ahead. It gets a
// budget of 2 * bit_ceil(max_cycle) applications of F, enough for every cycle of at most max_cycle
// states entered within bit_ceil(max_cycle) periods. If one is found, one more trip round it
// records the states and the variables that change on it; otherwise the variables that changed
// in the window are reported. The run may still settle inside the window: then it is solved.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

#include "engine/iterate/iteration_run.hpp"

namespace mvl {

namespace cycle_detail {

// The variables whose change count moved since `before`, by VarId.
std::vector<VarId> changed_since(const std::vector<std::uint32_t>& before,
                                 const std::vector<std::uint32_t>& now);
// The run ended during the search: solved, or stopped by a block's failure.
void settled(IterationResult& r);

}  // namespace cycle_detail

// Run: bool at_period_start() const; bool step() and bool period() (true when the run ended:
// solved or failed); Mark mark() const and bool same(const Mark&) const for what besides r.state
// determines the rest of the run. Sets r.status, r.oscillating and r.cycle.
template <class Run>
void find_cycle(Run& run, IterationResult& r, std::uint64_t max_cycle) {
  using cycle_detail::changed_since;
  using cycle_detail::settled;
  while (!run.at_period_start())
    if (run.step()) return settled(r);

  const std::vector<std::uint32_t> window_start = r.changes;
  const std::uint64_t budget = 2 * std::bit_ceil(std::max<std::uint64_t>(max_cycle, 1));
  State tortoise = r.state;
  auto tortoise_mark = run.mark();
  std::uint64_t power = 1, lambda = 1, applied = 1;
  if (run.period()) return settled(r);
  bool found = true;
  while (r.state != tortoise || !run.same(tortoise_mark)) {
    if (applied >= budget) {
      found = false;
      break;
    }
    if (power == lambda) {  // move the tortoise up to the hare, look twice as far
      tortoise = r.state;
      tortoise_mark = run.mark();
      power *= 2;
      lambda = 0;
    }
    if (run.period()) return settled(r);
    ++applied;
    ++lambda;
  }

  r.status = IterationStatus::oscillation;
  if (found && lambda <= max_cycle) {
    // The hare is on the cycle: go round once more, recording it.
    const std::vector<std::uint32_t> before = r.changes;
    r.cycle.reserve(lambda);
    for (std::uint64_t i = 0; i < lambda; ++i) {
      r.cycle.push_back(r.state);
      if (run.period()) return settled(r);
    }
    r.oscillating = changed_since(before, r.changes);
  } else {
    r.oscillating = changed_since(window_start, r.changes);
  }
}

// find_cycle for the static traces and the event trace (iteration_run.hpp): F is one period of
// the trace (for the event trace one step, since after the first step the next state is
// pi(state)); nothing but the state is marked.
void finish_oscillation(IterationRun& run);

}  // namespace mvl
