// The resolution clause of a native domain (FORMAT.md, "Resolutions"): `resolve strict`,
// `resolve wire` or `resolve { a b : r ... }` after the values or the count of a domain, for the
// nodes with several drivers (spec algorithm step 5). Each form becomes one k x k table, folded
// over a node's drivers from the first driver on, in the order of their definitions; so no identity
// value is needed, and a pair the table leaves open is an unresolvable conflict (E031 when the
// simulation meets it). A row gives both orders of its pair, so every resolution is commutative;
// associativity is checked here, because a fold that is not associative would make the value of a
// node depend on the order in which its drivers happen to be written.
#include <fmt/format.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "netlists/native/native_parser.hpp"

namespace mvl::native {
namespace {

constexpr std::uint16_t kConflict = TableResolution::kConflict;

// A fold from the first driver over a k x k table (TableResolution folds from an identity, which
// a strict bus without z does not have).
class FoldResolution final : public Resolution {
 public:
  FoldResolution(std::uint32_t k, std::vector<std::uint16_t> table)
      : k_(k), table_(std::move(table)) {}
  std::optional<Value> resolve(std::span<const Value> drivers) const override {
    if (drivers.empty() || drivers[0] >= k_) return std::nullopt;
    Value acc = drivers[0];
    for (Value d : drivers.subspan(1)) {
      if (d >= k_) return std::nullopt;
      const std::uint16_t r = table_[acc * k_ + d];
      if (r == kConflict) return std::nullopt;
      acc = r;
    }
    return acc;
  }

