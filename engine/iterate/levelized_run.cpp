// The levelized trace (spec "Iteration methods": a generalized iteration whose trace is chosen
// as it goes). The pending equations are those with an argument that changed since they were
// last evaluated. Step: J = the pending equations of the lowest pending rank above the previous
// step's rank (when there is none, a new round starts at the lowest pending rank); J is evaluated
// from the current state and committed at once, and the readers of what changed become pending.
// An equation left out of J is not pending, so it would recompute its current value: the run is
// solved exactly when nothing is pending.
//
// In the cut graph every reader of a non-cut node has a higher rank, so within a round a node is
// evaluated at most once, after all its non-cut arguments have settled; an acyclic network (empty
// cut) settles in one round, each node evaluated at most once. A cut node that changes makes its
// readers pending again, possibly at lower ranks, which the next round picks up.
//
// Oscillation: as for every trace, once a variable passes the change limit the run goes on
// looking for a cycle (Brent's algorithm, cycle_detect.hpp explains the budget). The state alone
// does not determine the rest of a levelized run; the state together with the pending set does,
// at the start of a round. So F = "one round" on (state, pending set), and the cycle reported is
// the states at the round starts.
#include "engine/iterate/levelized_run.hpp"

#include "engine/iterate/cycle_detect.hpp"

#include <algorithm>
#include <bit>
#include <optional>
#include <tuple>
#include <utility>

