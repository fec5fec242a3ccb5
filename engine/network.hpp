#pragma once
// A system of finite-valued equations x_i = f_i(args): input variables, node variables, and for
// every node one equation evaluated by calling its block. Register variables (the internal state
// R_i of clocked blocks: flip-flops, latches of BLIF and AIGER) hold their value through a tact
// and take the value of their own next-state equation at the tact boundary; within a tact they
// are fixed like inputs, so the equations of system (2) are those of the nodes alone. Arguments
// and fanouts are compressed arrays (CSR) indexed by VarId. Built once by NetworkBuilder,
// immutable afterwards. A gate costs about 65 bytes, its net included: the names in one array
// (name_table.hpp) with a flat index over them, a line and column per variable
// (source_positions.hpp; the file per run of variables), a block id, and one block object for all
// the nodes whose blocks would be equal (Block::shareable).
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/block.hpp"
#include "engine/diagnostic.hpp"
#include "engine/domain.hpp"
#include "engine/ids.hpp"
#include "engine/name_index.hpp"
#include "engine/name_table.hpp"
#include "engine/source_positions.hpp"
#include "engine/value.hpp"

namespace mvl {

enum class VarKind : std::uint8_t { input, node, state };

class Network {
 public:
  Network() = default;
  Network(Network&&) = default;
  Network& operator=(Network&&) = default;

  // Variables ---------------------------------------------------------------------------------
  std::size_t var_count() const { return names_.size(); }
  // Inputs, nodes, registers and outputs in order of declaration.
  std::span<const VarId> inputs() const { return inputs_; }
  std::span<const VarId> nodes() const { return nodes_; }
  std::span<const VarId> registers() const { return registers_; }
  std::span<const VarId> outputs() const { return outputs_; }
  VarKind kind(VarId v) const { return kinds_[v.index()]; }
  bool is_input(VarId v) const { return kind(v) == VarKind::input; }
  // A node: a variable with an equation solved within the tact.
  bool is_node(VarId v) const { return kind(v) == VarKind::node; }
  bool is_register(VarId v) const { return kind(v) == VarKind::state; }
  // The value a register holds before the first tact, and whether the netlist gave it (else it
  // is the domain's unknown value, or its first value when it has none).
  // (0 and false for a variable that is not a register)
  Value initial_value(VarId reg) const;
  bool initial_given(VarId reg) const;
  std::string_view name(VarId v) const { return names_[v.index()]; }
  std::optional<VarId> find(std::string_view name) const;
  SourceLoc loc(VarId v) const;

  // Domains -----------------------------------------------------------------------------------
  std::size_t domain_count() const { return domains_.size(); }
  const Domain& domain_at(DomainId d) const { return *domains_[d.index()]; }
  DomainId domain_id(VarId v) const { return var_domain_[v.index()]; }
  const Domain& domain(VarId v) const { return domain_at(domain_id(v)); }

