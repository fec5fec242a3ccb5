#pragma once
// The $scope tree of a VCD header: hierarchical variable names (the Yosys and BLIF readers'
// flattened names, "u1.q", "inst/net") become nested module scopes under one top scope.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

namespace mvl::vcd {

// The parts of a variable name: the scopes, then the leaf. Split at '.' and '/', except for a name
// that starts with '$' (generated names such as Yosys's "$abc$12$auto$blifparse.cc:396") and a
// name that would have an empty part ("a..b", ".x", "x/"): those stay one leaf.
std::vector<std::string_view> split_name(std::string_view name);

class ScopeTree {
 public:
  explicit ScopeTree(std::string top);
  // The scope of a path below the top scope (created on first use); 0 is the top scope.
  std::size_t scope(std::span<const std::string_view> path);
  // `wanted`, or `wanted` with "_1", "_2", ... appended, whichever no variable of the scope has
  // yet; it is then taken.
  std::string take_leaf(std::size_t scope, const std::string& wanted);
  // Adds a line ("$var wire 1 ! q $end") to the scope's declarations.
  void declare(std::size_t scope, std::string line);
  // $scope module NAME $end, its declarations, its child scopes, $upscope $end; depth first, in
  // order of first use.
  void write(std::string& out) const;

 private:
  struct Scope {
    std::string name;
    std::vector<std::string> lines;
    std::vector<std::size_t> children;
    std::unordered_set<std::string> leaves;
  };
  void write(std::string& out, std::size_t scope) const;

  std::vector<Scope> scopes_;
};

}  // namespace mvl::vcd
