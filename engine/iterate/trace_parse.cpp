// Trace::parse: the trace specifications of `mvlsim solve --method` (spec "Iteration methods").
//   simple | event | levelized | seidel | seidel:x3,x1,x2 | ranked | trace:{x3}{x4,x5}{x6} |
//   {x3}{x4,x5}{x6}
// Whitespace is tolerated around every token. Every name must be a node (an equation that can be
// recomputed); a static trace must recompute every node at least once per period, or a stretch of
// steps that changed nothing could never prove a solution. Every problem is one E022 diagnostic;
// all of them are collected before failing.
#include <algorithm>
#include <cctype>
#include <string>

#include "engine/iterate/trace.hpp"
#include "engine/structure/structure.hpp"

namespace mvl {

namespace {

constexpr std::size_t kListedUncovered = 10;

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool starts_with_word(std::string_view s, std::string_view word) {
  if (s.size() < word.size()) return false;
  for (std::size_t i = 0; i < word.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[i])) != word[i]) return false;
  return true;
}

bool equals_word(std::string_view s, std::string_view word) {
  return s.size() == word.size() && starts_with_word(s, word);
}

class TraceParser {
 public:
  TraceParser(std::string_view spec, const Network& net, Diagnostics& diags)
      : spec_(spec), net_(net), diags_(diags), errors_before_(diags.error_count()) {}

  bool failed() const { return diags_.error_count() != errors_before_; }

  void error(std::string message) {
    diags_.error(codes::kBadTrace, {}, std::move(message),
                 {"in trace '" + std::string(spec_) + "'"});
  }

  // A name that must be a node; std::nullopt (and an error) otherwise.
  std::optional<VarId> node(std::string_view name) {
    if (name.empty()) {
      error("empty name in trace");
      return std::nullopt;
    }
    auto v = net_.find(name);
    if (!v) {
      error("trace names '" + std::string(name) + "', which is not a variable of the network");
      return std::nullopt;
    }
    if (!net_.is_node(*v)) {
      error("trace names '" + std::string(name) + "', which is " +
            (net_.is_input(*v) ? "an input" : "a register") +
            ": only node equations can be recomputed");
      return std::nullopt;
    }
    return v;
  }

  // "x3, x1, x2": every node exactly once.
  std::vector<VarId> seidel_order(std::string_view list) {
    std::vector<VarId> order;
    std::vector<std::uint8_t> seen(net_.var_count(), 0);
    std::size_t begin = 0;
    while (begin <= list.size()) {
      std::size_t comma = std::min(list.find(',', begin), list.size());
      std::string_view name = trim(list.substr(begin, comma - begin));
      if (auto v = node(name)) {
        if (seen[v->index()])
          error("seidel order lists '" + std::string(name) + "' more than once");
        seen[v->index()] = 1;
        order.push_back(*v);
      }
      begin = comma + 1;
    }
    return order;
  }

  // "{x3}{x4, x5}{x6}".
  std::vector<std::vector<VarId>> steps(std::string_view text) {
    std::vector<std::vector<VarId>> period;
    std::vector<std::uint32_t> seen_in_step(net_.var_count(), 0);
    std::size_t i = 0;
    auto skip_space = [&] {
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    };
    skip_space();
    if (i == text.size()) error("trace has no steps: expected '{name, ...}'");
    while (i < text.size()) {
      if (text[i] != '{') {
        error("expected '{' at column " + std::to_string(i + 1) + " of the step list, found '" +
              std::string(1, text[i]) + "'");
        return period;
      }
      std::size_t close = text.find('}', i + 1);
      std::size_t nested = text.find('{', i + 1);
      if (close == std::string_view::npos || nested < close) {
        error("step opened at column " + std::to_string(i + 1) + " of the step list has no '}'");
        return period;
      }
      std::string_view body = trim(text.substr(i + 1, close - i - 1));
      std::vector<VarId> step;
      if (body.empty()) error("empty step '{}' in trace");
      std::size_t begin = 0;
      while (!body.empty() && begin <= body.size()) {
        std::size_t comma = std::min(body.find(',', begin), body.size());
        std::string_view name = trim(body.substr(begin, comma - begin));
        if (auto v = node(name)) {
          if (seen_in_step[v->index()] == period.size() + 1)
            error("trace step lists '" + std::string(name) + "' more than once");
          else
            step.push_back(*v);
          seen_in_step[v->index()] = static_cast<std::uint32_t>(period.size() + 1);
        }
        begin = comma + 1;
      }
      period.push_back(std::move(step));
      i = close + 1;
      skip_space();
    }
    return period;
  }

