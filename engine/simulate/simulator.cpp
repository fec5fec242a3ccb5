// The tact loop (spec "The simulation algorithm"). The first tact after reset() evaluates every
// node, because the start is not a solution of anything, and so does the tact after one that
// ended without a solution; other tacts hand the iterator the inputs and registers that changed,
// so that event-driven iteration starts from their fanout (step 3).
#include "engine/simulate/simulator.hpp"

#include <algorithm>
#include <utility>

#include "engine/compiled/eval_program.hpp"
#include "engine/csr.hpp"
#include "engine/heap_trim.hpp"

namespace mvl {

Simulator::Simulator(const Network& net, Trace trace, IterationOptions options)
    : net_(net), iterator_(std::in_place, net, std::move(trace), options), options_(options) {
  scratch_.resize(std::max<std::size_t>(net.max_arity(), 1));
  next_regs_.resize(net.registers().size());
  memory_at_.assign(net.registers().size(), kNoMemory);
  std::size_t words = 0;
  for (std::size_t i = 0; i < net.registers().size(); ++i)
    if (const std::size_t w = net.block(net.registers()[i]).memory_words()) {
      memory_at_[i] = words;
      words += w;
    }
  memory_.resize(words);
  classify_registers();
  changed_.resize(net.inputs().size() + net.registers().size());
  reset();
  trim_heap_after_setup(net.var_count());
}

// By how clock() computes each register's next value; a copy reads a deferred follower through
// its root, so this follows the iterator.
void Simulator::classify_registers() {
  for (auto* list : {&copy_regs_, &copy_from_, &plain_regs_, &checked_regs_, &other_regs_})
    list->clear();
  node_copies_.clear();
  readers_begin_.clear();  // the copy readers are built again by the next clean settle
  clean_ = false;
  marked_count_ = 0;
  for (std::uint32_t i = 0; i < net_.registers().size(); ++i) {
    const VarId r = net_.registers()[i];
    if (memory_at_[i] != kNoMemory) {
      other_regs_.push_back(i);
      continue;
    }
    if (net_.may_fail(r)) {
      checked_regs_.push_back(i);
      other_regs_.push_back(i);
    } else if (copies_its_argument(net_, r)) {
      VarId from = net_.args(r)[0];
      std::uint32_t flip = 0;
      // A deferred follower (IterationOptions::defer_internal) is read through its root, which
      // may be a register.
      if (const auto root = iterator_->deferred_root(from)) {
        from = root->first;
        flip = static_cast<std::uint32_t>(root->second);
      }
      if (net_.is_register(from)) {
        copy_regs_.push_back(i);
        copy_from_.push_back(from.index() | flip << 31);
      } else {
        node_copies_.push_back({r.index(), from.index(), flip});
      }
    } else {
      plain_regs_.push_back(i);
      other_regs_.push_back(i);
    }
  }
  through_next_ = other_regs_;
  through_next_.insert(through_next_.end(), copy_regs_.begin(), copy_regs_.end());
}

void Simulator::reset(bool zero_registers) {
  last_ = IterationResult{};
  last_.state = net_.first_state();
  if (zero_registers)
    for (VarId r : net_.registers())
      if (!net_.initial_given(r)) last_.state[r.index()] = 0;
  fresh_ = true;
  changed_count_ = 0;
  clean_ = false;
  marked_count_ = 0;
  tact_ = evaluations_ = steps_ = 0;
  if (active_) set_active_structure(true);  // a fresh tracker: its first tact recomputes
  for (std::size_t i = 0; i < memory_at_.size(); ++i) {
    if (memory_at_[i] == kNoMemory) continue;
    const Block& b = net_.block(net_.registers()[i]);
    b.initial_memory(std::span<Value>(memory_.data() + memory_at_[i], b.memory_words()));
  }
}

const IterationResult& Simulator::settle(std::span<const Value> inputs) {
  State state = std::move(last_.state);
  const auto ins = net_.inputs();
  const Value* const values = inputs.data();
  const VarId* const in = ins.data();
  commit(
      std::min(ins.size(), inputs.size()), state.data(), [in](std::size_t i) { return in[i]; },
      [values](std::size_t i) { return values[i]; });
  if (active_ && active_->update(state, tact_))
    active_iterator_.emplace(net_, Trace::steps(active_->structure().rank_sets()), options_);
  solve(std::move(state));
  ++tact_;
  return last_;
}

const IterationResult& Simulator::resettle() {
  solve(std::move(last_.state));
  return last_;
}

// Through locals: the stores into marked_ would otherwise make the compiler reload every member
// per variable.
template <class Source>
void Simulator::mark_readers(std::size_t n, const Source& source) {
  const std::uint32_t* const begin = readers_begin_.data();
  const std::uint32_t* const readers = readers_.data();
  const std::uint64_t* const read = read_by_copy_.data();
  Copy* const first = marked_.data();
  Copy* out = first + marked_count_;
  if (read_.size() < n) read_.resize(n);
  std::uint32_t* const sources = read_.data();
  std::size_t m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t v = source(i);
    sources[m] = v;
    m += read[v >> 6] >> (v & 63) & 1;
  }
  for (std::size_t i = 0; i < m; ++i) {
    const std::uint32_t v = sources[i];
    for (std::uint32_t k = begin[v], end = begin[v + 1]; k < end; ++k)
      *out++ = {readers[k] & ~kFlipBit, v, readers[k] >> 31};
  }
  marked_count_ = static_cast<std::size_t>(out - first);
}

