// REPL commands that move the simulation: set, step, substep, run, reset, load. A tact is the
// spec's "simulation algorithm" step: settle (iterate to a solution with the trace in use),
// sample, clock; `substep` shows the iteration steps inside one tact one at a time (the
// quasi-timing diagram of event-driven iteration).
#include <fmt/format.h>

#include <charconv>

#include "apps/repl_session.hpp"

namespace mvl::cli {
namespace {

// `run until COND` without a count and without a stimulus stops after this many tacts.
constexpr std::uint64_t kUntilTacts = 10000;

std::optional<std::uint64_t> parse_count(std::string_view word) {
  std::uint64_t n = 0;
  auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), n);
  if (ec != std::errc() || end != word.data() + word.size()) return std::nullopt;
  return n;
}

// "a=1 b = 0, c=1" -> {"a=1", "b=0", "c=1"}.
std::vector<std::string> assignment_items(std::string_view rest) {
  std::string joined;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    char c = rest[i];
    if (c == ' ' || c == '\t') {
      // Spaces around '=' belong to the item.
      std::size_t next = rest.find_first_not_of(" \t", i);
      if (next != std::string_view::npos && rest[next] == '=') continue;
      if (!joined.empty() && joined.back() == '=') continue;
      c = ' ';
    }
    joined += c == ',' ? ' ' : c;
  }
  std::vector<std::string> items;
  std::size_t i = 0;
  while (i < joined.size()) {
    std::size_t end = joined.find(' ', i);
    if (end == std::string::npos) end = joined.size();
    if (end > i) items.push_back(joined.substr(i, end - i));
    i = end + 1;
  }
  return items;
}

void merge(Json& into, const Json& from) {
  for (const auto& [key, value] : from.items()) into[key] = value;
}

void cmd_set(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  const Network& net = s.net();
  auto items = assignment_items(a.rest);
  if (items.empty()) return r.fail("usage: set NAME=VALUE ...");
  struct Change {
    VarId var;
    Value value;
  };
  std::vector<Change> changes;
  std::string error;
  for (const auto& item : items) {
    auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      return r.fail("expected NAME=VALUE, got '" + item + "'");
    auto var = find_variable(net, item.substr(0, eq), &error);
    if (!var) return r.fail(error);
    if (net.is_node(*var))
      return r.fail(
          fmt::format("'{}' is a node: set gives values to inputs (and registers), nodes follow",
                      net.name(*var)));
    if (net.is_register(*var) && s.in_tact())
      return r.fail(
          fmt::format("a tact is being shown by substep: finish it with step before setting '{}'",
                      net.name(*var)));
    auto value = parse_value(net, *var, item.substr(eq + 1), &error);
    if (!value) return r.fail(error);
    changes.push_back({*var, *value});
  }
  // All or nothing: applied only once every item is valid.
  Json set = Json::object();
  for (const auto& c : changes) {
    if (net.is_register(c.var)) {
      s.sim().set_register(c.var, c.value);
    } else {
      const auto ins = net.inputs();
      for (std::size_t i = 0; i < ins.size(); ++i)
        if (ins[i] == c.var) s.sim().set_input(i, c.value);
    }
    set[net.name(c.var)] = net.format(c.var, c.value);
  }
  r.json()["set"] = std::move(set);
}

void cmd_step(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  if (!a.words.empty()) return r.fail("usage: step (one tact; run N for more)");
  Json t;
  if (s.in_tact()) {
    s.finish_substeps(r, t, true);
  } else {
    s.begin_tact(false);
    s.finish_tact(r, t, true);
  }
  merge(r.json(), t);
}

void cmd_substep(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  std::uint64_t n = 1;
  if (a.words.size() > 1) return r.fail("usage: substep [N]");
  if (a.words.size() == 1) {
    auto count = parse_count(a.words[0]);
    if (!count || *count == 0) return r.fail("substep: N must be a positive number");
    n = *count;
  }
  if (!s.in_tact()) {
    s.start_substeps();
    r.line(fmt::format("tact {}: {} recorded", s.sim().tact() - 1,
                       s.sim().recorder().size() == 1
                           ? std::string("1 step")
                           : std::to_string(s.sim().recorder().size()) + " steps"));
  }
  Json shown = Json::array();
  for (std::uint64_t k = 0; k < n; ++k) {
    Json step;
    if (!s.reveal_step(r, step)) break;
    shown.push_back(std::move(step));
  }
  r.json()["substeps"] = std::move(shown);
  // The last step shown: the tact is settled, so it finishes (sample and clock) now.
  if (s.in_tact() && s.steps_left() == 0) {
    Json t;
    s.finish_substeps(r, t, true);
    r.json()["finished"] = std::move(t);
  }
}

