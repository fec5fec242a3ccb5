#pragma once
// The standard discretizations of a whole W(p), as references beside the integrator
// substitution models (issue 5, item 4): zoh, foh (triangle hold), tustin, tustin with prewarp
// at w_c, matched pole-zero, forward and backward Euler.
#include <optional>
#include <string_view>

#include "models/control/analysis/substitution.hpp"

namespace mvl::control {

enum class C2dMethod { zoh, foh, tustin, prewarp, matched, euler, backward };

inline constexpr C2dMethod kAllC2dMethods[] = {
    C2dMethod::zoh,     C2dMethod::foh,   C2dMethod::tustin,  C2dMethod::prewarp,
    C2dMethod::matched, C2dMethod::euler, C2dMethod::backward};

std::optional<C2dMethod> parse_c2d_method(std::string_view name);
const char* c2d_method_name(C2dMethod m);
const char* c2d_method_names();  // "zoh, foh, tustin, prewarp, matched, euler, backward"

// H(z) of W discretized with period T; w_c is the prewarp frequency (used by prewarp only; it
// must satisfy 0 < w_c T < pi). matched maps poles and finite zeros by exp(pT), puts the zeros
// at infinity at z = -1 and matches the gain at p = 0 (or, with a pole or zero at 0, at
// p = j w_c).
ZTransfer discretize(const ContinuousSystem& sys, C2dMethod m, double T, double w_c);

// Controllable canonical state space of W (monic D): x' = A x + B u, y = C x + Du, with
// A the companion matrix of D (last row -d0..-d_{n-1}), B = e_n. Row-major n x n A.
struct StateSpace {
  int n = 0;
  std::vector<double> a, b, c;  // a: n*n row-major; b, c: n
  double d = 0;
};
StateSpace canonical_state_space(const ContinuousSystem& sys);

}  // namespace mvl::control
