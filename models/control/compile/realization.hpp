#pragma once
// The continuous state-space realization x' = A x + B f, y = C x + D f of a system in one of the
// spec's two forms (adequacy.md, "The worked example"):
//   companion (the seed's SpDr, eq. 6): x_k' = x_{k+1} + b_k f (k < n), x_n' = -sum d_i x_{i+1}
//       + b_n f with D(p) monic, y = x_1 + b_0 f (b_0 = c_n, zero for a strictly proper W);
//   cascade (the seed's PSEZv, repaired eq. 7): one first- or second-order link after the other,
//       each realized as the spec says (g = feedthrough, beta1, beta2), chained by substituting the
//       previous link's output expression.
// State i (0-based) is x_{i+1}: x_1 is the output state, x_n the state the input reaches first.
// The groups are the elementary links whose algebraic loops the implicit policy solves: the whole
// system for the companion form, one group per link for the cascade, in order from the input.
#include <optional>
#include <string>
#include <vector>

#include "engine/diagnostic.hpp"
#include "models/control/system/continuous_system.hpp"

namespace mvl::control {

enum class Realization { companion, cascade };
std::optional<Realization> parse_realization(std::string_view name);
const char* realization_name(Realization r);

// The state equations of a realization (named apart from c2d.hpp's StateSpace: one name for two
// classes in one namespace is an ODR violation, and the linker then picks one destructor).
struct RealizedStateSpace {
  std::size_t n = 0;
  std::vector<double> a;  // n x n by rows: a[i*n + j]
  std::vector<double> b, c;
  double d = 0;
  std::vector<std::vector<std::size_t>> groups;  // from the input
  double at(std::size_t i, std::size_t j) const { return a[i * n + j]; }
  // C (sI - A)^-1 B + D, for tests against W(s).
  std::complex<double> response(std::complex<double> s) const;
};

// nullopt + an E008 diagnostic when the form is not available (cascade of a system given as C/D
// only, a link of degree > 2 or not proper, an improper W).
std::optional<RealizedStateSpace> realize(const ContinuousSystem& sys, Realization r,
                                          Diagnostics& diags);

}  // namespace mvl::control
