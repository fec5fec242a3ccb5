#pragma once
// The trace of a generalized iteration (spec "Iteration methods"): the sequence of subsets J of
// the equations recomputed at each step. Simple (Jacobi), Seidel, ranked and explicit traces are
// static: one period of subsets, repeated. Event-driven simple iteration is the dynamic trace
// "the equations with an argument that changed on the previous step" (all of them on the first).
// The levelized trace is dynamic too: the pending equations (those with an argument that changed
// since they were last evaluated; all of them at first) are kept in buckets by their rank in the
// cut graph (engine/structure), and each step J is the whole bucket of the lowest pending rank
// above the one of the previous step, evaluated from the current state and committed at once
// (equations of one rank do not read each other, except through a cut node, whose new value
// they then see on the next round). When no bucket above is pending, the next round starts again
// from the lowest pending rank. Outside the feedback cut every reader of a node has a higher
// rank, so in an acyclic network each equation is evaluated at most once per settle; nodes of the
// cut that change re-schedule their readers, and the iteration goes round again.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/diagnostic.hpp"
#include "engine/ids.hpp"
#include "engine/network.hpp"

namespace mvl {

class Structure;

enum class TraceKind { simple, event, seidel, ranked, explicit_steps, levelized };

class Trace {
 public:
  // J = all nodes, every step.
  static Trace simple(const Network& net);
  // Event-driven simple iteration: visits exactly the states of simple iteration.
  static Trace event(const Network& net);
  // {x_1}{x_2}...{x_n} in order of definition, or in the given order (which must list every node
  // once).
  static Trace seidel(const Network& net);
  static Trace seidel(std::vector<VarId> order);
  // R_1 R_2 ... R_L by rank of the cut graph.
  static Trace ranked(const Structure& structure);
  // Rank-ordered event scheduling (above), with the ranks of `structure`.
  static Trace levelized(const Network& net, const Structure& structure);
  // Any period of subsets, e.g. {x3}{x4,x5}{x6}.
  static Trace steps(std::vector<std::vector<VarId>> period);

  // "simple" | "event" | "levelized" | "seidel" | "seidel:x3,x1,..." | "ranked" |
  // "trace:{x3}{x4,x5}{x6}" (the "trace:" prefix may be omitted before "{"). Static traces must
  // cover every node (E022). `structure` is needed for "ranked"; "levelized" uses it when given,
  // else computes one with the heuristic cut (any valid cut gives a correct schedule).
  static std::optional<Trace> parse(std::string_view spec, const Network& net,
                                    const Structure* structure, Diagnostics& diags);

  TraceKind kind() const { return kind_; }
  bool dynamic() const { return kind_ == TraceKind::event || kind_ == TraceKind::levelized; }
  // One period of a static trace; for the dynamic traces, the single all-nodes first step.
  const std::vector<std::vector<VarId>>& period() const { return period_; }
  // Levelized trace: the rank of every variable's equation by VarId (0 for inputs and
  // registers). Empty for the other traces.
  const std::vector<std::uint32_t>& ranks() const { return ranks_; }
  // Frees a levelized trace's first step and ranks (8 bytes per variable) once an Iterator's run
  // holds what it needs of them; the kind and describe() stay. Nothing for another trace.
  void release_levelized_schedule();
  // "simple", "event", "levelized", "seidel", "ranked" or "{x3}{x4,x5}{x6}".
  std::string describe(const Network& net) const;

 private:
  Trace(TraceKind kind, std::vector<std::vector<VarId>> period)
      : kind_(kind), period_(std::move(period)) {}
  TraceKind kind_;
  std::vector<std::vector<VarId>> period_;
  std::vector<std::uint32_t> ranks_;
};

}  // namespace mvl
