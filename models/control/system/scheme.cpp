// The integration schemes of spec adequacy.md ("Numerical integration schemes") as linear
// multistep formulas y[n] = y[n-k] + T sum_i b_i x[n-i]; rk4 (the double integrator) has no such
// single-integrator form and is handled by the K_m closed forms only.
#include "models/control/system/scheme.hpp"

namespace mvl::control {

std::optional<Scheme> parse_scheme(std::string_view name) {
  for (Scheme s : kAllSchemes)
    if (name == scheme_name(s)) return s;
  return std::nullopt;
}

const char* scheme_name(Scheme s) {
  switch (s) {
    case Scheme::rect:
      return "rect";
    case Scheme::trap:
      return "trap";
    case Scheme::simp13:
      return "simp13";
    case Scheme::simp38:
      return "simp38";
    case Scheme::weddle:
      return "weddle";
    case Scheme::rk4:
      return "rk4";
  }
  return "?";
}

const char* scheme_names() { return "rect, trap, simp13, simp38, weddle, rk4"; }

SchemeCoefficients coefficients(Scheme s) {
  switch (s) {
    case Scheme::rect:
      return {1, {0.0, 1.0}};
    case Scheme::trap:
      return {1, {0.5, 0.5}};
    case Scheme::simp13:
      return {2, {1.0 / 3, 4.0 / 3, 1.0 / 3}};
    case Scheme::simp38:
      return {3, {3.0 / 8, 9.0 / 8, 9.0 / 8, 3.0 / 8}};
    case Scheme::weddle:
      return {6, {0.3, 1.5, 0.3, 1.8, 0.3, 1.5, 0.3}};
    case Scheme::rk4:
      return {0, {}};
  }
  return {0, {}};
}

}  // namespace mvl::control
