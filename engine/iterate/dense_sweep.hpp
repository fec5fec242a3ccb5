#pragma once
// Private to engine/iterate: the levelized sweep (levelized_run.hpp) computed for every node of
// the tact at once, for tacts where a quarter of the nodes or more are pending. A sparse sweep pays
// per event for the branches it cannot predict: which node is next, whether its value changed,
// which readers it has. Here every node is evaluated, in runs of one rank and width (one operation
// and arity, or a table run of gates padded to its width), each a loop without those branches. A
// node that is not pending (none of its arguments changed in this tact) recomputes the value it
// has, since the start solved the system; so every node commits what it computes, and its pending
// flag only decides whether it counts an evaluation. The result (state, change counts, evaluations,
// steps) is the sparse sweep's exactly; only the work differs.
//
// The change counts are the pending flags: a node's count is written (0 or 1) before any reader
// reads it, since readers have higher ranks, and the caller raises the counts of the inputs and
// registers that changed to 1 for the sweep.
//
// The nodes come in the sweep's order (by rank, and within a rank by arity and operation); within
// a rank their order is free, since no node reads one of its own rank. Each computes what the
// SweepEquations say: a gate that reads a deferred follower's root inverted, or a host of merged
// gates, runs in a truth-table run of its arity.
#include <cstdint>
#include <span>
#include <vector>

#include "engine/compiled/eval_program.hpp"
#include "engine/iterate/sweep_equations.hpp"
#include "engine/network.hpp"

namespace mvl {

class DenseSweep {
 public:
  // The nodes (VarId indices) in the sweep's order, and their ranks.
  DenseSweep(const Network& net, const EvalProgram& prog, const SweepEquations& eq,
             std::span<const std::uint32_t> nodes, std::span<const std::uint32_t> ranks);

  struct Tact {
    Value* state;  // by VarId index
    // By VarId index: 1 for the inputs and registers that changed since the last tact, 0 for the
    // other ones; every node's is written (0 or 1). Ignored (every node pending) when all.
    std::uint32_t* changes;
    bool all;
    Value* scratch;  // max(1, max_arity) entries, for the virtual call
    std::uint64_t evaluations = 0;
    std::uint64_t steps = 0;
  };
  void run(Tact& t) const;
  std::size_t runs() const { return runs_.size(); }
  // The nodes (VarId indices) in the order of the records: by rank as given, each rank's nodes in
  // the order of its runs.
  std::vector<std::uint32_t> nodes() const;
  // The nodes of the truth-table runs (SweepEquations::needs_table), by position in nodes(): the
  // table over sum(arg_i << i) as SweepEquations::table has it (over 2^arity bits) and the
  // arguments. The records hold the hosts' equations once SweepEquations::release_hosts().
  struct TruthRecord {
    std::uint32_t position, table, arity;
    std::uint32_t arg[4];
  };
  std::vector<TruthRecord> truth_records() const;

  // A fixed loop over a run's records: (arity + 1) VarId indices each, the node then its
  // arguments. Returns how many nodes were pending. Chosen at construction. from_solution: the
  // tact is not `all`, so the start solved the system and the flags are exact.
  using Kernel = std::uint64_t (*)(const std::uint32_t* rec, const std::uint32_t* end,
                                   std::uint32_t arity, bool from_solution, Value* state,
                                   std::uint32_t* changes);

 private:
  struct Run {
    Kernel kernel;        // nullptr: by EvalProgram::eval, the records are the nodes alone
    std::uint32_t arity;  // of every node (fixed loops only)
    std::uint32_t rank;
    std::uint32_t begin, end;  // into records_
    std::uint32_t nodes;
  };
  std::uint64_t by_program(const Run& run, Tact& t) const;
  // The node's record (its VarId index or'ed with its table, then its arguments, the first
  // repeated up to width) at the end of the last run, or of a new one when the kernel, the width
  // or the rank differ; append_truth: in a truth-table run (dense_sweep.cpp, truth()).
  void append(std::uint32_t node, std::uint32_t rank, Kernel kernel, std::uint32_t table,
              std::uint32_t width);
  void append_truth(std::uint32_t node, std::uint32_t rank, std::uint32_t arity);
  // The last run when it has this kernel, arity and rank, else a new one.
  void open_run(std::uint32_t rank, Kernel kernel, std::uint32_t arity);
  // The node's arguments, the first repeated up to width.
  void push_args(std::uint32_t node, std::uint32_t width);

  const Network& net_;
  const EvalProgram& prog_;
  const SweepEquations& eq_;
  std::vector<Run> runs_;
  std::vector<std::uint32_t> records_;
};

}  // namespace mvl
