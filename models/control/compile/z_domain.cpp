// The compiled network's own z-domain transfer function (z_domain.hpp). The matrices come from
// running the network, not from the compiler's equations, so a test of H against the substitution
// model checks the network the engine runs.
#include "models/control/compile/z_domain.hpp"

#include <Eigen/Dense>

#include "engine/iterate/iterator.hpp"
#include "models/control/fixed_point/real_domain.hpp"

namespace mvl::control {

std::complex<double> DigitalStateSpace::at(std::complex<double> z) const {
  const auto N = static_cast<Eigen::Index>(n);
  if (N == 0) return d;
  Eigen::MatrixXcd m(N, N);
  Eigen::VectorXcd bv(N), cv(N);
  for (Eigen::Index i = 0; i < N; ++i) {
    for (Eigen::Index j = 0; j < N; ++j)
      m(i, j) = (i == j ? z : 0.0) - a[static_cast<std::size_t>(i * N + j)];
    bv(i) = b[static_cast<std::size_t>(i)];
    cv(i) = c[static_cast<std::size_t>(i)];
  }
  return cv.dot(m.partialPivLu().solve(bv)) + d;
}

std::vector<std::complex<double>> DigitalStateSpace::poles() const {
  const auto N = static_cast<Eigen::Index>(n);
  if (N == 0) return {};
  Eigen::MatrixXd m(N, N);
  for (Eigen::Index i = 0; i < N; ++i)
    for (Eigen::Index j = 0; j < N; ++j) m(i, j) = a[static_cast<std::size_t>(i * N + j)];
  Eigen::EigenSolver<Eigen::MatrixXd> es(m, false);
  std::vector<std::complex<double>> p;
  for (Eigen::Index i = 0; i < N; ++i) p.push_back(es.eigenvalues()(i));
  return p;
}

double DigitalStateSpace::pole_radius() const {
  double r = 0;
  for (const auto& p : poles()) r = std::max(r, std::abs(p));
  return r;
}

std::optional<DigitalStateSpace> digital_state_space(const CompiledModel& model) {
  const Network& net = model.net;
  if (!dynamic_cast<const RealDomain*>(&net.domain(model.output))) return std::nullopt;
  const auto regs = net.registers();
  const std::size_t r = regs.size();
  DigitalStateSpace ss;
  ss.n = r;
  ss.a.assign(r * r, 0.0);
  ss.b.assign(r, 0.0);
  ss.c.assign(r, 0.0);
  Iterator it(net, model.trace());
  std::vector<Value> scratch(net.max_arity() + 1);
  // Column j of [A B; C D]: the response to register j (j < r) or the input (j = r) at 1.
  for (std::size_t j = 0; j <= r; ++j) {
    State s(net.var_count(), real_code(0.0));
    if (j < r)
      s[regs[j].index()] = real_code(1.0);
    else
      s[model.input.index()] = real_code(1.0);
    IterationResult res = it.run(std::move(s));
    if (res.status != IterationStatus::solved) return std::nullopt;
    for (std::size_t i = 0; i < r; ++i) {
      const double v = real_value(net.eval(regs[i], res.state, scratch));
      if (j < r)
        ss.a[i * r + j] = v;
      else
        ss.b[i] = v;
    }
    const double y = real_value(res.state[model.output.index()]);
    if (j < r)
      ss.c[j] = y;
    else
      ss.d = y;
  }
  return ss;
}

}  // namespace mvl::control
