#pragma once
// Builds a Network from what a reader found: domains, inputs, nodes with their equations and
// outputs, in any order (an equation may name a node defined later: feedback). build() resolves
// names, checks arity and domains through the block library, and reports every problem it finds
// with its location; readers answer questions, this builds the network (nextpnr's frontends).
// What it keeps until build() is flat too (names, locations as file ids), an argument is resolved
// to its variable id as it is added when its name is defined already (only the others keep a name
// and a location), and the per-variable and argument arrays become the network's, so that a
// million gates load in well under a second.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/block.hpp"
#include "engine/block_library.hpp"
#include "engine/diagnostic.hpp"
#include "engine/domain.hpp"
#include "engine/domain_library.hpp"
#include "engine/ids.hpp"
#include "engine/name_index.hpp"
#include "engine/name_table.hpp"
#include "engine/network.hpp"

namespace mvl {

struct ArgRef {
  std::string name;
  SourceLoc loc;
};

struct EquationSpec {
  std::string kind;  // block kind, looked up case-insensitively
  std::vector<BlockParam> params;
  std::vector<ArgRef> args;
  std::vector<TableRow> rows;  // truth tables only
  SourceLoc loc;               // of the block name
};

class NetworkBuilder {
 public:
  explicit NetworkBuilder(const BlockLibrary& library = BlockLibrary::builtin(),
                          const DomainLibrary& domains = DomainLibrary::builtin());

  // The predefined binary domain "bit" = {0, 1}.
  DomainId bit_domain() const { return DomainId(0); }
  // Adds a named domain; a duplicate name is an E003 error (and the first one is returned).
  DomainId add_domain(std::shared_ptr<const Domain> domain, const SourceLoc& loc,
                      Diagnostics& diags);
  // A declared domain, else a built-in one of the domain library (added to the network on first
  // use).
  std::optional<DomainId> find_domain(std::string_view name);
  const Domain& domain_at(DomainId d) const { return *domains_[d.index()]; }

  void add_input(std::string_view name, DomainId domain, const SourceLoc& loc);
  // A node defined more than once has several drivers: its domain must have a resolution (else
  // E003); each definition becomes a driver variable NAME#1, NAME#2, ... and NAME their
  // resolution (spec algorithm step 5).
  void add_node(std::string_view name, DomainId domain, EquationSpec equation,
                const SourceLoc& loc);
  // A register: holds its value through a tact, takes `next`'s value at the tact boundary. Its
  // initial value is `init` (a value name of the domain, E010 otherwise), or when none is given
  // the domain's unknown value (X) where it has one, else its first value.
  void add_register(std::string_view name, DomainId domain, EquationSpec next,
                    std::optional<BlockParam> init, const SourceLoc& loc);
  void add_output(std::string name, const SourceLoc& loc);

  // The fast path of a reader of many plain gates (.bench): add_node (or, with `init`,
  // add_register) of the equation kind(args), without an EquationSpec; every position is in
  // `file`.
  struct GatePos {
    std::uint32_t line = 0, column = 0;
  };
  struct GateArg {
    std::string_view name;
    GatePos at;
  };
  void add_gate(std::string_view name, DomainId domain, std::string_view kind,
                std::span<const GateArg> args, const std::string& file, GatePos at, GatePos kind_at,
                std::optional<BlockParam> init = std::nullopt);

  // Room for this many variables, arguments and characters of names, when a reader can tell (a
  // count of lines, the size of the text).
  void reserve(std::size_t vars, std::size_t args, std::size_t name_chars);

  // Checks everything and builds; std::nullopt when any error was added to diags. Once: the
  // builder gives its names to the network.
  std::optional<Network> build(Diagnostics& diags);

