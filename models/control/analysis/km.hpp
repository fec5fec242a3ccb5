#pragma once
// The methodical error of the integration schemes (spec adequacy.md, "Numerical integration
// schemes"): W_scheme(jw) = (1/jw) mu/(1 + j nu), G = jw W_scheme (for rk4, the double integrator:
// G = (jw)^2 W_rk-2), K_m = |1 - G| and its phase arg(1 - G), from the closed forms.
#include <complex>

#include "models/control/system/scheme.hpp"

namespace mvl::control {

struct MuNu {
  double mu, nu;
};
// The closed forms of mu and nu at wbar = w T (nu = 0 except for rect).
MuNu scheme_mu_nu(Scheme s, double wbar);
// G = mu / (1 + j nu).
std::complex<double> scheme_gain(Scheme s, double wbar);

struct KmPoint {
  double wbar;
  double km;         // |1 - G| (infinite at a pole of the scheme)
  double phase_deg;  // arg(1 - G) in (-180, 180]; 180 where mu > 1 and nu = 0
};
KmPoint methodical_error(Scheme s, double wbar);

}  // namespace mvl::control
