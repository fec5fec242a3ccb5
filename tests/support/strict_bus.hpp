#pragma once
// A strict tri-state bus {0, 1, Z} for the tests of nodes with several drivers: Z is the
// identity, equal values stay, 0 with 1 conflicts.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/domain.hpp"

namespace mvl::test {

inline std::shared_ptr<EnumDomain> strict_bus() {
  std::string why;
  auto d = make_enum_domain("bus3", {"0", "1", "Z"}, &why);
  const auto C = TableResolution::kConflict;
  d->set_resolution(std::make_shared<TableResolution>(
      3, 2, std::vector<std::uint16_t>{0, C, 0, C, 1, 1, 0, 1, 2}));
  return d;
}

}  // namespace mvl::test
