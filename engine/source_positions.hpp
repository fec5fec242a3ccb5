#pragma once
// Where each variable of a network is defined, line and column by VarId index: 6 bytes a variable
// where a pair of 32-bit numbers took 8 (of the 100 bytes a gate may cost, issue 6). A column of
// 65,535 or more, which only a very long line has, is kept aside with its variable.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/huge_pages.hpp"

namespace mvl {

class SourcePositions {
 public:
  std::size_t size() const { return lines_.size(); }
  void reserve(std::size_t count) {
    reserve_huge(lines_, count);
    reserve_huge(columns_, count);
  }
  void push_back(std::uint32_t line, std::uint32_t column) {
    if (column >= kWide) wide_.emplace_back(static_cast<std::uint32_t>(lines_.size()), column);
    lines_.push_back(line);
    columns_.push_back(static_cast<std::uint16_t>(std::min<std::uint32_t>(column, kWide)));
  }
  std::uint32_t line(std::size_t i) const { return lines_[i]; }
  std::uint32_t column(std::size_t i) const {
    if (columns_[i] != kWide) return columns_[i];
    const auto it = std::lower_bound(wide_.begin(), wide_.end(), i,
                                     [](const std::pair<std::uint32_t, std::uint32_t>& w,
                                        std::size_t v) { return w.first < v; });
    return it->second;
  }

 private:
  static constexpr std::uint32_t kWide = UINT16_MAX;
  std::vector<std::uint32_t> lines_;
  std::vector<std::uint16_t> columns_;                         // kWide: see wide_
  std::vector<std::pair<std::uint32_t, std::uint32_t>> wide_;  // (variable, column), by variable
};

}  // namespace mvl
