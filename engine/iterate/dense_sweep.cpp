#include "engine/iterate/dense_sweep.hpp"

#include <cstdint>

#include "engine/compiled/bool_folds.hpp"

namespace mvl {

namespace {

using Op = EvalProgram::Op;

// The binary operations with a loop of their own, and the arities they have one for.
bool has_fixed_loop(Op op, std::size_t arity) {
  switch (op) {
    case Op::b_buf:
    case Op::b_inv:
      return arity == 1;
    case Op::b_and:
    case Op::b_nand:
    case Op::b_or:
    case Op::b_nor:
    case Op::b_xor:
    case Op::b_xnor:
      return arity >= 2;
    default:
      return false;
  }
}

}  // namespace

DenseSweep::DenseSweep(const Network& net, const EvalProgram& prog,
                       std::span<const std::uint32_t> nodes, std::span<const std::uint32_t> ranks)
    : net_(net), prog_(prog), out_(nodes.begin(), nodes.end()) {
  for (std::uint32_t p = 0; p < nodes.size(); ++p) {
    const Op op = prog.op(nodes[p]);
    const auto args = net.args(VarId(nodes[p]));
    const bool by_program = !has_fixed_loop(op, args.size());
    // A by-program run mixes arities: each node reads its own argument list.
    const auto arity = static_cast<std::uint32_t>(by_program ? 0 : args.size());
    if (runs_.empty() || runs_.back().op != op || runs_.back().by_program != by_program ||
        runs_.back().arity != arity || runs_.back().rank != ranks[p])
      runs_.push_back({op, by_program, arity, ranks[p], p, p,
                       static_cast<std::uint32_t>(args_.size()), nullptr, nullptr});
    runs_.back().end = p + 1;
    if (!by_program)
      for (VarId a : args) args_.push_back(a.index());
  }
  for (Run& run : runs_) {
    run.kernel = kernel_for<false>(run);
    run.all_kernel = kernel_for<true>(run);
  }
}

// Per node: evaluate and commit. Branch-free, so a run costs the same whatever its values are:
// committing only what changed (a conditional store) compiled to a branch that the values decide,
// mispredicted for about every other node (c7552: 228 ms before, 87 ms after, perf stat).
// Everything the loop reads is in locals: its byte stores may alias anything, and would make the
// compiler reload members per node.
template <class Fold, Value kFlip, unsigned kArity, bool kAll>
std::uint64_t DenseSweep::fixed(const Run& run, Tact& t) const {
  Value* const state = t.state;
  std::uint8_t* const changed = t.changed;
  std::uint32_t* const changes = t.changes;
  const std::uint32_t* const out = out_.data();
  const std::uint32_t end = run.end;
  const std::uint32_t n = kArity != 0 ? kArity : run.arity;
  std::uint64_t evaluations = 0;
  const std::uint32_t* a = args_.data() + run.arg_begin;
  for (std::uint32_t p = run.begin; p < end; ++p, a += n) {
    Value x = Fold::kUnit;
    for (unsigned i = 0; i < n; ++i) x = Fold::apply(x, state[a[i]]);
    x ^= kFlip;
    std::uint32_t pending = 1;
    if constexpr (!kAll) {
      pending = changed[a[0]];
      for (unsigned i = 1; i < n; ++i) pending |= changed[a[i]];
    }
    const std::uint32_t v = out[p];
    const std::uint32_t c = static_cast<std::uint32_t>(x != state[v]);
    state[v] = x;
    changed[v] = static_cast<std::uint8_t>(c);
    changes[v] = c;
    evaluations += pending;
  }
  return evaluations;
}

// Any other node: EvalProgram's own evaluation, the pending flag from its argument list.
template <bool kAll>
std::uint64_t DenseSweep::generic(const Run& run, Tact& t) const {
  std::uint64_t evaluations = 0;
  for (std::uint32_t p = run.begin; p < run.end; ++p) {
    const std::uint32_t v = out_[p];
    std::uint32_t pending = 1;
    if constexpr (!kAll) {
      pending = 0;
      for (VarId a : net_.args(VarId(v))) pending |= t.changed[a.index()];
    }
    const Value x = prog_.eval(v, t.state, t.scratch);
    const std::uint32_t c = static_cast<std::uint32_t>(x != t.state[v]);
    t.state[v] = x;
    t.changed[v] = static_cast<std::uint8_t>(c);
    t.changes[v] = c;
    evaluations += pending;
  }
  return evaluations;
}

template <class Fold, Value kFlip, bool kAll>
DenseSweep::Kernel DenseSweep::by_arity(std::uint32_t arity) {
  switch (arity) {
    case 1:
      return &DenseSweep::fixed<Fold, kFlip, 1, kAll>;
    case 2:
      return &DenseSweep::fixed<Fold, kFlip, 2, kAll>;
    case 3:
      return &DenseSweep::fixed<Fold, kFlip, 3, kAll>;
    case 4:
      return &DenseSweep::fixed<Fold, kFlip, 4, kAll>;
    default:
      return &DenseSweep::fixed<Fold, kFlip, 0, kAll>;
  }
}

// buf and inv are the one-argument and and nand.
template <bool kAll>
DenseSweep::Kernel DenseSweep::kernel_for(const Run& run) {
  if (run.by_program) return &DenseSweep::generic<kAll>;
  switch (run.op) {
    case Op::b_buf:
    case Op::b_and:
      return by_arity<AndFold, 0, kAll>(run.arity);
    case Op::b_inv:
    case Op::b_nand:
      return by_arity<AndFold, 1, kAll>(run.arity);
    case Op::b_or:
      return by_arity<OrFold, 0, kAll>(run.arity);
    case Op::b_nor:
      return by_arity<OrFold, 1, kAll>(run.arity);
    case Op::b_xor:
      return by_arity<XorFold, 0, kAll>(run.arity);
    case Op::b_xnor:
      return by_arity<XorFold, 1, kAll>(run.arity);
    default:
      return &DenseSweep::generic<kAll>;
  }
}

void DenseSweep::run(Tact& t) const {
  std::uint32_t last_rank = 0;
  for (const Run& run : runs_) {
    const std::uint64_t e = (this->*(t.all ? run.all_kernel : run.kernel))(run, t);
    t.evaluations += e;
    // A step is a rank with an evaluation, as in the sparse sweep.
    if (e != 0 && run.rank != last_rank) {
      ++t.steps;
      last_rank = run.rank;
    }
  }
}

}  // namespace mvl
