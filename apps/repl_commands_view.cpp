// REPL commands that look at the simulation: print (one `NODE=VALUE` line per node, the issue's
// script format), show (a node's domain, block, place in the structure and value), watch and
// unwatch (the list printed with every tact), trace (the iteration method in use, and changing
// it: spec "Iteration methods").
#include <fmt/format.h>

#include <algorithm>

#include "apps/cli_common.hpp"
#include "apps/repl_session.hpp"
#include "engine/iterate/trace.hpp"

namespace mvl::cli {
namespace {

// The variables named by `words` (commas allowed), or nullopt after an error.
std::optional<std::vector<VarId>> variables(const Network& net,
                                            const std::vector<std::string>& words, ReplReply& r) {
  std::vector<VarId> vars;
  std::string error;
  for (const auto& word : words) {
    std::size_t i = 0;
    while (i <= word.size()) {
      std::size_t end = std::min(word.find(',', i), word.size());
      if (end > i) {
        auto v = find_variable(net, std::string_view(word).substr(i, end - i), &error);
        if (!v) {
          r.fail(error);
          return std::nullopt;
        }
        vars.push_back(*v);
      }
      i = end + 1;
    }
  }
  return vars;
}

void cmd_print(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  const Network& net = s.net();
  std::vector<VarId> vars;
  if (a.words.size() == 1 && a.words[0] == "*") {
    for (std::uint32_t i = 0; i < net.var_count(); ++i) vars.push_back(VarId(i));
  } else if (a.words.empty()) {
    vars.assign(net.outputs().begin(), net.outputs().end());
  } else {
    auto named = variables(net, a.words, r);
    if (!named) return;
    vars = std::move(*named);
  }
  const State state = s.view();
  for (VarId v : vars) r.line(fmt::format("{}={}", net.name(v), net.format(v, state[v.index()])));
  r.json()["values"] = values_json(net, vars, state);
}

const char* part_name(Part p) {
  switch (p) {
    case Part::input:
      return "input";
    case Part::state:
      return "register";
    case Part::input_acyclic:
      return "input acyclic";
    case Part::core:
      return "core";
    case Part::output_acyclic:
      return "output acyclic";
  }
  return "?";
}

void cmd_show(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  if (a.words.size() != 1) return r.fail("usage: show NAME");
  const Network& net = s.net();
  std::string error;
  auto found = find_variable(net, a.words[0], &error);
  if (!found) return r.fail(error);
  const VarId v = *found;
  const Structure& st = s.structure();
  const State state = s.view();
  const Domain& d = net.domain(v);
  Json& j = r.json();
  j["name"] = net.name(v);
  const char* kind = net.is_input(v) ? "input" : net.is_register(v) ? "register" : "node";
  j["kind"] = kind;
  if (net.is_input(v)) {
    r.line(fmt::format("{}: input", net.name(v)));
  } else {
    std::string args;
    for (VarId x : net.args(v)) args.append(args.empty() ? "" : ", ").append(net.name(x));
    r.line(fmt::format("{} = {}({})", net.name(v), net.block_kind(v), args));
    std::string where = kind;
    if (net.is_node(v)) {
      where += fmt::format(" ({}{}, rank {})", part_name(st.part(v)), st.is_cut(v) ? ", cut" : "",
                           st.rank(v));
      j["part"] = part_name(st.part(v));
      j["cut"] = st.is_cut(v);
      j["rank"] = st.rank(v);
    } else {
      where += " (takes the value of its equation at the clock)";
    }
    r.line("  kind: " + where);
    j["block"] = net.block_kind(v);
    j["args"] = names_json(net, net.args(v));
  }
  r.line("  domain: " + d.name() + " (" + domain_values(d) + ")");
  r.line("  value: " + net.format(v, state[v.index()]));
  r.line("  fanout: " + short_list(net, net.fanout(v), 16));
  j["domain"] = d.name();
  j["value"] = net.format(v, state[v.index()]);
  j["fanout"] = names_json(net, net.fanout(v));
  if (!net.loc(v).to_string().empty()) {
    r.line("  defined at: " + net.loc(v).to_string());
    j["defined_at"] = net.loc(v).to_string();
  }
}

void report_watch(ReplSession& s, ReplReply& r) {
  r.line("watch: " + join_names(s.net(), s.watch()));
  r.json()["watch"] = names_json(s.net(), s.watch());
}

void cmd_watch(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  auto named = variables(s.net(), a.words, r);
  if (!named) return;
  for (VarId v : *named)
    if (std::find(s.watch().begin(), s.watch().end(), v) == s.watch().end()) s.watch().push_back(v);
  report_watch(s, r);
}

void cmd_unwatch(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  auto named = variables(s.net(), a.words, r);
  if (!named) return;
  if (named->empty()) s.watch().clear();
  for (VarId v : *named) std::erase(s.watch(), v);
  report_watch(s, r);
}

// "{x1}{x2,x3}..." cut after about `width` characters.
std::string period_text(const Network& net, const Trace& trace, std::size_t width) {
  std::string s;
  for (const auto& step : trace.period()) {
    if (s.size() > width) return s + "...";
    s += "{";
    for (std::size_t i = 0; i < step.size(); ++i) {
      if (s.size() > width) return s + "...";
      s.append(i ? "," : "").append(net.name(step[i]));
    }
    s += "}";
  }
  return s;
}

void cmd_trace(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  const Network& net = s.net();
  if (!a.rest.empty()) {
    Diagnostics diags;
    const bool ranked = a.rest.rfind("ranked", 0) == 0;
    auto trace = Trace::parse(a.rest, net, ranked ? &s.structure() : nullptr, diags);
    if (!trace || diags.has_errors())
      return r.fail(diags.empty() ? "bad trace '" + a.rest + "'" : diags.items().front().message);
    s.sim().set_trace(std::move(*trace));
  }
  const Trace& t = s.sim().trace();
  r.line("trace: " + t.describe(net));
  r.json()["trace"] = t.describe(net);
  if (!t.dynamic()) {
    constexpr std::size_t kWidth = 200;
    r.line(fmt::format("period: {} step{}: {}", t.period().size(),
                       t.period().size() == 1 ? "" : "s", period_text(net, t, kWidth)));
    r.json()["period"] = t.period().size();
  }
}

const ReplRegistrar print_command(
    {"print",
     {"p"},
     "print [NAME ...]",
     "Print nodes as NAME=VALUE, one per line (alone: the outputs; '*': every variable)",
     "Values of the state the simulation is in: after step, the nodes as the tact settled\n"
     "and the registers already clocked; inputs as set for the next tact; during substeps,\n"
     "the state after the last step shown.",
     ReplCompletion::variables,
     cmd_print});
const ReplRegistrar show_command(
    {"show",
     {"info"},
     "show NAME",
     "A variable's block, arguments, part of the structure, rank, domain and value",
     "",
     ReplCompletion::variables,
     cmd_show});
const ReplRegistrar watch_command({"watch",
                                   {"w"},
                                   "watch [NAME ...]",
                                   "Add nodes to the watch list, printed with every tact",
                                   "watch alone prints the list.",
                                   ReplCompletion::variables,
                                   cmd_watch});
const ReplRegistrar unwatch_command({"unwatch",
                                     {},
                                     "unwatch [NAME ...]",
                                     "Remove nodes from the watch list (alone: all of them)",
                                     "",
                                     ReplCompletion::variables,
                                     cmd_unwatch});
const ReplRegistrar trace_command(
    {"trace",
     {"method"},
     "trace [METHOD]",
     "Show the trace in use, or change it (simple, event, seidel, ranked, {x3}{x4,x5}...)",
     "METHOD as for mvlsim solve --method: simple, event, seidel, seidel:x3,x1,..., ranked,\n"
     "trace:{x3}{x4,x5}{x6}. The new trace solves the following tacts; the state is kept.",
     ReplCompletion::traces,
     cmd_trace});

}  // namespace
}  // namespace mvl::cli
