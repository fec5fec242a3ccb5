#pragma once
// Stimulus files: one line per tact, the values of every input in declaration order.
//   - A line of one token with exactly one character per input, each a value name of its input's
//     domain: the 0/1 strings of ../shared/peers/gen_stim.py ("10111").
//   - Otherwise whitespace-separated value names, one per input ("lo hi 1").
// Blank lines and lines starting with '#' are skipped; CR before LF is ignored. Errors: E001 (a
// line with the wrong number of values), E010 (a value outside its input's domain), with
// file:line:column; every bad line is reported, up to 20 errors. The format is documented in
// netlists/FORMAT.md, "Stimulus files".
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/diagnostic.hpp"
#include "engine/network.hpp"
#include "engine/value.hpp"

namespace mvl {

// The values of every tact, in tact order. Stored one byte per value when every input's domain
// has at most 256 values (a line of 0/1 then costs a byte per input, not a Value), else as Values.
class Stimulus {
 public:
  explicit Stimulus(std::size_t width = 0, bool bytes = true) : width_(width), bytes_(bytes) {}
  // Whether every input's domain fits a byte.
  static bool fits_bytes(const Network& net);

  std::size_t width() const { return width_; }
  std::size_t tacts() const { return width_ == 0 ? 0 : size() / width_; }
  Value value(std::size_t t, std::size_t input) const {
    const std::size_t at = t * width_ + input;
    return bytes_ ? narrow_[at] : wide_[at];
  }
  // Tact t's values, decoded into this object's buffer: valid until the next call.
  std::span<const Value> tact(std::size_t t) const;
  // Appends a tact (width values; each must fit a byte when bytes).
  void append(std::span<const Value> row);
  void reserve_tacts(std::size_t tacts);

 private:
  std::size_t size() const { return bytes_ ? narrow_.size() : wide_.size(); }
  std::size_t width_;
  bool bytes_;
  std::vector<std::uint8_t> narrow_;
  std::vector<Value> wide_;
  mutable std::vector<Value> row_;
};

std::optional<Stimulus> parse_stimulus(std::string_view text, const std::string& file,
                                       const Network& net, Diagnostics& diags);

}  // namespace mvl
