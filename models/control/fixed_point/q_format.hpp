#pragma once
// Signed fixed-point words Qm.n (issue 5 item 1): m integer bits, n fraction bits and a sign bit,
// w = m + n + 1 <= 64 bits, two's complement. The value of a word with integer code I is I / 2^n;
// the Value code holds the w low bits of I (so code 0 is 0.0). Results of arithmetic are computed
// exactly (128-bit integers) and then fitted to the output format once: rounded to n fraction bits
// (`nearest`: to the nearest, ties away from zero; `truncate`: towards minus infinity, i.e. the
// dropped bits of two's complement) and brought into range (`saturate`: clamp to the extreme
// words; `wrap`: keep the w low bits). The status of a fit says whether the range was exceeded.
#include <cstdint>
#include <optional>
#include <string>

#include "engine/value.hpp"

namespace mvl::control {

enum class Rounding : std::uint8_t { nearest, truncate };
enum class Overflow : std::uint8_t { saturate, wrap };
// The status signal of an arithmetic block: codes of the domain `qstatus` = {ok, sat, wrap}.
enum class QStatus : std::uint8_t { ok = 0, sat = 1, wrap = 2 };

// GCC/Clang extension (the typedef silences -Wpedantic): exact products of two 64-bit words.
__extension__ typedef __int128 Int128;
__extension__ typedef unsigned __int128 UInt128;

struct QFormat {
  std::uint32_t m = 0, n = 0;
  Rounding rounding = Rounding::nearest;
  Overflow overflow = Overflow::saturate;

  std::uint32_t width() const { return m + n + 1; }
  std::int64_t max_int() const {
    return static_cast<std::int64_t>((~std::uint64_t{0}) >> (64 - m - n));
  }
  std::int64_t min_int() const { return -max_int() - 1; }
  // The two's complement integer of a code, and back (the w low bits).
  std::int64_t to_int(Value code) const;
  Value to_code(std::int64_t i) const;
  double to_double(Value code) const;
  // "q(3,12,nearest,saturate)"
  std::string describe() const;
  bool operator==(const QFormat&) const = default;
};

struct QFit {
  Value code = 0;
  QStatus status = QStatus::ok;
};

// The exact value v / 2^scale (scale may exceed 64: products) fitted to `f`.
QFit fit(Int128 v, int scale, const QFormat& f);
// A real number fitted to `f` (non-finite: saturates/wraps as +-infinity would; nan gives 0, sat).
QFit fit_double(double x, const QFormat& f);
// The integer round(x * 2^frac) by the rounding of f, or nullopt when it does not fit in 63 bits;
// used for block coefficients, which carry the fraction bits of their block's output.
std::optional<std::int64_t> quantize_coefficient(double x, std::uint32_t frac, Rounding r);
// Exact decimal text of the word (a dyadic number has at most n fraction digits).
std::string format_q(Value code, const QFormat& f);

}  // namespace mvl::control
