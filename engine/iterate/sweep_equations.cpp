#include "engine/iterate/sweep_equations.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <iterator>
#include <utility>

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
  deferred_bits_.assign(vars / 64 + 1, 0);
  for (VarId v : net.nodes())
    if (follower[v.index()] != 0 && kept[v.index()] == 0)
      deferred_bits_[v.index() >> 6] |= std::uint64_t{1} << (v.index() & 63);
  // Up each chain of deferred followers to its root, the flips composed; each follower is
  // resolved once, the chains above it reusing its root.
  std::vector<std::uint32_t> root(vars, 0);
  std::vector<std::uint8_t> flip(vars, 0), resolved(vars, 0);
  std::vector<std::uint32_t> path;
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
  deferred_.shrink_to_fit();
  merge_gates(kept, root, flip);
  if (completion_.empty()) std::vector<std::uint64_t>().swap(deferred_bits_);
}

// In an order of the nodes in which each comes after the nodes it reads (the sweep has no
// feedback; a node on a cycle is left out, and neither merged nor a host), each gate's equation
// over its leaves is composed from its arguments', so that a host reads through one table
// whatever it merged, and so did what it merged. A gate merges the gates whose sole reader it is,
// in the order of its arguments, as long as its leaves stay 4 or fewer.
void SweepEquations::merge_gates(const std::vector<std::uint8_t>& kept,
                                 const std::vector<std::uint32_t>& root,
                                 const std::vector<std::uint8_t>& flip) {
  const Network& net = net_;
  const std::size_t vars = net.var_count();
  auto resolve = [&](VarId a) {
    const bool d = deferred(a.index());
    return std::pair<std::uint32_t, std::uint32_t>(d ? root[a.index()] : a.index(),
                                                   d ? flip[a.index()] : 0u);
  };
  auto gate_table = [&](VarId v) {
    return truth_table(prog_.op(v.index()), static_cast<unsigned>(net.args(v).size()));
  };
  // The readers of a variable, a deferred follower replaced by its own: kNone, the one node, or
  // kMany (several, or a register, or the variable is kept). The fanouts list no register.
  constexpr std::uint32_t kNone = ~std::uint32_t{0}, kMany = kNone - 1;
  std::vector<std::uint8_t> read_by_register(vars, 0);
  for (VarId r : net.registers())
    for (VarId a : net.args(r)) read_by_register[a.index()] = 1;
  std::vector<std::uint32_t> chains;
  auto sole_reader = [&](VarId g) {
    std::uint32_t sole = kNone;
    chains.assign(1, g.index());
    while (!chains.empty()) {
      const std::uint32_t x = chains.back();
      chains.pop_back();
      if (kept[x] != 0 || read_by_register[x] != 0) return kMany;
      for (VarId f : net.fanout(VarId(x))) {
        if (deferred(f.index())) {
          chains.push_back(f.index());
          continue;
        }
        if (sole != kNone && sole != f.index()) return kMany;
        sole = f.index();
      }
    }
    return sole;
  };
  // Kahn's order; waiting: the node arguments not yet ordered, each counted once, as the fanouts
  // list a reader.
  std::vector<std::uint32_t> order, waiting(vars, 0);
  for (VarId x : net.nodes())
    for (VarId f : net.fanout(x)) ++waiting[f.index()];
  for (VarId v : net.nodes())
    if (waiting[v.index()] == 0) order.push_back(v.index());
  for (std::size_t k = 0; k < order.size(); ++k)
    for (VarId f : net.fanout(VarId(order[k])))
      if (--waiting[f.index()] == 0) order.push_back(f.index());
  std::vector<std::uint32_t>().swap(waiting);
  // The equation over its leaves of each gate that may be merged, by index in equations.
  struct Equation {
    std::uint32_t table, arity;
    std::uint32_t leaf[4];
  };
  std::vector<Equation> equations;
  std::vector<std::uint32_t> equation_at(vars, kNone), sole(vars, kNone);
  std::vector<std::uint8_t> merged(vars, 0);
  std::vector<Host> hosts;
  std::vector<std::uint32_t> leaves, trial;
  for (const std::uint32_t v : order) {
    const VarId id(v);
    if (deferred(v) || !gate_table(id)) continue;
    sole[v] = sole_reader(id);
    const auto args = net.args(id);
    leaves.clear();
    for (VarId a : args) {
      const std::uint32_t r = resolve(a).first;
      if (std::find(leaves.begin(), leaves.end(), r) == leaves.end()) leaves.push_back(r);
    }
    bool host = false;
    for (VarId a : args) {
      const std::uint32_t c = resolve(a).first;
      if (sole[c] != v || equation_at[c] == kNone || merged[c] != 0) continue;
      const Equation& e = equations[equation_at[c]];
      trial.clear();
      for (const std::uint32_t x : leaves)
        if (x != c) trial.push_back(x);
      for (std::uint32_t k = 0; k < e.arity; ++k)
        if (std::find(trial.begin(), trial.end(), e.leaf[k]) == trial.end())
          trial.push_back(e.leaf[k]);
      if (trial.size() > 4) continue;
      leaves.swap(trial);
      merged[c] = 1;
      host = true;
    }
    const bool wanted = sole[v] != kNone && sole[v] != kMany;
    if (!host && !wanted) continue;
    // The composed table, bit sum(leaf_j << j) over 4 slots (the slots past the leaves ignored).
    auto value_at = [&](std::uint32_t x, unsigned index) {
      const auto j = std::find(leaves.begin(), leaves.end(), x) - leaves.begin();
      return (index >> j) & 1u;
    };
    const std::uint32_t own = *gate_table(id);
    std::uint32_t table = 0;
    for (unsigned index = 0; index < 16; ++index) {
      const unsigned used = index & ((1u << leaves.size()) - 1);
      unsigned own_index = 0;
      for (std::size_t i = 0; i < args.size(); ++i) {
        const auto [r, f] = resolve(args[i]);
        unsigned x;
        if (merged[r] != 0 && sole[r] == v) {
          const Equation& e = equations[equation_at[r]];
          unsigned e_index = 0;
          for (std::uint32_t k = 0; k < e.arity; ++k) e_index |= value_at(e.leaf[k], used) << k;
          x = (e.table >> e_index) & 1u;
        } else {
          x = value_at(r, used);
        }
        own_index |= (x ^ f) << i;
      }
      table |= ((own >> own_index) & 1u) << index;
    }
    Equation e{table, static_cast<std::uint32_t>(leaves.size()), {}};
    for (std::size_t j = 0; j < 4; ++j) e.leaf[j] = leaves[j < leaves.size() ? j : 0];
    if (wanted) {
      equation_at[v] = static_cast<std::uint32_t>(equations.size());
      equations.push_back(e);
    }
    if (host) {
      hosts.push_back({v, e.table, std::max<std::uint32_t>(e.arity, 2), {}});
      std::copy(std::begin(e.leaf), std::end(e.leaf), hosts.back().leaf);
    }
  }
  // A gate that nothing reads is deferred too; a host that was merged is no host.
  for (const std::uint32_t v : order)
    if (!deferred(v) && sole[v] == kNone && gate_table(VarId(v))) merged[v] = 1;
  for (const Host& h : hosts)
    if (merged[h.node] == 0) hosts_.push_back(h);
  std::sort(hosts_.begin(), hosts_.end(),
            [](const Host& a, const Host& b) { return a.node < b.node; });
  if (!hosts_.empty()) host_bits_.assign(vars / 64 + 1, 0);
  for (const Host& h : hosts_) host_bits_[h.node >> 6] |= std::uint64_t{1} << (h.node & 63);
  for (const std::uint32_t v : order)
    if (deferred(v) || merged[v] != 0) completion_.push_back(v);
  for (const std::uint32_t v : order)
    if (merged[v] != 0) deferred_bits_[v >> 6] |= std::uint64_t{1} << (v & 63);
  completion_.shrink_to_fit();
}

