// From AIGER literals to a network (netlists/FORMAT.md, "AIGER", "The network"):
//   1. every variable gets a definition index d: inputs 0..I-1, latches I..I+L-1, AND gates
//      after them; a variable defined twice is E003 (ascii only: binary definitions are
//      implicit);
//   2. every literal used (AND inputs, latch next states, outputs) must be a constant or a
//      defined variable (E004); the complemented literals the AND gates use are marked;
//   3. names, handed out in this order: inputs, outputs, latches (their symbols, else i<k>, o<k>,
//      l<k>), AND gates (n<lhs>), constants (const0, const1), not-nodes (!<name>); a name
//      already taken gets "~<tag>" appended (the literal, or o<k> for an output), then "~2",
//      "~3", ... until it is free;
//   4. declarations in a topological-looking order: inputs, registers, constants, the not-nodes
//      of inputs and latches, each AND gate followed by its not-node, the output buffers;
//   5. the domain bit has no X, so uninitialized latches (reset = their own literal) start at 0,
//      and one warning names them.
// NetworkBuilder then resolves the names; an AND cycle (not allowed by AIGER, possible in an aag
// file) is read as feedback like in any other netlist.
#include <fmt/format.h>

#include <limits>
#include <unordered_map>
#include <unordered_set>

#include "engine/network_builder.hpp"
#include "netlists/aiger/aiger_file.hpp"
#include "netlists/text_lexer.hpp"

namespace mvl {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

class AigerNetwork {
 public:
  AigerNetwork(const AigerFile& aig, const LineIndex& lines, Diagnostics& diags)
      : aig_(aig), lines_(lines), diags_(diags), errors_before_(diags.error_count()) {
    n_inputs_ = aig.inputs.size();
    n_latches_ = aig.latches.size();
    n_defs_ = n_inputs_ + n_latches_ + aig.ands.size();
  }

  std::optional<Network> build() {
    define();
    if (!check_uses()) return std::nullopt;
    name();
    declare();
    warn_uninitialized();
    return builder_.build(diags_);
  }

 private:
  // 1. Variable -> definition index. Binary files define every variable, in order.
  std::uint32_t def_of(std::uint32_t var) const {
    if (aig_.binary) return var - 1;
    const auto it = def_by_var_.find(var);
    return it == def_by_var_.end() ? kNone : it->second;
  }
  std::uint32_t def_lit(std::uint32_t d) const {
    if (d < n_inputs_) return aig_.inputs[d];
    if (d < n_inputs_ + n_latches_) return aig_.latches[d - n_inputs_].lit;
    return aig_.ands[d - n_inputs_ - n_latches_].lhs;
  }
  std::size_t def_pos(std::uint32_t d) const {
    if (d < n_inputs_) return aig_.input_pos[d];
    if (d < n_inputs_ + n_latches_) return aig_.latches[d - n_inputs_].pos;
    return aig_.ands[d - n_inputs_ - n_latches_].pos;
  }
  void define() {
    if (aig_.binary) return;
    def_by_var_.reserve(n_defs_);
    for (std::uint32_t d = 0; d < n_defs_; ++d) {
      auto [it, fresh] = def_by_var_.emplace(def_lit(d) / 2, d);
      if (!fresh && !too_many_errors())
        diags_.error(codes::kDuplicate, lines_.loc(def_pos(d)),
                     fmt::format("literal {} is defined twice", def_lit(d)),
                     {"first defined at " + lines_.loc(def_pos(it->second)).to_string()});
    }
  }

  bool too_many_errors() {
    if (diags_.error_count() - errors_before_ < kMaxReaderErrors) return false;
    if (!stopped_) {
      diags_.add(Diagnostic{Severity::note,
                            "",
                            {lines_.file()},
                            fmt::format("stopped reading after {} errors", kMaxReaderErrors),
                            {}});
      stopped_ = true;
    }
    return true;
  }

