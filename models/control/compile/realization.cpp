// Continuous realizations of W(p) (realization.hpp; spec adequacy.md, "The worked example": the
// companion form with b from companion_b, and the cascade built link by link as the spec's
// repaired eq. (7) does, so that the cascade of W_h has exactly the seed's k1..k6 coefficients).
#include "models/control/compile/realization.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>

namespace mvl::control {

std::optional<Realization> parse_realization(std::string_view name) {
  if (name == "companion") return Realization::companion;
  if (name == "cascade") return Realization::cascade;
  return std::nullopt;
}

const char* realization_name(Realization r) {
  return r == Realization::companion ? "companion" : "cascade";
}

std::complex<double> RealizedStateSpace::response(std::complex<double> s) const {
  const auto N = static_cast<Eigen::Index>(n);
  Eigen::MatrixXcd m(N, N);
  Eigen::VectorXcd bv(N), cv(N);
  for (Eigen::Index i = 0; i < N; ++i) {
    for (Eigen::Index j = 0; j < N; ++j)
      m(i, j) = (i == j ? s : 0.0) - at(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
    bv(i) = b[static_cast<std::size_t>(i)];
    cv(i) = c[static_cast<std::size_t>(i)];
  }
  return cv.dot(m.partialPivLu().solve(bv)) + d;  // dot conjugates cv, which is real
}

namespace {

RealizedStateSpace companion(const ContinuousSystem& sys) {
  const int n = degree(sys.d);
  const auto N = static_cast<std::size_t>(n);
  const double lead = sys.d[N];
  RealizedStateSpace ss;
  ss.n = N;
  ss.a.assign(N * N, 0.0);
  // A biproper W = b0 + C'/D: the companion form realizes the strictly proper C'/D.
  ContinuousSystem rest = sys;
  ss.d = degree(sys.c) == n ? sys.c[N] / lead : 0.0;
  rest.c = trim(add(sys.c, scale(sys.d, -ss.d)));
  if (rest.c.empty()) rest.c = {0.0};
  ss.b = companion_b(rest);
  ss.c.assign(N, 0.0);
  ss.c[0] = 1.0;
  for (std::size_t k = 0; k + 1 < N; ++k) ss.a[k * N + k + 1] = 1.0;
  for (std::size_t i = 0; i < N; ++i) ss.a[(N - 1) * N + i] = -sys.d[i] / lead;
  std::vector<std::size_t> all;
  for (std::size_t i = 0; i < N; ++i) all.push_back(N - 1 - i);  // x_n first
  ss.groups.push_back(all);
  return ss;
}

std::optional<RealizedStateSpace> cascade(const ContinuousSystem& sys, Diagnostics& diags) {
  std::size_t n = 0;
  for (std::size_t l = 0; l < sys.links.size(); ++l) {
    const int dd = degree(sys.links[l].den), nd = degree(sys.links[l].num);
    if (dd < 1 || dd > 2 || nd > dd) {
      diags.error(codes::kBadParameter, {},
                  fmt::format("link {} of '{}' is not a proper first- or second-order link "
                              "(numerator degree {}, denominator degree {})",
                              l + 1, sys.name, nd, dd));
      return std::nullopt;
    }
    n += static_cast<std::size_t>(dd);
  }
  RealizedStateSpace ss;
  ss.n = n;
  ss.a.assign(n * n, 0.0);
  ss.b.assign(n, 0.0);
  // u = sum_j ux[j] x_j + uf f: the input of the current link, from the input f.
  std::vector<double> ux(n, 0.0);
  double uf = 1.0;
  std::size_t next = n;  // states are numbered down from the input: x_n first
  for (const Link& link : sys.links) {
    const int dd = degree(link.den);
    const double lead = link.den[static_cast<std::size_t>(dd)];
    auto nc = [&](std::size_t i) { return i < link.num.size() ? link.num[i] / lead : 0.0; };
    auto dc = [&](std::size_t i) { return link.den[i] / lead; };
    // Adds k * u to the derivative of state s.
    auto feed = [&](std::size_t s, double k) {
      for (std::size_t j = 0; j < n; ++j) ss.a[s * n + j] += k * ux[j];
      ss.b[s] += k * uf;
    };
    std::vector<double> yx(n, 0.0);
    double yf = 0;
    if (dd == 1) {
      const std::size_t x = --next;
      const double a0 = dc(0), g = nc(1);
      ss.a[x * n + x] -= a0;
      feed(x, nc(0) - a0 * g);
      yx[x] = 1.0;
      for (std::size_t j = 0; j < n; ++j) yx[j] += g * ux[j];
      yf = g * uf;
      ss.groups.push_back({x});
    } else {
      next -= 2;
      const std::size_t xa = next, xb = next + 1;  // x_a has the lower number
      const double a0 = dc(0), a1 = dc(1), g = nc(2);
      const double beta1 = nc(1) - a1 * g, beta2 = nc(0) - a0 * g - a1 * beta1;
      ss.a[xa * n + xb] += 1.0;
      feed(xa, beta1);
      ss.a[xb * n + xa] -= a0;
      ss.a[xb * n + xb] -= a1;
      feed(xb, beta2);
      yx[xa] = 1.0;
      for (std::size_t j = 0; j < n; ++j) yx[j] += g * ux[j];
      yf = g * uf;
      ss.groups.push_back({xb, xa});
    }
    ux = yx;
    uf = yf;
  }
  ss.c = ux;
  ss.d = uf;
  return ss;
}

}  // namespace

std::optional<RealizedStateSpace> realize(const ContinuousSystem& sys, Realization r,
                                          Diagnostics& diags) {
  const int n = degree(sys.d);
  if (n < 1 || degree(sys.c) > n) {
    diags.error(codes::kBadParameter, {},
                fmt::format("'{}' is not a proper transfer function of order >= 1", sys.name));
    return std::nullopt;
  }
  if (r == Realization::companion) return companion(sys);
  if (sys.links.empty()) {
    diags.error(codes::kBadParameter, {},
                fmt::format("the cascade realization needs the product form (links) of '{}'; "
                            "it was given as C(p)/D(p) only",
                            sys.name));
    return std::nullopt;
  }
  return cascade(sys, diags);
}

}  // namespace mvl::control
