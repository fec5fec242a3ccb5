#pragma once
// The digital model of W(p) by integrator substitution p -> p(z) of a scheme (spec adequacy.md,
// "Digital model ... by integrator substitution"), as a rational function in z.
#include <complex>
#include <vector>

#include "models/control/system/continuous_system.hpp"
#include "models/control/system/scheme.hpp"

namespace mvl::control {

// H(z) = num(z)/den(z), ascending powers of z.
struct ZTransfer {
  Poly num, den;
  std::complex<double> at(std::complex<double> z) const;
  // H(exp(+j w T)).
  std::complex<double> response(double w, double T) const;
};

// W(p(z)) with p(z) = (1 - z^-k) / (T sum_i b_i z^-i); rk4 is not a single-integrator scheme and
// is rejected (the result is empty: num = den = {}).
ZTransfer substitute(const ContinuousSystem& sys, Scheme s, double T);

// W(P(z)/Q(z)) for any rational map p -> P(z)/Q(z) (Tustin, Euler, the schemes):
// num = sum c_i P^i Q^(n-i), den = sum d_i P^i Q^(n-i), scaled to a monic den.
ZTransfer substitute_map(const ContinuousSystem& sys, const Poly& p_num, const Poly& p_den);
// The scheme's map p(z) = P(z)/Q(z): P = z^k - 1, Q = T sum_i b_i z^(k-i) (not rk4).
void scheme_map(Scheme s, double T, Poly& p_num, Poly& p_den);

// The substitution model's frequency response evaluated as W(p(e^{jwT})) directly. The expanded
// polynomials of substitute() have their roots clustered near z = 1 when w_kv is high, and
// evaluating them there loses digits (relative 1e-8 at w_kv = 300 for W_h, 1e-5 at 1000); this
// form is accurate to rounding and is what N(jw) uses.
std::complex<double> substitution_response(const ContinuousSystem& sys, Scheme s, double w,
                                           double T);

// The poles of the substitution model computed pole by pole (each pole s_i of W gives the k
// roots of P(z) - s_i Q(z)): better conditioned than the roots of the expanded den.
std::vector<std::complex<double>> substitution_poles(const ContinuousSystem& sys, Scheme s,
                                                     double T);

// The poles (roots of den) and the largest pole modulus; stable when the radius is < 1.
std::vector<std::complex<double>> poles(const ZTransfer& h);
double pole_radius(const ZTransfer& h);

}  // namespace mvl::control
