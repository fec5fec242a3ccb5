// The VCD scope tree (IEEE 1364-2005 18.2.3.6, $scope / $upscope): names are split into their
// hierarchy (vcd_scopes.hpp), every scope keeps its declarations and children in order of first
// use, and the header is written depth first. Scope and variable names are single VCD tokens, so
// anything outside printable ASCII is escaped.
#include "engine/waveform/vcd_scopes.hpp"

#include "engine/waveform/vcd_encoding.hpp"

namespace mvl::vcd {

std::vector<std::string_view> split_name(std::string_view name) {
  std::vector<std::string_view> parts;
  if (name.empty() || name[0] == '$') return {name};
  std::size_t begin = 0;
  for (std::size_t i = 0; i <= name.size(); ++i) {
    if (i < name.size() && name[i] != '.' && name[i] != '/') continue;
    if (i == begin) return {name};  // an empty part: not a hierarchical name
    parts.push_back(name.substr(begin, i - begin));
    begin = i + 1;
  }
  return parts;
}

ScopeTree::ScopeTree(std::string top) { scopes_.push_back(Scope{std::move(top), {}, {}, {}}); }

std::size_t ScopeTree::scope(std::span<const std::string_view> path) {
  std::size_t s = 0;
  for (std::string_view part : path) {
    std::size_t found = 0;
    for (std::size_t c : scopes_[s].children)
      if (scopes_[c].name == part) found = c;
    if (found == 0) {
      found = scopes_.size();
      scopes_.push_back(Scope{std::string(part), {}, {}, {}});
      scopes_[s].children.push_back(found);
    }
    s = found;
  }
  return s;
}

std::string ScopeTree::take_leaf(std::size_t scope, const std::string& wanted) {
  auto& leaves = scopes_[scope].leaves;
  std::string leaf = wanted;
  for (std::size_t n = 1; leaves.count(leaf) != 0; ++n) leaf = wanted + "_" + std::to_string(n);
  leaves.insert(leaf);
  return leaf;
}

void ScopeTree::declare(std::size_t scope, std::string line) {
  scopes_[scope].lines.push_back(std::move(line));
}

void ScopeTree::write(std::string& out) const { write(out, 0); }

void ScopeTree::write(std::string& out, std::size_t scope) const {
  const Scope& s = scopes_[scope];
  out += "$scope module " + escape_token(s.name) + " $end\n";
  for (const auto& line : s.lines) out += line + "\n";
  for (std::size_t c : s.children) write(out, c);
  out += "$upscope $end\n";
}

}  // namespace mvl::vcd
