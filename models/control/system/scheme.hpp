#pragma once
// The numerical integration schemes of the spec (adequacy.md, "Numerical integration schemes").
#include <optional>
#include <string_view>
#include <vector>

namespace mvl::control {

enum class Scheme { rect, trap, simp13, simp38, weddle, rk4 };

inline constexpr Scheme kAllSchemes[] = {Scheme::rect,   Scheme::trap,   Scheme::simp13,
                                         Scheme::simp38, Scheme::weddle, Scheme::rk4};

std::optional<Scheme> parse_scheme(std::string_view name);
const char* scheme_name(Scheme s);
// "rect, trap, simp13, simp38, weddle, rk4"
const char* scheme_names();

// The scheme as y[n] = y[n-k] + T * sum_{i=0..m} b_i x[n-i]: k and b (not for rk4: {0, {}}).
struct SchemeCoefficients {
  int k;
  std::vector<double> b;
};
SchemeCoefficients coefficients(Scheme s);

}  // namespace mvl::control
