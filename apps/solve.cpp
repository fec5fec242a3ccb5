// mvlsim solve: one generalized iteration (spec "Iteration methods") from a start state, with the
// inputs fixed by --set: the trace comes from --method (event-driven simple iteration by
// default), the start from --init, and the per-variable change limit from --limit (spec "The
// simulation algorithm", step 4). Oscillation is a result (JSON on stdout) and an error (a message
// naming the variables still changing on stderr, exit 1).
#include <CLI/CLI.hpp>
#include <ostream>

#include "apps/cli_common.hpp"
#include "apps/command.hpp"
#include "apps/output.hpp"
#include "engine/iterate/iterator.hpp"
#include "engine/iterate/trace.hpp"

namespace mvl::cli {
namespace {

constexpr const char* kFirst = "first";

std::string oscillation_message(const Network& net, const IterationResult& r,
                                const IterationOptions& options) {
  std::size_t n = r.oscillating.size();
  std::string s = "no solution: " + std::to_string(n) + (n == 1 ? " node" : " nodes") +
                  " still changing after " + std::to_string(options.change_limit) +
                  " changes (limit): " + join_names(net, r.oscillating);
  if (!r.cycle.empty())
    s += "; they cycle through " + std::to_string(r.cycle.size()) + " states";
  else
    s += "; no cycle of at most " + std::to_string(options.max_cycle) + " states found";
  return s;
}

class Solve final : public Command {
 public:
  void setup(CLI::App& app) override {
    add_network_options(app, options_);
    add_method_option(app, method_);
    add_assignment_option(app, "--init", init_,
                          "Start values of nodes (unlisted nodes start at the first value of "
                          "their domain); 'first' = all at the first value",
                          kFirst);
    add_limit_option(app, iteration_.change_limit,
                     "Changes of one variable after which the run stops with 'oscillation'");
  }

  int run(Io& io) override {
    Reporter rep(io, options_.json);
    // 1. Load the netlist.
    auto net = load_network(options_, rep.diags());
    if (!net || rep.diags().has_errors()) return rep.fail();
    // 2. The inputs, then the start values of the nodes.
    auto start = input_state(*net, options_.sets, rep.diags());
    if (!start) return rep.fail();
    std::vector<std::string> init;
    for (const auto& item : init_)
      if (item != kFirst) init.push_back(item);
    if (!apply_init(*net, init, *start, rep.diags())) return rep.fail();
    // 3. The trace; only the ranked trace needs the structure (and its cut).
    auto trace = parse_method(method_, *net, rep.diags());
    if (!trace || rep.diags().has_errors()) return rep.fail();
    std::string method = trace->describe(*net);
    // 4. Iterate.
    IterationResult r = Iterator(*net, std::move(*trace), iteration_).run(std::move(*start));
    // 5. Report.
    bool solved = r.status == IterationStatus::solved;
    std::optional<OscillationReport> report;
    if (r.status == IterationStatus::oscillation) {
      report = make_oscillation_report(*net, r, iteration_);
      rep.add(oscillation_diagnostic(*net, *report, oscillation_message(*net, r, iteration_)));
    }
    if (r.status == IterationStatus::failure) rep.add(failure_report(*net, r, ""));
    rep.flush();
    if (rep.json()) {
      Json j = to_json(*net, r, method);
      if (report) j["structural_cycle"] = names_json(*net, report->structural_cycle);
      if (!solved) j["diagnostics"] = rep.diagnostics();
      rep.print(j);
    } else {
      print_text(rep.out(), *net, r, method);
      if (report)
        rep.out() << "structural cycle: " << cycle_path(*net, report->structural_cycle) << "\n";
    }
    return solved ? kExitOk : kExitError;
  }

 private:
  Json to_json(const Network& net, const IterationResult& r, const std::string& method) const {
    Json j;
    j["status"] = status_name(r.status);
    j["values"] = values_json(net, net.nodes(), r.state);
    j["steps"] = r.steps;
    j["evaluations"] = r.evaluations;
    j["method"] = method;
    if (r.status == IterationStatus::failure) {
      j["failed"] = net.name(r.failed);
      j["failure"] = r.failure;
    }
    if (r.status == IterationStatus::oscillation) {
      j["oscillating"] = names_json(net, r.oscillating);
      Json cycle = Json::array();
      for (const auto& state : r.cycle) cycle.push_back(values_json(net, r.oscillating, state));
      j["cycle"] = std::move(cycle);
      j["limit"] = iteration_.change_limit;
    }
    return j;
  }

  void print_text(std::ostream& out, const Network& net, const IterationResult& r,
                  const std::string& method) const {
    out << "status: " << status_name(r.status) << "\n";
    out << "method: " << method << "\n";
    out << "steps: " << r.steps << "\n";
    out << "evaluations: " << r.evaluations << "\n";
    out << "values: " << join_values(net, net.nodes(), r.state) << "\n";
    if (r.status != IterationStatus::oscillation) return;
    out << "oscillating: " << join_names(net, r.oscillating) << "\n";
    for (std::size_t i = 0; i < r.cycle.size(); ++i)
      out << "cycle state " << i + 1 << ": " << join_values(net, r.oscillating, r.cycle[i]) << "\n";
    out << "limit: " << iteration_.change_limit << "\n";
  }

  NetworkOptions options_;
  std::string method_ = "event";
  std::vector<std::string> init_;
  IterationOptions iteration_;
};

const CommandRegistrar<Solve> registrar("solve", "Solve by iteration with a trace (--method)");

}  // namespace
}  // namespace mvl::cli
