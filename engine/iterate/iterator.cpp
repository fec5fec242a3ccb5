// The iteration engine (spec "Iteration methods": generalized iteration with a trace). The
// constructor flattens one period of the trace into CSR arrays and sizes every buffer once;
// run() applies steps (iteration_run.cpp) until the run is solved or a variable passes the change
// limit, and then hands over to the cycle detection (cycle_detect.cpp). The levelized trace has
// its own engine (levelized_run.cpp), built here once with its compiled program.
#include "engine/iterate/iterator.hpp"

#include <algorithm>
#include <atomic>

#include "engine/iterate/cycle_detect.hpp"
#include "engine/iterate/iteration_run.hpp"
#include "engine/iterate/levelized_run.hpp"

namespace mvl {

namespace {

// Unique over the process, so that a result filled by another Iterator never passes for ours.
std::uint64_t next_token() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

}  // namespace

Iterator::~Iterator() = default;
Iterator::Iterator(Iterator&&) noexcept = default;

bool Iterator::sweeps() const { return levelized_ && levelized_->sweeps(); }

void Iterator::complete(State& state) const {
  if (levelized_) levelized_->complete(state.data());
}

bool Iterator::defers() const { return levelized_ && levelized_->defers(); }

std::optional<std::pair<VarId, Value>> Iterator::deferred_root(VarId v) const {
  if (!levelized_) return std::nullopt;
  const auto r = levelized_->deferred_root(v.index());
  if (!r) return std::nullopt;
  return std::pair(r->root, r->flip);
}

void Iterator::watch(std::span<const VarId> vars) {
  if (levelized_) levelized_->watch(vars);
}

std::optional<std::span<const std::uint32_t>> Iterator::changed_watched() const {
  if (!lists_changes() || !levelized_->watching()) return std::nullopt;
  return levelized_->watched_changed();
}

bool Iterator::lists_changes() const { return sweeps() && !levelized_->counts_written(); }

const EvalProgram* Iterator::program() const {
  return levelized_ ? &levelized_->program() : nullptr;
}

Iterator::Iterator(const Network& net, Trace trace, IterationOptions options)
    : net_(net), trace_(std::move(trace)), options_(options) {
  const std::size_t vars = net_.var_count();
  // The levelized trace runs in its own LevelizedRun: the steps and buffers below, 32 bytes per
  // variable, are for the other traces only.
  const bool levelized = trace_.kind() == TraceKind::levelized;
  std::vector<std::uint8_t> seen(vars, 0);
  std::size_t widest = net_.nodes().size();
  step_begin_.push_back(0);
  for (const auto& subset : trace_.period()) {
    const std::size_t begin = step_nodes_.size();
    for (VarId v : subset) {
      // Only equations can be recomputed; Trace::parse reports anything else, this keeps a trace
      // built by hand from reaching a missing block.
      if (!v.valid() || v.index() >= vars || !net_.is_node(v)) continue;
      if (!levelized) step_nodes_.push_back(v);
      if (!seen[v.index()]) {
        seen[v.index()] = 1;
        ++cover_target_;
      }
    }
    widest = std::max(widest, step_nodes_.size() - begin);
    step_begin_.push_back(static_cast<std::uint32_t>(step_nodes_.size()));
  }
  scratch_.resize(std::max<std::size_t>(net_.max_arity(), 1));
  if (levelized) {
    levelized_ = std::make_unique<LevelizedRun>(net_, trace_.ranks(), options_);
    trace_.release_levelized_schedule();
    return;
  }
  next_.resize(widest);
  changed_.reserve(widest);
  current_.reserve(widest);
  pending_.reserve(widest);
  stamp_.assign(vars, 0);
  pending_stamp_.assign(vars, 0);
}

IterationResult Iterator::run(State start) { return run_from(std::move(start), nullptr); }

IterationResult Iterator::run(State start, std::span<const VarId> changed) {
  return run_from(std::move(start), &changed);
}

IterationResult Iterator::run_from(State start, const std::span<const VarId>* changed) {
  IterationResult r;
  start.resize(net_.var_count(), 0);
  r.state = std::move(start);
  r.changes.assign(net_.var_count(), 0);
  // Nothing to recompute (no nodes): the start is the solution, after 0 steps.
  if (cover_target_ == 0) return r;
  if (levelized_) {
    levelized_->clear_touched();
    r.run_token = last_token_ = next_token();
    levelized_->run(r, changed);
    return r;
  }

  IterationRun run(*this, r, changed);
  if (run.nothing_to_do()) return r;
  while (!run.over_limit())
    if (run.step()) return r;
  finish_oscillation(run);
  return r;
}

}  // namespace mvl

namespace mvl {

void Iterator::rerun(IterationResult& result) { rerun_from(result, nullptr); }

void Iterator::rerun(IterationResult& result, std::span<const VarId> changed) {
  rerun_from(result, &changed);
}

void Iterator::rerun_from(IterationResult& r, const std::span<const VarId>* changed) {
  if (!levelized_) {
    r = run_from(std::move(r.state), changed);
    return;
  }
  const std::size_t vars = net_.var_count();
  if (r.run_token != 0 && r.run_token == last_token_ && r.changes.size() == vars) {
    for (std::uint32_t v : levelized_->touched()) r.changes[v] = 0;
  } else {
    r.changes.assign(vars, 0);
  }
  levelized_->clear_touched();
  r.state.resize(vars, 0);
  r.status = IterationStatus::solved;
  r.steps = r.evaluations = 0;
  r.oscillating.clear();
  r.cycle.clear();
  r.failed = VarId();
  r.failure.clear();
  r.run_token = last_token_ = next_token();
  if (cover_target_ == 0) return;
  levelized_->run(r, changed);
}

}  // namespace mvl
