// NetworkBuilder::build: the checks every reader relies on, in this order:
//   1. names are unique (E003; indexed as the variables were added, again only after a duplicate);
//   2. every argument and output names a variable (E004, E014; most arguments were resolved a
//      few arguments after they were added, the others are resolved here);
//   3. every block kind exists (E005) and takes that many arguments (E006);
//   4. the block's factory accepts the argument and output domains and parameters (E007..E009);
//   5. the CSR arrays of arguments and fanouts are laid out by VarId.
// All problems are collected; the network is built only when there is none.
#include "engine/network_builder.hpp"

#include "engine/huge_pages.hpp"
#include "engine/resolve_block.hpp"

#include <algorithm>
#include <cstdint>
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
  // The block's id in the network (Network::own_blocks_), nullopt for none.
  std::optional<std::uint32_t> find(const BlockKind* kind, const Domain* out,
                                    const std::vector<const Domain*>& args,
                                    const std::vector<BlockParam>* params) {
    // The pointers' own bytes are the key (NOLINTs: sizeof of a pointer is meant).
    key_.assign(reinterpret_cast<const char*>(&kind),
                sizeof kind);  // NOLINT(bugprone-sizeof-expression)
    key_.append(reinterpret_cast<const char*>(&out),
                sizeof out);  // NOLINT(bugprone-sizeof-expression)
    key_.append(reinterpret_cast<const char*>(args.data()),
                args.size() * sizeof(const Domain*));  // NOLINT(bugprone-sizeof-expression)
    if (params)
      for (const auto& p : *params) key_.append(p.text).push_back('\0');
    auto it = blocks_.find(key_);
    if (it == blocks_.end()) return std::nullopt;
    return it->second;
  }
  // The block of the last find(), which found none.
  void add(std::uint32_t block) { blocks_.emplace(key_, block); }

 private:
  std::unordered_map<std::string, std::uint32_t> blocks_;
  std::string key_;
};

// For every variable the nodes that read it, each once, by increasing id (registers are
// evaluated at the tact boundary, not scheduled), with no temporary array: a freed one would stay
// resident. Every read is counted and laid out, begin[v] serving as v's cursor and shifted back
// afterwards; nodes are visited by increasing id, so a node reading v twice is listed twice in a
// row, and one pass drops the repeats.
void lay_out_fanouts(std::span<const VarId> nodes, const std::vector<std::uint32_t>& arg_begin,
                     const std::vector<VarId>& arg_ids, std::vector<std::uint32_t>& begin,
                     std::vector<VarId>& ids) {
  const std::size_t n = arg_begin.size() - 1;
  auto args = [&](VarId node) {
    return std::span<const VarId>(arg_ids.data() + arg_begin[node.index()],
                                  arg_ids.data() + arg_begin[node.index() + 1]);
  };
  reserve_huge(begin, n + 1);
  begin.assign(n + 1, 0);
  for (VarId node : nodes)
    for (VarId a : args(node)) ++begin[a.index() + 1];
  for (std::size_t i = 0; i < n; ++i) begin[i + 1] += begin[i];
  reserve_huge(ids, begin[n]);
  ids.resize(begin[n]);
  for (VarId node : nodes)
    for (VarId a : args(node)) ids[begin[a.index()]++] = node;
  for (std::size_t i = n; i > 0; --i) begin[i] = begin[i - 1];
  begin[0] = 0;
  std::uint32_t kept = 0;
  for (std::size_t v = 0; v < n; ++v) {
    const std::uint32_t first = begin[v], end = begin[v + 1];
    begin[v] = kept;
    for (std::uint32_t k = first; k < end; ++k)
      if (kept == begin[v] || ids[kept - 1] != ids[k]) ids[kept++] = ids[k];
  }
  begin[n] = kept;
  ids.resize(kept);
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
  return Where{std::prev(run)->file, locs_.line(var), locs_.column(var)};
}

std::uint32_t NetworkBuilder::kind_id(std::string_view kind) {
  for (std::size_t i = kind_names_.size(); i-- > 0;)
    if (kind_names_[i] == kind) return static_cast<std::uint32_t>(i);
  kind_names_.emplace_back(kind);
  return static_cast<std::uint32_t>(kind_names_.size() - 1);
}

void NetworkBuilder::push_var(std::string_view name, DomainId domain, VarKind kind,
                              const Where& at) {
  if (file_runs_.empty() || file_runs_.back().file != at.file)
    file_runs_.push_back({static_cast<std::uint32_t>(names_.size()), at.file});
  if (!names_.push_back(name)) {
    names_full_ = true;
    names_.push_back({});
  }
  locs_.push_back(at.line, at.column);
  domain_.push_back(domain);
  kinds_.push_back(kind);
  arg_begin_.push_back(static_cast<std::uint32_t>(arg_ids_.size()));
  // The slot of a name is a cache miss in a big index: the last name is added one variable
  // later, after its slot was fetched (push_arg finds it meanwhile).
  while (indexed_ + 1 < names_.size()) index_next_name();
  index_.prefetch(NameIndex::hash(names_.back()));
}

