// mvlsim analyze: the structure of a network (spec "Structure"): the input acyclic part, the
// cyclic core with its strongly connected components, the output acyclic part, the feedback cut
// of the core with its product of domain sizes, and the ranks of the cut graph. With --set (or
// for a network without inputs) also the forced values: the input acyclic part evaluated in rank
// order, which the inputs alone determine.
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <ostream>

#include "apps/cli_common.hpp"
#include "apps/command.hpp"
#include "apps/output.hpp"
#include "engine/structure/structure.hpp"

namespace mvl::cli {
namespace {

// The input acyclic part in rank order: every argument of such a node is an input or an earlier
// node of the part, so one pass computes them all.
State forced_values(const Network& net, const Structure& s, State state) {
  std::vector<Value> scratch(std::max<std::size_t>(net.max_arity(), 1));
  for (VarId v : s.rank_order())
    if (s.part(v) == Part::input_acyclic) state[v.index()] = net.eval(v, state, scratch);
  return state;
}

std::string components_text(const Network& net, const Structure& s) {
  if (s.cyclic_components().empty()) return "-";
  std::string text;
  for (const auto& c : s.cyclic_components())
    text += (text.empty() ? "{" : " {") + join_names(net, c) + "}";
  return text;
}

class Analyze final : public Command {
 public:
  void setup(CLI::App& app) override {
    add_network_options(app, options_);
    app.add_option("--cut-component", cut_.exact_max_component,
                   "Largest strongly connected component cut exactly; larger ones by the "
                   "heuristic")
        ->check(CLI::NonNegativeNumber)
        ->type_name("N")
        ->capture_default_str();
    app.add_option("--cut-budget", cut_.exact_budget,
                   "Branch-and-bound nodes per component before the cut is marked heuristic")
        ->check(CLI::NonNegativeNumber)
        ->type_name("N")
        ->capture_default_str();
  }

  int run(Io& io) override {
    Reporter rep(io, options_.json);
    // 1. Load the netlist.
    auto net = load_network(options_, rep.diags());
    if (!net || rep.diags().has_errors()) return rep.fail();
    // 2. The input values, when given: only the forced values need them.
    std::optional<State> inputs;
    if (!options_.sets.empty() || net->inputs().empty()) {
      inputs = input_state(*net, options_.sets, rep.diags());
      if (!inputs) return rep.fail();
    }
    // 3. Parts, core, cut and ranks.
    Structure s = Structure::compute(*net, cut_);
    // 4. The values the inputs force.
    std::optional<State> forced;
    if (inputs) forced = forced_values(*net, s, std::move(*inputs));
    rep.flush();
    if (rep.json())
      rep.print(to_json(*net, s, forced));
    else
      print_text(rep.out(), *net, s, forced);
    return kExitOk;
  }

 private:
  static Json to_json(const Network& net, const Structure& s, const std::optional<State>& forced) {
    Json j;
    j["nodes"] = names_json(net, net.nodes());
    j["inputs"] = names_json(net, net.inputs());
    j["registers"] = names_json(net, net.registers());
    j["outputs"] = names_json(net, net.outputs());
    j["input_acyclic"] = names_json(net, s.input_acyclic());
    j["core"] = names_json(net, s.core());
    j["output_acyclic"] = names_json(net, s.output_acyclic());
    Json comps = Json::array();
    for (const auto& c : s.cyclic_components()) comps.push_back(names_json(net, c));
    j["cyclic_components"] = std::move(comps);
    j["cut"] = names_json(net, s.cut());
    j["cut_product"] = s.cut_product();
    j["cut_product_saturated"] = s.cut_product_saturated();
    j["cut_method"] = s.cut_exact() ? "exact" : "heuristic";
    Json ranks = Json::object();
    for (VarId v : net.nodes()) ranks[net.name(v)] = s.rank(v);
    j["ranks"] = std::move(ranks);
    j["rank_count"] = s.rank_count();
    if (forced) j["forced"] = values_json(net, s.input_acyclic(), *forced);
    return j;
  }

  static void print_text(std::ostream& out, const Network& net, const Structure& s,
                         const std::optional<State>& forced) {
    out << "nodes: " << join_names(net, net.nodes()) << "\n";
    out << "inputs: " << join_names(net, net.inputs()) << "\n";
    if (!net.registers().empty()) out << "registers: " << join_names(net, net.registers()) << "\n";
    out << "outputs: " << join_names(net, net.outputs()) << "\n";
    out << "input acyclic: " << join_names(net, s.input_acyclic()) << "\n";
    out << "core: " << join_names(net, s.core()) << "\n";
    out << "output acyclic: " << join_names(net, s.output_acyclic()) << "\n";
    out << "cyclic components: " << components_text(net, s) << "\n";
    out << "cut: " << join_names(net, s.cut()) << "\n";
    out << "cut product: " << (s.cut_product_saturated() ? ">= " : "") << s.cut_product() << " ("
        << (s.cut_exact() ? "exact" : "heuristic") << ")\n";
    std::string ranks;
    for (VarId v : net.nodes())
      ranks += fmt::format("{}{}={}", ranks.empty() ? "" : " ", net.name(v), s.rank(v));
    out << "ranks: " << (ranks.empty() ? "-" : ranks) << " (" << s.rank_count() << " ranks)\n";
    if (forced) out << "forced: " << join_values(net, s.input_acyclic(), *forced) << "\n";
  }

  NetworkOptions options_;
  CutOptions cut_;
};

const CommandRegistrar<Analyze> registrar("analyze",
                                          "Structure: parts, cyclic core, feedback cut, ranks");

}  // namespace
}  // namespace mvl::cli
