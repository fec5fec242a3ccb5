// Parsing of REPL conditions (`NODE=V && NODE!=V`, see repl_condition.hpp) and the shared
// look-ups of names and values. A typo gets a suggestion: the closest name by Levenshtein
// distance, when it is at most 2 (1 for words of two letters) or a third of the word's length (so
// "stpe" suggests "step", "x99" suggests "x9", but an unrelated word suggests nothing).
#include "apps/repl_condition.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "apps/cli_common.hpp"

namespace mvl::cli {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string trim(std::string_view s) {
  auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

std::string closest(std::string_view word, std::span<const std::string> candidates) {
  const std::size_t allowed = word.size() <= 2 ? 1 : std::max<std::size_t>(2, word.size() / 3);
  std::string best;
  std::size_t best_distance = allowed + 1;
  for (const auto& c : candidates) {
    // The distance is at least the difference of the lengths: skip what cannot be close.
    std::size_t gap = c.size() > word.size() ? c.size() - word.size() : word.size() - c.size();
    if (gap >= best_distance) continue;
    std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

std::optional<VarId> find_variable(const Network& net, std::string_view name, std::string* error) {
  if (auto v = net.find(name)) return v;
  std::vector<std::string> names;
  names.reserve(net.var_count());
  for (std::uint32_t i = 0; i < net.var_count(); ++i) names.emplace_back(net.name(VarId(i)));
  std::string near = closest(name, names);
  *error = "unknown node '" + std::string(name) + "'";
  if (!near.empty()) *error += " (did you mean '" + near + "'?)";
  return std::nullopt;
}

std::optional<Value> parse_value(const Network& net, VarId v, std::string_view text,
                                 std::string* error) {
  const Domain& d = net.domain(v);
  if (auto code = d.parse(text)) return code;
  *error = fmt::format("'{}' is not a value of domain '{}' of '{}' (values: {})", text, d.name(),
                       net.name(v), domain_values(d));
  return std::nullopt;
}

bool Condition::holds(std::span<const Value> state) const {
  for (const auto& t : terms)
    if ((state[t.var.index()] == t.value) != t.equal) return false;
  return true;
}

std::string Condition::text(const Network& net) const {
  std::string s;
  for (const auto& t : terms) {
    if (!s.empty()) s += " && ";
    s += fmt::format("{}{}{}", net.name(t.var), t.equal ? "=" : "!=", net.format(t.var, t.value));
  }
  return s;
}

std::optional<Condition> parse_condition(const Network& net, std::string_view text,
                                         std::string* error) {
  Condition c;
  std::size_t pos = 0;
  while (true) {
    std::size_t amp = text.find("&&", pos);
    std::string term = trim(text.substr(pos, amp == std::string_view::npos ? amp : amp - pos));
    if (term.empty()) {
      *error = "expected NODE=VALUE or NODE!=VALUE in the condition '" + trim(text) + "'";
      return std::nullopt;
    }
    ConditionTerm t;
    std::size_t op = term.find("!=");
    std::size_t op_len = 2;
    if (op == std::string::npos) {
      op = term.find("==");
      if (op == std::string::npos) {
        op = term.find('=');
        op_len = 1;
      }
    } else {
      t.equal = false;
    }
    if (op == std::string::npos || op == 0 || op + op_len >= term.size()) {
      *error = "expected NODE=VALUE or NODE!=VALUE, got '" + term + "'";
      return std::nullopt;
    }
    auto var = find_variable(net, trim(term.substr(0, op)), error);
    if (!var) return std::nullopt;
    auto value = parse_value(net, *var, trim(term.substr(op + op_len)), error);
    if (!value) return std::nullopt;
    t.var = *var;
    t.value = *value;
    c.terms.push_back(t);
    if (amp == std::string_view::npos) break;
    pos = amp + 2;
  }
  return c;
}

}  // namespace mvl::cli