namespace mvl {

namespace {

void set_bit(std::uint64_t* words, std::uint32_t k) {
  words[k >> 6] |= std::uint64_t{1} << (k & 63);
}

// std::popcount without the popcnt instruction, which the x86-64 baseline lacks: GCC makes it a
// call into libgcc (2 % of s15850's tacts, perf).
std::uint64_t ones(std::uint64_t x) {
  x -= (x >> 1) & 0x5555555555555555u;
  x = (x & 0x3333333333333333u) + ((x >> 2) & 0x3333333333333333u);
  x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0fu;
  return (x * 0x0101010101010101u) >> 56;
}

}  // namespace

LevelizedRun::LevelizedRun(const Network& net, const std::vector<std::uint32_t>& ranks,
                           const IterationOptions& options)
    : net_(net), options_(options), prog_(net) {
  const std::size_t vars = net.var_count();
  rank_.assign(vars, 0);
  std::uint32_t levels = 0;
  for (VarId v : net.nodes()) {
    // A rank of 0 would collide with "none" in next_rank(): nodes have rank >= 1.
    const std::uint32_t rk =
        std::max<std::uint32_t>(v.index() < ranks.size() ? ranks[v.index()] : 1, 1);
    rank_[v.index()] = rk;
    levels = std::max(levels, rk);
  }
  scratch_.resize(std::max<std::size_t>(net.max_arity(), 1));
  build_sweep();
  // The sweep needs none of the buckets (nor the ranks by VarId: rank_end_ has what it needs): 9
  // bytes per variable less; its touched list comes with its sparse form (build_sparse).
  if (sweep_) {
    std::vector<std::uint32_t>().swap(rank_);
    return;
  }
  std::vector<std::uint32_t> count(levels + 2, 0);
  for (VarId v : net.nodes()) ++count[rank_[v.index()]];
  bucket_begin_.assign(levels + 2, 0);
  std::size_t widest = 1;
  for (std::uint32_t r = 1; r <= levels; ++r) {
    bucket_begin_[r + 1] = bucket_begin_[r] + count[r];
    widest = std::max<std::size_t>(widest, count[r]);
  }
  bucket_size_.assign(levels + 1, 0);
  bucket_nodes_.assign(net.nodes().size(), 0);
  touched_.assign(vars, 0);
  nonempty_.assign(levels / 64 + 1, 0);
  pending_.assign(vars, 0);
  step_node_.resize(widest);
  step_value_.resize(widest);
  if (options_.observer != nullptr) {
    observed_.reserve(widest);
    observed_changed_.reserve(widest);
  }
}

void LevelizedRun::build_sweep() {
  if (options_.observer != nullptr || options_.change_limit == 0) return;
  for (VarId v : net_.nodes()) {
    if (net_.may_fail(v)) return;
    for (VarId a : net_.args(v))
      if (net_.is_node(a) && rank_[a.index()] >= rank_[v.index()]) return;
  }
  sweep_ = true;
  eq_.emplace(net_, prog_, options_.defer_internal);
  // The deferred nodes have no position: neither form evaluates them.
  std::vector<std::uint32_t> node_at;
  node_at.reserve(net_.nodes().size() - eq_->deferred_count());
  for (VarId v : net_.nodes())
    if (!eq_->deferred(v.index())) node_at.push_back(v.index());
  auto key = [&](std::uint32_t v) { return std::tuple(rank_[v], eq_->arity(v), eq_->op(v)); };
  std::stable_sort(node_at.begin(), node_at.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  std::vector<std::uint32_t> rank_at(node_at.size());
  for (std::uint32_t p = 0; p < node_at.size(); ++p) {
    rank_at[p] = rank_[node_at[p]];
    if (p + 1 == node_at.size() || rank_[node_at[p + 1]] != rank_at[p]) rank_end_.push_back(p + 1);
  }
  sweep_nodes_ = node_at.size();
  sweep_bits_.assign(sweep_nodes_ / 64 + 1, 0);
  dense_.emplace(net_, prog_, *eq_, node_at, rank_at);
  eq_->release_hosts();
}

void LevelizedRun::build_sparse() {
  sparse_built_ = true;
  const SweepEquations& eq = *eq_;
  // The positions are the dense form's order, which keeps each rank's nodes together as the
  // sweep needs (rank_end_); so no order by position is kept for this sweep alone.
  const std::vector<std::uint32_t> node_at = dense_->nodes();
  constexpr std::uint32_t kNoPosition = ~std::uint32_t{0};
  std::vector<std::uint32_t> pos(net_.var_count(), kNoPosition);
  for (std::uint32_t p = 0; p < node_at.size(); ++p) pos[node_at[p]] = p;
  const bool deferral = eq.deferred_count() != 0;
  if (!deferral) {
    // In the Network's fanout order, so that its offsets index these lists too.
    const auto offsets = net_.fanout_offsets();
    fan_pos_.reserve(offsets.empty() ? 0 : offsets.back());
    for (std::uint32_t v = 0; v < net_.var_count(); ++v)
      for (VarId f : net_.fanout(VarId(v))) fan_pos_.push_back(pos[f.index()]);
  }
  touched_.assign(net_.var_count(), 0);
  gates_.resize(node_at.size() + 1);  // the last one ends the lists
  for (std::size_t p = 0; p < node_at.size(); ++p) {
    const std::uint32_t v = node_at[p];
    Gate& g = gates_[p];
    g.node = v;
    if (eq.needs_table(v)) continue;  // from the dense form's records, below
    const std::size_t n = eq.arity(v);
    const auto table = eq.table(v);
    if (!table) continue;
    g.table = *table;
    for (std::size_t i = 0; i < 4; ++i) g.arg[i] = eq.arg(v, i < n ? i : 0).index();
  }
  // Their tables over 2^arity bits, widened to 4 slots (the slots past the arity repeat the first).
  for (const DenseSweep::TruthRecord& r : dense_->truth_records()) {
    Gate& g = gates_[r.position];
    g.table = 0;
    for (unsigned index = 0; index < 16; ++index)
      g.table |= ((r.table >> (index & ((1u << r.arity) - 1))) & 1u) << index;
    for (std::size_t i = 0; i < 4; ++i) g.arg[i] = r.arg[i < r.arity ? i : 0];
  }
  seen_bits_.assign(sweep_bits_.size(), 0);
  for (std::uint32_t k = 0, begin = 0; k < rank_end_.size(); begin = rank_end_[k++]) {
    const std::uint32_t last_word = (rank_end_[k] - 1) >> 6;
    for (std::uint32_t w = begin >> 6; w <= last_word; ++w) {
      const std::uint32_t from = std::max(begin, w * 64) - w * 64;
      const std::uint32_t to = std::min(rank_end_[k], w * 64 + 64) - w * 64;
      const std::uint64_t below_to = to == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << to) - 1;
      rank_segments_.push_back(
          {below_to & ~((std::uint64_t{1} << from) - 1), w, w == last_word ? 1u : 0u});
    }
  }
  if (deferral) return build_reach_through_deferred(pos);
  // By variable: for a follower, 2 | its flip (its value with its argument at 0); 0 otherwise.
  std::vector<std::uint8_t> follows(net_.var_count(), 0);
  for (VarId v : net_.nodes())
    follows[v.index()] = SweepEquations::follows(prog_.op(v.index()), net_.args(v).size());
  // The scan evaluates the nodes that are not followers, and the followers of inputs and
  // registers; each of them lists its followers' whole trees (flips composed down each chain), so
  // that every follower of a node is in one list.
  std::vector<std::uint32_t> reach;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> stack;  // (follower, composed flip)
  for (std::uint32_t p = 0; p < node_at.size(); ++p) {
    const std::uint32_t v = node_at[p];
    gates_[p].follow = static_cast<std::uint32_t>(followers_.size());
    gates_[p].reach = static_cast<std::uint32_t>(reach_pos_.size());
    if (follows[v] != 0 && net_.is_node(net_.args(VarId(v))[0])) continue;
    reach.clear();
    stack.assign(1, {v, 0});
    while (!stack.empty()) {
      const auto [x, flip] = stack.back();
      stack.pop_back();
      for (VarId f : net_.fanout(VarId(x))) {
        const std::uint32_t q = pos[f.index()];
        if (follows[f.index()] == 0) {
          reach.push_back(q);
          continue;
        }
        const std::uint32_t composed = flip ^ (follows[f.index()] & 1u);
        followers_.push_back({f.index(), q << 2 | composed});
        stack.emplace_back(f.index(), composed);
      }
    }
    std::sort(reach.begin(), reach.end());
    reach.erase(std::unique(reach.begin(), reach.end()), reach.end());
    reach_pos_.insert(reach_pos_.end(), reach.begin(), reach.end());
  }
  gates_.back().follow = static_cast<std::uint32_t>(followers_.size());
  gates_.back().reach = static_cast<std::uint32_t>(reach_pos_.size());
}

void LevelizedRun::watch(std::span<const VarId> vars) {
  watching_ = true;
  watched_.clear();
  for (VarId v : vars) watched_.push_back(v.index());
  if (sparse_built_) flag_watched();
}

// The nodes among the watched variables (the others never change in a run) are flagged where the
// scan evaluates them: in their Gate, or in the list of followers they are in.
void LevelizedRun::flag_watched() {
  std::vector<bool> watched(net_.var_count(), false);
  for (std::uint32_t v : watched_) watched[v] = true;
  std::size_t flagged = 0;
  for (std::size_t p = 0; p + 1 < gates_.size(); ++p) {
    Gate& g = gates_[p];
    g.table = watched[g.node] ? g.table | kWatched : g.table & ~kWatched;
    flagged += watched[g.node] ? 1 : 0;
  }
  for (Follower& e : followers_) {
    e.pos_flip = watched[e.node] ? e.pos_flip | 2u : e.pos_flip & ~2u;
    flagged += watched[e.node] ? 1 : 0;
  }
  // One more: the scan writes every change there, and counts the watched ones.
  watched_changed_.assign(flagged + 1, 0);
  watched_count_ = 0;
}

// With deferred followers the few that are kept are scanned like the other nodes, without lists
// of followers, which would cost every change the reads of its offsets (per tact, callgrind,
// s9234: 5 of 79 changes reached a kept follower, and the lists' offsets took 1,430
// instructions). Each variable's readers, a deferred reader replaced by its own readers, are
// listed by position (at the Gate's offsets, read with it), then those of the inputs and
// registers; fan_range_ gives every variable's list.
void LevelizedRun::build_reach_through_deferred(const std::vector<std::uint32_t>& pos) {
  const SweepEquations& eq = *eq_;
  fan_range_.assign(net_.var_count(), {0, 0});
  std::vector<std::uint32_t> chains;
  auto list = [&](std::uint32_t v) {
    const auto begin = static_cast<std::uint32_t>(reach_pos_.size());
    chains.assign(1, v);
    while (!chains.empty()) {
      const std::uint32_t x = chains.back();
      chains.pop_back();
      for (VarId f : net_.fanout(VarId(x))) {
        if (eq.deferred(f.index()))
          chains.push_back(f.index());
        else
          reach_pos_.push_back(pos[f.index()]);
      }
    }
    // A host may read a variable through several of the gates it merged.
    std::sort(reach_pos_.begin() + begin, reach_pos_.end());
    reach_pos_.erase(std::unique(reach_pos_.begin() + begin, reach_pos_.end()), reach_pos_.end());
    fan_range_[v] = {begin, static_cast<std::uint32_t>(reach_pos_.size())};
  };
  for (std::uint32_t p = 0; p + 1 < gates_.size(); ++p) {
    gates_[p].reach = static_cast<std::uint32_t>(reach_pos_.size());
    list(gates_[p].node);
  }
  gates_.back().reach = static_cast<std::uint32_t>(reach_pos_.size());
  for (VarId v : net_.inputs()) list(v.index());
  for (VarId v : net_.registers()) list(v.index());
}

// A dense node costs about 1 ns, a sparse event 8 to 12 (its branches mispredict); so dense pays
// once a fraction of the nodes are pending, a quarter since gates are merged (their hosts' truth
// tables cost a dense node more, and fewer nodes are left). The activity of a circuit varies
// from tact to tact (s13207: 373 to 1524 of 7951 nodes before the deferral), and a switch from
// dense to sparse clears every count, so the choice follows a moving average of the sweeps'
// evaluations rather than the last one. Measured with the merged gates (run --passes 10, us per
// tact, the least of 7 runs, with the threshold at a half, a third, a quarter, a seventh):
// s15850 2.94, 2.87, 2.84, 3.72; s13207 3.40, 3.27, 3.49, 3.49; s38417 10.9, 9.34, 8.84, 8.77;
// s38584 20.7, 11.5, 11.3, 11.5; s5378 3.37, 1.52, 1.50, 1.49. The first run evaluates
// everything anyway.
bool LevelizedRun::sweep_densely(const std::span<const VarId>* changed) const {
  if (options_.sweep != SweepForm::adaptive || changed == nullptr)
    return options_.sweep != SweepForm::sparse;
  return recent_evaluations_ * kDenseFraction >= kRecentWeight * sweep_nodes_;
}

// A changed node (possible through Iterator::run) would have its flag overwritten before its
// readers see it, so such a run stays sparse: false, nothing done. The check rides on the loop
// that raises the flags (per vector, callgrind, c7552: the check's own loop and the flags' loops
// took 1,725 instructions, these two 1,443).
bool LevelizedRun::dense_sweep(IterationResult& r, const std::span<const VarId>* changed) {
  // The inputs' and registers' counts are the sweep's pending flags (dense_sweep.hpp) and zero
  // otherwise: an iteration changes nodes only.
  if (changed != nullptr) {
    bool node = false;
    for (VarId v : *changed) {
      r.changes[v.index()] = 1;
      node |= net_.is_node(v);
    }
    if (node) {
      for (VarId v : *changed) r.changes[v.index()] = 0;
      return false;
    }
  }
  DenseSweep::Tact t{r.state.data(), r.changes.data(), changed == nullptr, scratch_.data()};
  dense_->run(t);
  if (changed != nullptr)
    for (VarId v : *changed) r.changes[v.index()] = 0;
  counts_written_ = true;
  r.evaluations += t.evaluations;
  r.steps += t.steps;
  note_evaluations(t.evaluations, changed == nullptr);
  return true;
}

void LevelizedRun::sweep(IterationResult& r, const std::span<const VarId>* changed) {
  if (sweep_densely(changed) && dense_sweep(r, changed)) return;
  if (counts_written_) {
    // Every count: the others are zero anyway, and one fill costs less than a store per node
    // by position (run --passes 10, s, medians of 5: s15850 0.930 to 0.917, s13207 0.869 to
    // 0.854).
    std::fill(r.changes.begin(), r.changes.end(), 0);
    counts_written_ = false;
  }
  if (!sparse_built_) {
    build_sparse();
    flag_watched();
  }
  std::uint64_t* const bits = sweep_bits_.data();
  bool follow = changed != nullptr;
  if (changed == nullptr) {
    for (std::uint32_t p = 0; p < sweep_nodes_; ++p) set_bit(bits, p);
  } else if (!fan_range_.empty()) {
    // The changed variables' ranges are gathered first, in a loop without a branch, so that
    // their loads overlap, and the empty ones are left out (a flip-flop read by flip-flops
    // only, or by nothing); then the marks (run --passes 4, us per tact, least of 21: s13207
    // 2.58 to 2.49).
    if (ranges_.size() < changed->size()) ranges_.resize(changed->size());
    FanRange* const ranges = ranges_.data();
    const FanRange* const fan_range = fan_range_.data();
    const std::uint32_t* const reach = reach_pos_.data();
    std::size_t n = 0;
    for (VarId v : *changed) {
      ranges[n] = fan_range[v.index()];
      n += ranges[n].begin != ranges[n].end ? 1 : 0;
    }
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = ranges[i].begin; k < ranges[i].end; ++k) set_bit(bits, reach[k]);
  } else {
    const auto offsets = net_.fanout_offsets();
    for (VarId v : *changed) {
      // A changed node (Iterator::run) need not be where its followers put it: no shortcut.
      follow &= !net_.is_node(v);
      for (std::uint32_t k = offsets[v.index()]; k < offsets[v.index() + 1]; ++k)
        set_bit(bits, fan_pos_[k]);
    }
  }
  const std::uint64_t evaluations = !fan_range_.empty() ? scan<true, false>(r)
                                    : follow            ? scan<true, true>(r)
                                                        : scan<false, false>(r);
  note_evaluations(evaluations, changed == nullptr);
}

