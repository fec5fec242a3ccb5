#pragma once
// Small dense-table blocks shared by the value systems: a one-argument map (not, buf, the
// conversions) and a two-argument k x k table (bufif/notif). The tables are copied in: they are a
// few dozen bytes, and a copy keeps each block independent of where its table came from.
#include <cstdint>
#include <span>
#include <vector>

#include "engine/block.hpp"

namespace mvl::logic {

// f(x) = table[x]; `form` when the table is a known Boolean function (Block::bool_form).
class MapBlock final : public Block {
 public:
  explicit MapBlock(std::span<const std::uint8_t> table, BoolForm form = {})
      : table_(table.begin(), table.end()), form_(form) {}
  Value eval(std::span<const Value> a) const override { return table_[a[0]]; }
  BoolForm bool_form() const override { return form_; }

 private:
  std::vector<std::uint8_t> table_;
  BoolForm form_;
};

// f(x, y) = table[x * k + y], x of k values.
class PairBlock final : public Block {
 public:
  PairBlock(std::uint32_t k, std::span<const std::uint8_t> table)
      : k_(k), table_(table.begin(), table.end()) {}
  Value eval(std::span<const Value> a) const override { return table_[a[0] * k_ + a[1]]; }

 private:
  Value k_;
  std::vector<std::uint8_t> table_;
};

}  // namespace mvl::logic
