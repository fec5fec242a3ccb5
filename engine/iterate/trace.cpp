// The factories of the iteration traces and their description (spec "Iteration methods",
// generalized iteration): simple iteration recomputes every equation at each step, Seidel one
// equation per step in a fixed order, ranked iteration the rank sets R_1..R_L of the cut graph in
// turn, an explicit trace any repeated period of subsets. The event trace stores only its first
// step (all nodes); the iterator derives the later ones from the fanouts of what changed.
// Parsing of trace specifications lives in trace_parse.cpp.
#include "engine/iterate/trace.hpp"

#include <algorithm>

#include "engine/structure/structure.hpp"

namespace mvl {

namespace {

// The nodes in increasing VarId order: the order of definition, and a deterministic first step.
std::vector<VarId> sorted_nodes(const Network& net) {
  std::vector<VarId> nodes(net.nodes().begin(), net.nodes().end());
  std::sort(nodes.begin(), nodes.end());
  return nodes;
}

std::vector<std::vector<VarId>> singletons(const std::vector<VarId>& order) {
  std::vector<std::vector<VarId>> period;
  period.reserve(order.size());
  for (VarId v : order) period.push_back({v});
  return period;
}

}  // namespace

Trace Trace::simple(const Network& net) { return Trace(TraceKind::simple, {sorted_nodes(net)}); }

Trace Trace::event(const Network& net) { return Trace(TraceKind::event, {sorted_nodes(net)}); }

Trace Trace::seidel(const Network& net) {
  return Trace(TraceKind::seidel, singletons(sorted_nodes(net)));
}

Trace Trace::seidel(std::vector<VarId> order) {
  return Trace(TraceKind::seidel, singletons(order));
}

Trace Trace::ranked(const Structure& structure) {
  return Trace(TraceKind::ranked, structure.rank_sets());
}

Trace Trace::levelized(const Network& net, const Structure& structure) {
  Trace t(TraceKind::levelized, {sorted_nodes(net)});
  t.ranks_.assign(net.var_count(), 0);
  for (VarId v : net.nodes()) t.ranks_[v.index()] = structure.rank(v);
  return t;
}

void Trace::release_levelized_schedule() {
  if (kind_ != TraceKind::levelized) return;
  std::vector<std::vector<VarId>>().swap(period_);
  std::vector<std::uint32_t>().swap(ranks_);
}

Trace Trace::steps(std::vector<std::vector<VarId>> period) {
  return Trace(TraceKind::explicit_steps, std::move(period));
}

std::string Trace::describe(const Network& net) const {
  switch (kind_) {
    case TraceKind::simple:
      return "simple";
    case TraceKind::event:
      return "event";
    case TraceKind::levelized:
      return "levelized";
    case TraceKind::ranked:
      return "ranked";
    case TraceKind::seidel: {
      // A Seidel trace in an order other than that of definition names its order, so that the
      // description parses back to the same trace.
      std::vector<VarId> definition = sorted_nodes(net);
      bool in_definition_order = period_.size() == definition.size();
      for (std::size_t i = 0; in_definition_order && i < period_.size(); ++i)
        in_definition_order = period_[i].size() == 1 && period_[i][0] == definition[i];
      if (in_definition_order) return "seidel";
      std::string s = "seidel:";
      for (std::size_t i = 0; i < period_.size(); ++i) {
        if (i != 0) s += ',';
        for (VarId v : period_[i]) s += net.name(v);
      }
      return s;
    }
    case TraceKind::explicit_steps:
      break;
  }
  std::string s;
  for (const auto& subset : period_) {
    s += '{';
    for (std::size_t i = 0; i < subset.size(); ++i) {
      if (i != 0) s += ',';
      s += net.name(subset[i]);
    }
    s += '}';
  }
  return s;
}

}  // namespace mvl
