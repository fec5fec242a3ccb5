#pragma once
// A continuous (analog) linear system W(p) = C(p)/D(p), optionally in product form from the
// input (spec adequacy.md, "The worked example"), the built-in altitude channel W_h, and the
// system file reader (format: netlists/FORMAT.md, section "Continuous systems (.tf)").
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "engine/diagnostic.hpp"
#include "models/control/system/polynomial.hpp"

namespace mvl::control {

struct Link {  // a first- or second-order link, den degree 1 or 2
  Poly num, den;
};

struct ContinuousSystem {
  std::string name;
  Poly c, d;                // W(p) = C(p)/D(p): c0..cm, d0..dn
  std::vector<Link> links;  // product form, in order FROM THE INPUT; empty when given as C/D only
  std::complex<double> response(double w) const;  // W(jw)
  int order() const { return degree(d); }
};

// The system whose C and D are the expanded product of `links` (kept in `links`).
ContinuousSystem from_links(std::string name, std::vector<Link> links);

// The altitude channel W_h of the spec (7th order, product form with its expansion).
const ContinuousSystem& wh_system();

// "wh" or a file path: nullopt + diagnostics with file:line:column on error; checks a proper
// transfer function (deg C <= deg D), a nonzero leading coefficient d_n, link degrees.
std::optional<ContinuousSystem> load_system(const std::string& name_or_path, Diagnostics& diags);
// The same from text (`file` names it in diagnostics).
std::optional<ContinuousSystem> parse_system(const std::string& text, const std::string& file,
                                             Diagnostics& diags);

// b1..bn of the companion form (spec, variant "companion", the seed's SpDr, eq. 6), with D made
// monic: b_k = c_{n-k} - sum_{i<k} d_{n-k+i} b_i (c, d divided by d_n).
std::vector<double> companion_b(const ContinuousSystem& sys);

// Geometric-mean natural frequency Omega = (d0/dn)^(1/n).
double omega_mean(const ContinuousSystem& sys);

// Nyquist choice: the smallest w beyond which |W(jw)| stays below `threshold` (scanned on a
// logarithmic grid up to a frequency far above every pole and zero, then refined by bisection);
// 0 when |W| is below it everywhere; w_kv = 2 * this.
double nyquist_w(const ContinuousSystem& sys, double threshold);

}  // namespace mvl::control
