// The peers' checksum fold: h = ((h ^ w) * 0x9E3779B97F4A7C15) ^ (... >> 29), per 64-bit chunk.
#include "engine/simulate/output_checksum.hpp"

#include <fmt/format.h>

namespace mvl {

void OutputChecksum::add(std::string_view outputs) {
  // No outputs: no chunk, h unchanged (as benchlib.words_of_output_string).
  for (std::size_t begin = 0; begin < outputs.size(); begin += 64) {
    std::uint64_t w = 0;
    for (std::size_t k = 0; k < 64; ++k) {
      const std::size_t i = begin + k;
      w = (w << 1) | (i < outputs.size() && outputs[i] == '1' ? 1u : 0u);
    }
    add_chunk(w);
  }
}

std::string OutputChecksum::hex() const { return fmt::format("{:016x}", h_); }

}  // namespace mvl
