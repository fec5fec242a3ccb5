// Fixed-point arithmetic of Qm.n words (issue 5 item 1; format in q_format.hpp). fit() is the one
// place where rounding and overflow happen, so every block rounds exactly once, after an exact
// computation in 128-bit integers; tests compare it with independent integer arithmetic.
#include "models/control/fixed_point/q_format.hpp"

#include <fmt/format.h>

#include <cmath>

namespace mvl::control {

std::int64_t QFormat::to_int(Value code) const {
  const std::uint32_t w = width();
  if (w == 64) return static_cast<std::int64_t>(code);
  const Value sign = Value{1} << (w - 1);
  const Value low = code & ((Value{1} << w) - 1);
  return static_cast<std::int64_t>(low ^ sign) - static_cast<std::int64_t>(sign);
}

Value QFormat::to_code(std::int64_t i) const {
  const std::uint32_t w = width();
  const auto u = static_cast<Value>(i);
  return w == 64 ? u : u & ((Value{1} << w) - 1);
}

double QFormat::to_double(Value code) const {
  return std::ldexp(static_cast<double>(to_int(code)), -static_cast<int>(n));
}

std::string QFormat::describe() const {
  return fmt::format("q({},{},{},{})", m, n, rounding == Rounding::nearest ? "nearest" : "truncate",
                     overflow == Overflow::saturate ? "saturate" : "wrap");
}

namespace {

// v / 2^shift rounded to an integer (shift > 0).
Int128 round_shift(Int128 v, int shift, Rounding r) {
  if (shift >= 127) return (r == Rounding::truncate && v < 0) ? -1 : 0;
  if (r == Rounding::truncate) return v >> shift;  // arithmetic shift: floor
  const Int128 half = Int128{1} << (shift - 1);
  if (v >= 0) return (v + half) >> shift;
  return -((-v + half) >> shift);  // ties away from zero, symmetric
}

QFit out_of_range(Int128 q, const QFormat& f) {
  if (f.overflow == Overflow::saturate)
    return {f.to_code(q > 0 ? f.max_int() : f.min_int()), QStatus::sat};
  return {f.to_code(static_cast<std::int64_t>(static_cast<std::uint64_t>(q))), QStatus::wrap};
}

}  // namespace

QFit fit(Int128 v, int scale, const QFormat& f) {
  const int shift = scale - static_cast<int>(f.n);
  Int128 q = v;
  if (shift > 0) {
    q = round_shift(v, shift, f.rounding);
  } else if (shift < 0) {
    if (shift < -120) return v == 0 ? QFit{0, QStatus::ok} : out_of_range(v, f);
    const Int128 limit = (Int128{1} << (126 + shift));
    if (v >= limit || v <= -limit) return out_of_range(v, f);  // sign kept, magnitude huge
    q = v * (Int128{1} << -shift);
  }
  if (q > f.max_int() || q < f.min_int()) return out_of_range(q, f);
  return {f.to_code(static_cast<std::int64_t>(q)), QStatus::ok};
}

QFit fit_double(double x, const QFormat& f) {
  if (std::isnan(x)) return {0, QStatus::sat};
  if (std::isinf(x)) return out_of_range(x > 0 ? 1 : -1, f);
  if (x == 0) return {0, QStatus::ok};
  // x = mant * 2^(e - 53) exactly, mant a 53-bit integer: fit that exact dyadic number.
  int e = 0;
  const double fr = std::frexp(x, &e);
  const auto mant = static_cast<std::int64_t>(std::ldexp(fr, 53));
  return fit(static_cast<Int128>(mant), 53 - e, f);
}

std::optional<std::int64_t> quantize_coefficient(double x, std::uint32_t frac, Rounding r) {
  if (!std::isfinite(x)) return std::nullopt;
  const double s = std::ldexp(x, static_cast<int>(frac));
  const double q = r == Rounding::nearest ? std::round(s) : std::floor(s);
  if (std::fabs(q) >= 0x1p62) return std::nullopt;
  return static_cast<std::int64_t>(q);
}

std::string format_q(Value code, const QFormat& f) {
  const std::int64_t i = f.to_int(code);
  // |i| as unsigned (min_int of 64 bits has no positive int64).
  const std::uint64_t a =
      i < 0 ? ~static_cast<std::uint64_t>(i) + 1 : static_cast<std::uint64_t>(i);
  const std::uint64_t ip = f.n >= 64 ? 0 : a >> f.n;
  UInt128 frac = f.n == 0 ? 0 : (a & (f.n >= 64 ? ~0ULL : ((std::uint64_t{1} << f.n) - 1)));
  std::string s = i < 0 ? "-" : "";
  s += std::to_string(ip);
  if (frac != 0) {
    s += '.';
    const UInt128 mask = (static_cast<UInt128>(1) << f.n) - 1;
    while (frac != 0) {
      frac *= 10;
      s += static_cast<char>('0' + static_cast<int>(frac >> f.n));
      frac &= mask;
    }
  }
  return s;
}

}  // namespace mvl::control
