// Compiling a Network's equations into an evaluation program (see eval_program.hpp; spec
// "Iteration methods": the program only computes f_i, scheduling stays with the trace). Each
// equation gets the cheapest exact evaluator:
//   1. Block::bool_form(): the engine's own switch for that Boolean function, over binary codes
//      (0 false, 1 true; a 2-valued domain) or four-state codes (0, 1, x = 2, z = 3 read as x:
//      the Kleene extension, as IEEE 1364 gate tables). A block that may fail is never compiled
//      this way: its failure() has to be asked after every evaluation.
//   2. A table of the block's outputs over every combination of argument codes, built by calling
//      the block once per combination, when the product of the argument domain sizes is at most
//      kMaxTableEntries, the block cannot fail, and the total budget of computed entries is not
//      spent. Blocks are pure (engine/block.hpp), so the table is the function. Identical tables
//      (the same gate kind over the same domains, repeated all over a netlist) are stored once.
//   3. The virtual call.
#include "engine/compiled/eval_program.hpp"

#include <algorithm>

namespace mvl {

namespace {

EvalProgram::Op compiled_op(BoolForm form) {
  using Op = EvalProgram::Op;
  const bool q = form.encoding == BoolEncoding::four_state;
  switch (form.op) {
    case BoolOp::buf:
      return q ? Op::q_buf : Op::b_buf;
    case BoolOp::inv:
      return q ? Op::q_inv : Op::b_inv;
    case BoolOp::and_:
      return q ? Op::q_and : Op::b_and;
    case BoolOp::nand:
      return q ? Op::q_nand : Op::b_nand;
    case BoolOp::or_:
      return q ? Op::q_or : Op::b_or;
    case BoolOp::nor:
      return q ? Op::q_nor : Op::b_nor;
    case BoolOp::xor_:
      return q ? Op::q_xor : Op::b_xor;
    case BoolOp::xnor:
      return q ? Op::q_xnor : Op::b_xnor;
    case BoolOp::none:
      break;
  }
  return Op::call;
}

std::uint64_t hash_table(const std::vector<Value>& t) {
  std::uint64_t h = 0xCBF29CE484222325ull ^ t.size();
  for (Value v : t) h = (h ^ v) * 0x100000001B3ull;
  return h;
}

}  // namespace

EvalProgram::EvalProgram(const Network& net)
    : net_(&net), args_(net.all_args().data()), arg_begin_(net.arg_offsets().data()) {
  const std::size_t vars = net.var_count();
  ops_.assign(vars, Op::call);
  std::uint64_t budget = kMaxTotalTableEntries;
  auto compile = [&](VarId v) {
    const auto a = net.args(v);
    if (net.may_fail(v)) return;  // failure() must see every evaluation: keep the call
    if (net.block(v).memory_words() != 0) return;  // a memory: clocked by the Simulator itself
    const Op op = compiled_op(net.block(v).bool_form());
    // A one-argument function needs its argument; buf and inv need exactly one.
    const bool unary = op == Op::b_buf || op == Op::b_inv || op == Op::q_buf || op == Op::q_inv;
    if (op != Op::call && !a.empty() && (!unary || a.size() == 1)) {
      ops_[v.index()] = op;
      return;
    }
    try_tabulate(v, budget);
  };
  for (VarId v : net.nodes()) compile(v);
  for (VarId v : net.registers()) compile(v);
  decltype(dedup_)().swap(dedup_);  // only needed while building
}

bool EvalProgram::try_tabulate(VarId node, std::uint64_t& budget) {
  const Network& net = *net_;
  const auto a = net.args(node);
  std::uint64_t entries = 1;
  for (VarId x : a) {
    const std::uint64_t k = net.domain(x).size();
    if (k == 0 || k > kMaxTableEntries) return false;
    entries *= k;
    if (entries > kMaxTableEntries) return false;
  }
  if (entries > budget) return false;
  budget -= entries;

  const std::size_t n = a.size();
  std::vector<Value> table(n + entries);  // the weights, then the entries
  std::vector<Value> args(n, 0), sizes(n);
  std::uint64_t stride = 1;
  for (std::size_t i = 0; i < n; ++i) {
    sizes[i] = net.domain(a[i]).size();
    table[i] = stride;
    stride *= sizes[i];
  }
  const Block& block = net.block(node);
  // Odometer over the argument codes, argument 0 fastest: entry e has args[i] = digit i of e.
  for (std::uint64_t e = 0; e < entries; ++e) {
    table[n + e] = block.eval(args);
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (++args[i] < sizes[i]) break;
      args[i] = 0;
    }
  }
  if (table_at_.empty()) table_at_.assign(net.var_count(), 0);
  table_at_[node.index()] = store_table(std::move(table));
  ops_[node.index()] = Op::table;
  return true;
}

std::uint32_t EvalProgram::store_table(std::vector<Value>&& table) {
  // Equal tables are frequent (every 2-input std_logic AND of a netlist): find one stored before.
  const std::uint64_t h = hash_table(table);
  auto& offsets = dedup_[h];
  for (std::uint32_t off : offsets) {
    if (off + table.size() <= tables_.size() &&
        std::equal(table.begin(), table.end(), tables_.begin() + off))
      return off;
  }
  const auto off = static_cast<std::uint32_t>(tables_.size());
  tables_.insert(tables_.end(), table.begin(), table.end());
  offsets.push_back(off);
  return off;
}

std::optional<std::uint32_t> EvalProgram::ones_table(Op op, unsigned n) {
  if (n == 0 || n > 30) return std::nullopt;  // n + 1 bits in the table
  const std::uint32_t all = (std::uint32_t{1} << (n + 1)) - 1;
  const std::uint32_t odd = 0xAAAAAAAAu & all;
  switch (op) {
    case Op::b_buf:
      return n == 1 ? std::optional(0b10u) : std::nullopt;
    case Op::b_inv:
      return n == 1 ? std::optional(0b01u) : std::nullopt;
    case Op::b_and:
      return std::uint32_t{1} << n;
    case Op::b_nand:
      return all & ~(std::uint32_t{1} << n);
    case Op::b_or:
      return all & ~1u;
    case Op::b_nor:
      return 1u;
    case Op::b_xor:
      return odd;
    case Op::b_xnor:
      return all & ~odd;
    default:
      return std::nullopt;
  }
}

std::size_t EvalProgram::count(Op op) const {
  std::size_t n = 0;
  for (VarId v : net_->nodes())
    if (ops_[v.index()] == op) ++n;
  return n;
}

}  // namespace mvl
