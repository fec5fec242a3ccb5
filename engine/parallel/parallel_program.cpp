// Compiles a network for the pattern-parallel engine (issue 6, item 2). Every equation must be a
// Boolean function the engine knows (Block::bool_form): a binary one over 2-valued domains, or
// the four-state (Kleene, IEEE 1364) extension over domains of at most 4 values with codes
// 0 1 X Z. The evaluation order is a topological order of the structural graph when it is
// acyclic (Kahn's algorithm by levels, so one sweep solves the tact), else the rank order of the
// feedback cut's graph (spec "Structure", ranking), which the engine sweeps to a fixed point.
#include "engine/parallel/parallel_program.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <tuple>

#include "engine/structure/structure.hpp"

namespace mvl {
namespace {

std::optional<WordOp> word_op(BoolForm form) {
  const bool four = form.encoding == BoolEncoding::four_state;
  auto pick = [four](WordOp binary, WordOp four_state) { return four ? four_state : binary; };
  switch (form.op) {
    case BoolOp::buf:
      return pick(WordOp::buf, WordOp::buf4);
    case BoolOp::inv:
      return pick(WordOp::inv, WordOp::inv4);
    case BoolOp::and_:
      return pick(WordOp::and_, WordOp::and4);
    case BoolOp::nand:
      return pick(WordOp::nand, WordOp::nand4);
    case BoolOp::or_:
      return pick(WordOp::or_, WordOp::or4);
    case BoolOp::nor:
      return pick(WordOp::nor, WordOp::nor4);
    case BoolOp::xor_:
      return pick(WordOp::xor_, WordOp::xor4);
    case BoolOp::xnor:
      return pick(WordOp::xnor, WordOp::xnor4);
    case BoolOp::none:
      return std::nullopt;
  }
  return std::nullopt;
}

std::string describe(const Network& net, VarId v) {
  const char* what = net.is_input(v) ? "input" : net.is_register(v) ? "register" : "node";
  return fmt::format("{} '{}'", what, net.name(v));
}

// Why one variable is not supported, or nullopt.
std::optional<std::string> unsupported_var(const Network& net, VarId v) {
  const std::uint64_t k = net.domain(v).size();
  if (k < 2 || k > 4)
    return fmt::format(
        "{} has domain '{}' of {} values; the parallel engine takes 2-valued "
        "domains and 0/1/X/Z domains (at most 4 values)",
        describe(net, v), net.domain(v).name(), k == 0 ? "2^64" : fmt::format("{}", k));
  if (net.is_input(v)) return std::nullopt;
  const BoolForm form = net.block(v).bool_form();
  if (form.op == BoolOp::none)
    return fmt::format("{} ('{}') computes no Boolean function the parallel engine knows",
                       describe(net, v), net.block_kind(v));
  if (net.may_fail(v))
    return fmt::format("{} ('{}') may refuse its arguments", describe(net, v), net.block_kind(v));
  const bool four = form.encoding == BoolEncoding::four_state;
  if (!four && k != 2)
    return fmt::format("{} ('{}') is binary but its domain '{}' has {} values", describe(net, v),
                       net.block_kind(v), net.domain(v).name(), k);
  if (four && k == 2)
    return fmt::format("{} ('{}') is four-state but its domain '{}' has 2 values", describe(net, v),
                       net.block_kind(v), net.domain(v).name());
  for (VarId a : net.args(v))
    if (!four && net.domain(a).size() != 2)
      return fmt::format("{} ('{}') is binary but reads '{}' of domain '{}'", describe(net, v),
                         net.block_kind(v), net.name(a), net.domain(a).name());
  return std::nullopt;
}

// A topological order of the nodes over node -> node edges (Kahn by levels), or an empty vector
// when there is a cycle.
std::vector<VarId> topological_order(const Network& net) {
  const auto nodes = net.nodes();
  std::vector<std::uint32_t> pending(net.var_count(), 0);
  for (VarId u : nodes)
    for (VarId w : net.fanout(u)) ++pending[w.index()];
  std::vector<VarId> order;
  order.reserve(nodes.size());
  for (VarId v : nodes)
    if (pending[v.index()] == 0) order.push_back(v);
  for (std::size_t head = 0; head < order.size(); ++head)
    for (VarId w : net.fanout(order[head]))
      if (--pending[w.index()] == 0) order.push_back(w);
  if (order.size() != nodes.size()) order.clear();
  return order;
}

WordInstr instr(const Network& net, VarId v, std::uint32_t out, std::vector<std::uint32_t>& args) {
  WordInstr in{*word_op(net.block(v).bool_form()), out, static_cast<std::uint32_t>(args.size()), 0};
  for (VarId a : net.args(v)) args.push_back(a.index());
  in.arg_end = static_cast<std::uint32_t>(args.size());
  return in;
}

// An acyclic program (comb in a topological order, VarId indices) by levels, each level grouped
// by operation and arity, renumbered into slots in evaluation order, and cut into runs.
void lay_out(ParallelProgram& p) {
  const std::vector<std::uint32_t>& args = p.args;
  auto arity = [](const WordInstr& in) { return in.arg_end - in.arg_begin; };
  std::vector<std::uint32_t> level(p.var_count, 0);
  for (const WordInstr& in : p.comb)
    for (std::uint32_t i = in.arg_begin; i < in.arg_end; ++i)
      level[in.out] = std::max(level[in.out], level[args[i]] + 1);
  std::vector<WordInstr> order = p.comb;
  std::stable_sort(order.begin(), order.end(), [&](const WordInstr& a, const WordInstr& b) {
    return std::tuple(level[a.out], a.op, arity(a)) < std::tuple(level[b.out], b.op, arity(b));
  });
  constexpr std::uint32_t kNone = ~std::uint32_t{0};
  std::vector<std::uint32_t> slot(p.var_count, kNone);
  std::uint32_t next_slot = 0;
  auto place = [&](std::uint32_t v) {
    if (slot[v] == kNone) slot[v] = next_slot++;
  };
  for (std::uint32_t v : p.inputs) place(v);
  for (std::uint32_t v : p.registers) place(v);
  for (const WordInstr& in : order) place(in.out);
  for (std::uint32_t v = 0; v < p.var_count; ++v) place(v);

  std::vector<std::uint32_t> new_args;
  new_args.reserve(args.size());
  auto remap = [&](const WordInstr& in, std::uint32_t out) {
    WordInstr r{in.op, out, static_cast<std::uint32_t>(new_args.size()), 0};
    for (std::uint32_t i = in.arg_begin; i < in.arg_end; ++i) new_args.push_back(slot[args[i]]);
    r.arg_end = static_cast<std::uint32_t>(new_args.size());
    return r;
  };
  p.comb.clear();
  for (const WordInstr& in : order) {
    const WordInstr r = remap(in, slot[in.out]);
    if (p.runs.empty() || p.runs.back().op != r.op || p.runs.back().arity != arity(r))
      p.runs.push_back({r.op, arity(r), 0, r.out, r.arg_begin});
    ++p.runs.back().count;
    p.comb.push_back(r);
  }
  for (WordInstr& in : p.next) in = remap(in, in.out);
  p.args = std::move(new_args);
  for (auto* list : {&p.inputs, &p.registers, &p.outputs})
    for (std::uint32_t& v : *list) v = slot[v];
  p.slot = std::move(slot);
}

}  // namespace

std::optional<std::string> parallel_unsupported(const Network& net) {
  for (std::uint32_t i = 0; i < net.var_count(); ++i)
    if (auto why = unsupported_var(net, VarId(i))) return why;
  return std::nullopt;
}

std::optional<ParallelProgram> compile_parallel(const Network& net, Diagnostics& diags) {
  if (auto why = parallel_unsupported(net)) {
    diags.error(codes::kUnsupported, {}, "the parallel engine cannot run this network: " + *why,
                {"--engine scalar (or auto) runs every domain and block"});
    return std::nullopt;
  }
  ParallelProgram p;
  p.var_count = static_cast<std::uint32_t>(net.var_count());
  for (std::uint32_t i = 0; i < p.var_count; ++i)
    if (net.domain(VarId(i)).size() > 2) p.four_state = true;
  std::vector<VarId> order = topological_order(net);
  if (order.empty() && !net.nodes().empty()) {
    p.cyclic = true;
    order = Structure::compute(net).rank_order();
  }
  p.comb.reserve(order.size());
  p.args.reserve(order.size() * 2);
  for (VarId v : order) p.comb.push_back(instr(net, v, v.index(), p.args));
  const auto regs = net.registers();
  for (std::size_t r = 0; r < regs.size(); ++r) {
    p.registers.push_back(regs[r].index());
    p.next.push_back(instr(net, regs[r], static_cast<std::uint32_t>(r), p.args));
  }
  for (VarId v : net.inputs()) p.inputs.push_back(v.index());
  for (VarId v : net.outputs()) p.outputs.push_back(v.index());
  if (p.cyclic) {
    p.slot.resize(p.var_count);
    for (std::uint32_t v = 0; v < p.var_count; ++v) p.slot[v] = v;
  } else {
    lay_out(p);
  }
  return p;
}

}  // namespace mvl
