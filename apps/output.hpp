#pragma once
// How mvlsim prints: nodes by their file names, values by their declared names, results as one
// JSON object (keys in a fixed order, hence ordered_json) or as readable lines, diagnostics on
// stderr as Diagnostic::to_string() and, with --json, also as {"status":"error",...} on stdout.
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "apps/command.hpp"
#include "engine/analysis/oscillation_report.hpp"
#include "engine/diagnostic.hpp"
#include "engine/iterate/iterator.hpp"
#include "engine/network.hpp"

namespace mvl::cli {

using Json = nlohmann::ordered_json;

// ["x1", "x2", ...]
Json names_json(const Network& net, std::span<const VarId> vars);
// {"x1": "0", "x2": "1", ...} for the given variables, read from a full state.
Json values_json(const Network& net, std::span<const VarId> vars, std::span<const Value> state);
// [{"severity", "code", "message", "file", "line", "column", "notes"}, ...]; details[i], when it
// is an object, adds its keys to the object of diagnostic i.
Json diagnostics_json(const Diagnostics& diags, std::span<const Json> details = {});

// "x1, x2, x3" ("-" when empty).
std::string join_names(const Network& net, std::span<const VarId> vars);
// "x1=0 x2=1" ("-" when empty).
std::string join_values(const Network& net, std::span<const VarId> vars,
                        std::span<const Value> state);

// "solved", "oscillation" or "failure".
const char* status_name(IterationStatus status);

// A diagnostic and the keys its JSON object has beyond the common ones (an object, or null).
struct DetailedDiagnostic {
  Diagnostic diagnostic;
  Json details;
};

// A block that refused its arguments (IterationStatus::failure), with `context` (e.g. {"tact":
// 3}) first in its details.
//   E030, a forbidden combination: the model (the node and its block), why, its inputs (the
//     arguments, names=values) and its state (the node's own value). Notes "arguments: s=1, r=1,
//     q=1", "state: q=1"; keys "node", "block", "reason", "inputs" {name: value}, "state"
//     {node: value}.
//   E031, drivers of a node that its domain cannot resolve: the node, its drivers with their
//     values and, for each, its block and arguments. Notes "drivers: bus#1=0 (table), bus#2=1
//     (table)", then one "bus#1 = table(a=0, en1=1)" per driver; keys "node", "domain",
//     "reason", "drivers" [{"name", "value", "block", "inputs" {name: value}}].
DetailedDiagnostic failure_report(const Network& net, const IterationResult& r,
                                  const std::string& prefix, Json context = Json::object());
// failure_report(...).diagnostic.
Diagnostic failure_diagnostic(const Network& net, const IterationResult& r,
                              const std::string& prefix);
// E032 with `message` (which says the tact, the limit and the variables still changing) and the
// notes "on the cycle a -> b -> c -> a of the structural graph" and "they cycle through 2 states:
// a=0 b=1 c=0 -> a=1 b=0 c=1 -> ..." (or "no cycle of at most 64 states found"); keys, after
// `context`: "limit", "oscillating" [names], "structural_cycle" [names], "cycle" [{name: value}
// over the oscillating variables].
DetailedDiagnostic oscillation_diagnostic(const Network& net, const OscillationReport& report,
                                          std::string message, Json context = Json::object());
// Text of the parts of an oscillation report: "a -> b -> c -> a" ("-" when there is none) and
// "a=0 b=1 c=0" for state i of the cycle.
std::string cycle_path(const Network& net, std::span<const VarId> cycle);
std::string report_state(const Network& net, const OscillationReport& report, std::size_t i);

// The diagnostics and the output of one run.
class Reporter {
 public:
  Reporter(Io& io, bool json) : io_(io), json_(json) {}
  bool json() const { return json_; }
  std::ostream& out() { return io_.out; }
  std::ostream& err() { return io_.err; }
  // Where the run's steps put their diagnostics.
  Diagnostics& diags() { return diags_; }
  // Adds a diagnostic with the extra keys of its JSON object.
  void add(DetailedDiagnostic d);
  // diagnostics_json() of every diagnostic so far, details included.
  Json diagnostics() const { return diagnostics_json(diags_, details_); }

  // Prints the diagnostics not printed yet on stderr and, with --json, the error object (with
  // every diagnostic) on stdout; returns kExitError.
  int fail();
  // Prints the diagnostics not printed yet (warnings of a run that goes on) on stderr.
  void flush();
  // Prints a result object (pretty, newline-terminated) on stdout.
  void print(const Json& result);

 private:
  Io& io_;
  bool json_;
  Diagnostics diags_;
  std::vector<Json> details_;  // by diagnostic index; null where none
  std::size_t printed_ = 0;
};

}  // namespace mvl::cli
