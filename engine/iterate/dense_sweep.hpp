#pragma once
// Private to engine/iterate: the levelized sweep (levelized_run.hpp) computed for every node of
// the tact at once, for tacts where most nodes are pending anyway. A sparse sweep pays per event
// for the branches it cannot predict: which node is next, which operation it has, whether its
// value changed. Here every node is evaluated, in runs of one rank, operation and arity, each a
// loop without those branches. A node that is not pending (none of its arguments changed in this
// tact) recomputes the value it has, since the start solved the system; so every node commits what
// it computes, and its pending flag only decides whether it counts an evaluation. The result
// (state, change counts, evaluations, steps) is the sparse sweep's exactly; only the work differs.
//
// The nodes come in the sweep's order (by rank, and within a rank by operation and arity).
#include <cstdint>
#include <span>
#include <vector>

#include "engine/compiled/eval_program.hpp"
#include "engine/network.hpp"

namespace mvl {

class DenseSweep {
 public:
  // The nodes (VarId indices) in the sweep's order, and their ranks.
  DenseSweep(const Network& net, const EvalProgram& prog, std::span<const std::uint32_t> nodes,
             std::span<const std::uint32_t> ranks);

  struct Tact {
    Value* state;            // by VarId index
    std::uint32_t* changes;  // by VarId index: every node's is written (0 or 1)
    // By VarId index: 1 for the inputs and registers that changed since the last tact, 0 for the
    // other ones; the nodes' entries are written here. Ignored (every node pending) when all.
    std::uint8_t* changed;
    bool all;
    Value* scratch;  // max(1, max_arity) entries, for the virtual call
    std::uint64_t evaluations = 0;
    std::uint64_t steps = 0;
  };
  void run(Tact& t) const;

 private:
  using Op = EvalProgram::Op;
  struct Run;
  // The loop that runs one run; chosen at construction, so a run costs one indirect call.
  using Kernel = std::uint64_t (DenseSweep::*)(const Run&, Tact&) const;
  struct Run {
    Op op;
    bool by_program;  // evaluated by EvalProgram::eval, each node over its own arguments
    std::uint32_t arity;
    std::uint32_t rank;
    std::uint32_t begin, end;   // positions
    std::uint32_t arg_begin;    // into args_: arity entries per position (fixed loops only)
    Kernel kernel, all_kernel;  // a tact with some nodes pending, a tact with all
  };
  // A Boolean gate (compiled/bool_folds.hpp) of arity kArity, 0: the run's, known at run time.
  template <class Fold, Value kFlip, unsigned kArity, bool kAll>
  std::uint64_t fixed(const Run& run, Tact& t) const;
  template <bool kAll>
  std::uint64_t generic(const Run& run, Tact& t) const;
  template <class Fold, Value kFlip, bool kAll>
  static Kernel by_arity(std::uint32_t arity);
  template <bool kAll>
  static Kernel kernel_for(const Run& run);

  const Network& net_;
  const EvalProgram& prog_;
  std::vector<Run> runs_;
  std::vector<std::uint32_t> out_;   // by position: the node's VarId index
  std::vector<std::uint32_t> args_;  // fixed loops: the arguments' VarId indices
};

}  // namespace mvl
