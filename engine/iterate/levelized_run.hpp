#pragma once
// Private to engine/iterate: the levelized trace (trace.hpp) run by an Iterator. Pending
// equations wait in one bucket per rank of the cut graph; each step takes the whole bucket of the
// lowest pending rank above the previous step's (a new round starts from the lowest pending rank
// once none is above), evaluates it with the compiled program (engine/compiled) and commits it at
// once. Everything is sized at construction: flat arrays by VarId index, bucket capacity = the
// number of nodes of that rank, so no step and no run allocates (apart from what the result
// reports on oscillation).
//
// The sweep: when every node reads only nodes of lower rank (an empty cut: no feedback within the
// tact), no block may refuse its arguments and nothing observes the steps, a run is one pass over
// the nodes in rank order, each evaluated at most once; then the nodes are numbered by rank
// (positions) and the pending set is a bitmap over positions, scanned upwards, instead of buckets.
// It computes what the buckets would, step for step (a step is a rank), with a fraction of the
// bookkeeping per event: a binary Boolean gate is read from its truth table (Gate), a buffer or
// inverter reached by a change takes its value with it (Follower), any other node is evaluated by
// the program. Within a rank the nodes are grouped by arity and operation, the runs of the dense
// form (dense_sweep.hpp), which computes the same sweep without branches once a quarter of the
// nodes are pending (on a moving average, sweep_densely()). Both forms compute the equations of
// SweepEquations: with IterationOptions::defer_internal, the buffers and inverters that only
// gates and flip-flops read, and the gates merged into their one reader, have no position at
// all, their readers reading the roots of their chains and the hosts their leaves.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "engine/compiled/eval_program.hpp"
#include "engine/iterate/dense_sweep.hpp"
#include "engine/iterate/iterator.hpp"
#include "engine/iterate/sweep_equations.hpp"

namespace mvl {

class LevelizedRun {
 public:
  LevelizedRun(const Network& net, const std::vector<std::uint32_t>& ranks,
               const IterationOptions& options);

  // r.state holds the start (every variable), r.changes is zero, r's other fields are reset.
  // With `changed`, the pending equations are the readers of those variables (the start solved
  // the system before they changed); without, every equation.
  void run(IterationResult& r, const std::span<const VarId>* changed);
  // The variables whose change count the last run raised from zero (to reset them cheaply);
  // after a dense sweep, none: the next run writes or clears every node's count itself.
  std::span<const std::uint32_t> touched() const { return {touched_.data(), touched_count_}; }
  void clear_touched() {
    touched_count_ = 0;
    watched_count_ = 0;
  }
  // Lists the changes of these variables apart (watched_changed()), from the next run on.
  void watch(std::span<const VarId> vars);
  // Of the watched variables, those the last run changed, when it listed its changes (touched()
  // and counts_written() say when).
  std::span<const std::uint32_t> watched_changed() const {
    return {watched_changed_.data(), watched_count_};
  }
  bool watching() const { return watching_; }
  // The last sweep was dense (touched() lists none of what it changed).
  bool counts_written() const { return counts_written_; }
  const EvalProgram& program() const { return prog_; }
  bool sweeps() const { return sweep_; }
  // Writes the deferred followers' values (sweep_equations.hpp), which no run writes.
  void complete(Value* state) const {
    if (eq_) eq_->complete(state);
  }
  bool defers() const { return eq_ && eq_->deferred_count() != 0; }
  std::optional<SweepEquations::Root> deferred_root(std::uint32_t v) const {
    return eq_ ? eq_->root(v) : std::nullopt;
  }

