// mvlsim stategraph: the state graph H(W, Q) of simple iteration with the inputs fixed (spec
// "Iteration methods", Theorem 3): components, fixed points (the solutions), the cycles that are
// not self-loops, the longest chain without loops, and whether simple iteration converges from
// every start. With a --method other than simple or event (which visit the same states), also the
// starts from which that trace reaches a solution (Theorem 4). The state space is enumerated whole,
// within --max-states (E023 beyond it).
#include <CLI/CLI.hpp>
#include <ostream>

#include "apps/cli_common.hpp"
#include "apps/command.hpp"
#include "apps/output.hpp"
#include "engine/analysis/state_graph.hpp"
#include "engine/iterate/trace.hpp"

namespace mvl::cli {
namespace {

class StateGraph final : public Command {
 public:
  void setup(CLI::App& app) override {
    add_network_options(app, options_);
    app.add_option("--method", method_,
                   "Trace whose convergence is checked from every start (besides simple "
                   "iteration's state graph): seidel, seidel:..., ranked, trace:{...}")
        ->type_name("METHOD")
        ->capture_default_str();
    app.add_option("--max-states", graph_.max_states,
                   "Largest state space enumerated; beyond it the run stops with E023")
        ->check(CLI::NonNegativeNumber)
        ->type_name("N")
        ->capture_default_str();
    app.add_option("--max", max_listed_, "Nonconverging starts listed at most")
        ->check(CLI::NonNegativeNumber)
        ->type_name("N")
        ->capture_default_str();
  }

  int run(Io& io) override {
    Reporter rep(io, options_.json);
    // 1. Load the netlist.
    auto net = load_network(options_, rep.diags());
    if (!net || rep.diags().has_errors()) return rep.fail();
    // 2. The inputs.
    auto inputs = input_state(*net, options_.sets, rep.diags());
    if (!inputs) return rep.fail();
    // 3. The trace (checked before the long enumeration starts).
    auto trace = parse_method(method_, *net, rep.diags());
    if (!trace || rep.diags().has_errors()) return rep.fail();
    // 4. Simple iteration's state graph.
    auto summary = simple_state_graph(*net, *inputs, graph_, rep.diags());
    if (!summary || rep.diags().has_errors()) return rep.fail();
    // 5. The trace's convergence, unless it visits simple iteration's states.
    std::optional<TraceConvergence> convergence;
    if (trace->kind() != TraceKind::simple && trace->kind() != TraceKind::event) {
      convergence = trace_convergence(*net, *trace, *inputs, graph_, max_listed_, rep.diags());
      if (!convergence || rep.diags().has_errors()) return rep.fail();
    }
    rep.flush();
    std::string method = trace->describe(*net);
    if (rep.json())
      rep.print(to_json(*net, *summary, convergence, method));
    else
      print_text(rep.out(), *net, *summary, convergence, method);
    return kExitOk;
  }

 private:
  static Json to_json(const Network& net, const StateGraphSummary& g,
                      const std::optional<TraceConvergence>& c, const std::string& method) {
    Json j;
    j["states"] = g.states;
    j["components"] = g.components;
    j["fixed_points"] = g.fixed_points;
    j["cycles"] = g.cycles;
    j["longest_chain"] = g.longest_chain;
    j["converges_from_all"] = g.converges_from_all;
    if (c) {
      j["method"] = method;
      j["converging_starts"] = c->converging;
      Json starts = Json::array();
      for (const auto& s : c->nonconverging) starts.push_back(values_json(net, net.nodes(), s));
      j["nonconverging_starts"] = std::move(starts);
    }
    return j;
  }

  static void print_text(std::ostream& out, const Network& net, const StateGraphSummary& g,
                         const std::optional<TraceConvergence>& c, const std::string& method) {
    out << "states: " << g.states << "\n";
    out << "components: " << g.components << "\n";
    out << "fixed points: " << g.fixed_points << "\n";
    std::string cycles;
    for (auto len : g.cycles) cycles += (cycles.empty() ? "" : " ") + std::to_string(len);
    out << "cycles: " << (cycles.empty() ? "-" : cycles) << "\n";
    out << "longest chain: " << g.longest_chain << "\n";
    out << "converges from all: " << (g.converges_from_all ? "yes" : "no") << "\n";
    if (!c) return;
    out << "method: " << method << "\n";
    out << "converging starts: " << c->converging << " of " << c->starts << "\n";
    for (const auto& s : c->nonconverging)
      out << "nonconverging start: " << join_values(net, net.nodes(), s) << "\n";
  }

  NetworkOptions options_;
  std::string method_ = "simple";
  StateGraphOptions graph_;
  std::uint64_t max_listed_ = 100;
};

const CommandRegistrar<StateGraph> registrar("stategraph",
                                             "State graph of simple iteration; trace convergence");

}  // namespace
}  // namespace mvl::cli
