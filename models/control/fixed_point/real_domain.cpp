// The IEEE double domain `real` (issue 5 item 1): the reference against which fixed-point words
// are judged. Codes are bit patterns, so the engine compares values exactly (a tact that changes
// nothing changes no bit).
#include "models/control/fixed_point/real_domain.hpp"

#include <fmt/format.h>

#include <charconv>

#include "engine/domain_library.hpp"

namespace mvl::control {

std::string RealDomain::format(Value v) const { return fmt::format("{}", real_value(v)); }

std::optional<Value> RealDomain::parse(std::string_view text) const {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double v = 0;
  const auto* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (r.ec != std::errc() || r.ptr != end || text.empty()) return std::nullopt;
  return real_code(v);
}

std::shared_ptr<const RealDomain> real_domain() {
  static const auto d = std::make_shared<const RealDomain>("real");
  return d;
}

namespace {
const DomainRegistrar kReal{
    {real_domain(), "IEEE 754 double (code = bit pattern), the reference of sampled-data models"}};
}  // namespace

}  // namespace mvl::control
