#pragma once
// The folds of the Boolean gates, over whatever word holds their bits: one 0/1 code per Value
// (the scalar engine's dense sweep) or 64 patterns per word (the parallel engine). A gate is
// unit, folded with each argument, then complemented by the caller's flip for nand, nor, xnor
// and inv (and with one argument is buf or inv).
#include <cstdint>

namespace mvl {

struct AndFold {
  static constexpr std::uint64_t kUnit = ~std::uint64_t{0};
  static std::uint64_t apply(std::uint64_t a, std::uint64_t b) { return a & b; }
};
struct OrFold {
  static constexpr std::uint64_t kUnit = 0;
  static std::uint64_t apply(std::uint64_t a, std::uint64_t b) { return a | b; }
};
struct XorFold {
  static constexpr std::uint64_t kUnit = 0;
  static std::uint64_t apply(std::uint64_t a, std::uint64_t b) { return a ^ b; }
};

}  // namespace mvl