  // Every node must be recomputed somewhere in the period.
  void check_cover(const std::vector<std::vector<VarId>>& period) {
    std::vector<std::uint8_t> covered(net_.var_count(), 0);
    for (const auto& step : period)
      for (VarId v : step) covered[v.index()] = 1;
    std::vector<VarId> missing;
    for (VarId v : net_.nodes())
      if (!covered[v.index()]) missing.push_back(v);
    if (missing.empty()) return;
    std::string list;
    for (std::size_t k = 0; k < missing.size() && k < kListedUncovered; ++k)
      list.append(k == 0 ? "" : ", ").append(net_.name(missing[k]));
    if (missing.size() > kListedUncovered)
      list += " and " + std::to_string(missing.size() - kListedUncovered) + " more";
    error("trace does not recompute every node; " + std::to_string(missing.size()) +
          " never recomputed: " + list);
  }

 private:
  std::string_view spec_;
  const Network& net_;
  Diagnostics& diags_;
  std::size_t errors_before_;
};

}  // namespace

std::optional<Trace> Trace::parse(std::string_view spec, const Network& net,
                                  const Structure* structure, Diagnostics& diags) {
  TraceParser p(spec, net, diags);
  std::string_view s = trim(spec);
  if (equals_word(s, "simple")) return simple(net);
  if (equals_word(s, "event")) return event(net);
  if (equals_word(s, "levelized")) {
    if (structure != nullptr) return levelized(net, *structure);
    // Any valid cut gives a correct schedule; the heuristic one is cheap on any netlist.
    CutOptions heuristic;
    heuristic.exact_max_component = 0;
    return levelized(net, Structure::compute(net, heuristic));
  }
  if (equals_word(s, "seidel")) return seidel(net);
  if (equals_word(s, "ranked")) {
    if (structure == nullptr) {
      p.error("the ranked trace needs the structure of the network (none was computed)");
      return std::nullopt;
    }
    return ranked(*structure);
  }

  std::vector<std::vector<VarId>> period;
  bool is_seidel = false;
  if (starts_with_word(s, "seidel") && trim(s.substr(6)).starts_with(':')) {
    std::string_view rest = trim(s.substr(6));
    std::vector<VarId> order = p.seidel_order(rest.substr(1));
    for (VarId v : order) period.push_back({v});
    is_seidel = true;
  } else if (starts_with_word(s, "trace") && trim(s.substr(5)).starts_with(':')) {
    std::string_view rest = trim(s.substr(5));
    period = p.steps(rest.substr(1));
  } else if (s.starts_with('{')) {
    period = p.steps(s);
  } else {
    p.error("unknown iteration method '" + std::string(s) +
            "': expected simple, event, seidel, seidel:ORDER, ranked or trace:{x1,...}{...}");
    return std::nullopt;
  }
  // Coverage is only worth reporting for a trace whose names were all understood.
  if (!p.failed()) p.check_cover(period);
  if (p.failed()) return std::nullopt;
  if (is_seidel) {
    std::vector<VarId> order;
    for (const auto& step : period) order.push_back(step[0]);
    return seidel(std::move(order));
  }
  return steps(std::move(period));
}

}  // namespace mvl
