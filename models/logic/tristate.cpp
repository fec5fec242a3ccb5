// Verilog's tri-state gates bufif0, bufif1, notif0, notif1 (data, control), IEEE Std 1364-2005
// 7.4: the output is z while the control is inactive, the data (bufif) or its negation (notif)
// while it is active, x for x or z data. With an x or z control the standard gives L or H (a 0 or
// 1 of unknown drive, "0 or z", "1 or z"); in four states those are x, as the brief of this value
// system asks. Icarus Verilog computes the same (vvp/bufif.cc). Arguments and output must be
// domains of the verilog4 system.
#include <algorithm>
#include <array>
#include <memory>

#include "engine/block_library.hpp"
#include "models/logic/block_checks.hpp"
#include "models/logic/table_blocks.hpp"
#include "models/logic/verilog4.hpp"

namespace mvl::logic {
namespace {

// f(data, control) = table[data * 4 + control]. The data is inactive (Block::active_args) for a
// control under which the output does not depend on it: 0 for bufif1 (the output is z) and x or
// z (the output is x), so a disabled driver is no edge of the active structural graph.
class TristateBlock final : public Block {
 public:
  explicit TristateBlock(std::span<const std::uint8_t> table) {
    std::copy(table.begin(), table.end(), table_.begin());
    for (std::size_t c = 0; c < 4; ++c)
      for (std::size_t d = 1; d < 4; ++d) data_active_[c] |= table_[d * 4 + c] != table_[c];
    for (std::size_t d = 0; d < 4; ++d)
      for (std::size_t c = 1; c < 4; ++c) control_active_[d] |= table_[d * 4 + c] != table_[d * 4];
  }
  Value eval(std::span<const Value> a) const override { return table_[a[0] * 4 + a[1]]; }
  bool conditional_args() const override { return true; }
  void active_args(std::span<const Value> a, std::span<std::uint8_t> active) const override {
    active[0] = data_active_[a[1]];
    active[1] = control_active_[a[0]];
  }

 private:
  std::array<std::uint8_t, 16> table_{};
  std::array<std::uint8_t, 4> data_active_{}, control_active_{};
};

BlockKind tristate(const char* name, const char* summary,
                   std::initializer_list<std::string_view> rows) {
  auto table = table_from_rows(v4::kNames, rows);
  return BlockKind{name, summary, 2, 2,
                   [table](const BlockSpec& spec, Diagnostics& diags) -> std::unique_ptr<Block> {
                     const LogicSystem& v = *verilog4_system();
                     if (!require_params(spec, 0, diags) || !require_systems(spec, v, v, diags))
                       return nullptr;
                     return std::make_unique<TristateBlock>(table);
                   }};
}

// Rows: data 0 1 x z; columns: control 0 1 x z.
const BlockRegistrar kBufif1{tristate("bufif1", "Verilog tri-state buffer, active-high control",
                                      {"z0xx", "z1xx", "zxxx", "zxxx"})};
const BlockRegistrar kBufif0{tristate("bufif0", "Verilog tri-state buffer, active-low control",
                                      {"0zxx", "1zxx", "xzxx", "xzxx"})};
const BlockRegistrar kNotif1{tristate("notif1", "Verilog tri-state inverter, active-high control",
                                      {"z1xx", "z0xx", "zxxx", "zxxx"})};
const BlockRegistrar kNotif0{tristate("notif0", "Verilog tri-state inverter, active-low control",
                                      {"1zxx", "0zxx", "xzxx", "xzxx"})};

}  // namespace
}  // namespace mvl::logic
