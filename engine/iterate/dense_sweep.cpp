#include "engine/iterate/dense_sweep.hpp"

#include <cstdint>

#include "engine/compiled/bool_folds.hpp"

namespace mvl {

namespace {

using Op = EvalProgram::Op;

// Per node: evaluate and commit. Branch-free, so a run costs the same whatever its values are:
// committing only what changed (a conditional store) compiled to a branch that the values decide,
// mispredicted for about every other node (c7552: 228 ms before, 87 ms after, perf stat).
// Everything the loop reads comes in arguments, so it stays in registers.
template <class Fold, Value kFlip, unsigned kArity>
std::uint64_t fixed(const std::uint32_t* rec, const std::uint32_t* const end,
                    const std::uint32_t arity, Value* const state, std::uint32_t* const changes) {
  const std::uint32_t n = kArity != 0 ? kArity : arity;
  std::uint64_t pending_nodes = 0;
#pragma GCC unroll 4
  for (; rec != end; rec += n + 1) {
    const std::uint32_t* const a = rec + 1;
    Value x = Fold::kUnit;
    std::uint32_t pending = 0;
    for (unsigned i = 0; i < n; ++i) {
      x = Fold::apply(x, state[a[i]]);
      pending |= changes[a[i]];
    }
    x ^= kFlip;
    const std::uint32_t v = rec[0];
    const auto c = static_cast<std::uint32_t>(x != state[v]);
    state[v] = x;
    changes[v] = c;
    pending_nodes += pending;
  }
  return pending_nodes;
}

template <class Fold, Value kFlip>
DenseSweep::Kernel by_arity(std::size_t arity) {
  switch (arity) {
    case 1:
      return &fixed<Fold, kFlip, 1>;
    case 2:
      return &fixed<Fold, kFlip, 2>;
    case 3:
      return &fixed<Fold, kFlip, 3>;
    case 4:
      return &fixed<Fold, kFlip, 4>;
    default:
      return &fixed<Fold, kFlip, 0>;
  }
}

// The Boolean gates' loops; nullptr for any other node. buf and inv are the one-argument and and
// nand.
DenseSweep::Kernel kernel_for(Op op, std::size_t arity) {
  const bool single = arity == 1;
  switch (op) {
    case Op::b_buf:
      return single ? by_arity<AndFold, 0>(1) : nullptr;
    case Op::b_inv:
      return single ? by_arity<AndFold, 1>(1) : nullptr;
    case Op::b_and:
      return single ? nullptr : by_arity<AndFold, 0>(arity);
    case Op::b_nand:
      return single ? nullptr : by_arity<AndFold, 1>(arity);
    case Op::b_or:
      return single ? nullptr : by_arity<OrFold, 0>(arity);
    case Op::b_nor:
      return single ? nullptr : by_arity<OrFold, 1>(arity);
    case Op::b_xor:
      return single ? nullptr : by_arity<XorFold, 0>(arity);
    case Op::b_xnor:
      return single ? nullptr : by_arity<XorFold, 1>(arity);
    default:
      return nullptr;
  }
}

}  // namespace

DenseSweep::DenseSweep(const Network& net, const EvalProgram& prog,
                       std::span<const std::uint32_t> nodes, std::span<const std::uint32_t> ranks)
    : net_(net), prog_(prog) {
  for (std::uint32_t p = 0; p < nodes.size(); ++p) {
    const auto args = net.args(VarId(nodes[p]));
    const Kernel kernel = args.empty() ? nullptr : kernel_for(prog.op(nodes[p]), args.size());
    // A by-program run mixes arities: each node reads its own argument list.
    const auto arity = static_cast<std::uint32_t>(kernel == nullptr ? 0 : args.size());
    if (runs_.empty() || runs_.back().kernel != kernel || runs_.back().arity != arity ||
        runs_.back().rank != ranks[p]) {
      const auto at = static_cast<std::uint32_t>(records_.size());
      runs_.push_back({kernel, arity, ranks[p], at, at, 0});
    }
    records_.push_back(nodes[p]);
    if (kernel != nullptr)
      for (VarId a : args) records_.push_back(a.index());
    runs_.back().end = static_cast<std::uint32_t>(records_.size());
    ++runs_.back().nodes;
  }
}

// Any other node: EvalProgram's own evaluation, the pending flag from its argument list.
std::uint64_t DenseSweep::by_program(const Run& run, Tact& t) const {
  std::uint64_t pending_nodes = 0;
  for (std::uint32_t k = run.begin; k < run.end; ++k) {
    const std::uint32_t v = records_[k];
    std::uint32_t pending = 0;
    for (VarId a : net_.args(VarId(v))) pending |= t.changes[a.index()];
    const Value x = prog_.eval(v, t.state, t.scratch);
    const auto c = static_cast<std::uint32_t>(x != t.state[v]);
    t.state[v] = x;
    t.changes[v] = c;
    pending_nodes += pending;
  }
  return pending_nodes;
}

void DenseSweep::run(Tact& t) const {
  const std::uint32_t* const records = records_.data();
  std::uint32_t last_rank = 0;
  for (const Run& run : runs_) {
    std::uint64_t e = run.kernel != nullptr ? run.kernel(records + run.begin, records + run.end,
                                                         run.arity, t.state, t.changes)
                                            : by_program(run, t);
    if (t.all) e = run.nodes;
    t.evaluations += e;
    // A step is a rank with an evaluation, as in the sparse sweep.
    if (e != 0 && run.rank != last_rank) {
      ++t.steps;
      last_rank = run.rank;
    }
  }
}

}  // namespace mvl
