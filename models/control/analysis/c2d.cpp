// Standard discretizations of W(p) (issue 5, item 4). zoh and foh go through the controllable
// canonical state space and the matrix exponential of an augmented matrix (Van Loan), e.g. for
// zoh expm([[A, B], [0, 0]] T) = [[Phi, Gamma], [0, 1]]; foh adds the ramp block
// (Franklin-Powell). Their denominators are prod (z - exp(p_i T)); their numerators
// num(z) = H(z) den(z) (degree <= n) are recovered exactly from n+1 samples of H on a circle
// (an inverse DFT), which avoids the cancellation of subtracting characteristic polynomials.
// tustin, prewarp, euler and backward are rational substitutions p -> P(z)/Q(z).
#include "models/control/analysis/c2d.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <unsupported/Eigen/MatrixFunctions>

namespace mvl::control {

std::optional<C2dMethod> parse_c2d_method(std::string_view name) {
  for (C2dMethod m : kAllC2dMethods)
    if (name == c2d_method_name(m)) return m;
  return std::nullopt;
}

const char* c2d_method_name(C2dMethod m) {
  switch (m) {
    case C2dMethod::zoh:
      return "zoh";
    case C2dMethod::foh:
      return "foh";
    case C2dMethod::tustin:
      return "tustin";
    case C2dMethod::prewarp:
      return "prewarp";
    case C2dMethod::matched:
      return "matched";
    case C2dMethod::euler:
      return "euler";
    case C2dMethod::backward:
      return "backward";
  }
  return "?";
}

const char* c2d_method_names() { return "zoh, foh, tustin, prewarp, matched, euler, backward"; }

StateSpace canonical_state_space(const ContinuousSystem& sys) {
  StateSpace ss;
  int n = degree(sys.d);
  if (n < 1) return ss;
  auto N = static_cast<std::size_t>(n);
  double lead = sys.d[N];
  ss.n = n;
  ss.a.assign(N * N, 0.0);
  ss.b.assign(N, 0.0);
  ss.c.assign(N, 0.0);
  for (std::size_t i = 0; i + 1 < N; ++i) ss.a[i * N + i + 1] = 1.0;
  for (std::size_t j = 0; j < N; ++j) ss.a[(N - 1) * N + j] = -sys.d[j] / lead;
  ss.b[N - 1] = 1.0;
  // C(p)/D(p) = D_ff + (C - D_ff D)/D with the remainder of degree < n.
  double cn = N < sys.c.size() ? sys.c[N] / lead : 0.0;
  ss.d = cn;
  for (std::size_t j = 0; j < N; ++j) {
    double cj = j < sys.c.size() ? sys.c[j] / lead : 0.0;
    ss.c[j] = cj - cn * sys.d[j] / lead;
  }
  return ss;
}

namespace {

using Cx = std::complex<double>;

// The polynomial num (degree <= n) with num(z_k) = values[k] at z_k = r exp(j 2 pi (k + 1/2)/M),
// M = n + 1: an inverse DFT. The result is real for a real system; imaginary parts dropped.
Poly interpolate(const std::function<Cx(Cx)>& f, int n, double r) {
  int m = n + 1;
  std::vector<Cx> z(static_cast<std::size_t>(m)), v(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) {
    z[static_cast<std::size_t>(k)] = std::polar(r, 2 * M_PI * (k + 0.5) / m);
    v[static_cast<std::size_t>(k)] = f(z[static_cast<std::size_t>(k)]);
  }
  Poly out(static_cast<std::size_t>(m), 0.0);
  for (int i = 0; i < m; ++i) {
    Cx acc = 0;
    for (int k = 0; k < m; ++k)
      acc += v[static_cast<std::size_t>(k)] * std::pow(z[static_cast<std::size_t>(k)], -i);
    out[static_cast<std::size_t>(i)] = (acc / static_cast<double>(m)).real();
  }
  return out;
}

Poly real_from_roots(const std::vector<Cx>& r) {
  auto p = from_roots(r);
  Poly out;
  for (const auto& x : p) out.push_back(x.real());
  return out;
}

// Hold-equivalent discretization: H(z) = C (zI - Phi)^-1 (G1 + (z - 1) G2) + D.
ZTransfer hold_equivalent(const ContinuousSystem& sys, double T, bool first_order) {
  StateSpace ss = canonical_state_space(sys);
  int n = ss.n;
  int size = n + (first_order ? 2 : 1);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(size, size);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) m(i, j) = ss.a[static_cast<std::size_t>(i * n + j)];
    m(i, n) = ss.b[static_cast<std::size_t>(i)];
  }
  if (first_order) m(n, n + 1) = 1.0 / T;
  Eigen::MatrixXd e = (m * T).exp();
  Eigen::MatrixXd phi = e.topLeftCorner(n, n);
  Eigen::VectorXd g1 = e.block(0, n, n, 1);
  Eigen::VectorXd g2 =
      first_order ? Eigen::VectorXd(e.block(0, n + 1, n, 1)) : Eigen::VectorXd::Zero(n);
  Eigen::RowVectorXd c(n);
  for (int j = 0; j < n; ++j) c(j) = ss.c[static_cast<std::size_t>(j)];
  std::vector<Cx> zpoles;
  for (const auto& p : roots(sys.d)) zpoles.push_back(std::exp(p * T));
  ZTransfer h;
  h.den = real_from_roots(zpoles);
  auto value = [&](Cx z) {
    Eigen::MatrixXcd a = z * Eigen::MatrixXcd::Identity(n, n) - phi.cast<Cx>();
    Eigen::VectorXcd rhs = g1.cast<Cx>() + (z - 1.0) * g2.cast<Cx>();
    Eigen::VectorXcd x = a.partialPivLu().solve(rhs);
    Cx y = (c.cast<Cx>() * x)(0) + ss.d;
    return y * evaluate(h.den, z);
  };
  // A circle away from the poles exp(p_i T) (all inside or on the unit circle for a stable W).
  double r = 1.0;
  for (const auto& p : zpoles) r = std::max(r, 2 * std::abs(p));
  h.num = trim(interpolate(value, n, r));
  return h;
}