 private:
  std::uint32_t k_;
  std::vector<std::uint16_t> table_;
};

// The value named `lower` or, failing that, its upper-case form.
std::optional<Value> named(const EnumDomain& d, std::string_view lower, std::string_view upper) {
  if (auto v = d.parse(lower)) return v;
  return d.parse(upper);
}

std::string value_list(const EnumDomain& d) {
  std::string s;
  for (const auto& n : d.value_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// Equal values stay, z (if the domain has it) gives way to the other driver, and two different
// values are `clash`: a conflict (strict) or x (wire).
std::vector<std::uint16_t> agreeing_table(std::uint32_t k, std::optional<Value> z,
                                          std::uint16_t clash) {
  std::vector<std::uint16_t> t(std::size_t{k} * k);
  for (Value a = 0; a < k; ++a)
    for (Value b = 0; b < k; ++b)
      t[a * k + b] = a == b         ? static_cast<std::uint16_t>(a)
                     : z && a == *z ? static_cast<std::uint16_t>(b)
                     : z && b == *z ? static_cast<std::uint16_t>(a)
                                    : clash;
  return t;
}

// The first (a, b, c) with (a b) c != a (b c), a conflict absorbing everything, as in the fold.
struct NonAssociative {
  Value a, b, c;
  std::uint16_t left, right;
};
std::optional<NonAssociative> find_non_associative(std::uint32_t k,
                                                   const std::vector<std::uint16_t>& t) {
  for (Value a = 0; a < k; ++a)
    for (Value b = 0; b < k; ++b) {
      const std::uint16_t ab = t[a * k + b];
      for (Value c = 0; c < k; ++c) {
        const std::uint16_t bc = t[b * k + c];
        const std::uint16_t left = ab == kConflict ? kConflict : t[ab * k + c];
        const std::uint16_t right = bc == kConflict ? kConflict : t[a * k + bc];
        if (left != right) return NonAssociative{a, b, c, left, right};
      }
    }
  return std::nullopt;
}

}  // namespace

bool NativeParser::resolution_clause(std::shared_ptr<EnumDomain>& domain) {
  const Token resolve_tok = lex_.next();
  const Token& t = lex_.peek();
  std::vector<std::uint16_t> table;
  const std::uint32_t k = domain ? static_cast<std::uint32_t>(domain->size()) : 0;
  if (t.is(TokenKind::word) && (t.text == "strict" || t.text == "wire")) {
    const Token how = lex_.next();
    if (!domain) return true;
    const auto z = named(*domain, "z", "Z");
    if (how.text == "strict") {
      table = agreeing_table(k, z, kConflict);
    } else {
      const auto x = named(*domain, "x", "X");
      if (!x || !z) {
        diags_.error(codes::kBadDomain, lex_.loc(how),
                     fmt::format("'resolve wire' needs the values x and z, but domain '{}' has {}",
                                 domain->name(), value_list(*domain)),
                     {"a wire gives x for two different drivers and takes z for no driver; "
                      "'resolve strict' needs neither"});
        domain.reset();
        return true;
      }
      table = agreeing_table(k, z, static_cast<std::uint16_t>(*x));
    }
  } else if (t.is_punct('{')) {
    const Token open = lex_.next();
    std::vector<std::vector<Token>> rows;
    if (!resolution_rows(rows, open)) return false;
    if (!domain) return true;
    const std::size_t errors = diags_.error_count();
    table.assign(std::size_t{k} * k, kConflict);
    std::vector<bool> given(table.size(), false);
    auto value_of = [&](const Token& cell) -> std::optional<Value> {
      auto v = domain->parse(cell.text);
      if (!v)
        diags_.error(codes::kValueOutsideDomain, lex_.loc(cell),
                     fmt::format("'{}' is not a value of domain '{}' (values: {})", cell.text,
                                 domain->name(), value_list(*domain)));
      return v;
    };
    for (const auto& row : rows) {
      if (row.size() != 3) {
        diags_.error(codes::kTruthTable, lex_.loc(row.front()),
                     fmt::format("a row of the resolution of '{}' has 2 cells, one per driver, "
                                 "then ':' and the resolved value; this one has {} cell{}",
                                 domain->name(), row.size() - 1, row.size() == 2 ? "" : "s"));
        continue;
      }
      std::optional<Value> cell[2];
      bool ok = true;
      for (int i = 0; i < 2; ++i)
        if (row[i].text != "-") ok = (cell[i] = value_of(row[i])).has_value() && ok;
      const auto out = value_of(row[2]);
      if (!ok || !out) continue;
      for (Value a = 0; a < k; ++a)
        for (Value b = 0; b < k; ++b) {
          const bool match = (!cell[0] || *cell[0] == a) && (!cell[1] || *cell[1] == b);
          const bool swapped = (!cell[0] || *cell[0] == b) && (!cell[1] || *cell[1] == a);
          if (!match && !swapped) continue;
          for (std::size_t e : {std::size_t{a} * k + b, std::size_t{b} * k + a})
            if (!given[e]) {
              given[e] = true;
              table[e] = static_cast<std::uint16_t>(*out);
            }
        }
    }
    if (diags_.error_count() != errors) {
      domain.reset();
      return true;
    }
  } else {
    return syntax_error("'strict', 'wire' or '{' and the rows of the resolution after 'resolve'");
  }
  if (auto bad = find_non_associative(k, table)) {
    auto show = [&](std::uint16_t v) {
      return v == kConflict ? std::string("a conflict") : "'" + domain->format(v) + "'";
    };
    diags_.error(codes::kTruthTable, lex_.loc(resolve_tok),
                 fmt::format("the resolution of '{}' is not associative: ({} {}) {} gives {}, but "
                             "{} ({} {}) gives {}",
                             domain->name(), domain->format(bad->a), domain->format(bad->b),
                             domain->format(bad->c), show(bad->left), domain->format(bad->a),
                             domain->format(bad->b), domain->format(bad->c), show(bad->right)),
                 {"the drivers of a node are folded in the order of their definitions, so the "
                  "node's value would depend on that order"});
    domain.reset();
    return true;
  }
  domain->set_resolution(std::make_shared<const FoldResolution>(k, std::move(table)));
  return true;
}

// { rows }: like a truth table's body, every broken row reported and skipped (braced_rows).
bool NativeParser::resolution_rows(std::vector<std::vector<Token>>& rows, const Token& open) {
  return braced_rows(open, "resolution", [&] { return resolution_row(rows); });
}

// cell cell : value, the row ending at a newline, ';' or before the '}'.
bool NativeParser::resolution_row(std::vector<std::vector<Token>>& rows) {
  std::vector<Token> row;
  while (lex_.peek().is(TokenKind::word) || lex_.peek().is_punct('-')) row.push_back(lex_.next());
  if (!lex_.peek().is_punct(':'))
    return syntax_error("a value name, '-' or ':' in a row of the resolution");
  lex_.next();  // ':'
  if (!lex_.peek().is(TokenKind::word)) return syntax_error("the resolved value after ':'");
  row.push_back(lex_.next());
  const Token& e = lex_.peek();
  if (e.is(TokenKind::newline) || e.is_punct(';'))
    lex_.next();
  else if (!e.is_punct('}'))
    return syntax_error("end of the row (end of line, ';' or '}') after the resolved value");
  rows.push_back(std::move(row));
  return true;
}

}  // namespace mvl::native