void Simulator::build_readers() {
  const auto regs = net_.registers();
  // (source, register | flip << 31)
  std::vector<std::pair<std::uint32_t, std::uint32_t>> copies;
  for (const Copy& c : node_copies_) copies.emplace_back(c.source, c.reg | c.flip << 31);
  for (std::size_t k = 0; k < copy_regs_.size(); ++k)
    copies.emplace_back(copy_from_[k] & ~kFlipBit,
                        regs[copy_regs_[k]].index() | (copy_from_[k] & kFlipBit));
  build_csr(
      net_.var_count(), copies, [](const auto& c) { return c.first; },
      [](const auto& c) { return c.second; }, readers_begin_, readers_);
  read_by_copy_.assign(net_.var_count() / 64 + 1, 0);
  std::vector<VarId> sources;
  for (std::uint32_t v = 0; v < net_.var_count(); ++v) {
    if (readers_begin_[v + 1] == readers_begin_[v]) continue;
    read_by_copy_[v >> 6] |= std::uint64_t{1} << (v & 63);
    sources.emplace_back(v);
  }
  marked_.resize(readers_.size());
  marked_next_.resize(readers_.size());
  iterator_->watch(sources);
}

Value Simulator::own_source(std::uint32_t reg) const {
  return last_.state[net_.args(VarId(reg))[0].index()];
}

void Simulator::solve(State state) {
  roots_edited_ = false;
  Iterator& it = active_iterator_ ? *active_iterator_ : *iterator_;
  // rerun reuses last_'s buffers: a tact allocates nothing and touches only what changed.
  last_.state = std::move(state);
  if (fresh_)
    it.rerun(last_);
  else
    it.rerun(last_, std::span<const VarId>(changed_.data(), changed_count_));
  // After an oscillation the state is where the iteration stopped, not a solution: seeding the
  // next run with what changes then would take the oscillating nodes for settled.
  fresh_ = last_.status != IterationStatus::solved;
  if (clean_) {
    const auto nodes = it.changed_watched();
    if (!fresh_ && nodes && marked_count_ == 0) {
      const VarId* const changed = changed_.data();
      mark_readers(changed_count_, [changed](std::size_t i) { return changed[i].index(); });
      const std::uint32_t* const node = nodes->data();
      mark_readers(nodes->size(), [node](std::size_t i) { return node[i]; });
    } else {
      clean_ = false;
      // The first run that could list the copies' sources that changed: they are watched from
      // the next run on.
      if (!fresh_ && readers_begin_.empty() && &it == &*iterator_ && it.lists_changes())
        build_readers();
    }
  }
  changed_count_ = 0;
  evaluations_ += last_.evaluations;
  steps_ += last_.steps;
}

bool Simulator::clock() {
  const auto regs = net_.registers();
  // The levelized trace's compiled program has the registers' equations too.
  const EvalProgram* program = iterator_->program();
  Value* const next = next_regs_.data();
  if (!clean_)
    for (std::size_t k = 0; k < copy_regs_.size(); ++k)
      next[copy_regs_[k]] = roots_edited_
                                ? own_source(regs[copy_regs_[k]].index())
                                : last_.state[copy_from_[k] & ~kFlipBit] ^ (copy_from_[k] >> 31);
  if (program != nullptr) {
    const Value* const state = last_.state.data();
    Value* const scratch = scratch_.data();
    for (std::uint32_t i : plain_regs_) next[i] = program->eval(regs[i].index(), state, scratch);
  } else {
    for (std::uint32_t i : plain_regs_) next[i] = net_.eval(regs[i], last_.state, scratch_);
  }
  for (std::uint32_t i : checked_regs_) {
    next[i] = net_.eval(regs[i], last_.state, scratch_);
    if (auto why = net_.failure(regs[i], last_.state, scratch_)) {
      last_.status = IterationStatus::failure;
      last_.failed = regs[i];
      last_.failure = std::move(*why);
      return false;
    }
  }
  if (!memory_.empty() && !clock_memories()) return false;
  evaluations_ += regs.size();
  Value* const state = last_.state.data();
  const VarId* const reg = regs.data();
  if (clean_) {
    // Each marked copy reads its source before any register changes.
    Value* const marked_next = marked_next_.data();
    const Copy* const marked = marked_.data();
    for (std::size_t k = 0; k < marked_count_; ++k)
      marked_next[k] = state[marked[k].source] ^ marked[k].flip;
    commit(
        marked_count_, state, [marked](std::size_t k) { return VarId(marked[k].reg); },
        [marked_next](std::size_t k) { return marked_next[k]; });
    const std::uint32_t* const other = other_regs_.data();
    commit(
        other_regs_.size(), state, [reg, other](std::size_t k) { return reg[other[k]]; },
        [next, other](std::size_t k) { return next[other[k]]; });
    marked_count_ = 0;
    return true;
  }
  // A copy of a node or an input reads a variable that the commit leaves as it is.
  const Copy* const copies = node_copies_.data();
  if (roots_edited_)
    commit(
        node_copies_.size(), state, [copies](std::size_t k) { return VarId(copies[k].reg); },
        [this, copies](std::size_t k) { return own_source(copies[k].reg); });
  else
    commit(
        node_copies_.size(), state, [copies](std::size_t k) { return VarId(copies[k].reg); },
        [state, copies](std::size_t k) { return state[copies[k].source] ^ copies[k].flip; });
  roots_edited_ = false;
  const std::uint32_t* const through = through_next_.data();
  commit(
      through_next_.size(), state, [reg, through](std::size_t k) { return reg[through[k]]; },
      [next, through](std::size_t k) { return next[through[k]]; });
  // Without copies nothing is marked: the settles need not look for them. Marks left by a settle
  // that became unclean since (set_register before this clock) are done with too.
  clean_ = other_regs_.size() != regs.size();
  marked_count_ = 0;
  return true;
}

