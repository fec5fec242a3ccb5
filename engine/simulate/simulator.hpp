#pragma once
// The tact loop of the spec ("The simulation algorithm", steps 1-6) over a Network: each tact
// starts from the previous tact's node values and register states (1), applies its input values
// (2), and solves system (2) by iteration with the chosen trace from there (3-6: the event trace
// recomputes only the fanout of what changed). Sampling happens between settle() and clock(), so
// an observer sees the settled values before the clock edge; clock() moves every register to its
// next-state value, all at once.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "engine/iterate/iterator.hpp"
#include "engine/iterate/trace.hpp"
#include "engine/network.hpp"
#include "engine/structure/active_structure.hpp"
#include "engine/value.hpp"

namespace mvl {

class Simulator {
 public:
  Simulator(const Network& net, Trace trace, IterationOptions options = {});

  // Registers at their initial values, nodes at the first value of their domains; tact 0 next.
  // With zero_registers, a register whose netlist gives no initial value starts at its domain's
  // first value (0) instead of X.
  void reset(bool zero_registers = false);
  // One value per input, in declaration order. Solves the tact; the result's state is also the
  // simulator's. On oscillation the state is where the iteration stopped.
  const IterationResult& settle(std::span<const Value> inputs);
  // The tact boundary: every register takes the value of its next-state equation in the settled
  // state, all at the same time; then the next tact begins. false, with nothing changed and the
  // failure in last(), when a register's block refuses its arguments (a forbidden combination).
  bool clock();
  // Puts the given nodes at their domain's unknown value (X); false, and nothing changed, when
  // one of the domains has none. For --on-oscillation x.
  bool force_unknown(std::span<const VarId> nodes);
  // Solves the current tact again from the current state, with the same inputs (after
  // force_unknown, so that the X reaches the nodes downstream before the outputs are sampled).
  // The tact count does not change.
  const IterationResult& resettle();

  const Network& network() const { return net_; }
  // With IterationOptions::defer_internal, the nodes the sweep defers hold stale values in the
  // state after each settle (the outputs never do, nor the arguments of the registers other than
  // D flip-flops, which read a deferred follower through its root) until complete_state(),
  // between a settle and the next clock.
  const State& state() const { return last_.state; }
  void complete_state() { iterator_->complete(last_.state); }
  const IterationResult& last() const { return last_; }
  std::uint64_t tact() const { return tact_; }  // tacts settled so far (0-based number of the next)
  std::uint64_t evaluations() const { return evaluations_; }
  std::uint64_t steps() const { return steps_; }
  // The words of a register's memory block (Block::memory_words; empty for other registers), as
  // they are between tact boundaries.
  std::span<const Value> memory(VarId reg) const;
  // Active-structure mode (spec "Choice of method", point 3): at the start of each tact, with its
  // inputs applied, the activity of every argument (Block::active_args) is compared with that of
  // the last active structure; when it differs the structure of the active graph (ranks, cut) is
  // recomputed, and the tact is solved by the ranked trace R_1..R_L of that structure instead of
  // the trace given. Off by default; switching it on or off takes effect at the next tact.
  void set_active_structure(bool on);
  // What a debugger adds (the REPL): a register overwritten now (it holds the value through the
  // next tact), and another trace from the next settle on, the state kept.
  void set_register(VarId reg, Value v);
  void set_trace(Trace trace);
  // The tracker (its structure, recomputations and the tacts they happened at); null when off.
  const ActiveStructureTracker* active_structure() const { return active_.get(); }

 private:
  void solve(State state);
  // Before another iterator or the tracker reads the state: the deferred followers completed,
  // the next run fresh (simulator.cpp says why).
  void end_deferral();
  void classify_registers();
  // Writes value_of(i) into variable id_of(i), i < n, and appends those that changed to
  // changed_.
  template <class IdOf, class ValueOf>
  void commit(std::size_t n, Value* state, const IdOf& id_of, const ValueOf& value_of);

