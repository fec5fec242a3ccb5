#pragma once
// One iteration engine for every trace. A step recomputes the equations of its subset J from the
// current state and then commits them all at once (so J = all nodes is Jacobi and singletons are
// Seidel). The run ends
//   - solved: once a stretch of steps that changed nothing has evaluated every equation (for the
//     event trace: once no argument changed);
//   - oscillation: once some variable has changed more than the change limit. The engine then runs
//     on, looking for a short cycle of states (Brent's algorithm on (state, trace position)), to
//     name the variables still changing and, when the cycle is at most max_cycle states long, the
//     cycle itself.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "engine/ids.hpp"
#include "engine/iterate/trace.hpp"
#include "engine/network.hpp"
#include "engine/value.hpp"

namespace mvl {

class EvalProgram;

// Told about every step; used by tests, waveforms and the REPL. Not called when null.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  // After the step's commit: the subset evaluated, the variables that changed, the new state.
  virtual void on_step(std::uint64_t step, std::span<const VarId> evaluated,
                       std::span<const VarId> changed, std::span<const Value> state) = 0;
};

// How the levelized trace's sweep (levelized_run.hpp) runs a tact: over the pending nodes only
// (sparse), over every node with the pending ones committing (dense), or chosen per tact by the
// previous tact's share of pending nodes (adaptive). The results are the same; only speed differs.
enum class SweepForm : std::uint8_t { adaptive, sparse, dense };

struct IterationOptions {
  std::uint32_t change_limit = 1000;  // per variable
  std::uint32_t max_cycle = 64;       // longest cycle of states reported
  StepObserver* observer = nullptr;
  SweepForm sweep = SweepForm::adaptive;
  // The levelized trace's sweep may leave internal nodes unwritten (sweep_equations.hpp): the
  // buffers and inverters that only Boolean gates of 1 to 4 arguments and D flip-flops read (no
  // output, no other block or register), and the gates merged into the one gate that reads them
  // or that nothing reads. After a run their values in the state are stale, and their change
  // counts 0, until Iterator::complete; a flip-flop reads a deferred follower through
  // deferred_root. For a caller that reads the outputs and registers only (the Simulator does).
  bool defer_internal = false;
};

// failure: a block refused its arguments (a forbidden combination, a conflict of drivers); the
// run stopped before committing that step.
enum class IterationStatus { solved, oscillation, failure };

struct IterationResult {
  IterationStatus status = IterationStatus::solved;
  State state;                         // the final state (all variables; inputs as given)
  std::uint64_t steps = 0;             // trace steps applied
  std::uint64_t evaluations = 0;       // block calls
  std::vector<std::uint32_t> changes;  // per VarId: how often it changed
  // Oscillation only: the variables still changing (by VarId), and when found, the cycle of
  // states, each a full state, in the order visited (empty when longer than max_cycle).
  std::vector<VarId> oscillating;
  std::vector<State> cycle;
  // Failure only: the node whose block refused the arguments it has in `state`, and why.
  VarId failed;
  std::string failure;
  // Which run of which Iterator filled this result (Iterator::rerun reuses its buffers).
  std::uint64_t run_token = 0;
};

class LevelizedRun;

class Iterator {
 public:
  Iterator(const Network& net, Trace trace, IterationOptions options = {});
  ~Iterator();
  Iterator(Iterator&&) noexcept;
  // start holds a value for every variable; the input values are kept fixed.
  IterationResult run(State start);
  // The same from a state that solved the system until the variables `changed` (inputs,
  // registers) took new values: the event trace's first step is then their fanout instead of
  // every node (spec "The simulation algorithm", step 3). Static traces evaluate what they always
  // do.
  IterationResult run(State start, std::span<const VarId> changed);
  // The same as `result = run(std::move(result.state))` (or with `changed`), reusing the
  // result's buffers: when `result` is the last result of this Iterator, only the change counts
  // the last run raised are reset, so a tact of the levelized trace costs nothing per variable
  // that did not change. For the Simulator's tact loop.
  void rerun(IterationResult& result);
  void rerun(IterationResult& result, std::span<const VarId> changed);
  // The compiled program of the levelized trace (null for the other traces).
  const EvalProgram* program() const;
  // Whether the levelized trace runs as one sweep in rank order (levelized_run.hpp: an acyclic
  // network, no block that may refuse, no observer).
  bool sweeps() const;
  // Asks the runs from the next on to list the changes of these variables apart (for the
  // Simulator, the sources of its copy registers), where they can: the levelized trace's sweep.
  void watch(std::span<const VarId> vars);
  // The watched variables the last run changed (one may have changed back), when the run kept
  // that list: the levelized trace's sweep in its sparse form, after watch(). nullopt otherwise
  // (a dense sweep writes every count instead, other traces keep no list).
  std::optional<std::span<const std::uint32_t>> changed_watched() const;
  // Whether the last run kept that list, or would have, had any variable been watched.
  bool lists_changes() const;
  // Writes the values that the last run left unwritten (IterationOptions::defer_internal) into
  // state, a state that run gave; nothing for the other runs.
  void complete(State& state) const;
  // Whether runs leave some values unwritten (see complete).
  bool defers() const;
  // For a variable that runs leave unwritten: the variable it equals after every run, and the flip
  // (its value is that variable's xor the flip); nullopt for any other variable.
  std::optional<std::pair<VarId, Value>> deferred_root(VarId v) const;

 private:
  friend class IterationRun;
  IterationResult run_from(State start, const std::span<const VarId>* changed);
  void rerun_from(IterationResult& result, const std::span<const VarId>* changed);
  // the per-run worker (iteration_run.hpp) uses the buffers below

  const Network& net_;
  Trace trace_;
  IterationOptions options_;
  // One period of the trace, flattened (CSR): step s evaluates
  // step_nodes_[step_begin_[s] .. step_begin_[s+1]). Only node ids are kept.
  std::vector<std::uint32_t> step_begin_;
  std::vector<VarId> step_nodes_;
  std::size_t cover_target_ = 0;  // distinct nodes in one period
  // Reused by every run, so that no step allocates.
  std::vector<Value> next_, scratch_;
  std::vector<VarId> changed_, current_, pending_;
  std::vector<std::uint32_t> stamp_, pending_stamp_;
  // The levelized trace's own engine; null for the other traces.
  std::unique_ptr<LevelizedRun> levelized_;
  std::uint64_t last_token_ = 0;  // run_token of the last result this Iterator filled
};

}  // namespace mvl