// Branch-free: whether an input or a register changed is as good as random from tact to tact
// (with a branch per register, s5378 took 3.8 us per tact instead of 3.55, run --passes 10).
// Written through locals into a buffer that does not grow: resize() filled the new entries and
// the stores made the compiler load each id twice.
template <class IdOf, class ValueOf>
void Simulator::commit(std::size_t n, Value* state, const IdOf& id_of, const ValueOf& value_of) {
  if (changed_.size() < changed_count_ + n) changed_.resize(changed_count_ + n);
  VarId* const begin = changed_.data() + changed_count_;
  VarId* out = begin;
  for (std::size_t i = 0; i < n; ++i) {
    const VarId id = id_of(i);
    const Value x = value_of(i);
    Value& v = state[id.index()];
    *out = id;
    out += v != x;
    v = x;
  }
  changed_count_ += static_cast<std::size_t>(out - begin);
}

void Simulator::note_changed(VarId v) {
  if (changed_count_ == changed_.size()) changed_.resize(2 * changed_.size() + 1);
  changed_[changed_count_++] = v;
}

void Simulator::set_register(VarId reg, Value v) {
  Value& slot = last_.state[reg.index()];
  if (slot == v) return;
  // The root of a deferred follower that a copy reads may be this register: until the next
  // settle the copies read their own sources, completed now from the settled roots.
  if (iterator_->defers() && !roots_edited_) {
    complete_state();
    roots_edited_ = true;
  }
  slot = v;
  clean_ = false;
  note_changed(reg);
}

void Simulator::set_trace(Trace trace) {
  end_deferral();
  iterator_.emplace(net_, std::move(trace), options_);
  classify_registers();
}

// Another trace, or the tracker, reads every variable: the deferred followers take their values,
// and the next run evaluates every node, since after a clock a follower of a register that
// changed has its new value while its readers still hold what they computed from the old one
// (the run would take them for settled).
void Simulator::end_deferral() {
  if (!iterator_->defers()) return;
  complete_state();
  fresh_ = true;
}

// Every memory's refusal is checked before any word changes; then each block writes its words and
// gives its register's next value, all from the settled arguments.
bool Simulator::clock_memories() {
  const auto regs = net_.registers();
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < regs.size(); ++i) {
      if (memory_at_[i] == kNoMemory) continue;
      const Block& b = net_.block(regs[i]);
      const auto a = net_.args(regs[i]);
      for (std::size_t k = 0; k < a.size(); ++k) scratch_[k] = last_.state[a[k].index()];
      const std::span<const Value> args(scratch_.data(), a.size());
      const std::span<Value> words(memory_.data() + memory_at_[i], b.memory_words());
      if (pass == 1) {
        next_regs_[i] = b.clock_memory(args, words);
      } else if (auto why = b.memory_failure(args, words)) {
        last_.status = IterationStatus::failure;
        last_.failed = regs[i];
        last_.failure = std::move(*why);
        return false;
      }
    }
  }
  return true;
}

void Simulator::set_active_structure(bool on) {
  if (on) end_deferral();
  active_iterator_.reset();
  active_ = on ? std::make_unique<ActiveStructureTracker>(net_) : nullptr;
}

std::span<const Value> Simulator::memory(VarId reg) const {
  const auto regs = net_.registers();
  for (std::size_t i = 0; i < regs.size(); ++i)
    if (regs[i] == reg && memory_at_[i] != kNoMemory)
      return {memory_.data() + memory_at_[i], net_.block(reg).memory_words()};
  return {};
}

bool Simulator::force_unknown(std::span<const VarId> nodes) {
  for (VarId v : nodes)
    if (!net_.domain(v).unknown()) return false;
  for (VarId v : nodes) {
    last_.state[v.index()] = *net_.domain(v).unknown();
    note_changed(v);
  }
  clean_ = clean_ && nodes.empty();
  return true;
}

}  // namespace mvl
