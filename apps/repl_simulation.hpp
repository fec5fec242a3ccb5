#pragma once
// The tact loop of the REPL: the Simulator (engine/simulate/simulator.hpp: settle, sample, clock,
// memories included) with what a debugger adds to it: input values set between tacts and applied
// by the next settle, registers that can be overwritten, a trace that can be changed without
// losing the state, and a record of every iteration step of a tact, so that the steps can be
// shown one at a time (substep).
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "engine/iterate/iterator.hpp"
#include "engine/iterate/trace.hpp"
#include "engine/network.hpp"
#include "engine/simulate/simulator.hpp"
#include "engine/value.hpp"

namespace mvl::cli {

// Records the steps of one iteration (when enabled) and passes every step on to another
// observer (the VCD writer's) when one is set.
class StepRecorder final : public StepObserver {
 public:
  // Changes and evaluated variables kept at most over one tact; beyond, the record is truncated.
  static constexpr std::size_t kMaxEntries = std::size_t{1} << 22;

  void on_step(std::uint64_t step, std::span<const VarId> evaluated, std::span<const VarId> changed,
               std::span<const Value> state) override;
  void clear();
  void set_enabled(bool on) { enabled_ = on; }
  void set_next(StepObserver* next) { next_ = next; }

  std::size_t size() const { return steps_.size(); }
  bool truncated() const { return truncated_; }
  std::uint64_t number(std::size_t i) const { return steps_[i].number; }
  std::span<const VarId> evaluated(std::size_t i) const;
  std::span<const VarId> changed(std::size_t i) const;
  // The new values of changed(i), in the same order.
  std::span<const Value> values(std::size_t i) const;
  // How many equations step i evaluated (also when the record of their names was cut short).
  std::size_t evaluated_count(std::size_t i) const { return steps_[i].evaluated_count; }

 private:
  struct Step {
    std::uint64_t number;
    std::size_t evaluated_count;
    std::uint32_t evaluated_begin, evaluated_end, changed_begin, changed_end;
  };
  bool enabled_ = false;
  bool truncated_ = false;
  StepObserver* next_ = nullptr;
  std::vector<Step> steps_;
  std::vector<VarId> evaluated_, changed_;
  std::vector<Value> values_;
};

class ReplSimulation {
 public:
  ReplSimulation(const Network& net, Trace trace, IterationOptions options);
  // The iterator points at the recorder inside: not copied, not moved.
  ReplSimulation(const ReplSimulation&) = delete;
  ReplSimulation& operator=(const ReplSimulation&) = delete;

  // Tact 0 next: registers at their initial values, nodes at their first values. The input
  // values as set are kept.
  void reset();
  // The input values the next settle applies, one per input in declaration order.
  std::span<const Value> inputs() const { return inputs_; }
  void set_input(std::size_t position, Value v) { inputs_[position] = v; }
  // Overwrites a register's value now (it holds it through the next tact).
  void set_register(VarId reg, Value v);
  // Applies the inputs and solves the tact from the current state; with record, every step is
  // kept in recorder() and the start state in start().
  const IterationResult& settle(bool record);
  // The tact boundary: every register takes its next-state value (false, nothing changed and
  // the failure in last(), when a register's block refuses its arguments).
  bool clock();
  // Another trace from the next settle on; the state is kept.
  void set_trace(Trace trace);

  const Network& network() const { return net_; }
  const Trace& trace() const { return trace_; }
  const IterationOptions& options() const { return options_; }
  // Where the simulation is: after settle, the tact's final state; after clock, with the
  // registers at their new values.
  const State& state() const { return sim_.state(); }
  const IterationResult& last() const { return sim_.last(); }
  const State& start() const { return start_; }
  const StepRecorder& recorder() const { return recorder_; }
  void set_step_observer(StepObserver* next) { recorder_.set_next(next); }
  std::uint64_t tact() const { return sim_.tact(); }  // tacts settled since reset

 private:
  static IterationOptions observed(IterationOptions options, StepObserver* recorder) {
    options.observer = recorder;
    return options;
  }

  const Network& net_;
  Trace trace_;
  IterationOptions options_;
  StepRecorder recorder_;
  Simulator sim_;  // its iterator reports to recorder_
  State start_;
  std::vector<Value> inputs_;
};

}  // namespace mvl::cli