void NetworkBuilder::index_next_name() {
  if (indexed_ >= index_room_) grow_index(std::max<std::size_t>(64, 2 * names_.size()));
  const auto i = static_cast<std::uint32_t>(indexed_++);
  const std::uint32_t other = index_.insert(
      i, names_[i], [this](std::uint32_t j) -> std::string_view { return names_[j]; });
  if (other == NameIndex::kNone) return;
  duplicate_ = true;
  node_twice_ = node_twice_ || (kinds_[i] == VarKind::node && kinds_[other] == VarKind::node);
}

void NetworkBuilder::grow_index(std::size_t count) {
  index_room_ = count;
  index_.reset(count);
  auto name_of = [this](std::uint32_t j) -> std::string_view { return names_[j]; };
  for (std::size_t j = 0; j < indexed_; ++j)
    index_.insert(static_cast<std::uint32_t>(j), names_[j], name_of);
}

void NetworkBuilder::push_arg(std::string_view name, const Where& at) {
  constexpr std::size_t kStep = kLookahead / 3;
  if (pushed_args_ - resolved_args_ == kLookahead) resolve_arg(resolved_args_ % kLookahead);
  PendingArg& p = lookahead_[pushed_args_ % kLookahead];
  p.name.assign(name);
  p.hash = NameIndex::hash(name);
  p.arg = static_cast<std::uint32_t>(arg_ids_.size());
  p.candidate = NameIndex::kNone;
  p.at = at;
  index_.prefetch(p.hash);
  // The older ones a step further: their first slot is cached by now, then their offset.
  const std::size_t pending = pushed_args_ - resolved_args_;
  if (pending >= kStep) {
    PendingArg& q = lookahead_[(pushed_args_ - kStep) % kLookahead];
    q.candidate = index_.first(q.hash);
    if (q.candidate != NameIndex::kNone) names_.prefetch_offsets(q.candidate);
  }
  if (pending >= 2 * kStep) {
    const PendingArg& q = lookahead_[(pushed_args_ - 2 * kStep) % kLookahead];
    if (q.candidate != NameIndex::kNone) names_.prefetch_chars(q.candidate);
  }
  ++pushed_args_;
  push_arg(VarId());
}

void NetworkBuilder::resolve_arg(std::size_t k) {
  const PendingArg& p = lookahead_[k];
  auto id = index_.find(p.name, p.hash,
                        [this](std::uint32_t j) -> std::string_view { return names_[j]; });
  // The last variable's name is indexed with the next variable.
  if (!id && indexed_ < names_.size() && names_.back() == p.name)
    id = static_cast<std::uint32_t>(names_.size() - 1);
  if (id) {
    arg_ids_[p.arg] = VarId(*id);
  } else {
    unresolved_.push_back(UnresolvedArg{p.arg, static_cast<std::uint32_t>(arg_chars_.size()),
                                        static_cast<std::uint32_t>(p.name.size()), p.at});
    arg_chars_.append(p.name);
  }
  ++resolved_args_;
}

void NetworkBuilder::resolve_pending_args() {
  while (resolved_args_ < pushed_args_) resolve_arg(resolved_args_ % kLookahead);
}

void NetworkBuilder::push_arg(VarId id) {
  arg_ids_.push_back(id);
  arg_begin_.back() = static_cast<std::uint32_t>(arg_ids_.size());
}

void NetworkBuilder::add_var(std::string_view name, DomainId domain, VarKind kind,
                             EquationSpec equation, std::optional<BlockParam> init,
                             const SourceLoc& loc) {
  push_var(name, domain, kind, where(loc));
  PendingEquation eq;
  if (kind != VarKind::input) {
    eq.kind = kind_id(equation.kind);
    eq.at = where(equation.loc);
    for (const auto& a : equation.args) push_arg(a.name, where(a.loc));
  }
  if (!equation.params.empty() || !equation.rows.empty() || init) {
    eq.extra = static_cast<std::uint32_t>(extras_.size());
    extras_.push_back(
        PendingExtra{std::move(equation.params), std::move(equation.rows), std::move(init)});
  }
  equations_.push_back(eq);
}

void NetworkBuilder::add_input(std::string_view name, DomainId domain, const SourceLoc& loc) {
  add_var(name, domain, VarKind::input, {}, {}, loc);
}

void NetworkBuilder::add_node(std::string_view name, DomainId domain, EquationSpec equation,
                              const SourceLoc& loc) {
  add_var(name, domain, VarKind::node, std::move(equation), {}, loc);
}

