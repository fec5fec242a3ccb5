// NetworkBuilder::build: the checks every reader relies on, in this order:
//   1. names are unique (E003);
//   2. every argument and output names a variable (E004, E014);
//   3. every block kind exists (E005) and takes that many arguments (E006);
//   4. the block's factory accepts the argument and output domains and parameters (E007..E009);
//   5. the CSR arrays of arguments and fanouts are laid out by VarId.
// All problems are collected; the network is built only when there is none.
#include "engine/network_builder.hpp"

#include "engine/resolve_block.hpp"

#include <algorithm>
#include <unordered_map>

#include <fmt/format.h>

namespace mvl {

// The equation kind of a node with several drivers; no block of the library has a '$'.
static constexpr const char* kResolveKind = "$resolve";

NetworkBuilder::NetworkBuilder(const BlockLibrary& library, const DomainLibrary& domains)
    : library_(library), domain_library_(domains) {
  domains_.push_back(make_numbered_domain("bit", 2));
  domain_locs_.push_back({});
}

DomainId NetworkBuilder::add_domain(std::shared_ptr<const Domain> domain, const SourceLoc& loc,
                                    Diagnostics& diags) {
  // Only declared domains clash; a declaration shadows a built-in domain of the same name.
  if (auto existing = find_declared_domain(domain->name())) {
    diags.error(codes::kDuplicate, loc, fmt::format("domain '{}' is defined twice", domain->name()),
                {domain_locs_[existing->index()].line == 0
                     ? std::string("'bit' is predefined as {0, 1}")
                     : "first defined at " + domain_locs_[existing->index()].to_string()});
    return *existing;
  }
  domains_.push_back(std::move(domain));
  domain_locs_.push_back(loc);
  return DomainId(static_cast<std::uint32_t>(domains_.size() - 1));
}

std::optional<DomainId> NetworkBuilder::find_declared_domain(std::string_view name) const {
  for (std::size_t i = 0; i < domains_.size(); ++i)
    if (domains_[i]->name() == name) return DomainId(static_cast<std::uint32_t>(i));
  return std::nullopt;
}

std::optional<DomainId> NetworkBuilder::find_domain(std::string_view name) {
  if (auto declared = find_declared_domain(name)) return declared;
  auto builtin = domain_library_.find(name);
  if (!builtin) return std::nullopt;
  domains_.push_back(std::move(builtin));
  domain_locs_.push_back({});
  return DomainId(static_cast<std::uint32_t>(domains_.size() - 1));
}

void NetworkBuilder::add_input(std::string name, DomainId domain, SourceLoc loc) {
  vars_.push_back(PendingVar{std::move(name), domain, std::move(loc), VarKind::input, {}, {}});
}

void NetworkBuilder::add_node(std::string name, DomainId domain, EquationSpec equation,
                              SourceLoc loc) {
  vars_.push_back(
      PendingVar{std::move(name), domain, std::move(loc), VarKind::node, std::move(equation), {}});
}

void NetworkBuilder::add_register(std::string name, DomainId domain, EquationSpec next,
                                  std::optional<BlockParam> init, SourceLoc loc) {
  vars_.push_back(PendingVar{std::move(name), domain, std::move(loc), VarKind::state,
                             std::move(next), std::move(init)});
}

void NetworkBuilder::add_output(std::string name, SourceLoc loc) {
  outputs_.push_back(ArgRef{std::move(name), std::move(loc)});
}

Value NetworkBuilder::initial_value(const PendingVar& v, Diagnostics& diags) const {
  const Domain& d = *domains_[v.domain.index()];
  if (!v.init) return d.unknown().value_or(0);
  if (auto code = d.parse(v.init->text)) return *code;
  diags.error(codes::kValueOutsideDomain, v.init->loc.line ? v.init->loc : v.loc,
              fmt::format("initial value '{}' of register '{}' is not a value of domain '{}'",
                          v.init->text, v.name, d.name()));
  return 0;
}

void NetworkBuilder::split_drivers() {
  std::unordered_map<std::string, std::vector<std::size_t>> defs;
  for (std::size_t i = 0; i < vars_.size(); ++i)
    if (vars_[i].kind == VarKind::node) defs[vars_[i].name].push_back(i);
  // In order of first definition, so that the result does not depend on the hash map.
  std::vector<const std::vector<std::size_t>*> several;
  for (const auto& [name, list] : defs)
    if (list.size() > 1) several.push_back(&list);
  std::sort(several.begin(), several.end(),
            [](auto* a, auto* b) { return a->front() < b->front(); });
  for (const auto* list : several) {
    const PendingVar& first = vars_[list->front()];
    const Domain& d = *domains_[first.domain.index()];
    bool ok = d.resolution() != nullptr;
    for (std::size_t i : *list)
      if (vars_[i].domain.index() != first.domain.index()) ok = false;
    if (!ok) continue;  // step 1 of build() reports the duplicates
    PendingVar node{first.name, first.domain, first.loc, VarKind::node, {}, {}};
    node.equation.kind = kResolveKind;
    node.equation.loc = first.loc;
    for (std::size_t k = 0; k < list->size(); ++k) {
      PendingVar& driver = vars_[(*list)[k]];
      driver.name += "#" + std::to_string(k + 1);
      node.equation.args.push_back(ArgRef{driver.name, driver.loc});
    }
    vars_.push_back(std::move(node));
  }
}

std::optional<Network> NetworkBuilder::build(Diagnostics& diags) {
  const std::size_t errors_before = diags.error_count();
  // 0. A node defined several times in a domain with a resolution has several drivers.
  split_drivers();
  Network net;
  const std::size_t n = vars_.size();

  // 1. Unique names; ids in order of declaration.
  for (std::size_t i = 0; i < n; ++i) {
    const auto& v = vars_[i];
    auto [it, fresh] = net.by_name_.emplace(v.name, VarId(static_cast<std::uint32_t>(i)));
    if (fresh) continue;
    std::vector<std::string> notes{"first defined at " + vars_[it->second.index()].loc.to_string()};
    const PendingVar& other = vars_[it->second.index()];
    if (v.kind == VarKind::node && other.kind == VarKind::node) {
      const Domain& d = *domains_[v.domain.index()];
      notes.push_back(v.domain.index() != other.domain.index()
                          ? "the drivers of one node must have the same domain"
                          : "domain '" + d.name() +
                                "' has no resolution, so a node in it has one driver (nodes "
                                "with several drivers need a domain such as verilog4 or "
                                "std_logic)");
    }
    diags.error(codes::kDuplicate, v.loc, fmt::format("'{}' is defined twice", v.name),
                std::move(notes));
  }

  net.domains_ = domains_;
  net.names_.reserve(n);
  net.blocks_.resize(n);
  net.block_kinds_.resize(n);
  net.arg_begin_.assign(1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& v = vars_[i];
    VarId id(static_cast<std::uint32_t>(i));
    net.names_.push_back(v.name);
    net.locs_.push_back(v.loc);
    net.var_domain_.push_back(v.domain);
    net.kinds_.push_back(v.kind);
    net.initial_.push_back(0);
    net.initial_given_.push_back(v.init ? 1 : 0);
    (v.kind == VarKind::input  ? net.inputs_
     : v.kind == VarKind::node ? net.nodes_
                               : net.registers_)
        .push_back(id);
    if (v.kind == VarKind::state) net.initial_.back() = initial_value(v, diags);
    if (v.kind != VarKind::input) {
      // 2. Arguments name variables.
      const auto& eq = v.equation;
      BlockSpec spec;
      spec.kind = eq.kind;
      spec.params = eq.params;
      spec.rows = eq.rows;
      spec.out_domain = domains_[v.domain.index()].get();
      spec.node = v.name;
      spec.loc = eq.loc;
      bool args_ok = true;
      for (const auto& a : eq.args) {
        auto it = net.by_name_.find(a.name);
        if (it == net.by_name_.end()) {
          diags.error(codes::kUndefined, a.loc,
                      fmt::format("'{}' is used by '{}' but never defined", a.name, v.name));
          args_ok = false;
          continue;
        }
        net.arg_ids_.push_back(it->second);
        spec.arg_domains.push_back(domains_[vars_[it->second.index()].domain.index()].get());
      }
      net.max_arity_ = std::max(net.max_arity_, eq.args.size());
      // 3. The block kind exists and takes this many arguments.
      const BlockKind* kind = library_.find(eq.kind);
      if (eq.kind == kResolveKind) {
        if (args_ok) net.blocks_[i] = make_resolve_block(*domains_[v.domain.index()]);
        net.block_kinds_[i] = "resolve";
      } else if (kind == nullptr) {
        diags.error(codes::kUnknownBlock, eq.loc,
                    fmt::format("unknown block '{}' in the equation of '{}'", eq.kind, v.name));
      } else if (eq.args.size() < kind->min_arity || eq.args.size() > kind->max_arity) {
        std::string expected = kind->min_arity == kind->max_arity ? std::to_string(kind->min_arity)
                               : kind->max_arity == std::numeric_limits<std::size_t>::max()
                                   ? fmt::format("at least {}", kind->min_arity)
                                   : fmt::format("{} to {}", kind->min_arity, kind->max_arity);
        const bool one = expected == "1" || expected == "at least 1";
        diags.error(codes::kArity, eq.loc,
                    fmt::format("'{}' takes {} argument{}, '{}' gives it {}", kind->name, expected,
                                one ? "" : "s", v.name, eq.args.size()));
      } else if (args_ok) {
        // 4. The factory checks domains and parameters.
        net.blocks_[i] = kind->make(spec, diags);
        net.block_kinds_[i] = kind->name;
        // Memory changes only at the tact boundary, so it belongs to a register (block.hpp).
        if (net.blocks_[i] && net.blocks_[i]->memory_words() > 0 && v.kind != VarKind::state)
          diags.error(codes::kUnsupported, eq.loc,
                      fmt::format("'{}' keeps memory, so it is the next-state equation of a "
                                  "register: write 'register {} = {}...'",
                                  kind->name, v.name, kind->name));
      }
    }
    net.arg_begin_.push_back(static_cast<std::uint32_t>(net.arg_ids_.size()));
  }

  for (const auto& o : outputs_) {
    auto it = net.by_name_.find(o.name);
    if (it == net.by_name_.end())
      diags.error(codes::kUnknownOutput, o.loc,
                  fmt::format("output '{}' names no input or node", o.name));
    else if (std::find(net.outputs_.begin(), net.outputs_.end(), it->second) == net.outputs_.end())
      net.outputs_.push_back(it->second);
  }

  if (diags.error_count() != errors_before) return std::nullopt;

  net.may_fail_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (net.blocks_[i] && net.blocks_[i]->may_fail()) net.may_fail_[i] = 1;

  // 5. Fanouts: for every variable the nodes that read it, each once, by increasing id.
  std::vector<std::vector<VarId>> fanout(n);
  for (VarId node : net.nodes_)  // registers are evaluated at the tact boundary, not scheduled
    for (VarId a : net.args(node))
      if (fanout[a.index()].empty() || fanout[a.index()].back() != node)
        fanout[a.index()].push_back(node);
  net.fanout_begin_.assign(1, 0);
  for (auto& f : fanout) {
    std::sort(f.begin(), f.end());
    f.erase(std::unique(f.begin(), f.end()), f.end());
    net.fanout_ids_.insert(net.fanout_ids_.end(), f.begin(), f.end());
    net.fanout_begin_.push_back(static_cast<std::uint32_t>(net.fanout_ids_.size()));
  }
  return net;
}

}  // namespace mvl
