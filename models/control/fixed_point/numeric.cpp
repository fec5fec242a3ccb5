// The numeric formats of the control blocks and their exact linear core (numeric.hpp; issue 5
// item 1). Over q words, one rounding per block: the MAC of a DSP with a wide accumulator.
#include "models/control/fixed_point/numeric.hpp"

#include <algorithm>
#include <cmath>

#include "models/control/fixed_point/q_domain.hpp"
#include "models/control/fixed_point/real_domain.hpp"

namespace mvl::control {

std::optional<NumFormat> numeric_format(const Domain& d) {
  if (dynamic_cast<const RealDomain*>(&d)) return NumFormat{};
  if (const auto* q = dynamic_cast<const QDomain*>(&d)) return NumFormat{false, q->qformat()};
  return std::nullopt;
}

double to_double(const NumFormat& f, Value code) {
  return f.real ? real_value(code) : f.q.to_double(code);
}

QFit from_double(const NumFormat& f, double x) {
  if (f.real) return {real_code(x), std::isfinite(x) ? QStatus::ok : QStatus::sat};
  return fit_double(x, f.q);
}

std::optional<LinearForm> LinearForm::make(std::vector<double> k, std::vector<NumFormat> in,
                                           NumFormat out) {
  LinearForm l;
  l.k_ = std::move(k);
  l.in_ = std::move(in);
  l.out_ = out;
  if (!out.real) {
    int max_frac = 0;
    for (const auto& f : l.in_) max_frac = std::max(max_frac, static_cast<int>(f.q.n));
    l.scale_ = max_frac + static_cast<int>(out.q.n);
    for (std::size_t i = 0; i < l.k_.size(); ++i) {
      const auto kq = quantize_coefficient(l.k_[i], out.q.n, out.q.rounding);
      if (!kq) return std::nullopt;
      l.kq_.push_back(*kq);
      l.align_.push_back(max_frac - static_cast<int>(l.in_[i].q.n));
    }
  }
  return l;
}

QFit LinearForm::eval(std::span<const Value> args) const {
  if (out_.real) {
    double s = 0;
    for (std::size_t i = 0; i < k_.size(); ++i) s += k_[i] * real_value(args[i]);
    return {real_code(s), std::isfinite(s) ? QStatus::ok : QStatus::sat};
  }
  // |x| < 2^63, |k| < 2^62, aligned by at most 63 bits: a term may pass 2^127, so accumulate with
  // overflow checks and report an overflowing accumulator as out of range (its sign kept).
  Int128 sum = 0;
  for (std::size_t i = 0; i < kq_.size(); ++i) {
    Int128 term = static_cast<Int128>(in_[i].q.to_int(args[i])) * kq_[i];
    const int a = align_[i];
    if (a > 0) {
      if (term != 0 && (a >= 64 || (term > 0 ? term : -term) >= (Int128{1} << (126 - a))))
        return fit(term > 0 ? (Int128{1} << 120) : -(Int128{1} << 120), 0, out_.q);
      term *= Int128{1} << a;
    }
    if (__builtin_add_overflow(sum, term, &sum))
      return fit(term > 0 ? (Int128{1} << 120) : -(Int128{1} << 120), 0, out_.q);
  }
  return fit(sum, scale_, out_.q);
}

std::vector<double> LinearForm::effective_coefficients() const {
  if (out_.real) return k_;
  std::vector<double> e;
  for (auto kq : kq_) e.push_back(std::ldexp(static_cast<double>(kq), -static_cast<int>(out_.q.n)));
  return e;
}

}  // namespace mvl::control
