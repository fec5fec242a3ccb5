#pragma once
// What every subcommand shares: the FILE/--format/--set/--json options, loading the netlist, and
// turning --set and --init assignments into a state. Errors go into Diagnostics (E010, E012,
// E020, E021, E024 and the reader's own); the caller prints them.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/diagnostic.hpp"
#include "engine/iterate/trace.hpp"
#include "engine/network.hpp"
#include "engine/value.hpp"

namespace CLI {  // NOLINT(readability-identifier-naming): CLI11's namespace
class App;
class Option;
}  // namespace CLI

namespace mvl::cli {

struct NetworkOptions {
  std::string file;
  std::string format;             // "" = by the file's extension
  std::vector<std::string> sets;  // NAME=VALUE items, from every --set
  bool json = false;
};

// Adds FILE (required positional), --format and --json to `app`.
void add_file_options(CLI::App& app, NetworkOptions& options);
// The same and --set.
void add_network_options(CLI::App& app, NetworkOptions& options);
// --method METHOD: the trace of solve, run and repl (engine/iterate/trace.hpp, Trace::parse).
void add_method_option(CLI::App& app, std::string& method);
// The trace --method names, over `net` (the ranked trace computes the structure it needs).
std::optional<Trace> parse_method(const std::string& method, const Network& net,
                                  Diagnostics& diags);
// --limit N: the change limit of an iteration (IterationOptions::change_limit), N >= 1.
void add_limit_option(CLI::App& app, std::uint32_t& limit, const std::string& help);

// An option taking NAME=VALUE items, repeatable and comma-separated ("--set a=1,b=0 --set c=1").
// `also_allowed` is a single word accepted besides assignments ("first" for --init), or "".
CLI::Option* add_assignment_option(CLI::App& app, const std::string& name,
                                   std::vector<std::string>& items, const std::string& help,
                                   const std::string& also_allowed = "");

// Reads options.file with the reader of options.format.
std::optional<Network> load_network(const NetworkOptions& options, Diagnostics& diags);

// A full state: every input at its --set value, every node at the first value of its domain.
// Every input must be given (E020); names must be inputs (E021) and values in their domains (E010).
std::optional<State> input_state(const Network& net, const std::vector<std::string>& sets,
                                 Diagnostics& diags);

// Sets the start values of the nodes named by --init items in `state`; false on an error (E021,
// E010).
bool apply_init(const Network& net, const std::vector<std::string>& items, State& state,
                Diagnostics& diags);

// "0, 1" or, for a large domain, its first and last values around "...".
std::string domain_values(const Domain& domain);

}  // namespace mvl::cli
