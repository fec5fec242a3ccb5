#include "engine/iterate/dense_sweep.hpp"

#include <array>
#include <cstdint>
#include <optional>

#include "engine/compiled/bool_folds.hpp"

namespace mvl {

namespace {

using Op = EvalProgram::Op;

// Per node: evaluate and commit. Branch-free, so a run costs the same whatever its values are:
// committing only what changed (a conditional store) compiled to a branch that the values decide,
// mispredicted for about every other node (c7552: 228 ms before, 87 ms after, perf stat).
// Everything the loop reads comes in arguments, so it stays in registers. A binary node's values
// are 0 and 1, so the change flag is old ^ new (one instruction where x != old took three; per
// vector, callgrind: c7552 65,551 to 63,666 instructions, s1196 13,680 to 13,414).
// A one-argument gate (buf, inv, or a one-argument and, or, xor or complement) is a bijection of
// its argument's 0/1: once the start solved the system, and the flags of the inputs and registers
// name those that took new values, its value changed exactly when its argument's did. That spares
// the load of its old value (run --passes 20: c7552 4.29 to 4.10 us per vector, s5378 3.35 to 3.11
// us per tact).
template <class Fold, Value kFlip, unsigned kArity>
std::uint64_t fixed(const std::uint32_t* rec, const std::uint32_t* const end,
                    const std::uint32_t arity, const bool from_solution, Value* const state,
                    std::uint32_t* const changes) {
  const std::uint32_t n = kArity != 0 ? kArity : arity;
  const bool follows_argument = kArity == 1 && from_solution;
  std::uint64_t pending_nodes = 0;
#pragma GCC unroll 4
  for (; rec != end; rec += n + 1) {
    const std::uint32_t* const a = rec + 1;
    Value x = Fold::kUnit;
    std::uint32_t pending = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
      x = Fold::apply(x, state[a[i]]);
      pending |= changes[a[i]];
    }
    x ^= kFlip;
    const std::uint32_t v = rec[0];
    const auto c = follows_argument ? pending : static_cast<std::uint32_t>(x ^ state[v]);
    state[v] = x;
    changes[v] = c;
    pending_nodes += pending;
  }
  return pending_nodes;
}

// The Boolean gates of up to kMaxSymmetric arguments are symmetric: the value depends only on
// how many arguments are 1. So one loop per arity serves every operation (and, or, their
// complements, xor, xnor, buf, inv), reading the value from a table of kMaxSymmetric + 1 bits in
// the top bits of the node's record word. A run's entry and exit cost more than that decoding
// when the run is short: a rank's groups of fewer than kLongGroup nodes of one operation share
// table runs (hosts(); before the padding, one run per arity: c880's 95 runs became 57, and per
// vector, run --passes 20, c880 0.94 to 0.81 us, s1196 1.25 to 1.00 us). Longer groups keep their
// operation's loop, three instructions a node cheaper: tables everywhere made c6288 7% slower.
// 16 measured better than 8 or 32, and again than 24 or 32 with the padding.
constexpr unsigned kMaxSymmetric = 4;
constexpr unsigned kTableShift = 32 - (kMaxSymmetric + 1);
constexpr std::uint32_t kNodeMask = (std::uint32_t{1} << kTableShift) - 1;
constexpr std::size_t kLongGroup = 16;

template <unsigned kArity>
std::uint64_t symmetric(const std::uint32_t* rec, const std::uint32_t* const end, std::uint32_t,
                        bool, Value* const state, std::uint32_t* const changes) {
  std::uint64_t pending_nodes = 0;
#pragma GCC unroll 4
  for (; rec != end; rec += kArity + 1) {
    const std::uint32_t* const a = rec + 1;
    Value ones = 0;
    std::uint32_t pending = 0;
    for (unsigned i = 0; i < kArity; ++i) {
      ones += state[a[i]];
      pending |= changes[a[i]];
    }
    const Value x = (rec[0] >> (kTableShift + ones)) & 1;
    const std::uint32_t v = rec[0] & kNodeMask;
    const auto c = static_cast<std::uint32_t>(x ^ state[v]);
    state[v] = x;
    changes[v] = c;
    pending_nodes += pending;
  }
  return pending_nodes;
}

// A gate that reads a deferred follower's root (sweep_equations.hpp) reads it through the
// chain's flip, and a host reads its leaves through the gates it merged, both in its own table,
// over sum(arg_i << i): the record holds the node
// (kPacked: with the table in its top bits, as for the symmetric tables above; else the table in
// the next word), then its arguments. A table of two arguments fits in the top bits: the records
// of a deferral are then no longer than those without (seq netlist of 10^6 gates, make
// bench-scale's: 100.5 bytes a gate with the table in a word of its own).
template <unsigned kArity, bool kPacked>
std::uint64_t truth(const std::uint32_t* rec, const std::uint32_t* const end, std::uint32_t, bool,
                    Value* const state, std::uint32_t* const changes) {
  constexpr unsigned kHead = kPacked ? 1 : 2;
  std::uint64_t pending_nodes = 0;
#pragma GCC unroll 4
  for (; rec != end; rec += kArity + kHead) {
    const std::uint32_t* const a = rec + kHead;
    Value index = 0;
    std::uint32_t pending = 0;
    for (unsigned i = 0; i < kArity; ++i) {
      index |= state[a[i]] << i;
      pending |= changes[a[i]];
    }
    const std::uint32_t table = kPacked ? rec[0] >> kTableShift : rec[1];
    const Value x = (table >> index) & 1;
    const std::uint32_t v = kPacked ? rec[0] & kNodeMask : rec[0];
    const auto c = static_cast<std::uint32_t>(x ^ state[v]);
    state[v] = x;
    changes[v] = c;
    pending_nodes += pending;
  }
  return pending_nodes;
}

template <class Fold, Value kFlip>
DenseSweep::Kernel by_arity(unsigned arity) {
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

// The Boolean gates' loops by operation; nullptr for any other node.
DenseSweep::Kernel by_operation(Op op, unsigned arity) {
  switch (op) {
    case Op::b_buf:
    case Op::b_and:
      return by_arity<AndFold, 0>(arity);
    case Op::b_inv:
    case Op::b_nand:
      return by_arity<AndFold, 1>(arity);
    case Op::b_or:
      return by_arity<OrFold, 0>(arity);
    case Op::b_nor:
      return by_arity<OrFold, 1>(arity);
    case Op::b_xor:
      return by_arity<XorFold, 0>(arity);
    case Op::b_xnor:
      return by_arity<XorFold, 1>(arity);
    default:
      return nullptr;
  }
}

constexpr DenseSweep::Kernel kSymmetric[kMaxSymmetric + 1] = {nullptr, &symmetric<1>, &symmetric<2>,
                                                              &symmetric<3>, &symmetric<4>};
// Gates with flips and hosts have 2 to 4 arguments (a follower takes its flip into its
// operation); a table of 2 arguments (4 bits) fits in the kMaxSymmetric + 1 bits above
// kTableShift.
constexpr DenseSweep::Kernel kTruth[kMaxSymmetric + 1] = {nullptr, nullptr, &truth<2, false>,
                                                          &truth<3, false>, &truth<4, false>};
constexpr unsigned kMaxPacked = 2;
constexpr DenseSweep::Kernel kTruthPacked[kMaxSymmetric + 1] = {nullptr, nullptr, &truth<2, true>,
                                                                nullptr, nullptr};

bool is_in(const DenseSweep::Kernel (&kernels)[kMaxSymmetric + 1], DenseSweep::Kernel kernel) {
  return kernel != nullptr &&
         std::find(std::begin(kernels), std::end(kernels), kernel) != std::end(kernels);
}

// A gate of n arguments joins a table run of m > n arguments with its first argument repeated
// m - n more times, when m >= 2n - 1: the first argument then weighs w = m - n + 1 in the count
// of ones and the others sum to at most n - 1 < w, so the count still tells which of them are 1
// (by how many). Fewer runs: a run's entry and exit, and the indirect call, mostly cost more than
// the loads of the repeats (run --passes 10, s, medians of 5, without a limit on the repeats: c432
// 0.0388 to 0.0362, c880 0.0802 to 0.0756, c3540 0.246 to 0.239, s1196 0.0963 to 0.0922; but
// c2670 0.210 to 0.219, which the limit below mends).
std::uint32_t padded_table(Op op, unsigned n, unsigned m) {
  const std::uint32_t bits = *EvalProgram::ones_table(op, n);
  const unsigned w = m - n + 1;
  std::uint32_t padded = 0;
  for (unsigned first = 0; first <= 1; ++first)
    for (unsigned others = 0; others < n; ++others)
      padded |= ((bits >> (first + others)) & 1u) << (w * first + others);
  return padded;
}

// The run that hosts each arity's short groups in a rank: a run of arity 3 or 4 may take the
// groups of one and two arguments (m >= 2n - 1), a run of two those of one. Each repeat costs
// about 5 instructions (its index, value and flag loads), a run's entry and exit about 45; so a
// host takes an arity's groups only while their repeats number fewer than kPadBudget (run
// --passes 10, s, medians of 5, no limit / 16: c7552 0.440 / 0.428, c2670 0.211 / 0.202, s1196
// 0.0905 / 0.0870; 9 and 32 within 2.4% of 16, mostly slower).
constexpr std::size_t kPadBudget = 16;

std::array<unsigned, kMaxSymmetric + 1> hosts(const std::size_t (&groups)[kMaxSymmetric + 1],
                                              const std::size_t (&nodes)[kMaxSymmetric + 1]) {
  std::array<unsigned, kMaxSymmetric + 1> host{0, 1, 2, 3, 4};
  auto fits = [&](unsigned n, unsigned m) {
    return groups[m] != 0 && (m - n) * nodes[n] < kPadBudget;
  };
  host[2] = fits(2, 3) ? 3 : fits(2, 4) ? 4 : 2;
  // The groups of one argument join those of two wherever these go, else a run of 3 or 4.
  if (groups[2] != 0 && (host[2] - 1) * nodes[1] < kPadBudget)
    host[1] = host[2];
  else if (fits(1, 3))
    host[1] = 3;
  else if (fits(1, 4))
    host[1] = 4;
  return host;
}

}  // namespace

DenseSweep::DenseSweep(const Network& net, const EvalProgram& prog, const SweepEquations& eq,
                       std::span<const std::uint32_t> nodes, std::span<const std::uint32_t> ranks)
    : net_(net), prog_(prog), eq_(eq) {
  // The table's bits leave kTableShift for the node: a wider network runs every gate by operation.
  const bool tables = net.var_count() <= kNodeMask;
  auto arity = [&](std::size_t p) { return static_cast<unsigned>(eq.arity(nodes[p])); };
  auto op = [&](std::size_t p) { return eq.op(nodes[p]); };
  // Per rank: its groups (one arity and operation) of kLongGroup nodes or more keep their
  // operation's loop, which decodes no table; the shorter ones share table runs, one per arity
  // that hosts some (hosts()), unless a run would hold a single group. The gates that need their
  // own table (SweepEquations::needs_table) come last, in truth-table runs.
  std::vector<std::uint32_t> short_at[kMaxSymmetric + 1];  // positions, by arity
  std::vector<std::uint32_t> plain, tabled;                // positions
  for (std::size_t p = 0, end = 0; p < nodes.size(); p = end) {
    end = p;
    while (end < nodes.size() && ranks[end] == ranks[p]) ++end;
    plain.clear();
    tabled.clear();
    for (std::size_t k = p; k < end; ++k)
      (eq.needs_table(nodes[k]) ? tabled : plain).push_back(static_cast<std::uint32_t>(k));
    std::size_t groups[kMaxSymmetric + 1] = {}, short_nodes[kMaxSymmetric + 1] = {};
    for (auto& at : short_at) at.clear();
    for (std::size_t g = 0, g_end = 0; g < plain.size(); g = g_end) {
      const unsigned n = arity(plain[g]);
      const Op group_op = op(plain[g]);
      while (g_end < plain.size() && arity(plain[g_end]) == n && op(plain[g_end]) == group_op)
        ++g_end;
      if (tables && n != 0 && n <= kMaxSymmetric && EvalProgram::ones_table(group_op, n) &&
          g_end - g < kLongGroup) {
        short_at[n].insert(short_at[n].end(), plain.begin() + g, plain.begin() + g_end);
        ++groups[n];
        short_nodes[n] += g_end - g;
        continue;
      }
      for (std::size_t i = g; i < g_end; ++i) {
        const std::uint32_t k = plain[i];
        append(nodes[k], ranks[k], n == 0 ? nullptr : by_operation(op(k), n), 0, n);
      }
    }
    const auto host = hosts(groups, short_nodes);
    std::size_t hosted[kMaxSymmetric + 1] = {};
    for (unsigned n = 1; n <= kMaxSymmetric; ++n) hosted[host[n]] += groups[n];
    for (unsigned m = 1; m <= kMaxSymmetric; ++m)
      for (unsigned n = 1; n <= kMaxSymmetric; ++n) {
        if (host[n] != m) continue;
        for (std::uint32_t k : short_at[n])
          if (hosted[m] > 1)
            append(nodes[k], ranks[k], kSymmetric[m], padded_table(op(k), n, m) << kTableShift, m);
          else
            append(nodes[k], ranks[k], by_operation(op(k), n), 0, n);
      }
    for (std::uint32_t k : tabled) append_truth(nodes[k], ranks[k], arity(k));
  }
  // Grown by doubling: up to half of each array would be room never used.
  records_.shrink_to_fit();
  runs_.shrink_to_fit();
}

void DenseSweep::append(std::uint32_t node, std::uint32_t rank, Kernel kernel, std::uint32_t table,
                        std::uint32_t width) {
  // A by-program run mixes arities: each node reads its own argument list.
  open_run(rank, kernel, kernel == nullptr ? 0 : width);
  records_.push_back(node | table);
  if (kernel != nullptr) push_args(node, width);
  runs_.back().end = static_cast<std::uint32_t>(records_.size());
  ++runs_.back().nodes;
}

void DenseSweep::append_truth(std::uint32_t node, std::uint32_t rank, std::uint32_t arity) {
  const std::uint32_t table = *eq_.table(node) & ((1u << (1u << arity)) - 1);
  if (arity <= kMaxPacked && net_.var_count() <= kNodeMask) {
    open_run(rank, kTruthPacked[arity], arity);
    records_.push_back(node | table << kTableShift);
  } else {
    open_run(rank, kTruth[arity], arity);
    records_.push_back(node);
    records_.push_back(table);
  }
  push_args(node, arity);
  runs_.back().end = static_cast<std::uint32_t>(records_.size());
  ++runs_.back().nodes;
}

void DenseSweep::open_run(std::uint32_t rank, Kernel kernel, std::uint32_t arity) {
  if (runs_.empty() || runs_.back().kernel != kernel || runs_.back().arity != arity ||
      runs_.back().rank != rank) {
    const auto at = static_cast<std::uint32_t>(records_.size());
    runs_.push_back({kernel, arity, rank, at, at, 0});
  }
}

void DenseSweep::push_args(std::uint32_t node, std::uint32_t width) {
  const std::size_t n = eq_.arity(node);
  for (std::size_t k = 0; k < width; ++k) records_.push_back(eq_.arg(node, k < n ? k : 0).index());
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

std::vector<std::uint32_t> DenseSweep::nodes() const {
  std::vector<std::uint32_t> out;
  out.reserve(records_.size());
  for (const Run& run : runs_) {
    // A table run's records carry the table in the node's top bits, so do a packed truth-table
    // run's; the other truth-table runs' in a word of their own.
    const bool table = is_in(kSymmetric, run.kernel) || is_in(kTruthPacked, run.kernel);
    const std::uint32_t step =
        run.kernel == nullptr ? 1 : run.arity + (is_in(kTruth, run.kernel) ? 2 : 1);
    for (std::uint32_t k = run.begin; k < run.end; k += step)
      out.push_back(table ? records_[k] & kNodeMask : records_[k]);
  }
  return out;
}

std::vector<DenseSweep::TruthRecord> DenseSweep::truth_records() const {
  std::vector<TruthRecord> out;
  std::uint32_t position = 0;
  for (const Run& run : runs_) {
    const bool packed = is_in(kTruthPacked, run.kernel);
    if (!packed && !is_in(kTruth, run.kernel)) {
      position += run.nodes;
      continue;
    }
    const std::uint32_t head = packed ? 1 : 2;
    for (std::uint32_t k = run.begin; k < run.end; k += run.arity + head) {
      TruthRecord r{
          position++, packed ? records_[k] >> kTableShift : records_[k + 1], run.arity, {}};
      for (std::uint32_t i = 0; i < run.arity; ++i) r.arg[i] = records_[k + head + i];
      out.push_back(r);
    }
  }
  return out;
}

void DenseSweep::run(Tact& t) const {
  // In locals: the kernels are called through a pointer, so the compiler would otherwise store
  // and reload t's fields around every run.
  const std::uint32_t* const records = records_.data();
  const bool all = t.all;
  Value* const state = t.state;
  std::uint32_t* const changes = t.changes;
  std::uint64_t evaluations = 0, steps = 0;
  std::uint32_t last_rank = 0;
  for (const Run& run : runs_) {
    std::uint64_t e = run.kernel != nullptr ? run.kernel(records + run.begin, records + run.end,
                                                         run.arity, !all, state, changes)
                                            : by_program(run, t);
    if (all) e = run.nodes;
    evaluations += e;
    // A step is a rank with an evaluation, as in the sparse sweep.
    if (e != 0 && run.rank != last_rank) {
      ++steps;
      last_rank = run.rank;
    }
  }
  t.evaluations += evaluations;
  t.steps += steps;
}

}  // namespace mvl