  // 2. Every literal used names a constant or a defined variable.
  void use(std::uint32_t lit, std::size_t pos, bool and_input, const char* what,
           std::size_t index) {
    if (lit < 2) {
      const_used_[lit] = true;
      return;
    }
    const std::uint32_t d = def_of(lit / 2);
    if (d == kNone) {
      if (!too_many_errors())
        diags_.error(codes::kUndefined, lines_.loc(pos),
                     fmt::format("literal {} (variable {}) is used by {} {} but never defined", lit,
                                 lit / 2, what, index));
      return;
    }
    if (and_input && lit % 2 == 1) neg_used_[d] = true;
  }
  bool check_uses() {
    neg_used_.assign(n_defs_, false);
    for (std::size_t k = 0; k < aig_.latches.size(); ++k)
      use(aig_.latches[k].next, aig_.latches[k].next_pos, false, "latch", k);
    for (std::size_t k = 0; k < aig_.outputs.size(); ++k)
      use(aig_.outputs[k].lit, aig_.outputs[k].pos, false, "output", k);
    for (std::size_t k = 0; k < aig_.ands.size(); ++k) {
      use(aig_.ands[k].rhs0, aig_.ands[k].pos0, true, "AND gate", k);
      use(aig_.ands[k].rhs1, aig_.ands[k].pos1, true, "AND gate", k);
    }
    return diags_.error_count() == errors_before_;
  }

  // 3. Unique names.
  std::string claim(std::string preferred, std::string_view tag) {
    if (taken_.insert(preferred).second) return preferred;
    std::string base = preferred + "~" + std::string(tag);
    if (taken_.insert(base).second) return base;
    for (std::size_t k = 2;; ++k) {
      std::string s = fmt::format("{}~{}", base, k);
      if (taken_.insert(s).second) return s;
    }
  }
  static const std::string& symbol(const std::vector<std::string>& names, std::size_t k) {
    static const std::string kEmpty;
    return k < names.size() ? names[k] : kEmpty;
  }
  void name() {
    taken_.reserve(2 * n_defs_ + aig_.outputs.size() + 2);
    names_.resize(n_defs_);
    neg_names_.resize(n_defs_);
    for (std::size_t k = 0; k < n_inputs_; ++k) {
      const std::string& s = symbol(aig_.input_names, k);
      names_[k] = claim(s.empty() ? fmt::format("i{}", k) : s, std::to_string(aig_.inputs[k]));
    }
    for (std::size_t k = 0; k < aig_.outputs.size(); ++k) {
      const std::string& s = symbol(aig_.output_names, k);
      output_names_.push_back(claim(s.empty() ? fmt::format("o{}", k) : s, fmt::format("o{}", k)));
    }
    for (std::size_t k = 0; k < n_latches_; ++k) {
      const std::string& s = symbol(aig_.latch_names, k);
      names_[n_inputs_ + k] =
          claim(s.empty() ? fmt::format("l{}", k) : s, std::to_string(aig_.latches[k].lit));
    }
    for (std::uint32_t d = n_inputs_ + n_latches_; d < n_defs_; ++d)
      names_[d] = claim(fmt::format("n{}", def_lit(d)), std::to_string(def_lit(d)));
    for (int c = 0; c < 2; ++c)
      if (const_used_[c]) const_names_[c] = claim(c ? "const1" : "const0", std::to_string(c));
    for (std::uint32_t d = 0; d < n_defs_; ++d)
      if (neg_used_[d]) neg_names_[d] = claim("!" + names_[d], std::to_string(def_lit(d) + 1));
  }

  // The variable that carries `lit` as an AND input: constant, variable or its not-node.
  const std::string& literal_name(std::uint32_t lit) const {
    if (lit < 2) return const_names_[lit];
    const std::uint32_t d = def_of(lit / 2);
    return lit % 2 ? neg_names_[d] : names_[d];
  }
  // buf(x) or not(x) of a variable, buf(const) of a constant: latch next states and outputs.
  EquationSpec single(std::uint32_t lit, const SourceLoc& loc) const {
    const bool negate = lit >= 2 && lit % 2 == 1;
    const std::string& arg = lit < 2 ? const_names_[lit] : names_[def_of(lit / 2)];
    return EquationSpec{negate ? "not" : "buf", {}, {ArgRef{arg, loc}}, {}, loc};
  }
  void add_not(std::uint32_t d) {
    if (!neg_used_[d]) return;
    const SourceLoc loc = lines_.loc(def_pos(d));
    builder_.add_node(neg_names_[d], builder_.bit_domain(),
                      EquationSpec{"not", {}, {ArgRef{names_[d], loc}}, {}, loc}, loc);
  }