void cmd_run(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  const char* usage = "usage: run [N] [until CONDITION] (run alone: the rest of the stimulus)";
  std::optional<std::uint64_t> count;
  std::optional<Condition> until;
  std::size_t w = 0;
  if (w < a.words.size() && a.words[w] != "until") {
    count = parse_count(a.words[w]);
    if (!count) return r.fail(usage);
    ++w;
  }
  if (w < a.words.size()) {
    if (a.words[w] != "until" || w + 1 == a.words.size()) return r.fail(usage);
    std::string error;
    until = parse_condition(s.net(), a.rest.substr(a.rest.find("until") + 5), &error);
    if (!until) return r.fail(error);
  }
  const bool stop_at_end = s.has_stimulus() && s.stimulus_left() > 0;
  if (!count && !until && !stop_at_end)
    return r.fail(s.has_stimulus() ? "run: the stimulus has no lines left (give N)" : usage);
  const std::uint64_t limit =
      count ? *count : (stop_at_end ? s.stimulus_left() + (s.in_tact() ? 1 : 0) : kUntilTacts);
  const Condition* cond = until ? &*until : nullptr;
  const bool lines = !s.watch().empty();
  Json tacts = Json::array();
  std::uint64_t ran = 0, first = 0;
  std::string stopped = "count", why;
  while (ran < limit) {
    Json t;
    TactOutcome o;
    if (s.in_tact()) {
      o = s.finish_substeps(r, t, lines, cond);
    } else {
      if (stop_at_end && s.stimulus_left() == 0) {
        stopped = "stimulus";
        why = ", the stimulus has no more lines";
        break;
      }
      s.begin_tact(false);
      o = s.finish_tact(r, t, lines, cond);
    }
    if (ran == 0) first = o.tact;
    ++ran;
    tacts.push_back(std::move(t));
    if (o.status != IterationStatus::solved || !o.clocked) {
      stopped = o.status == IterationStatus::oscillation ? "oscillation" : "failure";
      why = fmt::format(", stopped at tact {}: {}", o.tact,
                        stopped == "oscillation" ? "no solution" : "failure");
      break;
    }
    if (o.held) {
      stopped = "until";
      why = fmt::format(", {} holds at tact {}", until->text(s.net()), o.tact);
      break;
    }
    if (!o.hit.empty()) {
      stopped = "breakpoint";
      why = fmt::format(", stopped at breakpoint {}", o.hit.front());
      break;
    }
  }
  if (until && stopped == "count") {
    stopped = "limit";
    why = fmt::format(", {} did not hold", until->text(s.net()));
  }
  std::string range = ran == 0   ? ""
                      : ran == 1 ? fmt::format(" ({})", first)
                                 : fmt::format(" ({}..{})", first, first + ran - 1);
  r.line(fmt::format("ran {} tact{}{}{}", ran, ran == 1 ? "" : "s", range, why));
  r.json()["ran"] = ran;
  r.json()["stopped"] = stopped;
  r.json()["tacts"] = std::move(tacts);
}

void cmd_reset(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  if (!a.words.empty()) return r.fail("usage: reset");
  s.reset();
  r.line("reset: tact 0 next");
}

void cmd_load(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  if (a.rest.empty()) return r.fail("usage: load STIMULUS_FILE");
  Diagnostics diags;
  if (!s.load_stimulus(a.rest, diags)) {
    const Diagnostic& d = diags.items().front();
    std::string more =
        diags.items().size() > 1 ? fmt::format(" (and {} more)", diags.items().size() - 1) : "";
    return r.fail((d.loc.to_string().empty() ? "" : d.loc.to_string() + ": ") + d.message + more);
  }
  const std::size_t n = s.stimulus_left();
  r.line(fmt::format("loaded {}: {} tact{}", a.rest, n, n == 1 ? "" : "s"));
  r.json()["file"] = a.rest;
  r.json()["tacts"] = n;
}

const ReplRegistrar set_command({"set",
                                 {},
                                 "set NAME=VALUE ...",
                                 "Set inputs (or registers) by value name, for the next tact",
                                 "Every item is checked first; none is applied when one is wrong.\n"
                                 "Items are separated by spaces or commas.",
                                 ReplCompletion::variables,
                                 cmd_set});
const ReplRegistrar step_command(
    {"step",
     {"s", "tact"},
     "step",
     "One tact: settle, sample (watch list, breakpoints, VCD), clock",
     "Prints 'tact T: solved in S steps' (with the watch list after '; ').\n"
     "During substeps it finishes the tact being shown.",
     ReplCompletion::none,
     cmd_step});
const ReplRegistrar substep_command(
    {"substep",
     {"istep", "ss"},
     "substep [N]",
     "Show the next N (1) iteration steps inside the current tact",
     "The first substep of a tact applies its inputs and solves it with every step recorded;\n"
     "each substep then shows one step: the equations evaluated and the nodes that changed.\n"
     "print shows the state after the steps shown. After the last step the tact finishes.",
     ReplCompletion::none,
     cmd_substep});
const ReplRegistrar run_command(
    {"run",
     {"r", "continue", "c"},
     "run [N] [until CONDITION]",
     "Run N tacts, or until CONDITION holds, or the rest of the stimulus",
     "CONDITION: NODE=VALUE, NODE==VALUE, NODE!=VALUE joined by &&.\n"
     "Stops early at a breakpoint, at a tact without a solution, and when the stimulus\n"
     "(if one is loaded and had lines left) ends. 'run until' alone runs at most 10000 tacts.",
     ReplCompletion::variables,
     cmd_run});
const ReplRegistrar reset_command({"reset",
                                   {},
                                   "reset",
                                   "Back to tact 0: registers at their initial values",
                                   "The inputs keep their values as set; the stimulus is rewound.",
                                   ReplCompletion::none,
                                   cmd_reset});
const ReplRegistrar load_command(
    {"load",
     {},
     "load STIMULUS_FILE",
     "Load a stimulus: each following tact takes its inputs from the next line",
     "The format of mvlsim run --stimulus (netlists/FORMAT.md, \"Stimulus files\").",
     ReplCompletion::none,
     cmd_load});

}  // namespace
}  // namespace mvl::cli
