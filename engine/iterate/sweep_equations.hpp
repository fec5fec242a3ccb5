#pragma once
// Private to engine/iterate: the equations as the levelized sweep (levelized_run.hpp) reads them.
// Without deferral they are the Network's. With IterationOptions::defer_internal, a follower (a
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
//
// A gate is merged too: a binary Boolean gate of 1 to 4 arguments that one gate alone reads
// (through deferred followers or not; no output, no register) is deferred into that reader, its
// host, when the host's arguments, each merged gate replaced by its own, number 4 or fewer: the
// host then reads those (its leaves) through one truth table, in which the merged gates and the
// chains' flips are composed. Its leaves are never deferred. A gate that nothing reads (no output,
// no register, no gate) is deferred with no host. This defers 41 to 52 % of the gates of s9234,
// s13207 and s15850 that are not deferred followers (1,045 of 2,049; 1,112 of 2,694; 1,848 of
// 3,535; SweepEquations.DefersOnTheIscasCircuits): the sweep evaluates one node where it evaluated
// two or three. The merge takes a network without feedback among its nodes, as the sweep does (a
// node on a cycle is neither merged nor a host).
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

  bool deferred(std::uint32_t v) const { return bit(deferred_bits_, v); }
  // The deferred followers and gates.
  std::size_t deferred_count() const { return completion_.size(); }
  // A deferred follower's root and flip (its value is the root's xor the flip); nullopt for any
  // other variable.
  struct Root {
    VarId root;
    Value flip;
  };
  std::optional<Root> root(std::uint32_t v) const;
  // What node v computes from its arity(v) arguments arg(v, i). A node that is not a host:
  // op(v) over its own arguments, a deferred follower replaced by its root, argument i inverted
  // where bit i of flips(v) is set; a follower whose argument is deferred takes its chain's flip
  // into its operation (a buffer becomes an inverter), so only gates of 2 to 4 arguments have
  // flips. Computed when asked (at construction of the sweep's forms), so that deferral costs no
  // copy of the arguments. A host: its leaves (2 to 4, the first repeated when there is one).
  // table(v), for a binary Boolean gate of 1 to 4 arguments, is its truth table as
  // truth_table() has it (over 4 slots, bit sum(arg(v, i) << i)); needs_table(v): op(v) alone
  // does not say what v computes (a host, or flips).
  std::size_t arity(std::uint32_t v) const;
  VarId arg(std::uint32_t v, std::size_t i) const;
  Op op(std::uint32_t v) const;
  std::uint32_t flips(std::uint32_t v) const;
  std::optional<std::uint32_t> table(std::uint32_t v) const;
  bool needs_table(std::uint32_t v) const { return bit(host_bits_, v) || flips(v) != 0; }
  bool hosts(std::uint32_t v) const { return bit(host_bits_, v); }
  // Frees the hosts' equations, which the dense form's records hold (DenseSweep::truth_records):
  // 28 bytes a host. arity, arg and table are not asked of a host afterwards.
  void release_hosts() { std::vector<Host>().swap(hosts_); }
  // Writes every deferred node's value (its Network equation, after those it reads).
  void complete(Value* state) const {
    for (const std::uint32_t v : completion_) state[v] = prog_.eval(v, state, nullptr);
  }

 private:
  const Network& net_;
  const EvalProgram& prog_;
  // By node, for binary search (root()): 8 bytes a deferred follower, and the bitmap a bit a
  // variable (nothing without deferral). root_flip: the root's VarId index << 1 | the flip.
  struct Deferred {
    std::uint32_t node, root_flip;
  };
  std::vector<Deferred> deferred_;  // filled in the order of nodes(), which is VarId order
  std::vector<std::uint64_t> deferred_bits_;
  // The deferred nodes in an order in which each comes after the deferred nodes it reads.
  std::vector<std::uint32_t> completion_;
  // By node, for binary search: 28 bytes a host, and the bitmap a bit a variable.
  struct Host {
    std::uint32_t node, table, arity;
    std::uint32_t leaf[4];
  };
  std::vector<Host> hosts_;
  std::vector<std::uint64_t> host_bits_;
  const Host* host(std::uint32_t v) const;
  static bool bit(const std::vector<std::uint64_t>& bits, std::uint32_t v) {
    return !bits.empty() && ((bits[v >> 6] >> (v & 63)) & 1) != 0;
  }
  void merge_gates(const std::vector<std::uint8_t>& kept, const std::vector<std::uint32_t>& root,
                   const std::vector<std::uint8_t>& flip);
};

}  // namespace mvl
