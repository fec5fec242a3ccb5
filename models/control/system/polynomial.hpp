#pragma once
// Real polynomials by ascending powers (spec adequacy.md: C(p), D(p) and the z-domain models).
#include <complex>
#include <vector>

namespace mvl::control {

using Poly = std::vector<double>;  // p[0] + p[1] s + p[2] s^2 + ...

// Degree after dropping trailing (highest-power) zero coefficients; -1 for the zero polynomial.
int degree(const Poly& p);
// The same polynomial without trailing zero coefficients (the zero polynomial becomes {}).
Poly trim(Poly p);
Poly multiply(const Poly& a, const Poly& b);
Poly add(const Poly& a, const Poly& b);
Poly scale(const Poly& p, double k);
// Horner evaluation.
std::complex<double> evaluate(const Poly& p, std::complex<double> x);
// Complex polynomial from its roots and leading coefficient (lead * prod (x - r)); the imaginary
// parts cancel for conjugate pairs, so callers take the real part.
std::vector<std::complex<double>> from_roots(const std::vector<std::complex<double>>& r,
                                             std::complex<double> lead = 1.0);
// The roots (eigenvalues of the companion matrix, Eigen); {} for a constant polynomial.
std::vector<std::complex<double>> roots(const Poly& p);

}  // namespace mvl::control
