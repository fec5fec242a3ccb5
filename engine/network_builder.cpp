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
#include <array>
#include <unordered_map>

#include <fmt/format.h>

namespace mvl {

// The equation kind of a node with several drivers; no block of the library has a '$'.
static constexpr const char* kResolveKind = "$resolve";

namespace {

// The blocks the builder shares (Block::shareable) by kind, output and argument domains and
// parameters, which find() writes into a key that add() then files the block under.
class SharedBlocks {
 public:
  const Block* find(const BlockKind* kind, const Domain* out,
                    const std::vector<const Domain*>& args, const std::vector<BlockParam>* params) {
    key_.assign(reinterpret_cast<const char*>(&kind), sizeof kind);
    key_.append(reinterpret_cast<const char*>(&out), sizeof out);
    key_.append(reinterpret_cast<const char*>(args.data()), args.size() * sizeof(const Domain*));
    if (params)
      for (const auto& p : *params) key_.append(p.text).push_back('\0');
    auto it = blocks_.find(key_);
    return it == blocks_.end() ? nullptr : it->second;
  }
  // The block of the last find(), which found none.
  void add(const Block* block) { blocks_.emplace(key_, block); }

 private:
  std::unordered_map<std::string, const Block*> blocks_;
  std::string key_;
};

// For every variable the nodes that read it, each once, by increasing id (registers are
// evaluated at the tact boundary, not scheduled). Nodes are visited by increasing id, so a node
// reading v twice does so in a row: counted, then laid out in place.
void lay_out_fanouts(std::span<const VarId> nodes, const std::vector<std::uint32_t>& arg_begin,
                     const std::vector<VarId>& arg_ids, std::vector<std::uint32_t>& begin,
                     std::vector<VarId>& ids) {
  const std::size_t n = arg_begin.size() - 1;
  auto args = [&](VarId node) {
    return std::span<const VarId>(arg_ids.data() + arg_begin[node.index()],
                                  arg_ids.data() + arg_begin[node.index() + 1]);
  };
  begin.assign(n + 1, 0);
  std::vector<std::uint32_t> last(n, UINT32_MAX);
  for (VarId node : nodes)
    for (VarId a : args(node))
      if (last[a.index()] != node.index()) {
        last[a.index()] = node.index();
        ++begin[a.index() + 1];
      }
  for (std::size_t i = 0; i < n; ++i) begin[i + 1] += begin[i];
  ids.resize(begin[n]);
  std::vector<std::uint32_t> end(begin.begin(), begin.end() - 1);
  for (VarId node : nodes)
    for (VarId a : args(node)) {
      std::uint32_t& e = end[a.index()];
      if (e == begin[a.index()] || ids[e - 1] != node) ids[e++] = node;
    }
}

}  // namespace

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

std::uint32_t NetworkBuilder::file_id(const std::string& file) {
  // Readers name one file, or a few in turn: the last one is nearly always it.
  if (!files_.empty() && files_.back() == file)
    return static_cast<std::uint32_t>(files_.size() - 1);
  auto it = std::find(files_.begin(), files_.end(), file);
  if (it != files_.end()) return static_cast<std::uint32_t>(it - files_.begin());
  files_.push_back(file);
  return static_cast<std::uint32_t>(files_.size() - 1);
}

NetworkBuilder::Where NetworkBuilder::var_at(std::size_t var) const {
  auto run = std::upper_bound(file_runs_.begin(), file_runs_.end(), var,
                              [](std::size_t i, const Network::FileRun& r) { return i < r.first; });
  return Where{std::prev(run)->file, locs_[var].line, locs_[var].column};
}

std::uint32_t NetworkBuilder::kind_id(std::string_view kind) {
  for (std::size_t i = kind_names_.size(); i-- > 0;)
    if (kind_names_[i] == kind) return static_cast<std::uint32_t>(i);
  kind_names_.emplace_back(kind);
  return static_cast<std::uint32_t>(kind_names_.size() - 1);
}

void NetworkBuilder::push_var(std::string name, DomainId domain, VarKind kind, const Where& at) {
  if (file_runs_.empty() || file_runs_.back().file != at.file)
    file_runs_.push_back({static_cast<std::uint32_t>(names_.size()), at.file});
  names_.push_back(std::move(name));
  locs_.push_back({at.line, at.column});
  domain_.push_back(domain);
  kinds_.push_back(kind);
}

void NetworkBuilder::push_arg(std::string_view name, const Where& at) {
  args_.push_back(PendingArg{static_cast<std::uint32_t>(arg_chars_.size()),
                             static_cast<std::uint32_t>(name.size()), at});
  arg_chars_.append(name);
}

void NetworkBuilder::add_var(std::string name, DomainId domain, VarKind kind, EquationSpec equation,
                             std::optional<BlockParam> init, const SourceLoc& loc) {
  push_var(std::move(name), domain, kind, where(loc));
  PendingEquation eq;
  if (kind != VarKind::input) {
    eq.kind = kind_id(equation.kind);
    eq.at = where(equation.loc);
    eq.arg_begin = static_cast<std::uint32_t>(args_.size());
    for (const auto& a : equation.args) push_arg(a.name, where(a.loc));
    eq.arg_end = static_cast<std::uint32_t>(args_.size());
  }
  if (!equation.params.empty() || !equation.rows.empty() || init) {
    eq.extra = static_cast<std::uint32_t>(extras_.size());
    extras_.push_back(
        PendingExtra{std::move(equation.params), std::move(equation.rows), std::move(init)});
  }
  equations_.push_back(eq);
}

void NetworkBuilder::add_input(std::string name, DomainId domain, SourceLoc loc) {
  add_var(std::move(name), domain, VarKind::input, {}, {}, loc);
}

void NetworkBuilder::add_node(std::string name, DomainId domain, EquationSpec equation,
                              SourceLoc loc) {
  add_var(std::move(name), domain, VarKind::node, std::move(equation), {}, loc);
}

void NetworkBuilder::add_register(std::string name, DomainId domain, EquationSpec next,
                                  std::optional<BlockParam> init, SourceLoc loc) {
  add_var(std::move(name), domain, VarKind::state, std::move(next), std::move(init), loc);
}

void NetworkBuilder::add_gate(std::string_view name, DomainId domain, std::string_view kind,
                              std::span<const GateArg> args, const std::string& file, GatePos at,
                              GatePos kind_at, std::optional<BlockParam> init) {
  const std::uint32_t f = file_id(file);
  push_var(std::string(name), domain, init ? VarKind::state : VarKind::node,
           Where{f, at.line, at.column});
  PendingEquation eq;
  eq.kind = kind_id(kind);
  eq.at = Where{f, kind_at.line, kind_at.column};
  eq.arg_begin = static_cast<std::uint32_t>(args_.size());
  for (const GateArg& a : args) push_arg(a.name, Where{f, a.at.line, a.at.column});
  eq.arg_end = static_cast<std::uint32_t>(args_.size());
  if (init) {
    eq.extra = static_cast<std::uint32_t>(extras_.size());
    extras_.push_back(PendingExtra{{}, {}, std::move(init)});
  }
  equations_.push_back(eq);
}

void NetworkBuilder::add_output(std::string name, SourceLoc loc) {
  outputs_.push_back(PendingOutput{std::move(name), where(loc)});
}

void NetworkBuilder::reserve(std::size_t vars, std::size_t args, std::size_t arg_chars) {
  arg_chars_.reserve(arg_chars);
  names_.reserve(vars);
  locs_.reserve(vars);
  domain_.reserve(vars);
  kinds_.reserve(vars);
  equations_.reserve(vars);
  args_.reserve(args);
}

Value NetworkBuilder::initial_value(std::size_t var, Diagnostics& diags) const {
  const Domain& d = *domains_[domain_[var].index()];
  const std::uint32_t extra = equations_[var].extra;
  const auto* init = extra == kNoExtra ? nullptr : &extras_[extra].init;
  if (!init || !*init) return d.unknown().value_or(0);
  if (auto code = d.parse((*init)->text)) return *code;
  diags.error(codes::kValueOutsideDomain,
              (*init)->loc.line ? (*init)->loc : source_loc(var_at(var)),
              fmt::format("initial value '{}' of register '{}' is not a value of domain '{}'",
                          (*init)->text, names_[var], d.name()));
  return 0;
}

void NetworkBuilder::split_drivers() {
  std::unordered_map<std::string, std::vector<std::size_t>> defs;
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (kinds_[i] == VarKind::node) defs[names_[i]].push_back(i);
  // In order of first definition, so that the result does not depend on the hash map.
  std::vector<const std::vector<std::size_t>*> several;
  for (const auto& [name, list] : defs)
    if (list.size() > 1) several.push_back(&list);
  std::sort(several.begin(), several.end(),
            [](auto* a, auto* b) { return a->front() < b->front(); });
  const std::uint32_t resolve = kind_id(kResolveKind);
  for (const auto* list : several) {
    const std::size_t first = list->front();
    const Domain& d = *domains_[domain_[first].index()];
    bool ok = d.resolution() != nullptr;
    for (std::size_t i : *list)
      if (domain_[i] != domain_[first]) ok = false;
    if (!ok) continue;  // step 1 of build() reports the duplicates
    PendingEquation eq;
    eq.kind = resolve;
    eq.at = var_at(first);
    eq.arg_begin = static_cast<std::uint32_t>(args_.size());
    const std::string name = names_[first];
    for (std::size_t k = 0; k < list->size(); ++k) {
      const std::size_t driver = (*list)[k];
      names_[driver] += "#" + std::to_string(k + 1);
      push_arg(names_[driver], var_at(driver));
    }
    eq.arg_end = static_cast<std::uint32_t>(args_.size());
    push_var(name, domain_[first], VarKind::node, var_at(first));
    equations_.push_back(eq);
  }
}

bool NetworkBuilder::index_names(NameIndex& index, Diagnostics* report, bool& node_twice) const {
  auto name_of = [this](std::uint32_t i) -> std::string_view { return names_[i]; };
  index.reset(names_.size());
  node_twice = false;
  bool unique = true;
  for (std::size_t i = 0; i < names_.size(); ++i) {
    const std::uint32_t other = index.insert(static_cast<std::uint32_t>(i), names_[i], name_of);
    if (other == NameIndex::kNone) continue;
    unique = false;
    const bool nodes = kinds_[i] == VarKind::node && kinds_[other] == VarKind::node;
    node_twice = node_twice || nodes;
    if (!report) continue;
    std::vector<std::string> notes{"first defined at " + source_loc(var_at(other)).to_string()};
    if (nodes) {
      const Domain& d = *domains_[domain_[i].index()];
      notes.push_back(domain_[i] != domain_[other]
                          ? "the drivers of one node must have the same domain"
                          : "domain '" + d.name() +
                                "' has no resolution, so a node in it has one driver (nodes "
                                "with several drivers need a domain such as verilog4 or "
                                "std_logic)");
    }
    report->error(codes::kDuplicate, source_loc(var_at(i)),
                  fmt::format("'{}' is defined twice", names_[i]), std::move(notes));
  }
  return unique;
}

std::vector<std::uint32_t> NetworkBuilder::resolve_args(const NameIndex& index) const {
  // A name's slot and the name in it are two cache misses in a big network: they are fetched
  // kAhead and kAhead / 2 arguments before the comparison.
  constexpr std::size_t kAhead = 16, kRing = 32;
  std::array<std::size_t, kRing> hashes{};
  auto name_of = [this](std::uint32_t i) -> std::string_view { return names_[i]; };
  const std::size_t m = args_.size();
  std::vector<std::uint32_t> resolved(m, NameIndex::kNone);
  for (std::size_t i = 0; i < m + kAhead; ++i) {
    if (i < m) {
      hashes[i % kRing] = NameIndex::hash(arg_name(args_[i]));
      index.prefetch(hashes[i % kRing]);
    }
    if (i >= kAhead / 2 && i - kAhead / 2 < m) {
      const std::uint32_t id = index.first(hashes[(i - kAhead / 2) % kRing]);
      if (id != NameIndex::kNone) __builtin_prefetch(&names_[id]);
    }
    if (i >= kAhead) {
      const std::size_t j = i - kAhead;
      resolved[j] =
          index.find(arg_name(args_[j]), hashes[j % kRing], name_of).value_or(NameIndex::kNone);
    }
  }
  return resolved;
}

std::optional<Network> NetworkBuilder::build(Diagnostics& diags) {
  const std::size_t errors_before = diags.error_count();
  Network net;
  // 0. A node defined several times in a domain with a resolution has several drivers.
  // 1. Unique names; ids in order of declaration. Duplicates are rare: the names are indexed
  //    again, reporting, only when there is one.
  bool node_twice = false;
  bool unique = index_names(net.by_name_, nullptr, node_twice);
  if (node_twice) {
    split_drivers();
    unique = index_names(net.by_name_, nullptr, node_twice);
  }
  if (!unique) index_names(net.by_name_, &diags, node_twice);

  const std::size_t n = names_.size();
  auto lookup = [&](std::string_view name) -> std::optional<std::uint32_t> {
    return net.by_name_.find(name,
                             [this](std::uint32_t i) -> std::string_view { return names_[i]; });
  };
  // Per kind as written: the library's kind, and its id among the network's kind names.
  const std::uint32_t resolve = kind_id(kResolveKind);
  std::vector<const BlockKind*> library_kind(kind_names_.size());
  for (std::size_t k = 0; k < kind_names_.size(); ++k)
    library_kind[k] = library_.find(kind_names_[k]);
  std::vector<std::uint16_t> net_kind(kind_names_.size(), 0);
  net.block_kind_names_.emplace_back();
  auto net_kind_id = [&](std::uint32_t k, const std::string& name) {
    if (net_kind[k] == 0) {
      auto it = std::find(net.block_kind_names_.begin(), net.block_kind_names_.end(), name);
      net_kind[k] = static_cast<std::uint16_t>(it - net.block_kind_names_.begin());
      if (it == net.block_kind_names_.end()) net.block_kind_names_.push_back(name);
    }
    return net_kind[k];
  };
  std::vector<std::uint32_t> resolved = resolve_args(net.by_name_);
  SharedBlocks shared;
  std::vector<const Domain*> arg_domains;

  net.domains_ = domains_;
  net.files_ = files_;
  net.blocks_.assign(n, nullptr);
  net.block_kinds_.assign(n, 0);
  net.arg_begin_.reserve(n + 1);
  net.arg_begin_.push_back(0);
  net.arg_ids_.reserve(args_.size());
  for (std::size_t i = 0; i < n; ++i) {
    const PendingEquation& eq = equations_[i];
    const VarKind var_kind = kinds_[i];
    const std::string& name = names_[i];
    VarId id(static_cast<std::uint32_t>(i));
    (var_kind == VarKind::input  ? net.inputs_
     : var_kind == VarKind::node ? net.nodes_
                                 : net.registers_)
        .push_back(id);
    if (var_kind == VarKind::state) {
      net.initial_.push_back(initial_value(i, diags));
      net.initial_given_.push_back(eq.extra != kNoExtra && extras_[eq.extra].init ? 1 : 0);
    }
    if (var_kind != VarKind::input) {
      // 2. Arguments name variables.
      const Domain* out_domain = domains_[domain_[i].index()].get();
      arg_domains.clear();
      bool args_ok = true;
      for (std::uint32_t k = eq.arg_begin; k < eq.arg_end; ++k) {
        const PendingArg& a = args_[k];
        const std::optional<std::uint32_t> arg =
            resolved[k] == NameIndex::kNone ? std::nullopt : std::optional(resolved[k]);
        if (!arg) {
          diags.error(codes::kUndefined, source_loc(a.at),
                      fmt::format("'{}' is used by '{}' but never defined", arg_name(a), name));
          args_ok = false;
          continue;
        }
        net.arg_ids_.push_back(VarId(*arg));
        arg_domains.push_back(domains_[domain_[*arg].index()].get());
      }
      const std::size_t arity = eq.arg_end - eq.arg_begin;
      net.max_arity_ = std::max(net.max_arity_, arity);
      // 3. The block kind exists and takes this many arguments.
      const BlockKind* kind = library_kind[eq.kind];
      const std::string& written = kind_names_[eq.kind];
      if (eq.kind == resolve) {
        if (args_ok) {
          net.own_blocks_.push_back(make_resolve_block(*out_domain));
          net.blocks_[i] = net.own_blocks_.back().get();
        }
        net.block_kinds_[i] = net_kind_id(eq.kind, "resolve");
      } else if (kind == nullptr) {
        diags.error(codes::kUnknownBlock, source_loc(eq.at),
                    fmt::format("unknown block '{}' in the equation of '{}'", written, name));
      } else if (arity < kind->min_arity || arity > kind->max_arity) {
        std::string expected = kind->min_arity == kind->max_arity ? std::to_string(kind->min_arity)
                               : kind->max_arity == std::numeric_limits<std::size_t>::max()
                                   ? fmt::format("at least {}", kind->min_arity)
                                   : fmt::format("{} to {}", kind->min_arity, kind->max_arity);
        const bool one = expected == "1" || expected == "at least 1";
        diags.error(codes::kArity, source_loc(eq.at),
                    fmt::format("'{}' takes {} argument{}, '{}' gives it {}", kind->name, expected,
                                one ? "" : "s", name, arity));
      } else if (args_ok) {
        // 4. The factory checks domains and parameters, once per shared block.
        const PendingExtra* extra = eq.extra == kNoExtra ? nullptr : &extras_[eq.extra];
        const bool may_share = extra == nullptr || extra->rows.empty();
        const Block* found =
            may_share ? shared.find(kind, out_domain, arg_domains, extra ? &extra->params : nullptr)
                      : nullptr;
        if (found) {
          net.blocks_[i] = found;
        } else {
          BlockSpec spec;
          spec.kind = written;
          if (extra) {
            spec.params = extra->params;
            spec.rows = extra->rows;
          }
          spec.arg_domains = arg_domains;
          spec.out_domain = out_domain;
          spec.node = name;
          spec.loc = source_loc(eq.at);
          const std::size_t errors = diags.error_count();
          if (auto block = kind->make(spec, diags)) {
            net.blocks_[i] = block.get();
            if (may_share && block->shareable() && diags.error_count() == errors)
              shared.add(block.get());
            net.own_blocks_.push_back(std::move(block));
          }
        }
        net.block_kinds_[i] = net_kind_id(eq.kind, kind->name);
        // Memory changes only at the tact boundary, so it belongs to a register (block.hpp).
        if (net.blocks_[i] && net.blocks_[i]->memory_words() > 0 && var_kind != VarKind::state)
          diags.error(codes::kUnsupported, source_loc(eq.at),
                      fmt::format("'{}' keeps memory, so it is the next-state equation of a "
                                  "register: write 'register {} = {}...'",
                                  kind->name, name, kind->name));
      }
    }
    net.arg_begin_.push_back(static_cast<std::uint32_t>(net.arg_ids_.size()));
  }

  std::vector<std::uint8_t> is_output(n, 0);
  for (const auto& o : outputs_) {
    auto id = lookup(o.name);
    if (!id) {
      diags.error(codes::kUnknownOutput, source_loc(o.at),
                  fmt::format("output '{}' names no input or node", o.name));
    } else if (!is_output[*id]) {
      is_output[*id] = 1;
      net.outputs_.push_back(VarId(*id));
    }
  }

  // The equations are in the network now: their memory goes back before the fanouts take some.
  std::vector<std::uint32_t>().swap(resolved);
  std::vector<PendingArg>().swap(args_);
  std::string().swap(arg_chars_);
  std::vector<PendingEquation>().swap(equations_);
  if (diags.error_count() != errors_before) return std::nullopt;

  // The per-variable arrays; the name index reads net.names_ from now on.
  net.names_ = std::move(names_);
  net.locs_ = std::move(locs_);
  net.file_runs_ = std::move(file_runs_);
  net.var_domain_ = std::move(domain_);
  net.kinds_ = std::move(kinds_);
  net.may_fail_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (net.blocks_[i] && net.blocks_[i]->may_fail()) net.may_fail_[i] = 1;

  // 5. Fanouts.
  lay_out_fanouts(net.nodes_, net.arg_begin_, net.arg_ids_, net.fanout_begin_, net.fanout_ids_);
  return net;
}

}  // namespace mvl
