// Real polynomials by ascending powers. Roots are the eigenvalues of the companion matrix of the
// monic polynomial (Eigen's general eigensolver), as MATLAB's roots() does (spec adequacy.md uses
// them for the poles of W and of its digital models).
#include "models/control/system/polynomial.hpp"

#include <Eigen/Dense>
#include <algorithm>

namespace mvl::control {

int degree(const Poly& p) {
  int n = static_cast<int>(p.size()) - 1;
  while (n >= 0 && p[static_cast<std::size_t>(n)] == 0.0) --n;
  return n;
}

Poly trim(Poly p) {
  p.resize(static_cast<std::size_t>(degree(p) + 1));
  return p;
}

Poly multiply(const Poly& a, const Poly& b) {
  if (a.empty() || b.empty()) return {};
  Poly r(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return r;
}

Poly add(const Poly& a, const Poly& b) {
  Poly r(std::max(a.size(), b.size()), 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) r[i] += a[i];
  for (std::size_t i = 0; i < b.size(); ++i) r[i] += b[i];
  return r;
}

Poly scale(const Poly& p, double k) {
  Poly r = p;
  for (double& x : r) x *= k;
  return r;
}

std::complex<double> evaluate(const Poly& p, std::complex<double> x) {
  std::complex<double> acc = 0.0;
  for (std::size_t i = p.size(); i-- > 0;) acc = acc * x + p[i];
  return acc;
}

std::vector<std::complex<double>> from_roots(const std::vector<std::complex<double>>& r,
                                             std::complex<double> lead) {
  std::vector<std::complex<double>> p{lead};
  for (const auto& root : r) {
    std::vector<std::complex<double>> q(p.size() + 1, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      q[i + 1] += p[i];
      q[i] -= root * p[i];
    }
    p = std::move(q);
  }
  return p;
}

std::vector<std::complex<double>> roots(const Poly& p) {
  int n = degree(p);
  if (n <= 0) return {};
  // Roots at zero first: they would only make the companion matrix singular.
  std::size_t low = 0;
  while (p[low] == 0.0) ++low;
  std::vector<std::complex<double>> result(low, 0.0);
  int m = n - static_cast<int>(low);
  if (m == 0) return result;
  double lead = p[static_cast<std::size_t>(n)];
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(m, m);
  for (int i = 1; i < m; ++i) c(i, i - 1) = 1.0;
  for (int i = 0; i < m; ++i) c(i, m - 1) = -p[low + static_cast<std::size_t>(i)] / lead;
  Eigen::EigenSolver<Eigen::MatrixXd> solver(c, false);
  for (int i = 0; i < m; ++i) result.push_back(solver.eigenvalues()[i]);
  return result;
}

}  // namespace mvl::control
