// Random networks with feedback for the property tests (issue 2, "at least 1000 random small
// networks with feedback and mixed domain sizes"), and brute-force references:
//   - random_network draws the sizes, then every equation (a full truth table, or a binary gate
//   when
//     everything it touches is binary) over distinct arguments among all variables, and draws
//     again until G' has a cycle;
//   - brute_force_solutions enumerates every node state in mixed radix and keeps those where every
//     h_i(x) = x_i (Theorem 1's definition of a solution), with no use of the structure.
#include "support/random_network.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "engine/diagnostic.hpp"
#include "engine/domain.hpp"
#include "engine/network_builder.hpp"

namespace mvl::test {
namespace {

std::uint32_t uniform(std::mt19937_64& rng, std::uint32_t lo, std::uint32_t hi) {
  return std::uniform_int_distribution<std::uint32_t>(lo, hi)(rng);
}

bool chance(std::mt19937_64& rng, double p) { return std::bernoulli_distribution(p)(rng); }

struct Draft {
  std::string name;
  std::uint32_t size = 2;
  bool input = false;
};

// Every combination of the argument domains as table rows, first argument most significant,
// each mapped to a random output value.
std::vector<TableRow> random_rows(std::mt19937_64& rng, const std::vector<std::uint32_t>& sizes,
                                  std::uint32_t out_size) {
  std::uint64_t combos = 1;
  for (auto s : sizes) combos *= s;
  std::vector<TableRow> rows;
  rows.reserve(combos);
  std::vector<std::uint32_t> digit(sizes.size(), 0);
  for (std::uint64_t c = 0; c < combos; ++c) {
    TableRow row;
    for (auto d : digit) row.cells.push_back(std::to_string(d));
    row.cells.push_back(std::to_string(uniform(rng, 0, out_size - 1)));
    rows.push_back(std::move(row));
    for (std::size_t i = sizes.size(); i-- > 0;) {
      if (++digit[i] < sizes[i]) break;
      digit[i] = 0;
    }
  }
  return rows;
}

EquationSpec random_gate(std::mt19937_64& rng, std::vector<std::string> args) {
  static constexpr const char* kMulti[] = {"and", "or", "nand", "nor", "xor", "xnor"};
  EquationSpec eq;
  if (args.size() == 1)
    eq.kind = chance(rng, 0.5) ? "not" : "buf";
  else
    eq.kind = kMulti[uniform(rng, 0, 5)];
  for (auto& a : args) eq.args.push_back(ArgRef{std::move(a), {}});
  return eq;
}

// Each block called directly on the arguments gathered here (not through Network::eval).
bool every_equation_holds(const Network& net, std::span<const Value> state,
                          std::vector<Value>& args) {
  for (VarId v : net.nodes()) {
    args.clear();
    for (VarId a : net.args(v)) args.push_back(state[a.index()]);
    if (net.block(v).eval(args) != state[v.index()]) return false;
  }
  return true;
}

Network build_once(std::mt19937_64& rng, const RandomNetworkOptions& o) {
  const std::uint32_t inputs = uniform(rng, o.min_inputs, o.max_inputs);
  const std::uint32_t nodes = uniform(rng, o.min_nodes, o.max_nodes);
  const bool all_binary = chance(rng, o.all_binary_chance);
  std::vector<Draft> vars;
  for (std::uint32_t i = 0; i < inputs; ++i) vars.push_back({fmt::format("i{}", i), 2, true});
  for (std::uint32_t i = 0; i < nodes; ++i) vars.push_back({fmt::format("x{}", i), 2, false});
  for (auto& v : vars) v.size = all_binary ? 2 : uniform(rng, o.min_domain, o.max_domain);
  std::shuffle(vars.begin(), vars.end(), rng);  // declaration order = VarId order

  NetworkBuilder builder;
  Diagnostics diags;
  std::vector<DomainId> by_size(o.max_domain + 1);
  for (std::uint32_t k = 2; k <= o.max_domain; ++k)
    by_size[k] =
        k == 2 ? builder.bit_domain()
               : builder.add_domain(make_numbered_domain(fmt::format("k{}", k), k), {}, diags);

  std::vector<std::uint32_t> order(vars.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  for (const auto& v : vars) {
    if (v.input) {
      builder.add_input(v.name, by_size[v.size], {});
      continue;
    }
    const auto arity = std::min<std::uint32_t>(uniform(rng, o.min_arity, o.max_arity), vars.size());
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<std::string> args;
    std::vector<std::uint32_t> sizes;
    bool binary = v.size == 2;
    for (std::uint32_t i = 0; i < arity; ++i) {
      args.push_back(vars[order[i]].name);
      sizes.push_back(vars[order[i]].size);
      binary = binary && vars[order[i]].size == 2;
    }
    EquationSpec eq;
    if (binary && chance(rng, o.gate_chance)) {
      eq = random_gate(rng, std::move(args));
    } else {
      eq.kind = "table";
      for (auto& a : args) eq.args.push_back(ArgRef{std::move(a), {}});
      eq.rows = random_rows(rng, sizes, v.size);
    }
    builder.add_node(v.name, by_size[v.size], std::move(eq), {});
  }
  auto net = builder.build(diags);
  if (!net || diags.has_errors())
    throw std::logic_error("random_network built an invalid network:\n" + diags.to_string());
  return std::move(*net);
}

}  // namespace

Network random_network(std::mt19937_64& rng, const RandomNetworkOptions& options) {
  for (;;) {
    Network net = build_once(rng, options);
    if (!options.require_feedback || has_feedback(net)) return net;
  }
}

bool has_feedback(const Network& net) {
  // Depth-first search over node -> fanout node edges; a grey successor closes a cycle.
  enum : std::uint8_t { kWhite, kGrey, kBlack };
  std::vector<std::uint8_t> color(net.var_count(), kWhite);
  std::vector<std::pair<VarId, std::size_t>> stack;
  for (VarId root : net.nodes()) {
    if (color[root.index()] != kWhite) continue;
    stack.push_back({root, 0});
    color[root.index()] = kGrey;
    while (!stack.empty()) {
      auto& [v, next] = stack.back();
      auto out = net.fanout(v);
      if (next == out.size()) {
        color[v.index()] = kBlack;
        stack.pop_back();
        continue;
      }
      VarId w = out[next++];
      if (color[w.index()] == kGrey) return true;
      if (color[w.index()] == kWhite) {
        color[w.index()] = kGrey;
        stack.push_back({w, 0});
      }
    }
  }
  return false;
}

State random_state(const Network& net, std::mt19937_64& rng) {
  State s(net.var_count());
  for (std::size_t v = 0; v < s.size(); ++v)
    s[v] = std::uniform_int_distribution<Value>(0, net.domain(VarId(v)).size() - 1)(rng);
  return s;
}

std::uint64_t node_state_count(const Network& net) {
  std::uint64_t n = 1;
  for (VarId v : net.nodes()) n *= net.domain(v).size();
  return n;
}

std::set<State> brute_force_solutions(const Network& net, std::span<const Value> inputs) {
  State s(inputs.begin(), inputs.end());
  for (VarId v : net.nodes()) s[v.index()] = 0;
  std::set<State> found;
  const auto nodes = net.nodes();
  std::vector<Value> args;  // reused: no allocation per state
  for (;;) {
    if (every_equation_holds(net, s, args)) found.insert(s);
    // Next node state in mixed radix, the first node least significant.
    std::size_t i = 0;
    for (; i < nodes.size(); ++i) {
      Value& d = s[nodes[i].index()];
      if (++d < net.domain(nodes[i]).size()) break;
      d = 0;
    }
    if (i == nodes.size()) return found;
  }
}

bool satisfies_every_equation(const Network& net, std::span<const Value> state) {
  std::vector<Value> args;
  return every_equation_holds(net, state, args);
}

std::string to_native_text(const Network& net) {
  std::string out;
  for (std::size_t d = 1; d < net.domain_count(); ++d)
    out += fmt::format("domain {} = {}\n", net.domain_at(DomainId(d)).name(),
                       net.domain_at(DomainId(d)).size());
  for (VarId v : net.inputs())
    out += fmt::format("input {} : {}\n", net.name(v), net.domain(v).name());
  for (VarId v : net.nodes()) {
    std::vector<std::string> names;
    for (VarId a : net.args(v)) names.emplace_back(net.name(a));
    out += fmt::format("node {} : {} = {}({})", net.name(v), net.domain(v).name(),
                       net.block_kind(v), fmt::join(names, ", "));
    if (net.block_kind(v) != "table") {
      out += "\n";
      continue;
    }
    // Spell the table out by evaluating the block on every combination.
    out += " {\n";
    auto args = net.args(v);
    std::vector<Value> digit(args.size(), 0);
    for (;;) {
      out += " ";
      for (std::size_t i = 0; i < args.size(); ++i)
        out += fmt::format(" {}", net.format(args[i], digit[i]));
      out += fmt::format(" : {}\n", net.format(v, net.block(v).eval(digit)));
      std::size_t i = args.size();
      while (i-- > 0) {
        if (++digit[i] < net.domain(args[i]).size()) break;
        digit[i] = 0;
      }
      if (i == static_cast<std::size_t>(-1)) break;
    }
    out += "}\n";
  }
  return out;
}

}  // namespace mvl::test