  const Network& net_;
  std::optional<Iterator> iterator_;  // always set; replaced by set_trace
  IterationResult last_;
  // Evaluate every node in the next run: nothing was solved since reset(), or the last run ended
  // without a solution (its state is not a fixed point, whatever changes next).
  bool fresh_ = true;
  // changed_[0, changed_count_): the inputs and registers (and forced nodes) changed since the
  // last settle. Sized for every input and register at once, so that commit() never grows it.
  std::vector<VarId> changed_;
  std::size_t changed_count_ = 0;
  void note_changed(VarId v);
  std::vector<Value> next_regs_;  // scratch of clock()
  std::vector<Value> scratch_;
  // Memory blocks at the tact boundary (Block::clock_memory); false, with nothing changed, when
  // one refuses its arguments.
  bool clock_memories();
  // Every memory block's words, register after register; memory_at_[i] is the first word of
  // register i's block, kNoMemory for a register without memory.
  static constexpr std::size_t kNoMemory = SIZE_MAX;
  std::vector<Value> memory_;
  std::vector<std::size_t> memory_at_;
  // The ordinals of the registers without memory, by how clock() computes their next value: a
  // copy of another register (a binary buffer: a D flip-flop; copy_from_ has the source's VarId
  // index, kFlipBit set when it is read inverted through a deferred follower), the compiled
  // program or the block (plain), or the block asked whether it refuses its arguments (checked).
  std::vector<std::uint32_t> copy_regs_, copy_from_, plain_regs_, checked_regs_;
  // A binary buffer of a variable that is no register, which the commit copies without a pass
  // through next_regs_ (it does not change during the commit), in a loop of its own (per tact,
  // callgrind, s38417: the clock of every register 29,620 instructions before, with each register
  // asked whether it is such a copy).
  // The register's value is the source's xor flip: a deferred follower is read through its root
  // (Iterator::deferred_root).
  struct Copy {
    std::uint32_t reg, source;  // VarId indices
    std::uint32_t flip;
  };
  std::vector<Copy> node_copies_;
  // set_register since the last settle, with deferred followers: the copies read their own
  // sources (completed by set_register) instead of the roots. own_source: a copy's source value.
  bool roots_edited_ = false;
  Value own_source(std::uint32_t reg) const;
  // The ordinals of the registers that are no such copy: they commit next_regs_.
  std::vector<std::uint32_t> through_next_;
  // The copies' clock from what changed. While clean_, every copy register (both kinds above)
  // holds what its source held at the last clock, except those in marked_: their source changed
  // since (an input or a register at the last clock, a node the settle changed). Then the clock
  // moves the marked copies only, since a register whose source did not change keeps its value
  // (per tact, cachegrind, s13207, 669 copies of which about 60 marked: the marks and the clock
  // take 8,500 instructions, 150 L1 misses and 61 mispredicted branches, where the clock of every
  // register took 12,000, 345 and 70). Any other change of the state (set_register,
  // force_unknown, a second settle before the clock, a run that ends without a solution or keeps
  // no list of the copies' sources it changed: Iterator::changed_watched) leaves it unclean
  // until a clock of every register.
  bool clean_ = false;
  std::vector<Copy> marked_;  // one entry a copy register, marked_count_ in use
  std::vector<Value> marked_next_;
  std::size_t marked_count_ = 0;
  // By variable: the copy registers that read it, each with its flip in the top bit (built by the
  // first clean settle whose run lists changes, so that a circuit swept densely does not pay its
  // 4 bytes a variable; the iterator watches their sources from then on).
  std::vector<std::uint32_t> readers_begin_, readers_;
  static constexpr std::uint32_t kFlipBit = std::uint32_t{1} << 31;
  // Bit v: variable v has copy readers, tested before its offsets (per tact, cachegrind, s13207:
  // L1 misses 1,863 to 1,627).
  std::vector<std::uint64_t> read_by_copy_;
  void build_readers();
  // Marks the copy registers that read the variables source(i), i < n. Those with copy readers
  // are gathered into read_ first, without a branch: whether a changed input or register has
  // such readers is as good as random (run --passes 4, us per tact, least of 21: s13207 3.15 to
  // 3.05).
  template <class Source>
  void mark_readers(std::size_t n, const Source& source);
  std::vector<std::uint32_t> read_;
  // The ordinals of the registers that are no copy (plain, checked, memory), for the clean clock.
  std::vector<std::uint32_t> other_regs_;
  // Active-structure mode: the tracker and the iterator of its ranked trace.
  std::unique_ptr<ActiveStructureTracker> active_;
  std::optional<Iterator> active_iterator_;
  IterationOptions options_;
  std::uint64_t tact_ = 0;
  std::uint64_t evaluations_ = 0;
  std::uint64_t steps_ = 0;
};

}  // namespace mvl
