#pragma once
// The equations of a Network compiled for the hot loop of an iteration: per node an opcode (and
// for a table, where it is stored), its arguments read where the Network keeps them, evaluated by
// a switch instead of a virtual call; 1 byte a variable (5 when some node is a table).
//   - A block whose Block::bool_form() names a Boolean function is run by the engine's own code
//     for that function over binary codes or Verilog four-state codes.
//   - Any other block that cannot refuse its arguments and whose argument domains have a small
//     product of sizes (at most kMaxTableEntries) is tabulated once, at build: the output for
//     every combination of argument codes, indexed in mixed radix. Equal tables are stored once.
//   - Everything else keeps the virtual call (Network::eval).
// Immutable after construction; eval() does not allocate.
#include <cstdint>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "engine/ids.hpp"
#include "engine/network.hpp"
#include "engine/value.hpp"

namespace mvl {

class EvalProgram {
 public:
  // Tables of at most this many entries per node are built...
  static constexpr std::uint64_t kMaxTableEntries = 4096;
  // ...and at most this many entries are computed in all (bounds the build time and memory of
  // very large netlists; the rest falls back to the virtual call).
  static constexpr std::uint64_t kMaxTotalTableEntries = std::uint64_t{1} << 24;

  enum class Op : std::uint8_t {
    call,  // the block's virtual eval
    table,
    b_buf,
    b_inv,
    b_and,
    b_nand,
    b_or,
    b_nor,
    b_xor,
    b_xnor,  // binary codes
    q_buf,
    q_inv,
    q_and,
    q_nand,
    q_or,
    q_nor,
    q_xor,
    q_xnor,  // four-state codes
  };

  explicit EvalProgram(const Network& net);

  // f_node(state), the same value as net.eval(node, state, scratch); scratch has at least
  // max(1, net.max_arity()) entries (used by the virtual call only).
  // Inlined into the iteration's inner loop: the call would cost as much as most gates.
  [[gnu::always_inline]] Value eval(std::uint32_t node, const Value* state, Value* scratch) const {
    const Op op = ops_[node];
    const VarId* a = args_ + arg_begin_[node];
    const std::uint32_t n = arg_begin_[node + 1] - arg_begin_[node];
    switch (op) {
      case Op::b_buf:
        return state[a[0].index()];
      case Op::b_inv:
        return state[a[0].index()] ^ 1;
      case Op::b_and:
      case Op::b_nand: {
        Value acc = 1;
        for (std::uint32_t i = 0; i < n; ++i) acc &= state[a[i].index()];
        return op == Op::b_and ? acc : acc ^ 1;
      }
      case Op::b_or:
      case Op::b_nor: {
        Value acc = 0;
        for (std::uint32_t i = 0; i < n; ++i) acc |= state[a[i].index()];
        return op == Op::b_or ? acc : acc ^ 1;
      }
      case Op::b_xor:
      case Op::b_xnor: {
        Value acc = 0;
        for (std::uint32_t i = 0; i < n; ++i) acc ^= state[a[i].index()];
        return op == Op::b_xor ? acc : acc ^ 1;
      }
      case Op::q_buf: {
        const Value x = state[a[0].index()];
        return x >= 2 ? 2 : x;
      }
      case Op::q_inv: {
        const Value x = state[a[0].index()];
        return x >= 2 ? 2 : x ^ 1;
      }
      case Op::q_and:
      case Op::q_nand: {
        // Kleene: any 0 decides; else any unknown (x or z) gives x.
        bool zero = false, unknown = false;
        for (std::uint32_t i = 0; i < n; ++i) {
          const Value x = state[a[i].index()];
          zero |= x == 0;
          unknown |= x >= 2;
        }
        const Value r = zero ? 0 : unknown ? 2 : 1;
        return op == Op::q_and || r == 2 ? r : r ^ 1;
      }
      case Op::q_or:
      case Op::q_nor: {
        bool one = false, unknown = false;
        for (std::uint32_t i = 0; i < n; ++i) {
          const Value x = state[a[i].index()];
          one |= x == 1;
          unknown |= x >= 2;
        }
        const Value r = one ? 1 : unknown ? 2 : 0;
        return op == Op::q_or || r == 2 ? r : r ^ 1;
      }
      case Op::q_xor:
      case Op::q_xnor: {
        Value acc = 0;
        bool unknown = false;
        for (std::uint32_t i = 0; i < n; ++i) {
          const Value x = state[a[i].index()];
          unknown |= x >= 2;
          acc ^= x & 1;
        }
        if (unknown) return 2;
        return op == Op::q_xor ? acc : acc ^ 1;
      }
      case Op::table: {
        const Value* const t = tables_.data() + table_at_[node];  // the weights, then the entries
        std::uint64_t index = 0;
        for (std::uint32_t i = 0; i < n; ++i) index += state[a[i].index()] * t[i];
        return t[n + index];
      }
      case Op::call:
        break;
    }
    return net_->eval(VarId(node), std::span<const Value>(state, net_->var_count()),
                      std::span<Value>(scratch, net_->max_arity() == 0 ? 1 : net_->max_arity()));
  }

  Op op(std::uint32_t node) const { return ops_[node]; }
  // A binary Boolean gate of n arguments is symmetric: bit k of its table is its value when k of
  // the arguments are 1. nullopt for the other operations (and buf or inv with n != 1).
  static std::optional<std::uint32_t> ones_table(Op op, unsigned n);
  // How the nodes were compiled, for tests and reports.
  std::size_t count(Op op) const;
  std::size_t table_entries() const { return tables_.size(); }  // weights included

 private:
  bool try_tabulate(VarId node, std::uint64_t& budget);
  std::uint32_t store_table(std::vector<Value>&& table);

  const Network* net_;
  // By VarId index (inputs: call, unused). A table node's table is at tables_[table_at_[node]]
  // (table_at_ is empty while no node has one: a binary netlist's program is a byte a variable).
  std::vector<Op> ops_;
  std::vector<std::uint32_t> table_at_;
  // The Network's arguments (all_args()) and their offsets (arg_offsets()): shared, not copied.
  const VarId* args_;
  const std::uint32_t* arg_begin_;
  // Per table: the mixed-radix weight of each argument, then the entries (one block, stored once
  // for every node with the same weights and entries).
  std::vector<Value> tables_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> dedup_;  // build only: by hash
};

}  // namespace mvl