template <bool kByPosition, bool kFollowers>
std::uint64_t LevelizedRun::scan(IterationResult& r) {
  // Everything the loop reads is hoisted into locals: the stores into the state would otherwise
  // make the compiler reload each vector's data pointer per event.
  std::uint64_t* const bits = sweep_bits_.data();
  const std::size_t words = sweep_bits_.size();
  Value* const state = r.state.data();
  Value* const scratch = scratch_.data();
  std::uint32_t* const changes = r.changes.data();
  const Gate* const gates = gates_.data();
  // What a change makes pending: its readers' positions (by variable), or with the followers
  // those of the readers that are not followers, its own and its followers' (by position).
  const std::uint32_t* const fan_begin = net_.fanout_offsets().data();
  const std::uint32_t* const pend_pos = kByPosition ? reach_pos_.data() : fan_pos_.data();
  const Follower* const followers = followers_.data();
  std::uint64_t* const seen_bits = seen_bits_.data();
  std::size_t touched = touched_count_;
  std::uint32_t* const touched_at = touched_.data();
  std::size_t watched = watched_count_;
  std::uint32_t* const watched_at = watched_changed_.data();
  // Readers sit at higher positions than what they read, so one upward scan settles the tact.
  // The loop counts nothing (the evaluations and steps are counted from seen_bits_ after it):
  // it needs more registers than there are, and what does not fit costs a load and a store.
  const auto end_base = static_cast<std::uint32_t>(words * 64);
  for (std::uint32_t base = 0; base != end_base; base += 64) {
    std::uint64_t word = bits[base >> 6];
    bits[base >> 6] = 0;
    std::uint64_t seen = word;  // every position of the word pending in this tact
    while (word != 0) {
      const std::uint32_t p = base + static_cast<std::uint32_t>(std::countr_zero(word));
      word &= word - 1;
      const Gate& g = gates[p];
      const std::uint32_t v = g.node;
      Value x;
      if ((g.table & kByProgram) == 0) [[likely]] {
        const Value index =
            state[g.arg[0]] | state[g.arg[1]] << 1 | state[g.arg[2]] << 2 | state[g.arg[3]] << 3;
        x = (g.table >> index) & 1;
      } else {
        x = prog_.eval(v, state, scratch);
      }
      if (x == state[v]) continue;
      state[v] = x;
      // A node changes at most once in a sweep, and every count starts at zero.
      changes[v] = 1;
      touched_at[touched++] = v;
      watched_at[watched] = v;
      watched += (g.table & kWatched) >> 16;
      if constexpr (kFollowers) {
        // Each follower is evaluated here, once: its argument changed only now.
        const Follower* e = followers + g.follow;
        const Follower* const e_end = followers + gates[p + 1].follow;
        for (; e != e_end; ++e) {
          const std::uint32_t d = e->node;
          const Value y = x ^ (e->pos_flip & 1);
          const auto c = static_cast<std::uint32_t>(y ^ state[d]);
          state[d] = y;
          changes[d] = c;
          touched_at[touched] = d;
          touched += c;
          watched_at[watched] = d;
          watched += c & (e->pos_flip >> 1);
          set_bit(seen_bits, e->pos_flip >> 2);
        }
      }
      const std::uint32_t* f = pend_pos + (kByPosition ? g.reach : fan_begin[v]);
      const std::uint32_t* const end =
          pend_pos + (kByPosition ? gates[p + 1].reach : fan_begin[v + 1]);
      // Readers in this word join the scan at once, through a register: or'ed into memory and
      // read back, the word waited for the stores of every change before (run --passes 4, us
      // per tact, least of 21: s15850 2.92 to 2.59, s13207 3.32 to 3.13, s9234 1.18 to 1.02).
      // Later words are read when reached.
      for (; f != end; ++f) {
        const std::uint32_t q = *f;
        const std::uint64_t b = std::uint64_t{1} << (q & 63);
        if ((q & ~63u) == base) {
          word |= b;
          seen |= b;
        } else {
          bits[q >> 6] |= b;
        }
      }
    }
    seen_bits[base >> 6] |= seen;
  }
  touched_count_ = touched;
  watched_count_ = watched;
  // Each position is evaluated at most once, a follower's too (its one list).
  std::uint64_t evaluations = 0;
  for (const std::uint64_t seen : seen_bits_) evaluations += ones(seen);
  r.evaluations += evaluations;
  r.steps += count_steps();
  return evaluations;
}

