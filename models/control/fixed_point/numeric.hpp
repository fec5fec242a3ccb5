#pragma once
// What the control blocks compute over: a numeric domain is `real` (double) or a q(m,n) word.
// LinearForm is the exact core of every linear block (add, sub, gain, lincomb, integrators,
// linsolve): y = sum_i k_i x_i. Over `real` it is a double sum in argument order; over q words each
// coefficient is quantized once to the output's fraction bits (by the output's rounding), the
// products and their sum are exact 128-bit integers, and the sum is fitted to the output once.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "engine/domain.hpp"
#include "engine/value.hpp"
#include "models/control/fixed_point/q_format.hpp"

namespace mvl::control {

struct NumFormat {
  bool real = true;
  QFormat q;  // when !real
  bool operator==(const NumFormat&) const = default;
};

// The numeric format of a domain: real or a q word; nullopt for any other domain.
std::optional<NumFormat> numeric_format(const Domain& d);
double to_double(const NumFormat& f, Value code);
// A double into the format (q: one rounding, overflow by the format's mode).
QFit from_double(const NumFormat& f, double x);

class LinearForm {
 public:
  // Coefficients k[i] for arguments of formats in[i], result in `out`. Fails (nullopt) when a q
  // coefficient does not fit 62 bits at the output's fraction bits.
  static std::optional<LinearForm> make(std::vector<double> k, std::vector<NumFormat> in,
                                        NumFormat out);
  QFit eval(std::span<const Value> args) const;
  const std::vector<double>& coefficients() const { return k_; }
  // The coefficients as the hardware holds them (q: quantized), as doubles.
  std::vector<double> effective_coefficients() const;

 private:
  std::vector<double> k_;
  std::vector<std::int64_t> kq_;  // q: k * 2^n_out, quantized
  std::vector<int> align_;        // q: left shift of argument i to the common scale
  std::vector<NumFormat> in_;
  NumFormat out_;
  int scale_ = 0;  // q: fraction bits of the exact sum
};

}  // namespace mvl::control
