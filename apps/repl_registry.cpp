// The registry of REPL commands: filled by static ReplRegistrar objects before main runs, read by
// the session (dispatch, help) and by tab completion.
#include "apps/repl_registry.hpp"

#include <algorithm>

namespace mvl::cli {

ReplRegistry& ReplRegistry::builtin() {
  static ReplRegistry registry;
  return registry;
}

const ReplCommandInfo* ReplRegistry::find(std::string_view name) const {
  for (const auto& c : commands_) {
    if (c.name == name) return &c;
    for (const auto& a : c.aliases)
      if (a == name) return &c;
  }
  return nullptr;
}

std::vector<const ReplCommandInfo*> ReplRegistry::sorted() const {
  std::vector<const ReplCommandInfo*> list;
  for (const auto& c : commands_) list.push_back(&c);
  std::sort(list.begin(), list.end(),
            [](const ReplCommandInfo* a, const ReplCommandInfo* b) { return a->name < b->name; });
  return list;
}

std::vector<std::string> ReplRegistry::spellings() const {
  std::vector<std::string> list;
  for (const auto& c : commands_) {
    list.push_back(c.name);
    list.insert(list.end(), c.aliases.begin(), c.aliases.end());
  }
  std::sort(list.begin(), list.end());
  return list;
}

}  // namespace mvl::cli