// Branch-free: which ranks the tact reached is as good as random.
std::uint64_t LevelizedRun::count_steps() {
  const std::uint64_t* const seen = seen_bits_.data();
  std::uint64_t steps = 0, any = 0;
  for (const RankSegment& s : rank_segments_) {
    any |= seen[s.word] & s.mask;
    steps += static_cast<std::uint64_t>(any != 0) & s.last;
    any &= std::uint64_t{s.last} - 1;
  }
  std::fill(seen_bits_.begin(), seen_bits_.end(), 0);
  return steps;
}

std::uint32_t LevelizedRun::next_rank(std::uint32_t from) const {
  std::size_t w = from >> 6;
  if (w >= nonempty_.size()) return 0;
  std::uint64_t bits = nonempty_[w] & (~std::uint64_t{0} << (from & 63));
  while (bits == 0) {
    if (++w == nonempty_.size()) return 0;
    bits = nonempty_[w];
  }
  return static_cast<std::uint32_t>(w * 64 + std::countr_zero(bits));
}

bool LevelizedRun::at_round_start() const {
  return pending_total_ == 0 || last_rank_ == 0 || next_rank(last_rank_ + 1) == 0;
}

void LevelizedRun::clear_pending() {
  for (std::uint32_t r = 1; r < bucket_size_.size(); ++r) {
    const std::uint32_t* b = bucket_nodes_.data() + bucket_begin_[r];
    for (std::uint32_t k = 0; k < bucket_size_[r]; ++k) pending_[b[k]] = 0;
    bucket_size_[r] = 0;
  }
  std::fill(nonempty_.begin(), nonempty_.end(), 0);
  pending_total_ = 0;
}

