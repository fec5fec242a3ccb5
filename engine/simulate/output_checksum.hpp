#pragma once
// The output checksum of ../shared/peers/README.md ("Checksum"), so that a run can be compared
// with Icarus Verilog and Verilator on the same stimulus: per tact, the output string (character
// j = output j) padded with '0' to a multiple of 64 characters, each 64-character chunk read as a
// binary number (first character = MSB, '1' = 1, anything else = 0) and folded into h.
#include <cstdint>
#include <string>
#include <string_view>

namespace mvl {

class OutputChecksum {
 public:
  void add(std::string_view outputs);
  // One 64-character chunk already read as its binary number (what add() folds per chunk).
  void add_chunk(std::uint64_t w) {
    h_ = (h_ ^ w) * 0x9E3779B97F4A7C15ull;
    h_ ^= h_ >> 29;
  }
  std::uint64_t value() const { return h_; }
  std::string hex() const;  // 16 lower-case hex digits

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ull;
};

}  // namespace mvl