  // 4. Declarations.
  void declare() {
    const DomainId bit = builder_.bit_domain();
    for (std::size_t k = 0; k < n_inputs_; ++k)
      builder_.add_input(names_[k], bit, lines_.loc(aig_.input_pos[k]));
    for (std::size_t k = 0; k < n_latches_; ++k) {
      const AigerFile::Latch& l = aig_.latches[k];
      const SourceLoc loc = lines_.loc(l.pos);
      // An uninitialized latch (reset = its own literal) starts at 0, like the peers' DFFs.
      builder_.add_register(names_[n_inputs_ + k], bit, single(l.next, lines_.loc(l.next_pos)),
                            BlockParam{l.reset == 1 ? "1" : "0", loc}, loc);
    }
    for (int c = 0; c < 2; ++c)
      if (const_used_[c]) {
        const SourceLoc loc{lines_.file(), 1, 1};
        builder_.add_node(const_names_[c], bit,
                          EquationSpec{"const", {BlockParam{c ? "1" : "0", loc}}, {}, {}, loc},
                          loc);
      }
    for (std::uint32_t d = 0; d < n_inputs_ + n_latches_; ++d) add_not(d);
    for (std::size_t k = 0; k < aig_.ands.size(); ++k) {
      const AigerFile::And& g = aig_.ands[k];
      const auto d = static_cast<std::uint32_t>(n_inputs_ + n_latches_ + k);
      const SourceLoc loc = lines_.loc(g.pos);
      builder_.add_node(names_[d], bit,
                        EquationSpec{"and",
                                     {},
                                     {ArgRef{literal_name(g.rhs0), lines_.loc(g.pos0)},
                                      ArgRef{literal_name(g.rhs1), lines_.loc(g.pos1)}},
                                     {},
                                     loc},
                        loc);
      add_not(d);
    }
    for (std::size_t k = 0; k < aig_.outputs.size(); ++k) {
      const SourceLoc loc = lines_.loc(aig_.outputs[k].pos);
      builder_.add_node(output_names_[k], bit, single(aig_.outputs[k].lit, loc), loc);
      builder_.add_output(output_names_[k], loc);
    }
  }

  // 5. One warning for the latches that start at 0 only because the domain bit has no X.
  void warn_uninitialized() {
    constexpr std::size_t kShown = 8;
    std::size_t n = 0;
    std::string names;
    SourceLoc first;
    for (std::size_t k = 0; k < n_latches_; ++k) {
      const AigerFile::Latch& l = aig_.latches[k];
      if (l.reset != l.lit) continue;
      if (n == 0) first = lines_.loc(l.pos);
      if (n < kShown) names += (n ? ", '" : "'") + names_[n_inputs_ + k] + "'";
      ++n;
    }
    if (n == 0) return;
    if (n > kShown) names += fmt::format(", ... ({} in all)", n);
    diags_.add(Diagnostic{
        Severity::warning,
        codes::kUnsupported,
        first,
        fmt::format("{} latch{} start{} at 0: {} uninitialized (reset value = own literal), and "
                    "the domain bit has no X: {}",
                    n, n == 1 ? "" : "es", n == 1 ? "s" : "", n == 1 ? "it is" : "they are", names),
        {"give the latch the reset value 0 or 1 to silence this"}});
  }

  const AigerFile& aig_;
  const LineIndex& lines_;
  Diagnostics& diags_;
  std::size_t errors_before_;
  bool stopped_ = false;
  std::uint32_t n_inputs_ = 0, n_latches_ = 0, n_defs_ = 0;
  std::unordered_map<std::uint32_t, std::uint32_t> def_by_var_;  // ascii only
  std::vector<bool> neg_used_;
  bool const_used_[2] = {false, false};
  std::unordered_set<std::string> taken_;
  std::vector<std::string> names_, neg_names_, output_names_;
  std::string const_names_[2];
  NetworkBuilder builder_;
};

}  // namespace

std::optional<Network> aiger_to_network(const AigerFile& aig, const LineIndex& lines,
                                        Diagnostics& diags) {
  return AigerNetwork(aig, lines, diags).build();
}

}  // namespace mvl