void LevelizedRun::run(IterationResult& r, const std::span<const VarId>* changed) {
  if (sweep_) return sweep(r, changed);
  if (pending_total_ != 0) clear_pending();  // left over by a failed or oscillating run
  last_rank_ = 0;
  over_limit_ = false;
  if (changed == nullptr) {
    for (VarId v : net_.nodes()) schedule(v.index());
  } else {
    for (VarId v : *changed)
      for (VarId f : net_.fanout(v)) schedule(f.index());
  }
  while (pending_total_ != 0) {
    if (over_limit_) return finish_oscillation(r);
    if (!step(r)) return;
  }
}

bool LevelizedRun::step(IterationResult& r) {
  std::uint32_t rk = last_rank_ == 0 ? 0 : next_rank(last_rank_ + 1);
  if (rk == 0) rk = next_rank(1);  // a new round
  const std::uint32_t m = bucket_size_[rk];
  const std::uint32_t* j = bucket_nodes_.data() + bucket_begin_[rk];
  Value* state = r.state.data();
  Value* scratch = scratch_.data();
  std::uint32_t c = 0;
  for (std::uint32_t k = 0; k < m; ++k) {
    const std::uint32_t v = j[k];
    const Value x = prog_.eval(v, state, scratch);
    if (net_.may_fail(VarId(v))) {
      if (auto why = net_.failure(VarId(v), r.state, scratch_)) {
        r.evaluations += k + 1;
        r.status = IterationStatus::failure;
        r.failed = VarId(v);
        r.failure = std::move(*why);
        return false;
      }
    }
    step_node_[c] = v;
    step_value_[c] = x;
    c += x != state[v];
  }
  r.evaluations += m;
  // J leaves its bucket before the commit, which may make some of it pending again.
  for (std::uint32_t k = 0; k < m; ++k) pending_[j[k]] = 0;
  if (options_.observer != nullptr) {
    observed_.clear();
    for (std::uint32_t k = 0; k < m; ++k) observed_.push_back(VarId(j[k]));
  }
  pending_total_ -= m;
  bucket_size_[rk] = 0;
  nonempty_[rk >> 6] &= ~(std::uint64_t{1} << (rk & 63));
  last_rank_ = rk;

  std::uint32_t* changes = r.changes.data();
  const std::uint32_t limit = options_.change_limit;
  for (std::uint32_t i = 0; i < c; ++i) {
    const std::uint32_t v = step_node_[i];
    state[v] = step_value_[i];
    if (changes[v]++ == 0) touched_[touched_count_++] = v;
    if (changes[v] > limit) over_limit_ = true;
    for (VarId f : net_.fanout(VarId(v))) schedule(f.index());
  }
  ++r.steps;
  if (options_.observer != nullptr) {
    observed_changed_.clear();
    for (std::uint32_t i = 0; i < c; ++i) observed_changed_.push_back(VarId(step_node_[i]));
    options_.observer->on_step(r.steps, observed_, observed_changed_, r.state);
  }
  return true;
}

bool LevelizedRun::round(IterationResult& r) {
  do {
    if (pending_total_ == 0) return true;
    if (!step(r)) return true;
  } while (!at_round_start());
  return pending_total_ == 0;
}

// F = one round on (state, pending set), the cycle search of cycle_detect.hpp.
struct LevelizedRun::Rounds {
  LevelizedRun& run;
  IterationResult& r;
  bool at_period_start() const { return run.at_round_start(); }
  bool step() { return !run.step(r) || run.pending_total_ == 0; }
  bool period() { return run.round(r); }
  std::vector<std::uint8_t> mark() const { return run.pending_; }
  bool same(const std::vector<std::uint8_t>& m) const { return run.pending_ == m; }
};

void LevelizedRun::finish_oscillation(IterationResult& r) {
  Rounds rounds{*this, r};
  find_cycle(rounds, r, options_.max_cycle);
}

}  // namespace mvl