 private:
  // Locations are a file id (into files_), line and column: a reader's SourceLoc names the same
  // file a million times.
  struct Where {
    std::uint32_t file = 0, line = 0, column = 0;
  };
  // An argument naming no variable yet when it was looked up (a name defined further on):
  // build() resolves it. Its name is arg_chars_[begin, begin + size); its location is kept for
  // E004.
  struct UnresolvedArg {
    std::uint32_t arg = 0;  // into arg_ids_
    std::uint32_t begin = 0, size = 0;
    Where at;
  };
  struct PendingOutput {
    std::string name;
    Where at;
  };
  // What few equations have: parameters, table rows, a register's initial value.
  struct PendingExtra {
    std::vector<BlockParam> params;
    std::vector<TableRow> rows;
    std::optional<BlockParam> init;
  };
  static constexpr std::uint32_t kNoExtra = UINT32_MAX;
  struct PendingEquation {
    std::uint32_t kind = 0;          // into kind_names_, as written
    Where at;                        // of the block name
    std::uint32_t extra = kNoExtra;  // into extras_
  };
  std::optional<DomainId> find_declared_domain(std::string_view name) const;
  void add_var(std::string_view name, DomainId domain, VarKind kind, EquationSpec equation,
               std::optional<BlockParam> init, const SourceLoc& loc);
  // Appends a variable's name (indexed with the next variable or by build()), kind, domain and
  // location (the per-variable arrays the network takes over), with no arguments yet.
  void push_var(std::string_view name, DomainId domain, VarKind kind, const Where& at);
  // Appends an argument of the last variable, resolved a few arguments later (lookahead_) when
  // its name is defined by then, else by build().
  void push_arg(std::string_view name, const Where& at);
  void push_arg(VarId id);
  // Resolves the argument in lookahead_ slot k: its id, or an entry of unresolved_.
  void resolve_arg(std::size_t k);
  void resolve_pending_args();
  // Adds names_[indexed_] to index_ (the first definition of a name keeps it).
  void index_next_name();
  // Sizes index_ for `count` names and indexes the first indexed_ names again.
  void grow_index(std::size_t count);
  std::string_view arg_name(const UnresolvedArg& a) const {
    return std::string_view(arg_chars_).substr(a.begin, a.size);
  }
  std::uint32_t file_id(const std::string& file);
  Where where(const SourceLoc& loc) { return Where{file_id(loc.file), loc.line, loc.column}; }
  Where var_at(std::size_t var) const;
  SourceLoc source_loc(const Where& at) const { return {files_[at.file], at.line, at.column}; }
  std::uint32_t kind_id(std::string_view kind);
  // Gives each driver of a node defined several times (in one domain with a resolution) a
  // variable NAME#k of its own, and the node the resolution of them; the arguments that named
  // the node name the resolution.
  void split_drivers();
  // Indexes the names again, reporting each duplicate when `report` is given; true when they are
  // unique. node_twice: some node is defined more than once.
  bool index_names(NameIndex& index, Diagnostics* report, bool& node_twice) const;
  Value initial_value(std::size_t var, Diagnostics& diags) const;
  // Step 2 of build(): resolves the arguments added before their names were defined.
  void resolve_later_args();

  const BlockLibrary& library_;
  const DomainLibrary& domain_library_;
  std::vector<std::shared_ptr<const Domain>> domains_;
  std::vector<SourceLoc> domain_locs_;
  // By variable, moved into the network by build().
  NameTable names_;
  bool names_full_ = false;  // a name was left out: NameTable::kMaxChars (reported by build())
  SourcePositions locs_;
  std::vector<Network::FileRun> file_runs_;
  std::vector<DomainId> domain_;
  std::vector<VarKind> kinds_;
  std::vector<PendingEquation> equations_;  // by variable; empty for inputs
  // Arguments by variable, as the network keeps them: arg_begin_ has var_count() + 1 entries,
  // and an argument's id is invalid until its name is resolved.
  std::vector<std::uint32_t> arg_begin_{0};
  std::vector<VarId> arg_ids_;
  std::vector<UnresolvedArg> unresolved_;  // by increasing arg
  // The arguments added last, not resolved yet. A lookup in a big network is three cache misses
  // one after the other (the name's slot in index_, the id's offset in names_, the characters),
  // so each argument's lookup is started kLookahead arguments ahead and taken one step further
  // every kLookahead / 3 arguments, prefetching what the next step reads (the .bench load of 10^7
  // gates spent 40 % of its time in these misses).
  static constexpr std::size_t kLookahead = 16;
  struct PendingArg {
    std::string name;  // a copy: a reader's names need not outlive add_var
    std::size_t hash = 0;
    std::uint32_t arg = 0, candidate = 0;  // into arg_ids_; the id in the name's first slot
    Where at;
  };
  std::array<PendingArg, kLookahead> lookahead_;
  std::size_t pushed_args_ = 0, resolved_args_ = 0;  // by push_arg(name), ever
  std::string arg_chars_;                            // names of unresolved_
  // The names by first definition: names_[0, indexed_) as variables are added (the last one is
  // added with the next), in a table sized for index_room_ names; whether some name was defined
  // twice (node_twice_: by two nodes).
  NameIndex index_;
  std::size_t indexed_ = 0, index_room_ = 0;
  bool duplicate_ = false, node_twice_ = false;
  std::vector<PendingExtra> extras_;
  std::vector<std::string> files_;
  std::vector<std::string> kind_names_;
  std::vector<PendingOutput> outputs_;
};

}  // namespace mvl
