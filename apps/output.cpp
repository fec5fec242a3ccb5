// Formatting of names, values and diagnostics for the terminal and for JSON (see output.hpp).
#include "apps/output.hpp"

#include <fmt/format.h>

#include <ostream>

namespace mvl::cli {

Json names_json(const Network& net, std::span<const VarId> vars) {
  Json list = Json::array();
  for (VarId v : vars) list.push_back(net.name(v));
  return list;
}

Json values_json(const Network& net, std::span<const VarId> vars, std::span<const Value> state) {
  Json obj = Json::object();
  for (VarId v : vars) obj[net.name(v)] = net.format(v, state[v.index()]);
  return obj;
}

Json diagnostics_json(const Diagnostics& diags, std::span<const Json> details) {
  Json list = Json::array();
  for (std::size_t i = 0; i < diags.items().size(); ++i) {
    const Diagnostic& d = diags.items()[i];
    Json item;
    item["severity"] = d.severity == Severity::error     ? "error"
                       : d.severity == Severity::warning ? "warning"
                                                         : "note";
    item["code"] = d.code;
    item["message"] = d.message;
    item["file"] = d.loc.file.empty() ? Json() : Json(d.loc.file);
    item["line"] = d.loc.line == 0 ? Json() : Json(d.loc.line);
    item["column"] = d.loc.column == 0 ? Json() : Json(d.loc.column);
    item["notes"] = d.notes;
    if (i < details.size() && details[i].is_object())
      for (const auto& [key, value] : details[i].items()) item[key] = value;
    list.push_back(std::move(item));
  }
  return list;
}

std::string join_names(const Network& net, std::span<const VarId> vars) {
  if (vars.empty()) return "-";
  std::string s;
  for (std::size_t i = 0; i < vars.size(); ++i) s.append(i ? ", " : "").append(net.name(vars[i]));
  return s;
}

std::string join_values(const Network& net, std::span<const VarId> vars,
                        std::span<const Value> state) {
  if (vars.empty()) return "-";
  std::string s;
  for (std::size_t i = 0; i < vars.size(); ++i)
    s += fmt::format("{}{}={}", i ? " " : "", net.name(vars[i]),
                     net.format(vars[i], state[vars[i].index()]));
  return s;
}

void Reporter::add(DetailedDiagnostic d) {
  details_.resize(diags_.items().size());
  details_.push_back(std::move(d.details));
  diags_.add(std::move(d.diagnostic));
}

int Reporter::fail() {
  flush();
  if (json_) {
    Json result;
    result["status"] = "error";
    result["diagnostics"] = diagnostics();
    print(result);
  }
  return kExitError;
}

void Reporter::flush() {
  const auto& items = diags_.items();
  for (; printed_ < items.size(); ++printed_) io_.err << items[printed_].to_string() << "\n";
}

// Invalid UTF-8 (a netlist's bytes quoted in a message) is replaced, not thrown on.
void Reporter::print(const Json& result) {
  io_.out << result.dump(2, ' ', false, Json::error_handler_t::replace) << "\n";
}

const char* status_name(IterationStatus status) {
  switch (status) {
    case IterationStatus::solved:
      return "solved";
    case IterationStatus::oscillation:
      return "oscillation";
    case IterationStatus::failure:
      return "failure";
  }
  return "failure";
}

// "a=0, b=1" over the arguments of `node` in `state`.
static std::string argument_values(const Network& net, VarId node, std::span<const Value> state,
                                   const char* separator) {
  std::string s;
  for (VarId a : net.args(node))
    s += fmt::format("{}{}={}", s.empty() ? "" : separator, net.name(a),
                     net.format(a, state[a.index()]));
  return s;
}

DetailedDiagnostic failure_report(const Network& net, const IterationResult& r,
                                  const std::string& prefix, Json context) {
  const VarId v = r.failed;
  const bool drivers = net.block_kind(v) == "resolve";
  std::string args;
  for (VarId a : net.args(v)) {
    if (!args.empty()) args += ", ";
    args += fmt::format("{}={}", net.name(a), net.format(a, r.state[a.index()]));
    if (drivers) args += " (" + net.block_kind(a) + ")";
  }
  DetailedDiagnostic out{Diagnostic{}, std::move(context)};
  Diagnostic& d = out.diagnostic;
  Json& j = out.details;
  d.code = drivers ? codes::kConflict : codes::kForbidden;
  d.loc = net.loc(v);
  d.message = prefix + (drivers ? fmt::format("node '{}': {}", net.name(v), r.failure)
                                : fmt::format("the block '{}' of '{}' refuses its arguments: {}",
                                              net.block_kind(v), net.name(v), r.failure));
  d.notes.push_back((drivers ? "drivers: " : "arguments: ") + (args.empty() ? "-" : args));
  j["node"] = net.name(v);
  if (drivers) {
    // Each driver with the arguments that made its value: where the short circuit comes from.
    j["domain"] = net.domain(v).name();
    j["reason"] = r.failure;
    Json list = Json::array();
    for (VarId a : net.args(v)) {
      const bool has_block = !net.is_input(a);
      if (has_block)
        d.notes.push_back(fmt::format("{} = {}({})", net.name(a), net.block_kind(a),
                                      argument_values(net, a, r.state, ", ")));
      Json item;
      item["name"] = net.name(a);
      item["value"] = net.format(a, r.state[a.index()]);
      item["block"] = has_block ? Json(net.block_kind(a)) : Json();
      item["inputs"] = has_block ? values_json(net, net.args(a), r.state) : Json::object();
      list.push_back(std::move(item));
    }
    j["drivers"] = std::move(list);
  } else {
    d.notes.push_back(fmt::format("state: {}={}", net.name(v), net.format(v, r.state[v.index()])));
    j["block"] = net.block_kind(v);
    j["reason"] = r.failure;
    j["inputs"] = values_json(net, net.args(v), r.state);
    const VarId self[] = {v};
    j["state"] = values_json(net, self, r.state);
  }
  return out;
}

Diagnostic failure_diagnostic(const Network& net, const IterationResult& r,
                              const std::string& prefix) {
  return failure_report(net, r, prefix).diagnostic;
}

std::string cycle_path(const Network& net, std::span<const VarId> cycle) {
  if (cycle.empty()) return "-";
  std::string s;
  for (VarId v : cycle) s.append(net.name(v)).append(" -> ");
  return s.append(net.name(cycle.front()));
}

std::string report_state(const Network& net, const OscillationReport& report, std::size_t i) {
  std::string s;
  for (std::size_t k = 0; k < report.oscillating.size(); ++k) {
    const VarId v = report.oscillating[k];
    s += fmt::format("{}{}={}", k ? " " : "", net.name(v), net.format(v, report.states[i][k]));
  }
  return s;
}

DetailedDiagnostic oscillation_diagnostic(const Network& net, const OscillationReport& report,
                                          std::string message, Json context) {
  DetailedDiagnostic out{Diagnostic{}, std::move(context)};
  Diagnostic& d = out.diagnostic;
  d.code = codes::kOscillation;
  d.message = std::move(message);
  if (!report.structural_cycle.empty())
    d.notes.push_back("on the cycle " + cycle_path(net, report.structural_cycle) +
                      " of the structural graph");
  if (report.states.empty()) {
    d.notes.push_back("no cycle of at most " + std::to_string(report.max_cycle) + " states found");
  } else {
    std::string states;
    for (std::size_t i = 0; i < report.states.size(); ++i)
      states += report_state(net, report, i) + " -> ";
    d.notes.push_back("they cycle through " + std::to_string(report.states.size()) +
                      (report.states.size() == 1 ? " state: " : " states: ") + states + "...");
  }
  Json& j = out.details;
  j["limit"] = report.limit;
  j["oscillating"] = names_json(net, report.oscillating);
  j["structural_cycle"] = names_json(net, report.structural_cycle);
  Json cycle = Json::array();
  for (const auto& values : report.states) {
    Json state = Json::object();
    for (std::size_t k = 0; k < report.oscillating.size(); ++k)
      state[net.name(report.oscillating[k])] = net.format(report.oscillating[k], values[k]);
    cycle.push_back(std::move(state));
  }
  j["cycle"] = std::move(cycle);
  return out;
}

}  // namespace mvl::cli