void NetworkBuilder::add_register(std::string_view name, DomainId domain, EquationSpec next,
                                  std::optional<BlockParam> init, const SourceLoc& loc) {
  add_var(name, domain, VarKind::state, std::move(next), std::move(init), loc);
}

void NetworkBuilder::add_gate(std::string_view name, DomainId domain, std::string_view kind,
                              std::span<const GateArg> args, const std::string& file, GatePos at,
                              GatePos kind_at, std::optional<BlockParam> init) {
  const std::uint32_t f = file_id(file);
  push_var(name, domain, init ? VarKind::state : VarKind::node, Where{f, at.line, at.column});
  PendingEquation eq;
  eq.kind = kind_id(kind);
  eq.at = Where{f, kind_at.line, kind_at.column};
  for (const GateArg& a : args) push_arg(a.name, Where{f, a.at.line, a.at.column});
  if (init) {
    eq.extra = static_cast<std::uint32_t>(extras_.size());
    extras_.push_back(PendingExtra{{}, {}, std::move(init)});
  }
  equations_.push_back(eq);
}

void NetworkBuilder::add_output(std::string name, const SourceLoc& loc) {
  outputs_.push_back(PendingOutput{std::move(name), where(loc)});
}

void NetworkBuilder::reserve(std::size_t vars, std::size_t args, std::size_t name_chars) {
  reserve_huge(names_.offset_array(), vars);
  reserve_huge(names_.char_array(), name_chars);
  locs_.reserve(vars);
  reserve_huge(domain_, vars);
  reserve_huge(kinds_, vars);
  reserve_huge(equations_, vars);
  reserve_huge(arg_begin_, vars + 1);
  reserve_huge(arg_ids_, args);
  if (vars > index_room_) grow_index(vars);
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
    if (kinds_[i] == VarKind::node) defs[std::string(names_[i])].push_back(i);
  // In order of first definition, so that the result does not depend on the hash map.
  std::vector<const std::vector<std::size_t>*> several;
  for (const auto& [name, list] : defs)
    if (list.size() > 1) several.push_back(&list);
  std::sort(several.begin(), several.end(),
            [](auto* a, auto* b) { return a->front() < b->front(); });
  const std::uint32_t resolve = kind_id(kResolveKind);
  // An argument added so far that names a split node was resolved to its first driver.
  const std::size_t args_before = arg_ids_.size();
  std::unordered_map<std::uint32_t, VarId> resolution_of;
  std::vector<std::pair<std::uint32_t, std::string>> suffixes;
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
    const std::string name(names_[first]);
    resolution_of.emplace(static_cast<std::uint32_t>(first),
                          VarId(static_cast<std::uint32_t>(names_.size())));
    push_var(name, domain_[first], VarKind::node, var_at(first));
    for (std::size_t k = 0; k < list->size(); ++k) {
      const std::size_t driver = (*list)[k];
      suffixes.emplace_back(static_cast<std::uint32_t>(driver), "#" + std::to_string(k + 1));
      push_arg(VarId(static_cast<std::uint32_t>(driver)));
    }
    equations_.push_back(eq);
  }
  std::sort(suffixes.begin(), suffixes.end());
  if (!names_.append_suffixes(suffixes)) names_full_ = true;
  for (std::size_t k = 0; k < args_before; ++k)
    if (auto it = resolution_of.find(arg_ids_[k].index()); it != resolution_of.end())
      arg_ids_[k] = it->second;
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

void NetworkBuilder::resolve_later_args() {
  auto name_of = [this](std::uint32_t i) -> std::string_view { return names_[i]; };
  for (const UnresolvedArg& a : unresolved_)
    if (auto id = index_.find(arg_name(a), name_of)) arg_ids_[a.arg] = VarId(*id);
}

