// The linear control blocks (issue 5 items 1-3), all on the exact core LinearForm (numeric.hpp):
//   lincomb[k1,..,kn](x1..xn) = sum k_i x_i        num_add(a, b) = a + b   num_sub(a, b) = a - b
//   gain[k](x) = k x
//   integ[SCHEME,T](y_k, r0, r1, .., rm) = y_k + T sum_i b_i r_i: one step of the scheme's
//       integrator y[n] = y[n-k] + T sum b_i r[n-i] (spec adequacy.md, "Numerical integration
//       schemes"); y_k = y[n-k] and r1..rm = r[n-1..n-m] are the history registers the compiler
//       builds around it;
//   linsolve[N,I,a11,..,aNN](e1..eN) = component I of A^-1 e: the block that solves a link's
//       algebraic loop within the tact (policy `implicit`); A is inverted once, at build time;
//   rk4_x1[T](x1[k-2], x2[k-2], f[k-2], f[k-1]) = x1[k-2] + 2T x2[k-2] + (2/3)T^2 (f[k-2] +
//       2 f[k-1]) and rk4_x2[T](x2[k-2], f[k], f[k-1], f[k-2]) = x2[k-2] + (T/3)(f[k-2] + 4 f[k-1]
//       + f[k]): classic Runge-Kutta 4 for the double integrator x'' = f with the step 2T, the
//       half-step stages reading the sample in between (the seed's equations before W_rk-2).
// Each has a twin KIND_ovf taking the same parameters and arguments plus, last, the node of the
// result: its output (qstatus, or a 2-valued domain) is the status of the fit into that node's
// format: ok, sat (saturated) or wrap (wrapped). Over `real`, sat means a non-finite result.
#include <fmt/format.h>

#include <Eigen/Dense>

#include "engine/block_library.hpp"
#include "engine/domain.hpp"
#include "models/control/blocks/block_checks.hpp"
#include "models/control/system/scheme.hpp"

namespace mvl::control {
namespace {

class LinearBlock final : public Block {
 public:
  LinearBlock(LinearForm form, std::uint64_t status_size)
      : form_(std::move(form)), status_size_(status_size) {}
  Value eval(std::span<const Value> args) const override {
    const QFit r = form_.eval(args);
    if (status_size_ == 0) return r.code;
    if (status_size_ == 2) return r.status == QStatus::ok ? 0 : 1;
    return static_cast<Value>(r.status);
  }

