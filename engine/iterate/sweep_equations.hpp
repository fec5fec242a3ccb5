#pragma once
// Private to engine/iterate: the equations as the levelized sweep (levelized_run.hpp) reads them.
// Without deferral they are the Network's. With IterationOptions::defer_followers, a follower (a
// binary gate of one argument whose value is a bijection of it: a buffer or an inverter) is
// deferred when only binary Boolean gates of 1 to 4 arguments read it (no register, no output, no
// other block): the sweep neither evaluates nor writes it. Each of its readers reads instead the
// root of its chain (the first variable up the chain that is not deferred) through the chain's
// flips composed, folded into the reader's truth table; so the sweep computes every other value
// exactly as before, and a deferred follower's own value, its root's xor its flip, is written
// when asked (complete()). A register that copies its argument (a binary buffer of one argument
// that cannot refuse it and has no memory: the Simulator's D flip-flop) reads it as root(), so it
// does not keep it either. Three fifths of the gates of s5378, s9234, s13207, s15850 and s38417
// are inverters, nearly all of them read by gates and flip-flops only.
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/compiled/eval_program.hpp"
#include "engine/ids.hpp"
#include "engine/network.hpp"
#include "engine/value.hpp"

namespace mvl {

class SweepEquations {
 public:
  using Op = EvalProgram::Op;
  SweepEquations(const Network& net, const EvalProgram& prog, bool defer);

  // The truth table of a binary Boolean gate of 1 to 4 arguments over 4 slots, bit
  // sum(arg_i << i) its value, the slots past n repeating the first, argument i read inverted
  // where bit i of flips is set; nullopt for any other operation.
  static std::optional<std::uint32_t> truth_table(Op op, unsigned n, std::uint32_t flips = 0);
  // For a follower (a gate of one argument whose value is a bijection of it), 2 | its value with
  // its argument at 0; else 0.
  static std::uint8_t follows(Op op, std::size_t arity);

  bool deferred(std::uint32_t v) const {
    return !deferred_bits_.empty() && ((deferred_bits_[v >> 6] >> (v & 63)) & 1) != 0;
  }
  std::size_t deferred_count() const { return deferred_.size(); }
  // A deferred follower's root and flip (its value is the root's xor the flip); nullopt for any
  // other variable.
  struct Root {
    VarId root;
    Value flip;
  };
  std::optional<Root> root(std::uint32_t v) const;
  // What node v computes: op(v) over its arity(v) arguments arg(v, i) (a deferred one replaced
  // by its root), argument i inverted where bit i of flips(v) is set. A follower whose argument
  // is deferred takes its chain's flip into its operation (a buffer becomes an inverter), so only
  // gates of 2 to 4 arguments have flips. Computed when asked (at construction of the sweep's
  // forms), so that deferral costs no copy of the arguments.
  std::size_t arity(std::uint32_t v) const { return net_.args(VarId(v)).size(); }
  VarId arg(std::uint32_t v, std::size_t i) const;
  Op op(std::uint32_t v) const;
  std::uint32_t flips(std::uint32_t v) const;
  // Writes every deferred follower's value from its root's.
  void complete(Value* state) const {
    for (const Deferred& d : deferred_) state[d.node] = state[d.root_flip >> 1] ^ (d.root_flip & 1);
  }

 private:
  const Network& net_;
  const EvalProgram& prog_;
  // By node, for binary search (root()): 8 bytes a deferred follower, and the bitmap a bit a
  // variable (nothing without deferral). root_flip: the root's VarId index << 1 | the flip.
  struct Deferred {
    std::uint32_t node, root_flip;
  };
  std::vector<Deferred> deferred_;
  std::vector<std::uint64_t> deferred_bits_;
};

}  // namespace mvl
