#include "engine/iterate/sweep_equations.hpp"

#include <algorithm>
#include <bit>

namespace mvl {

std::optional<std::uint32_t> SweepEquations::truth_table(Op op, unsigned n, std::uint32_t flips) {
  if (n == 0 || n > 4) return std::nullopt;
  const auto ones = EvalProgram::ones_table(op, n);
  if (!ones) return std::nullopt;
  std::uint32_t table = 0;
  for (unsigned index = 0; index < 16; ++index) {
    const auto k = std::popcount((index ^ flips) & ((1u << n) - 1));
    table |= ((*ones >> k) & 1u) << index;
  }
  return table;
}

std::uint8_t SweepEquations::follows(Op op, std::size_t arity) {
  const auto table = arity == 1 ? truth_table(op, 1) : std::nullopt;
  // The table's bits 0 and 15 are the values at 0 and at 1.
  if (!table || (*table & 1) == ((*table >> 15) & 1)) return 0;
  return static_cast<std::uint8_t>(2 | (*table & 1));
}

SweepEquations::SweepEquations(const Network& net, const EvalProgram& prog, bool defer)
    : net_(net), prog_(prog) {
  const std::size_t vars = net.var_count();
  // A root's index and its flip share a word.
  if (!defer || vars >= (std::size_t{1} << 31)) return;
  // By VarId index: for a follower, 2 | its flip (its value with its argument at 0); else 0.
  std::vector<std::uint8_t> follower(vars, 0);
  // 1: read by something the sweep cannot give a root: a register, the outputs, another block.
  std::vector<std::uint8_t> kept(vars, 0);
  for (VarId o : net.outputs()) kept[o.index()] = 1;
  for (VarId r : net.registers())
    if (!copies_its_argument(net, r))
      for (VarId a : net.args(r)) kept[a.index()] = 1;
  for (VarId v : net.nodes()) {
    const auto args = net.args(v);
    const auto table = truth_table(prog.op(v.index()), static_cast<unsigned>(args.size()));
    if (!table)
      for (VarId a : args) kept[a.index()] = 1;
    follower[v.index()] = follows(prog.op(v.index()), args.size());
  }
  std::vector<std::uint64_t> bits(vars / 64 + 1, 0);
  std::size_t count = 0;
  for (VarId v : net.nodes())
    if (follower[v.index()] != 0 && kept[v.index()] == 0) {
      bits[v.index() >> 6] |= std::uint64_t{1} << (v.index() & 63);
      ++count;
    }
  if (count == 0) return;
  deferred_bits_ = std::move(bits);
  // Up each chain of deferred followers to its root, the flips composed; each follower is
  // resolved once, the chains above it reusing its root.
  std::vector<std::uint32_t> root(vars, 0);
  std::vector<std::uint8_t> flip(vars, 0), resolved(vars, 0);
  std::vector<std::uint32_t> path;
  deferred_.reserve(count);
  for (VarId v : net.nodes()) {
    if (!deferred(v.index()) || resolved[v.index()] != 0) continue;
    path.clear();
    std::uint32_t x = v.index();
    while (deferred(x) && resolved[x] == 0) {
      path.push_back(x);
      x = net.args(VarId(x))[0].index();
    }
    std::uint32_t r = deferred(x) ? root[x] : x;
    auto f = static_cast<std::uint8_t>(deferred(x) ? flip[x] : 0);
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      f ^= follower[*it] & 1;
      root[*it] = r;
      flip[*it] = f;
      resolved[*it] = 1;
    }
  }
  for (VarId v : net.nodes())
    if (deferred(v.index()))
      deferred_.push_back({v.index(), root[v.index()] << 1 | flip[v.index()]});
  std::sort(deferred_.begin(), deferred_.end(),
            [](const Deferred& a, const Deferred& b) { return a.node < b.node; });
}

VarId SweepEquations::arg(std::uint32_t v, std::size_t i) const {
  const VarId a = net_.args(VarId(v))[i];
  const auto r = root(a.index());
  return r ? r->root : a;
}

SweepEquations::Op SweepEquations::op(std::uint32_t v) const {
  const Op own = prog_.op(v);
  if (arity(v) != 1) return own;
  const auto r = root(net_.args(VarId(v))[0].index());
  if (!r || r->flip == 0) return own;
  // Every gate of one argument that reads a deferred follower is a follower itself (a bijection):
  // inverted by the chain, it is an inverter where it was a buffer and the other way round.
  return (follows(own, 1) & 1) == 0 ? Op::b_inv : Op::b_buf;
}

std::uint32_t SweepEquations::flips(std::uint32_t v) const {
  const auto args = net_.args(VarId(v));
  if (args.size() < 2 || deferred_.empty()) return 0;
  std::uint32_t mask = 0;
  for (std::size_t i = 0; i < args.size(); ++i)
    if (const auto r = root(args[i].index())) mask |= static_cast<std::uint32_t>(r->flip) << i;
  return mask;
}

std::optional<SweepEquations::Root> SweepEquations::root(std::uint32_t v) const {
  if (!deferred(v)) return std::nullopt;
  const auto it = std::lower_bound(deferred_.begin(), deferred_.end(), v,
                                   [](const Deferred& d, std::uint32_t x) { return d.node < x; });
  return Root{VarId(it->root_flip >> 1), Value{it->root_flip & 1}};
}

}  // namespace mvl
