#pragma once
// Looking variables up by name in tests: the names of a list of variables, and a variable that
// must exist (a test that names a missing one fails with its name, not with a crash).
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/network.hpp"

namespace mvl::test {

inline std::vector<std::string> names(const Network& net, std::span<const VarId> ids) {
  std::vector<std::string> out;
  for (VarId v : ids) out.emplace_back(net.name(v));
  return out;
}

inline VarId var(const Network& net, std::string_view name) {
  auto v = net.find(name);
  if (!v) throw std::runtime_error("no variable " + std::string(name));
  return *v;
}

}  // namespace mvl::test