  // Equations (nodes; for a register, its next-state equation) --------------------------------
  const Block& block(VarId node) const { return *own_blocks_[block_ids_[node.index()]]; }
  // The kind of the node's block ("" for an input).
  const std::string& block_kind(VarId node) const {
    const std::uint32_t b = block_ids_[node.index()];
    return block_kind_names_[b == kNoBlock ? 0 : block_kinds_[b]];
  }
  std::span<const VarId> args(VarId node) const {
    return {arg_ids_.data() + arg_begin_[node.index()],
            arg_ids_.data() + arg_begin_[node.index() + 1]};
  }
  // The nodes whose equations read v, each once, in increasing VarId order (registers, whose
  // equations are evaluated only at the tact boundary, are not listed).
  std::span<const VarId> fanout(VarId v) const {
    return {fanout_ids_.data() + fanout_begin_[v.index()],
            fanout_ids_.data() + fanout_begin_[v.index() + 1]};
  }
  // Every equation's arguments in one array, of which args(v) is a slice; and the offsets of the
  // fanout lists, var_count()+1 of them (fanout(v) is from the v-th to the next). For compiled
  // forms that index the Network's arrays instead of holding copies.
  std::span<const VarId> all_args() const { return arg_ids_; }
  // Where each equation's arguments start in all_args(), var_count()+1 offsets.
  std::span<const std::uint32_t> arg_offsets() const { return arg_begin_; }
  std::span<const std::uint32_t> fanout_offsets() const { return fanout_begin_; }
  std::size_t max_arity() const { return max_arity_; }
  // The node's block may refuse its arguments (Block::may_fail): check failure() after eval.
  bool may_fail(VarId node) const { return may_fail_[node.index()]; }
  // Block::failure of the node's block for its arguments in `state`.
  std::optional<std::string> failure(VarId node, std::span<const Value> state,
                                     std::span<Value> scratch) const {
    auto a = args(node);
    for (std::size_t i = 0; i < a.size(); ++i) scratch[i] = state[a[i].index()];
    return block(node).failure(scratch.first(a.size()));
  }

  // f_node(state): gathers the arguments into scratch (size >= max_arity()) and calls the block.
  Value eval(VarId node, std::span<const Value> state, std::span<Value> scratch) const {
    auto a = args(node);
    for (std::size_t i = 0; i < a.size(); ++i) scratch[i] = state[a[i].index()];
    return block(node).eval(scratch.first(a.size()));
  }

  // A state with every variable at the first value of its domain (code 0), and every register at
  // its initial value.
  State first_state() const;
  std::string format(VarId v, Value code) const { return domain(v).format(code); }

 private:
  friend class NetworkBuilder;

  // Variables first..(the next run's first) are in files_[file].
  struct FileRun {
    std::uint32_t first = 0, file = 0;
  };
  // The position of a register in registers_ (sorted by VarId), registers_.size() for another
  // variable.
  std::size_t register_ordinal(VarId reg) const;

  NameTable names_;
  NameIndex by_name_;  // VarId indices by names_
  SourcePositions locs_;
  std::vector<std::string> files_;
  std::vector<FileRun> file_runs_;
  std::vector<DomainId> var_domain_;
  std::vector<VarKind> kinds_;
  std::vector<Value> initial_;               // by register ordinal
  std::vector<std::uint8_t> initial_given_;  // by register ordinal
  std::vector<VarId> inputs_, nodes_, registers_, outputs_;

  std::vector<std::shared_ptr<const Domain>> domains_;

  // By VarId, into own_blocks_ (4 bytes a variable, where a pointer and a kind id took 10).
  static constexpr std::uint32_t kNoBlock = UINT32_MAX;  // an input's
  std::vector<std::uint32_t> block_ids_;
  std::vector<std::unique_ptr<Block>> own_blocks_;  // each block once, shared ones too
  std::vector<std::uint16_t> block_kinds_;          // by block, into block_kind_names_
  std::vector<std::string> block_kind_names_;       // [0] is "", the kind of inputs
  std::vector<std::uint32_t> arg_begin_;            // var_count()+1 entries
  std::vector<VarId> arg_ids_;
  std::vector<std::uint32_t> fanout_begin_;  // var_count()+1 entries
  std::vector<VarId> fanout_ids_;
  std::vector<bool> may_fail_;  // by VarId
  std::size_t max_arity_ = 0;
};

// A register whose next value is its one argument's, a binary buffer that cannot refuse it and
// has no memory (a D flip-flop): the Simulator copies it at the clock, and the levelized sweep may
// let it read a deferred follower through its root (sweep_equations.hpp).
inline bool copies_its_argument(const Network& net, VarId reg) {
  const BoolForm form = net.block(reg).bool_form();
  return form.op == BoolOp::buf && form.encoding == BoolEncoding::binary &&
         net.args(reg).size() == 1 && !net.may_fail(reg) && net.block(reg).memory_words() == 0;
}

}  // namespace mvl