 private:
  LinearForm form_;
  std::uint64_t status_size_;  // 0: the value; 2 or 3: the status
};

// The coefficients of one kind from its parameters (`n_args` value arguments).
using Coefficients =
    std::function<std::optional<std::vector<double>>(const BlockSpec&, std::size_t, Diagnostics&)>;

std::unique_ptr<Block> make_linear(const BlockSpec& spec, Diagnostics& diags,
                                   const Coefficients& coefficients, bool status) {
  if (status && spec.arg_domains.size() < 2) {
    domain_error(spec, diags, "the last argument must be the node whose status is reported");
    return nullptr;
  }
  const std::size_t n = spec.arg_domains.size() - (status ? 1 : 0);
  std::vector<NumFormat> in;
  std::optional<NumFormat> out;
  if (status) {
    if (!require_status_out(spec, diags)) return nullptr;
    // The format the value is fitted to is the result node's (the last argument).
    BlockSpec value_spec = spec;
    value_spec.out_domain = spec.arg_domains.back();
    out = numeric_args_and_out(value_spec, diags, in, 0, n);
  } else {
    out = numeric_args_and_out(spec, diags, in, 0, n);
  }
  auto k = coefficients(spec, n, diags);
  if (!out || !k) return nullptr;
  auto form = LinearForm::make(std::move(*k), std::move(in), *out);
  if (!form) {
    param_error(spec, 0, diags,
                fmt::format("a coefficient does not fit a 62-bit constant with the {} fraction "
                            "bits of the output",
                            out->q.n));
    return nullptr;
  }
  return std::make_unique<LinearBlock>(std::move(*form),
                                       status ? spec.out_domain->size() : std::uint64_t{0});
}

std::optional<std::vector<double>> lincomb_k(const BlockSpec& spec, std::size_t n,
                                             Diagnostics& diags) {
  if (!require_params(spec, n, "one coefficient per argument", diags)) return std::nullopt;
  std::vector<double> k;
  for (std::size_t i = 0; i < n; ++i) {
    auto v = param_real(spec, i, "a coefficient", diags);
    if (!v) return std::nullopt;
    k.push_back(*v);
  }
  return k;
}

Coefficients fixed_k(std::vector<double> k) {
  return [k](const BlockSpec& spec, std::size_t,
             Diagnostics& diags) -> std::optional<std::vector<double>> {
    if (!require_params(spec, 0, "none", diags)) return std::nullopt;
    return k;
  };
}

std::optional<std::vector<double>> gain_k(const BlockSpec& spec, std::size_t, Diagnostics& diags) {
  if (!require_params(spec, 1, "the gain k", diags)) return std::nullopt;
  auto v = param_real(spec, 0, "the gain", diags);
  if (!v) return std::nullopt;
  return std::vector<double>{*v};
}

std::optional<std::vector<double>> integ_k(const BlockSpec& spec, std::size_t n,
                                           Diagnostics& diags) {
  if (!require_params(spec, 2, "the scheme and the sampling period T", diags)) return std::nullopt;
  const auto s = parse_scheme(spec.params[0].text);
  if (!s || *s == Scheme::rk4) {
    param_error(spec, 0, diags,
                fmt::format("the scheme is one of rect, trap, simp13, simp38, weddle, not '{}'{}",
                            spec.params[0].text,
                            s ? " (rk4 integrates x'' = f: the blocks rk4_x1 and rk4_x2)" : ""));
    return std::nullopt;
  }
  const auto t = param_real(spec, 1, "the sampling period T", diags);
  if (!t) return std::nullopt;
  const SchemeCoefficients c = coefficients(*s);
  if (n != c.b.size() + 1) {
    diags.error(
        codes::kArity, spec.loc,
        fmt::format("'integ[{}]' of node '{}' takes {} arguments (y[n-{}], r[n], .., "
                    "r[n-{}]), not {}",
                    spec.params[0].text, spec.node, c.b.size() + 1, c.k, c.b.size() - 1, n));
    return std::nullopt;
  }
  std::vector<double> k{1.0};
  for (double b : c.b) k.push_back(*t * b);
  return k;
}

std::optional<double> rk4_period(const BlockSpec& spec, Diagnostics& diags) {
  if (!require_params(spec, 1, "the sampling period T", diags)) return std::nullopt;
  return param_real(spec, 0, "the sampling period T", diags);
}

std::optional<std::vector<double>> rk4_x1_k(const BlockSpec& spec, std::size_t,
                                            Diagnostics& diags) {
  const auto t = rk4_period(spec, diags);
  if (!t) return std::nullopt;
  const double tt = *t * *t;
  return std::vector<double>{1.0, 2 * *t, 2 * tt / 3, 4 * tt / 3};
}

std::optional<std::vector<double>> rk4_x2_k(const BlockSpec& spec, std::size_t,
                                            Diagnostics& diags) {
  const auto t = rk4_period(spec, diags);
  if (!t) return std::nullopt;
  return std::vector<double>{1.0, *t / 3, 4 * *t / 3, *t / 3};
}

std::optional<std::vector<double>> linsolve_k(const BlockSpec& spec, std::size_t n,
                                              Diagnostics& diags) {
  if (spec.params.size() != 2 + n * n) {
    diags.error(codes::kBadParameter, spec.loc,
                fmt::format("'linsolve' of node '{}' with {} arguments takes {} parameters (N, I "
                            "and the N x N matrix by rows), not {}",
                            spec.node, n, 2 + n * n, spec.params.size()));
    return std::nullopt;
  }
  const auto nn = param_real(spec, 0, "N", diags);
  const auto ii = param_real(spec, 1, "I", diags);
  if (!nn || !ii) return std::nullopt;
  if (*nn != static_cast<double>(n) || *ii < 1 || *ii > *nn || *ii != std::floor(*ii)) {
    param_error(spec, 0, diags,
                fmt::format("N must be the number of arguments ({}) and I in 1..N", n));
    return std::nullopt;
  }
  Eigen::MatrixXd a(n, n);
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t c = 0; c < n; ++c) {
      auto v = param_real(spec, 2 + r * n + c, "a matrix entry", diags);
      if (!v) return std::nullopt;
      a(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = *v;
    }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
  if (!lu.isInvertible()) {
    param_error(spec, 2, diags,
                "the matrix is singular: the algebraic loop has no unique solution");
    return std::nullopt;
  }
  const Eigen::MatrixXd inv = lu.inverse();
  std::vector<double> k;
  for (std::size_t c = 0; c < n; ++c)
    k.push_back(inv(static_cast<Eigen::Index>(*ii) - 1, static_cast<Eigen::Index>(c)));
  return k;
}

struct Registered {
  Registered(const char* name, const char* summary, std::size_t lo, std::size_t hi, Coefficients k)
      : value({name, summary, lo, hi,
               [k](const BlockSpec& s, Diagnostics& d) { return make_linear(s, d, k, false); }}),
        status({std::string(name) + "_ovf",
                std::string("overflow status of ") + name + " (args + the result node last)",
                lo + 1, hi == SIZE_MAX ? hi : hi + 1,
                [k](const BlockSpec& s, Diagnostics& d) { return make_linear(s, d, k, true); }}) {}
  BlockRegistrar value, status;
};

const Registered kLincomb{"lincomb", "sum of k_i x_i over real or q(m,n) words", 1, SIZE_MAX,
                          &lincomb_k};
const Registered kNumAdd{"num_add", "a + b over real or q(m,n) words (rounded, saturated)", 2, 2,
                         fixed_k({1.0, 1.0})};
const Registered kNumSub{"num_sub", "a - b over real or q(m,n) words (rounded, saturated)", 2, 2,
                         fixed_k({1.0, -1.0})};
const Registered kGain{"gain", "k x, constant gain over real or q(m,n) words", 1, 1, &gain_k};
const Registered kInteg{"integ", "one step of an integration scheme: y[n-k] + T sum b_i r[n-i]", 3,
                        SIZE_MAX, &integ_k};
const Registered kRk4X1{"rk4_x1",
                        "RK4 position of x'' = f: x1[k-2] + 2T x2[k-2] + (2/3)T^2 (f[k-2] + "
                        "2 f[k-1])",
                        4, 4, &rk4_x1_k};
const Registered kRk4X2{"rk4_x2",
                        "RK4 velocity of x'' = f: x2[k-2] + (T/3)(f[k] + 4 f[k-1] + f[k-2])", 4, 4,
                        &rk4_x2_k};
const Registered kLinsolve{"linsolve", "component I of A^-1 e (an algebraic loop solved)", 1,
                           SIZE_MAX, &linsolve_k};

}  // namespace
}  // namespace mvl::control
