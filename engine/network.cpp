// Name lookup and locations over a built network.
#include "engine/network.hpp"

#include <algorithm>

namespace mvl {

State Network::first_state() const {
  State s(var_count(), 0);
  for (VarId r : registers_) s[r.index()] = initial_value(r);
  return s;
}

std::optional<VarId> Network::find(std::string_view name) const {
  auto id = by_name_.find(name, [this](std::uint32_t i) -> std::string_view { return names_[i]; });
  if (!id) return std::nullopt;
  return VarId(*id);
}

SourceLoc Network::loc(VarId v) const {
  SourceLoc loc;
  auto run = std::upper_bound(file_runs_.begin(), file_runs_.end(), v.index(),
                              [](std::uint32_t i, const FileRun& r) { return i < r.first; });
  if (run != file_runs_.begin()) loc.file = files_[std::prev(run)->file];
  loc.line = locs_.line(v.index());
  loc.column = locs_.column(v.index());
  return loc;
}

std::size_t Network::register_ordinal(VarId reg) const {
  auto it = std::lower_bound(registers_.begin(), registers_.end(), reg,
                             [](VarId a, VarId b) { return a.index() < b.index(); });
  if (it == registers_.end() || *it != reg) return registers_.size();
  return static_cast<std::size_t>(it - registers_.begin());
}

Value Network::initial_value(VarId reg) const {
  std::size_t r = register_ordinal(reg);
  return r < initial_.size() ? initial_[r] : 0;
}

bool Network::initial_given(VarId reg) const {
  std::size_t r = register_ordinal(reg);
  return r < initial_given_.size() && initial_given_[r] != 0;
}

}  // namespace mvl
