// The REPL's tact loop: the Simulator's, plus the record of the steps of a tact (kept as deltas:
// the changed variables and their new values, so a record costs what changed, not a state per
// step) and the input values held between tacts.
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
    : net_(net),
      trace_(std::move(trace)),
      options_(options),
      sim_(net, trace_, observed(options, &recorder_)) {
  inputs_.assign(net.inputs().size(), 0);
  reset();
}

void ReplSimulation::reset() {
  sim_.reset();
  start_ = sim_.state();
  recorder_.clear();
}

void ReplSimulation::set_register(VarId reg, Value v) { sim_.set_register(reg, v); }

const IterationResult& ReplSimulation::settle(bool record) {
  recorder_.clear();
  recorder_.set_enabled(record);
  if (record) {
    start_ = sim_.state();
    const auto ins = net_.inputs();
    for (std::size_t i = 0; i < ins.size(); ++i) start_[ins[i].index()] = inputs_[i];
  }
  const IterationResult& r = sim_.settle(inputs_);
  recorder_.set_enabled(false);
  return r;
}

bool ReplSimulation::clock() { return sim_.clock(); }

void ReplSimulation::set_trace(Trace trace) {
  trace_ = std::move(trace);
  sim_.set_trace(trace_);
}

}  // namespace mvl::cli
