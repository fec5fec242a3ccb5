#pragma once
// Conditions of the REPL's `run until` and `break`: terms NODE=VALUE (or NODE==VALUE) and
// NODE!=VALUE joined by &&, with values by the names of the node's domain. Also the name and
// value look-ups that every command shares, with their one-line error messages.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/network.hpp"
#include "engine/value.hpp"

namespace mvl::cli {

struct ConditionTerm {
  VarId var;
  Value value = 0;
  bool equal = true;  // == (else !=)
};

struct Condition {
  std::vector<ConditionTerm> terms;
  // Every term holds in `state` (a full state by VarId).
  bool holds(std::span<const Value> state) const;
  // Canonical spelling: "x7=1 && x8!=0".
  std::string text(const Network& net) const;
};

// nullopt with *error set on a malformed term, an unknown name or a value outside the domain.
std::optional<Condition> parse_condition(const Network& net, std::string_view text,
                                         std::string* error);

// The variable of that name, or nullopt with "unknown node 'x99' (did you mean 'x9'?)".
std::optional<VarId> find_variable(const Network& net, std::string_view name, std::string* error);
// The code of a value name of v's domain, or nullopt with "'7' is not a value of domain 'bit' of
// 'x9' (values: 0, 1)".
std::optional<Value> parse_value(const Network& net, VarId v, std::string_view text,
                                 std::string* error);
// The closest of `candidates` to `word` by edit distance when it is close enough, else "".
std::string closest(std::string_view word, std::span<const std::string> candidates);

std::string trim(std::string_view s);

}  // namespace mvl::cli
