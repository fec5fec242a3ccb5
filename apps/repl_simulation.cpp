// The REPL's tact loop (spec "The simulation algorithm", steps 1-6), the same as Simulator's:
// settle applies the input values and solves the tact from the previous tact's state (the event
// trace seeded with the inputs and registers that changed, step 3), clock moves every register to
// its next-state value at once. It is kept here rather than wrapped around Simulator because a
// debugger needs what a batch run does not: overwriting registers, changing the trace mid-run,
// and recording the steps of a tact (kept as deltas: the changed variables and their new values,
// so a record costs what changed, not a state per step).
#include "apps/repl_simulation.hpp"

#include <algorithm>

namespace mvl::cli {

void StepRecorder::on_step(std::uint64_t step, std::span<const VarId> evaluated,
                           std::span<const VarId> changed, std::span<const Value> state) {
  if (next_ != nullptr) next_->on_step(step, evaluated, changed, state);
  if (!enabled_ || truncated_) return;
  if (evaluated_.size() + changed_.size() + evaluated.size() + changed.size() > kMaxEntries) {
    truncated_ = true;
    return;
  }
  Step s{step,
         evaluated.size(),
         static_cast<std::uint32_t>(evaluated_.size()),
         0,
         static_cast<std::uint32_t>(changed_.size()),
         0};
  evaluated_.insert(evaluated_.end(), evaluated.begin(), evaluated.end());
  for (VarId v : changed) {
    changed_.push_back(v);
    values_.push_back(state[v.index()]);
  }
  s.evaluated_end = static_cast<std::uint32_t>(evaluated_.size());
  s.changed_end = static_cast<std::uint32_t>(changed_.size());
  steps_.push_back(s);
}

void StepRecorder::clear() {
  truncated_ = false;
  steps_.clear();
  evaluated_.clear();
  changed_.clear();
  values_.clear();
}

std::span<const VarId> StepRecorder::evaluated(std::size_t i) const {
  return std::span<const VarId>(evaluated_)
      .subspan(steps_[i].evaluated_begin, steps_[i].evaluated_end - steps_[i].evaluated_begin);
}

std::span<const VarId> StepRecorder::changed(std::size_t i) const {
  return std::span<const VarId>(changed_).subspan(steps_[i].changed_begin,
                                                  steps_[i].changed_end - steps_[i].changed_begin);
}

std::span<const Value> StepRecorder::values(std::size_t i) const {
  return std::span<const Value>(values_).subspan(steps_[i].changed_begin,
                                                 steps_[i].changed_end - steps_[i].changed_begin);
}

ReplSimulation::ReplSimulation(const Network& net, Trace trace, IterationOptions options)
    : net_(net), trace_(std::move(trace)), options_(options) {
  options_.observer = &recorder_;
  iterator_ = std::make_unique<Iterator>(net_, trace_, options_);
  scratch_.resize(std::max<std::size_t>(net.max_arity(), 1));
  next_regs_.resize(net.registers().size());
  inputs_.assign(net.inputs().size(), 0);
  reset();
}

void ReplSimulation::reset() {
  last_ = IterationResult{};
  last_.state = net_.first_state();
  start_ = last_.state;
  recorder_.clear();
  fresh_ = true;
  changed_.clear();
  tact_ = 0;
}

void ReplSimulation::set_register(VarId reg, Value v) {
  Value& slot = last_.state[reg.index()];
  if (slot == v) return;
  slot = v;
  changed_.push_back(reg);
}

const IterationResult& ReplSimulation::settle(bool record) {
  State state = std::move(last_.state);
  const auto ins = net_.inputs();
  for (std::size_t i = 0; i < ins.size(); ++i) {
    Value& v = state[ins[i].index()];
    if (v == inputs_[i]) continue;
    v = inputs_[i];
    changed_.push_back(ins[i]);
  }
  recorder_.clear();
  recorder_.set_enabled(record);
  if (record) start_ = state;
  last_ = fresh_ ? iterator_->run(std::move(state)) : iterator_->run(std::move(state), changed_);
  recorder_.set_enabled(false);
  fresh_ = last_.status != IterationStatus::solved;
  changed_.clear();
  ++tact_;
  return last_;
}

bool ReplSimulation::clock() {
  const auto regs = net_.registers();
  for (std::size_t i = 0; i < regs.size(); ++i) {
    next_regs_[i] = net_.eval(regs[i], last_.state, scratch_);
    if (!net_.may_fail(regs[i])) continue;
    if (auto why = net_.failure(regs[i], last_.state, scratch_)) {
      last_.status = IterationStatus::failure;
      last_.failed = regs[i];
      last_.failure = std::move(*why);
      return false;
    }
  }
  for (std::size_t i = 0; i < regs.size(); ++i) set_register(regs[i], next_regs_[i]);
  return true;
}

void ReplSimulation::set_trace(Trace trace) {
  trace_ = std::move(trace);
  iterator_ = std::make_unique<Iterator>(net_, trace_, options_);
}

}  // namespace mvl::cli
