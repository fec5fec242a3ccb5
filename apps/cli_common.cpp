// Shared command-line plumbing: options common to every subcommand, netlist loading, and the
// parsing of NAME=VALUE assignments (--set for inputs, --init for start values of nodes) against
// the network's names and domains. Every bad item becomes one diagnostic, so that one run reports
// all of them (style rule 5: collect what you can and fail once).
#include "apps/cli_common.hpp"

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <limits>

#include "engine/structure/structure.hpp"
#include "netlists/netlist_reader.hpp"

namespace mvl::cli {
namespace {

struct Assignment {
  std::string name;
  std::string value;
};

std::string trim(std::string_view s) {
  auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

// Items are checked by the option's validator, so '=' is present with text on both sides.
Assignment split(const std::string& item) {
  auto eq = item.find('=');
  return {trim(std::string_view(item).substr(0, eq)), trim(std::string_view(item).substr(eq + 1))};
}

std::string input_list(const Network& net) {
  if (net.inputs().empty()) return "the network has no inputs";
  std::string s = "inputs: ";
  for (std::size_t i = 0; i < net.inputs().size(); ++i)
    s.append(i ? ", " : "").append(net.name(net.inputs()[i]));
  return s;
}

// The value's code, or nullopt with an E010 diagnostic naming `what` ("input 'x9'").
std::optional<Value> parse_value(const Network& net, VarId v, const std::string& text,
                                 const std::string& what, Diagnostics& diags) {
  const Domain& d = net.domain(v);
  if (auto code = d.parse(text)) return code;
  diags.error(codes::kValueOutsideDomain, {},
              "'" + text + "' is not a value of domain '" + d.name() + "' of " + what +
                  " (values: " + domain_values(d) + ")");
  return std::nullopt;
}

}  // namespace

void add_file_options(CLI::App& app, NetworkOptions& options) {
  app.add_option("FILE", options.file,
                 "Netlist file (.mvl native, .bench ISCAS, .blif, .aag/.aig AIGER, .json Yosys)")
      ->required()
      ->type_name("");
  app.add_option(
         "--format", options.format,
         "Netlist reader by name (native, bench, blif, aiger, yosys); default: by the file's "
         "extension")
      ->type_name("NAME");
  app.add_flag("--json", options.json, "Print the result as one JSON object on stdout");
}

void add_method_option(CLI::App& app, std::string& method) {
  app.add_option("--method", method,
                 "Trace: levelized, simple, event, seidel, seidel:x3,x1,..., ranked or "
                 "trace:{x3}{x4,x5}{x6}")
      ->type_name("METHOD")
      ->capture_default_str();
}

std::optional<Trace> parse_method(const std::string& method, const Network& net,
                                  Diagnostics& diags) {
  std::optional<Structure> structure;
  if (method.rfind("ranked", 0) == 0) structure = Structure::compute(net);
  return Trace::parse(method, net, structure ? &*structure : nullptr, diags);
}

void add_limit_option(CLI::App& app, std::uint32_t& limit, const std::string& help) {
  app.add_option("--limit", limit, help)
      ->check(CLI::Range(std::uint32_t{1}, std::numeric_limits<std::uint32_t>::max()))
      ->type_name("N")
      ->capture_default_str();
}

void add_network_options(CLI::App& app, NetworkOptions& options) {
  add_file_options(app, options);
  add_assignment_option(app, "--set", options.sets,
                        "Input values, NAME=VALUE with value names of the input's domain; "
                        "repeatable and comma-separated");
}

CLI::Option* add_assignment_option(CLI::App& app, const std::string& name,
                                   std::vector<std::string>& items, const std::string& help,
                                   const std::string& also_allowed) {
  CLI::Validator check(
      [also_allowed](std::string& item) -> std::string {
        std::string t = trim(item);
        if (!also_allowed.empty() && t == also_allowed) return {};
        auto eq = t.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == t.size())
          return "expected NAME=VALUE, got '" + item + "'";
        return {};
      },
      "");  // no name: the type name below already says NAME=VALUE
  return app.add_option(name, items, help)
      ->delimiter(',')
      ->allow_extra_args(false)
      ->type_name(also_allowed.empty() ? "NAME=VALUE" : also_allowed + "|NAME=VALUE")
      ->check(check);
}

std::optional<Network> load_network(const NetworkOptions& options, Diagnostics& diags) {
  return load_netlist(options.file, diags, options.format);
}

std::optional<State> input_state(const Network& net, const std::vector<std::string>& sets,
                                 Diagnostics& diags) {
  State state = net.first_state();
  std::vector<std::uint8_t> given(net.var_count(), 0);
  bool ok = true;
  for (const auto& item : sets) {
    auto [name, text] = split(item);
    auto v = net.find(name);
    if (!v) {
      diags.error(codes::kUnknownVariable, {}, "unknown variable '" + name + "' in --set",
                  {input_list(net)});
      ok = false;
      continue;
    }
    if (!net.is_input(*v)) {
      diags.error(codes::kUnknownVariable, {},
                  "'" + name + "' is a node, not an input: --set gives input values only",
                  {input_list(net), "start values of nodes are given with solve --init"});
      ok = false;
      continue;
    }
    auto code = parse_value(net, *v, text, "input '" + name + "'", diags);
    if (!code) {
      ok = false;
      continue;
    }
    if (given[v->index()] && state[v->index()] != *code) {
      std::string message = "input '" + name + "' is given twice, as ";
      message += net.format(*v, state[v->index()]);
      message += " and as " + text;
      diags.error(codes::kDuplicate, {}, std::move(message));
      ok = false;
      continue;
    }
    state[v->index()] = *code;
    given[v->index()] = 1;
  }
  for (VarId in : net.inputs()) {
    if (given[in.index()]) continue;
    std::vector<std::string> notes;
    if (!net.loc(in).to_string().empty()) notes.push_back("declared at " + net.loc(in).to_string());
    diags.error(
        codes::kMissingInput, {},
        fmt::format("input '{0}' has no value (give it with --set {0}=VALUE)", net.name(in)),
        std::move(notes));
    ok = false;
  }
  if (!ok) return std::nullopt;
  return state;
}

bool apply_init(const Network& net, const std::vector<std::string>& items, State& state,
                Diagnostics& diags) {
  bool ok = true;
  for (const auto& item : items) {
    auto [name, text] = split(item);
    auto v = net.find(name);
    if (!v) {
      diags.error(codes::kUnknownVariable, {}, "unknown variable '" + name + "' in --init");
      ok = false;
      continue;
    }
    if (net.is_input(*v)) {
      diags.error(codes::kUnknownVariable, {},
                  "'" + name + "' is an input: its value is given with --set, not --init");
      ok = false;
      continue;
    }
    auto code = parse_value(net, *v, text, "node '" + name + "'", diags);
    if (!code) {
      ok = false;
      continue;
    }
    state[v->index()] = *code;
  }
  return ok;
}

std::string domain_values(const Domain& domain) {
  constexpr std::uint64_t kListed = 16;
  std::uint64_t n = domain.size();
  std::string s;
  if (n != 0 && n <= kListed) {
    for (std::uint64_t i = 0; i < n; ++i) s += (i ? ", " : "") + domain.format(i);
    return s;
  }
  for (std::uint64_t i = 0; i < 4; ++i) s += domain.format(i) + ", ";
  return s + "..., " + domain.format(n - 1);  // n == 0 (2^64): n - 1 is the largest code
}

}  // namespace mvl::cli