 private:
  // One step; false when a block refused its arguments (the failure is in r, nothing committed).
  bool step(IterationResult& r);
  void sweep(IterationResult& r, const std::span<const VarId>* changed);
  bool sweep_densely(const std::span<const VarId>* changed) const;
  bool dense_sweep(IterationResult& r, const std::span<const VarId>* changed);
  void build_sweep();
  // Steps up to the end of the current round; true when the run ended (solved or failed).
  bool round(IterationResult& r);
  // The next step starts a new round (also true when nothing is pending).
  bool at_round_start() const;
  struct Rounds;  // the cycle search's view of a run
  void finish_oscillation(IterationResult& r);
  void schedule(std::uint32_t node) {
    if (pending_[node]) return;
    pending_[node] = 1;
    const std::uint32_t rk = rank_[node];
    bucket_nodes_[bucket_begin_[rk] + bucket_size_[rk]++] = node;
    nonempty_[rk >> 6] |= std::uint64_t{1} << (rk & 63);
    ++pending_total_;
  }
  // The lowest rank >= from with a pending equation, 0 when there is none.
  std::uint32_t next_rank(std::uint32_t from) const;
  void clear_pending();

  const Network& net_;
  IterationOptions options_;
  EvalProgram prog_;
  std::vector<std::uint32_t> rank_;          // by VarId index
  std::vector<std::uint32_t> bucket_begin_;  // by rank, 0..L+1
  std::vector<std::uint32_t> bucket_size_;   // by rank
  std::vector<std::uint32_t> bucket_nodes_;
  std::vector<std::uint64_t> nonempty_;  // bit r: bucket r holds a pending equation
  std::vector<std::uint8_t> pending_;    // by VarId index
  std::size_t pending_total_ = 0;
  std::uint32_t last_rank_ = 0;  // rank of the previous step of this round; 0 at its start
  bool over_limit_ = false;
  // The values of one step that differ from the state, before the commit.
  std::vector<std::uint32_t> step_node_;
  std::vector<Value> step_value_;
  std::vector<VarId> observed_, observed_changed_;  // for the StepObserver only
  std::vector<Value> scratch_;
  // var_count() entries (the sweep's from build_sparse on), the first touched_count_ in use.
  std::vector<std::uint32_t> touched_;
  std::size_t touched_count_ = 0;
  // The sweep, when it applies: its nodes, numbered by position in rank order (the dense form's
  // order, DenseSweep::nodes()).
  bool sweep_ = false;
  std::size_t sweep_nodes_ = 0;
  std::vector<std::uint32_t> rank_end_;    // by rank, in order: the position after its last node
  std::vector<std::uint64_t> sweep_bits_;  // bit p: position p is pending
  // For the sparse sweep, built by the first one (build_sparse), so that a network swept densely
  // does not pay their 40 bytes a node and 4 a variable (the followers' lists below add 8 bytes
  // a follower and at most 4 a reader): the positions of each variable's
  // readers, at the Network's fanout offsets; the touched list; and by position the node, and
  // for a binary Boolean gate of 1 to 4 arguments its truth table over sum(arg_i << i), the
  // arguments past its arity repeating the first. Evaluated without the program's switch and
  // argument loop, whose branches the events' order makes unpredictable (run --passes 10, s,
  // medians of 5: s9234 0.360 to 0.341, s13207 0.867 to 0.848, s15850 0.952 to 0.908). Any other
  // node: kByProgram, by the program. Above the table's 16 bits, kWatched: the node is watched.
  static constexpr std::uint32_t kWatched = std::uint32_t{1} << 16;
  static constexpr std::uint32_t kByProgram = std::uint32_t{1} << 17;
  // With the node's lists of the followers' sweep (below), which end where the next position's
  // begin: read with the gate, they cost no access of their own (per tact, cachegrind, s13207:
  // the scan's L1 misses 1,181 to 1,102 with the lists' offsets by variable moved here).
  struct Gate {
    std::uint32_t node = 0;
    std::uint32_t table = kByProgram;
    std::uint32_t arg[4] = {};
    std::uint32_t follow = 0, reach = 0;  // into followers_, reach_pos_
  };
  std::vector<std::uint32_t> fan_pos_;
  std::vector<Gate> gates_;
  // The watched nodes (watch()) and, after a sparse sweep, the first watched_count_ of
  // watched_changed_ are those it changed: the Simulator's copy registers read them, and a flag
  // in the node's table lists them as the scan goes, without a test per change (the Simulator's
  // test of every changed node for copy readers took a fifth of s13207's tacts, perf; run
  // --passes 4, us per tact, least of 21: s13207 3.28 to 2.88, s15850 2.74 to 2.51).
  bool watching_ = false;
  std::vector<std::uint32_t> watched_, watched_changed_;
  std::size_t watched_count_ = 0;
  void flag_watched();
  // Followers: the one-argument binary gates (buf, inv). From a solution, a follower changes
  // exactly when its argument does, to the argument's new value (xor its flip); so when a
  // variable changes in a sweep that starts from a solution, its followers take their values at
  // once, without a pass through the pending bits, the scan and the truth table (three fifths of
  // the gates of s9234, s13207, s15850 are followers, mostly of other followers). By position,
  // at the Gate's offsets, for those such a sweep evaluates (the nodes that are not followers, and
  // the followers of inputs and registers): the followers reached through chains of followers
  // (node, position << 2 | watched << 1 | the flips composed), and the positions its change
  // makes pending, the readers of it and of those followers that are not followers. Each
  // follower of a node is in one list.
  struct Follower {
    std::uint32_t node = 0;
    std::uint32_t pos_flip = 0;
  };
  std::vector<Follower> followers_;
  std::vector<std::uint32_t> reach_pos_;
  // Bit p: the sweep evaluated position p (followers and gates alike). The evaluations are
  // counted from them after the scan, and the steps are the ranks with such a bit, counted over
  // rank_segments_ (each rank's positions within one word): a test per evaluation for a new rank
  // mispredicted (per tact, cachegrind, s15850: 52 of the scan's 215 mispredicted branches), and
  // the counters took registers the scan's loop needs (it spilled them to the stack).
  std::vector<std::uint64_t> seen_bits_;
  struct RankSegment {
    std::uint64_t mask;  // the rank's positions in the word
    std::uint32_t word;
    std::uint32_t last;  // 1 in the rank's last segment
  };
  std::vector<RankSegment> rank_segments_;
  std::uint64_t count_steps();
  bool sparse_built_ = false;
  void build_sparse();
  // With deferred followers, by variable: its readers in reach_pos_ (build_reach_through_deferred);
  // empty otherwise.
  struct FanRange {
    std::uint32_t begin = 0, end = 0;
  };
  std::vector<FanRange> fan_range_;
  std::vector<FanRange> ranges_;  // scratch of sweep(): those of the changed variables
  void build_reach_through_deferred(const std::vector<std::uint32_t>& pos);
  // The scan of the sparse sweep, the pending bits set. kByPosition: what a change makes pending
  // is at the Gate's offsets into reach_pos_ (else by variable in fan_pos_); kFollowers: the start
  // solved the system (a run of changed inputs and registers) and there are lists of followers,
  // so a change reaches its followers at once. Returns its evaluations.
  template <bool kByPosition, bool kFollowers>
  std::uint64_t scan(IterationResult& r);
  // The equations both forms compute (with the sweep only), then the dense form.
  std::optional<SweepEquations> eq_;
  std::optional<DenseSweep> dense_;
  // kRecentWeight x the moving average of the sweeps' evaluations, each sweep weighing
  // 1 / kRecentWeight; a run of every equation starts it afresh.
  static constexpr std::uint64_t kRecentWeight = 8;
  // Dense once 1 / kDenseFraction of the nodes are pending on that average (sweep_densely()).
  static constexpr std::uint64_t kDenseFraction = 4;
  std::uint64_t recent_evaluations_ = 0;
  void note_evaluations(std::uint64_t evaluations, bool all) {
    recent_evaluations_ =
        all ? kRecentWeight * evaluations
            : recent_evaluations_ - recent_evaluations_ / kRecentWeight + evaluations;
  }
  // The last sweep was dense: it wrote every node's change count (touched_ lists none of them),
  // so a sparse sweep, which counts up from zero, clears them first.
  bool counts_written_ = false;
};

}  // namespace mvl
