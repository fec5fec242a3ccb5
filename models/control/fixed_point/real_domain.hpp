#pragma once
// The reference domain `real`: IEEE 754 double precision, one variable per signal. The value code
// is the double's bit pattern (so code 0 is +0.0 and every pattern is a value: size() = 0, that is
// 2^64). format() writes the shortest decimal that reads back to the same double; parse() reads
// any decimal or "inf"/"nan".
#include <bit>
#include <memory>

#include "engine/domain.hpp"

namespace mvl::control {

inline Value real_code(double v) { return std::bit_cast<Value>(v); }
inline double real_value(Value code) { return std::bit_cast<double>(code); }

class RealDomain final : public Domain {
 public:
  explicit RealDomain(std::string name) : Domain(std::move(name)) {}
  std::uint64_t size() const override { return 0; }
  std::string format(Value v) const override;
  std::optional<Value> parse(std::string_view text) const override;
};

// The built-in `real` domain (registered in the domain library).
std::shared_ptr<const RealDomain> real_domain();

}  // namespace mvl::control
