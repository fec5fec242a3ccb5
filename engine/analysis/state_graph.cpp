// The state graph H(W, Q) of simple iteration and the convergence of a trace (spec "Iteration
// methods", Theorems 3 and 4). W, the product of the node domains with the inputs fixed, is coded
// mixed radix (state_codec.hpp). pi has one edge out of every state, so H is a functional graph:
// each weakly connected component holds exactly one cycle, and simple iteration converges from a
// start iff the cycle of its component is a self-loop. Walks over H (functional_graph.hpp) find the
// cycles, the components (one per cycle) and the longest chain in time linear in |W|, computing
// each pi(s) once as they go, with a few arrays of |W| entries and no recursion.
//
// A static trace with period P is deterministic on the pairs (s, position), so the same walks on
// W x P decide Theorem 4: a start (s, 0) converges iff its walk reaches a solution (a fixed point
// of pi: every delta^J leaves it unchanged, so the cycle reached is made of solutions). The event
// trace visits exactly the states of simple iteration, so it is decided on H itself.
#include "engine/analysis/state_graph.hpp"

#include <algorithm>
#include <cstdint>

#include <fmt/format.h>

#include "engine/analysis/analysis_common.hpp"
#include "engine/analysis/functional_graph.hpp"
#include "engine/analysis/state_codec.hpp"

namespace mvl {
namespace {

using detail::FunctionalGraph;
using detail::StateCodec;

// Walks H: the vertex is the code of the node values; one step applies pi (Jacobi).
class SimpleWalker {
 public:
  SimpleWalker(const Network& net, const StateCodec& codec, std::span<const Value> inputs)
      : net_(net),
        codec_(codec),
        state_(inputs.begin(), inputs.end()),
        next_(net.nodes().size()),
        scratch_(std::max<std::size_t>(net.max_arity(), 1)) {}

  void start(std::uint64_t v) { codec_.decode(v, state_); }
  std::uint64_t next() {
    const auto nodes = net_.nodes();
    for (std::size_t i = 0; i < nodes.size(); ++i) next_[i] = net_.eval(nodes[i], state_, scratch_);
    std::uint64_t code = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      state_[nodes[i].index()] = next_[i];
      code += next_[i] * codec_.weight(nodes[i]);
    }
    return code;
  }
  bool at_solution() { return detail::satisfies_all(net_, state_, scratch_); }

 private:
  const Network& net_;
  const StateCodec& codec_;
  State state_;
  std::vector<Value> next_, scratch_;
};

// Walks the graph of a static trace: the vertex (s, k) is s * P + k; one step applies delta^J for
// the k-th subset J of the period (all of J from the current state, then committed together).
class TraceWalker {
 public:
  TraceWalker(const Network& net, const StateCodec& codec, const Trace& trace,
              std::span<const Value> inputs)
      : net_(net),
        codec_(codec),
        period_(trace.period()),
        state_(inputs.begin(), inputs.end()),
        scratch_(std::max<std::size_t>(net.max_arity(), 1)) {
    std::size_t widest = 0;
    for (const auto& j : period_) widest = std::max(widest, j.size());
    next_.resize(widest);
  }

  void start(std::uint64_t v) {
    code_ = v / period_.size();
    pos_ = v % period_.size();
    codec_.decode(code_, state_);
  }
  std::uint64_t next() {
    const auto& j = period_[pos_];
    for (std::size_t i = 0; i < j.size(); ++i) next_[i] = net_.eval(j[i], state_, scratch_);
    for (std::size_t i = 0; i < j.size(); ++i) {
      Value& cell = state_[j[i].index()];
      // Unsigned wrap-around cancels out: the code stays exact.
      code_ += (next_[i] - cell) * codec_.weight(j[i]);
      cell = next_[i];
    }
    pos_ = pos_ + 1 == period_.size() ? 0 : pos_ + 1;
    return code_ * period_.size() + pos_;
  }
  bool at_solution() { return detail::satisfies_all(net_, state_, scratch_); }

