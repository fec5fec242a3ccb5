// Integrator substitution (spec adequacy.md, "Digital model of W(p) = C(p)/D(p) by integrator
// substitution"): every analog integrator 1/p becomes the scheme's digital integrator
// T sum b_i z^-i / (1 - z^-k), i.e. p -> P(z)/Q(z); W(P/Q) is cleared of fractions by Q^n.
#include "models/control/analysis/substitution.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace mvl::control {

std::complex<double> ZTransfer::at(std::complex<double> z) const {
  return evaluate(num, z) / evaluate(den, z);
}

std::complex<double> ZTransfer::response(double w, double T) const {
  return at(std::polar(1.0, w * T));
}

ZTransfer substitute_map(const ContinuousSystem& sys, const Poly& p_num, const Poly& p_den) {
  int n = degree(sys.d);
  ZTransfer h;
  if (n < 0) return h;
  auto N = static_cast<std::size_t>(n);
  // powers P^i and Q^i, i = 0..n
  std::vector<Poly> pp(N + 1), qq(N + 1);
  pp[0] = qq[0] = {1.0};
  for (std::size_t i = 1; i <= N; ++i) {
    pp[i] = multiply(pp[i - 1], p_num);
    qq[i] = multiply(qq[i - 1], p_den);
  }
  for (std::size_t i = 0; i <= N; ++i) {
    Poly term = multiply(pp[i], qq[N - i]);
    if (i < sys.c.size()) h.num = add(h.num, scale(term, sys.c[i]));
    h.den = add(h.den, scale(term, sys.d[i]));
  }
  h.den = trim(h.den);
  h.num = trim(h.num);
  if (!h.den.empty()) {
    double lead = h.den.back();
    h.num = scale(h.num, 1.0 / lead);
    h.den = scale(h.den, 1.0 / lead);
  }
  return h;
}

void scheme_map(Scheme s, double T, Poly& p_num, Poly& p_den) {
  SchemeCoefficients sc = coefficients(s);
  auto k = static_cast<std::size_t>(sc.k);
  p_num.assign(k + 1, 0.0);
  p_num[0] = -1.0;
  p_num[k] = 1.0;
  p_den.assign(std::max(k, sc.b.size() - 1) + 1, 0.0);
  for (std::size_t i = 0; i < sc.b.size(); ++i) p_den[k - i] += T * sc.b[i];
}

ZTransfer substitute(const ContinuousSystem& sys, Scheme s, double T) {
  if (s == Scheme::rk4) return {};
  Poly p_num, p_den;
  scheme_map(s, T, p_num, p_den);
  return substitute_map(sys, p_num, p_den);
}

std::complex<double> substitution_response(const ContinuousSystem& sys, Scheme s, double w,
                                           double T) {
  Poly p_num, p_den;
  scheme_map(s, T, p_num, p_den);
  std::complex<double> z = std::polar(1.0, w * T);
  std::complex<double> p = evaluate(p_num, z) / evaluate(p_den, z);
  return evaluate(sys.c, p) / evaluate(sys.d, p);
}

namespace {

// Roots of a complex polynomial (ascending powers) by its companion matrix.
std::vector<std::complex<double>> complex_roots(std::vector<std::complex<double>> p) {
  while (!p.empty() && p.back() == 0.0) p.pop_back();
  std::vector<std::complex<double>> out;
  if (p.size() < 2) return out;
  int m = static_cast<int>(p.size()) - 1;
  Eigen::MatrixXcd c = Eigen::MatrixXcd::Zero(m, m);
  for (int i = 1; i < m; ++i) c(i, i - 1) = 1.0;
  for (int i = 0; i < m; ++i) c(i, m - 1) = -p[static_cast<std::size_t>(i)] / p.back();
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(c, false);
  for (int i = 0; i < m; ++i) out.push_back(solver.eigenvalues()[i]);
  return out;
}

}  // namespace

std::vector<std::complex<double>> substitution_poles(const ContinuousSystem& sys, Scheme s,
                                                     double T) {
  std::vector<std::complex<double>> out;
  if (s == Scheme::rk4) return out;
  Poly p_num, p_den;
  scheme_map(s, T, p_num, p_den);
  std::size_t len = std::max(p_num.size(), p_den.size());
  for (const auto& pole : roots(sys.d)) {
    std::vector<std::complex<double>> q(len, 0.0);
    for (std::size_t i = 0; i < p_num.size(); ++i) q[i] += p_num[i];
    for (std::size_t i = 0; i < p_den.size(); ++i) q[i] -= pole * p_den[i];
    for (const auto& r : complex_roots(q)) out.push_back(r);
  }
  return out;
}

std::vector<std::complex<double>> poles(const ZTransfer& h) { return roots(h.den); }

double pole_radius(const ZTransfer& h) {
  double r = 0.0;
  for (const auto& p : poles(h)) r = std::max(r, std::abs(p));
  return r;
}

}  // namespace mvl::control