std::optional<Network> NetworkBuilder::build(Diagnostics& diags) {
  const std::size_t errors_before = diags.error_count();
  Network net;
  if (names_full_) {
    diags.error(codes::kLimit, SourceLoc{},
                fmt::format("the names of the variables take {} bytes or more, more than a network "
                            "holds",
                            NameTable::kMaxChars));
    return std::nullopt;
  }
  // 0. A node defined several times in a domain with a resolution has several drivers.
  // 1. Unique names; ids in order of declaration. The names were indexed as they were added;
  //    duplicates are rare: the names are indexed again, reporting, only when there is one.
  resolve_pending_args();
  while (indexed_ < names_.size()) index_next_name();
  bool unique = !duplicate_;
  if (node_twice_) {
    split_drivers();
    unique = index_names(index_, nullptr, node_twice_);
  }
  if (!unique) index_names(index_, &diags, node_twice_);
  // 2. The arguments added before their names were defined.
  resolve_later_args();

  const std::size_t n = names_.size();
  auto lookup = [&](std::string_view name) -> std::optional<std::uint32_t> {
    return index_.find(name, [this](std::uint32_t i) -> std::string_view { return names_[i]; });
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
  SharedBlocks shared;
  std::vector<const Domain*> arg_domains;
  auto unresolved = unresolved_.begin();  // the first one at or after the argument at hand

  net.domains_ = domains_;
  net.files_ = files_;
  reserve_huge(net.block_ids_, n);
  net.block_ids_.assign(n, Network::kNoBlock);
  // A new block of the network for variable i, of kind k (as written): its id.
  auto add_block = [&](std::size_t i, std::unique_ptr<Block> block, std::uint32_t k,
                       const std::string& kind_name) {
    const auto id = static_cast<std::uint32_t>(net.own_blocks_.size());
    net.own_blocks_.push_back(std::move(block));
    net.block_kinds_.push_back(net_kind_id(k, kind_name));
    net.block_ids_[i] = id;
    return id;
  };
  // Sized at once: a vector that grows frees its old buffers, which glibc may keep resident.
  const auto count = [&](VarKind k) {
    return static_cast<std::size_t>(std::count(kinds_.begin(), kinds_.end(), k));
  };
  net.inputs_.reserve(count(VarKind::input));
  reserve_huge(net.nodes_, count(VarKind::node));
  net.registers_.reserve(count(VarKind::state));
  net.initial_.reserve(net.registers_.capacity());
  net.initial_given_.reserve(net.registers_.capacity());
  for (std::size_t i = 0; i < n; ++i) {
    const PendingEquation& eq = equations_[i];
    const VarKind var_kind = kinds_[i];
    const std::string_view name = names_[i];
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
      for (std::uint32_t k = arg_begin_[i]; k < arg_begin_[i + 1]; ++k) {
        const VarId arg = arg_ids_[k];
        if (!arg.valid()) {
          while (unresolved->arg < k) ++unresolved;
          diags.error(
              codes::kUndefined, source_loc(unresolved->at),
              fmt::format("'{}' is used by '{}' but never defined", arg_name(*unresolved), name));
          args_ok = false;
          continue;
        }
        arg_domains.push_back(domains_[domain_[arg.index()].index()].get());
      }
      const std::size_t arity = arg_begin_[i + 1] - arg_begin_[i];
      net.max_arity_ = std::max(net.max_arity_, arity);
      // 3. The block kind exists and takes this many arguments.
      const BlockKind* kind = library_kind[eq.kind];
      const std::string& written = kind_names_[eq.kind];
      if (eq.kind == resolve) {
        if (args_ok) add_block(i, make_resolve_block(*out_domain), eq.kind, "resolve");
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
        const std::optional<std::uint32_t> found =
            may_share ? shared.find(kind, out_domain, arg_domains, extra ? &extra->params : nullptr)
                      : std::nullopt;
        if (found) {
          net.block_ids_[i] = *found;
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
            const bool share = may_share && block->shareable() && diags.error_count() == errors;
            const std::uint32_t block_id = add_block(i, std::move(block), eq.kind, kind->name);
            if (share) shared.add(block_id);
          }
        }
        // Memory changes only at the tact boundary, so it belongs to a register (block.hpp).
        if (net.block_ids_[i] != Network::kNoBlock && net.block(id).memory_words() > 0 &&
            var_kind != VarKind::state)
          diags.error(codes::kUnsupported, source_loc(eq.at),
                      fmt::format("'{}' keeps memory, so it is the next-state equation of a "
                                  "register: write 'register {} = {}...'",
                                  kind->name, name, kind->name));
      }
    }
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
  std::vector<UnresolvedArg>().swap(unresolved_);
  std::string().swap(arg_chars_);
  std::vector<PendingEquation>().swap(equations_);
  if (diags.error_count() != errors_before) return std::nullopt;

  // The per-variable and argument arrays; the name index reads net.names_ from now on.
  net.by_name_ = std::move(index_);
  net.arg_begin_ = std::move(arg_begin_);
  net.arg_ids_ = std::move(arg_ids_);
  net.names_ = std::move(names_);
  net.locs_ = std::move(locs_);
  net.file_runs_ = std::move(file_runs_);
  net.var_domain_ = std::move(domain_);
  net.kinds_ = std::move(kinds_);
  net.may_fail_.assign(n, false);
  for (std::size_t i = 0; i < n; ++i)
    if (net.block_ids_[i] != Network::kNoBlock &&
        net.block(VarId(static_cast<std::uint32_t>(i))).may_fail())
      net.may_fail_[i] = true;

  // 5. Fanouts.
  lay_out_fanouts(net.nodes_, net.arg_begin_, net.arg_ids_, net.fanout_begin_, net.fanout_ids_);
  return net;
}

}  // namespace mvl