 private:
  const Network& net_;
  const StateCodec& codec_;
  const std::vector<std::vector<VarId>>& period_;
  State state_;
  std::vector<Value> next_, scratch_;
  std::uint64_t code_ = 0;
  std::size_t pos_ = 0;
};

// The codec of W, or nullopt after E023 when |W| passes the limit.
std::optional<StateCodec> state_space(const Network& net, std::uint64_t limit, Diagnostics& diags) {
  StateCodec codec(net, net.nodes());
  if (!codec.saturated() && codec.size() <= limit) return codec;
  detail::report_limit(
      diags,
      fmt::format("the state space has {} states (the product of the domain sizes of {} nodes), "
                  "more than the limit of {}",
                  detail::count_text(codec.size(), codec.saturated()), net.nodes().size(), limit),
      "--max-states");
  return std::nullopt;
}

template <class Index>
StateGraphSummary summarize(const Network& net, const StateCodec& codec,
                            std::span<const Value> inputs) {
  FunctionalGraph<Index> graph(codec.size());
  SimpleWalker walker(net, codec, inputs);
  for (std::uint64_t s = 0; s < codec.size(); ++s) graph.visit(s, walker);
  StateGraphSummary summary;
  summary.states = codec.size();
  summary.components = graph.cycle_lengths().size();
  for (std::uint64_t length : graph.cycle_lengths()) {
    if (length == 1)
      ++summary.fixed_points;
    else
      summary.cycles.push_back(length);
  }
  std::sort(summary.cycles.begin(), summary.cycles.end());
  summary.longest_chain = graph.longest_chain();
  summary.converges_from_all = summary.cycles.empty();
  return summary;
}

// Visits the vertex (s, 0) = s * stride for every s in W and collects the verdicts.
template <class Index, class Walker>
TraceConvergence converge(const StateCodec& codec, std::uint64_t vertices, std::uint64_t stride,
                          Walker& walker, std::span<const Value> inputs, std::uint64_t max_listed) {
  FunctionalGraph<Index> graph(vertices);
  TraceConvergence result;
  result.starts = codec.size();
  for (std::uint64_t s = 0; s < codec.size(); ++s) {
    graph.visit(s * stride, walker);
    if (graph.good(s * stride)) {
      ++result.converging;
    } else if (result.nonconverging.size() < max_listed) {
      State start(inputs.begin(), inputs.end());
      codec.decode(s, start);
      result.nonconverging.push_back(std::move(start));
    }
  }
  return result;
}

template <class Index>
TraceConvergence converge_on(const Network& net, const StateCodec& codec, const Trace& trace,
                             std::span<const Value> inputs, std::uint64_t max_listed) {
  if (trace.dynamic()) {
    SimpleWalker walker(net, codec, inputs);
    return converge<Index>(codec, codec.size(), 1, walker, inputs, max_listed);
  }
  TraceWalker walker(net, codec, trace, inputs);
  const std::uint64_t period = trace.period().size();
  return converge<Index>(codec, codec.size() * period, period, walker, inputs, max_listed);
}

// The walkers evaluate the subsets of a static trace blindly: every entry must be a node.
bool check_trace(const Network& net, const Trace& trace, Diagnostics& diags) {
  // The levelized trace's pending set is part of its state, so its walk is not one over H(W, Q).
  if (trace.kind() == TraceKind::levelized) {
    diags.error(codes::kBadTrace, {},
                "the convergence of the levelized trace from every start is not analysed; "
                "'ranked' evaluates in the same order as a static trace");
    return false;
  }
  if (trace.dynamic()) return true;
  if (trace.period().empty()) {
    diags.error(codes::kBadTrace, {}, "the trace has no steps");
    return false;
  }
  for (const auto& j : trace.period())
    for (VarId v : j)
      if (v.index() >= net.var_count() || !net.is_node(v)) {
        diags.error(
            codes::kBadTrace, {},
            v.index() >= net.var_count()
                ? fmt::format("the trace names variable #{}, which does not exist", v.index())
                : fmt::format("the trace names the {} '{}': only nodes have equations",
                              net.is_input(v) ? "input" : "register", net.name(v)));
        return false;
      }
  return true;
}

}  // namespace

std::optional<StateGraphSummary> simple_state_graph(const Network& net,
                                                    std::span<const Value> inputs,
                                                    const StateGraphOptions& options,
                                                    Diagnostics& diags) {
  if (!detail::check_inputs(net, inputs, diags)) return std::nullopt;
  auto codec = state_space(net, options.max_states, diags);
  if (!codec) return std::nullopt;
  if (codec->size() <= FunctionalGraph<std::uint32_t>::kMaxVertices)
    return summarize<std::uint32_t>(net, *codec, inputs);
  return summarize<std::uint64_t>(net, *codec, inputs);
}

std::optional<TraceConvergence> trace_convergence(const Network& net, const Trace& trace,
                                                  std::span<const Value> inputs,
                                                  const StateGraphOptions& options,
                                                  std::uint64_t max_listed, Diagnostics& diags) {
  if (!detail::check_inputs(net, inputs, diags) || !check_trace(net, trace, diags))
    return std::nullopt;
  auto codec = state_space(net, options.max_states, diags);
  if (!codec) return std::nullopt;
  const std::uint64_t period = trace.dynamic() ? 1 : trace.period().size();
  if (codec->size() > options.max_states / period) {
    const bool saturated = codec->size() > UINT64_MAX / period;
    detail::report_limit(
        diags,
        fmt::format("the state space of the trace has {} states ({} states times a period of {} "
                    "steps), more than the limit of {}",
                    detail::count_text(codec->size() * period, saturated), codec->size(), period,
                    options.max_states),
        "--max-states");
    return std::nullopt;
  }
  if (codec->size() * period <= FunctionalGraph<std::uint32_t>::kMaxVertices)
    return converge_on<std::uint32_t>(net, *codec, trace, inputs, max_listed);
  return converge_on<std::uint64_t>(net, *codec, trace, inputs, max_listed);
}

}  // namespace mvl