const SweepEquations::Host* SweepEquations::host(std::uint32_t v) const {
  if (!bit(host_bits_, v)) return nullptr;
  assert(!hosts_.empty());  // not asked after release_hosts()
  return &*std::lower_bound(hosts_.begin(), hosts_.end(), v,
                            [](const Host& h, std::uint32_t x) { return h.node < x; });
}

std::size_t SweepEquations::arity(std::uint32_t v) const {
  const Host* h = host(v);
  return h != nullptr ? h->arity : net_.args(VarId(v)).size();
}

std::optional<std::uint32_t> SweepEquations::table(std::uint32_t v) const {
  if (const Host* h = host(v)) return h->table;
  return truth_table(op(v), static_cast<unsigned>(arity(v)), flips(v));
}

VarId SweepEquations::arg(std::uint32_t v, std::size_t i) const {
  if (const Host* h = host(v)) return VarId(h->leaf[i]);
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
  if (args.size() < 2 || deferred_.empty() || hosts(v)) return 0;
  std::uint32_t mask = 0;
  for (std::size_t i = 0; i < args.size(); ++i)
    if (const auto r = root(args[i].index())) mask |= static_cast<std::uint32_t>(r->flip) << i;
  return mask;
}

std::optional<SweepEquations::Root> SweepEquations::root(std::uint32_t v) const {
  if (!deferred(v)) return std::nullopt;
  const auto it = std::lower_bound(deferred_.begin(), deferred_.end(), v,
                                   [](const Deferred& d, std::uint32_t x) { return d.node < x; });
  if (it == deferred_.end() || it->node != v) return std::nullopt;  // a merged gate
  return Root{VarId(it->root_flip >> 1), Value{it->root_flip & 1}};
}

}  // namespace mvl