ZTransfer matched(const ContinuousSystem& sys, double T, double w_c) {
  auto ps = roots(sys.d), zs = roots(sys.c);
  std::vector<Cx> zp, zz;
  for (const auto& p : ps) zp.push_back(std::exp(p * T));
  for (const auto& z : zs) zz.push_back(std::exp(z * T));
  for (std::size_t i = zs.size(); i < ps.size(); ++i) zz.push_back(-1.0);
  ZTransfer h;
  h.den = real_from_roots(zp);
  h.num = real_from_roots(zz);
  bool at_zero = std::abs(evaluate(sys.d, 0.0)) > 0 && std::abs(evaluate(sys.c, 0.0)) > 0;
  Cx s0 = at_zero ? Cx(0.0) : Cx(0.0, w_c);
  Cx w = evaluate(sys.c, s0) / evaluate(sys.d, s0);
  Cx hz = h.at(std::exp(s0 * T));
  double k = std::abs(w) / std::abs(hz);
  if (at_zero && (w.real() < 0) != (hz.real() < 0)) k = -k;
  h.num = scale(h.num, k);
  return h;
}

}  // namespace

ZTransfer discretize(const ContinuousSystem& sys, C2dMethod m, double T, double w_c) {
  switch (m) {
    case C2dMethod::zoh:
      return hold_equivalent(sys, T, false);
    case C2dMethod::foh:
      return hold_equivalent(sys, T, true);
    case C2dMethod::tustin:
      return substitute_map(sys, {-2.0 / T, 2.0 / T}, {1.0, 1.0});
    case C2dMethod::prewarp: {
      double k = w_c / std::tan(w_c * T / 2);
      return substitute_map(sys, {-k, k}, {1.0, 1.0});
    }
    case C2dMethod::matched:
      return matched(sys, T, w_c);
    case C2dMethod::euler:
      return substitute_map(sys, {-1.0 / T, 1.0 / T}, {1.0});
    case C2dMethod::backward:
      return substitute_map(sys, {-1.0 / T, 1.0 / T}, {0.0, 1.0});
  }
  return {};
}

}  // namespace mvl::control
