// The sine experiment run by the engine (sine_experiment.hpp; spec adequacy.md, "Conventions" and
// "The time-domain variants"). Steps: 1. compile the model, and the same model over `real` for its
// z-domain H and pole radius; 2. unstable: report the radius and stop; 3. simulate tact by tact
// with the Simulator (settle, sample y and the status nodes, clock); 4. least squares over whole
// periods after the transient; 5. the settling time from the residual.
#include "models/control/experiment/sine_experiment.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "engine/simulate/simulator.hpp"
#include "models/control/compile/z_domain.hpp"
#include "models/control/fixed_point/numeric.hpp"

namespace mvl::control {

void adequacy_pair(std::complex<double> w, std::complex<double> h, double& delA, double& dfi_deg) {
  delA = std::abs(h) / std::abs(w) - 1.0;
  double d = std::arg(w) - std::arg(h);
  const double two_pi = 2 * std::numbers::pi;
  d = std::fmod(d, two_pi);
  if (d <= -std::numbers::pi) d += two_pi;
  if (d > std::numbers::pi) d -= two_pi;
  dfi_deg = d * 180.0 / std::numbers::pi;
}

std::optional<SineResult> run_sine(const ContinuousSystem& sys, const SineOptions& opt,
                                   Diagnostics& diags) {
  if (!(opt.wkv > 0) || !std::isfinite(opt.wkv)) {
    diags.error(codes::kBadParameter, {}, fmt::format("w_kv must be > 0, not {}", opt.wkv));
    return std::nullopt;
  }
  if (!(opt.x >= 2) || !std::isfinite(opt.x)) {
    diags.error(codes::kBadParameter, {},
                fmt::format("x must be >= 2 (w_c = w_kv / x at or below Nyquist), not {}", opt.x));
    return std::nullopt;
  }
  SineResult res;
  res.T = 2 * std::numbers::pi / opt.wkv;
  res.wc = opt.wkv / opt.x;
  // Step 1: the model and its real twin.
  CompileOptions co = opt.compile;
  co.T = res.T;
  co.status_nodes = co.word.has_value();
  auto model = compile_system(sys, co, diags);
  if (!model) return std::nullopt;
  CompileOptions ro = co;
  ro.word.reset();
  ro.status_nodes = false;
  auto real_model = co.word ? compile_system(sys, ro, diags) : std::nullopt;
  if (co.word && !real_model) return std::nullopt;
  const auto zss = digital_state_space(co.word ? *real_model : *model);
  if (!zss) {
    diags.error(codes::kOscillation, {}, "the compiled network does not solve within a tact");
    return std::nullopt;
  }
  res.pole_radius = zss->pole_radius();
  // Step 2.
  res.stable = res.pole_radius < 1.0;
  if (!res.stable) return res;
  const std::complex<double> w = sys.response(res.wc);
  double da = 0, df = 0;
  adequacy_pair(w, zss->response(res.wc, res.T), da, df);
  res.delA_analytic = da;
  res.dfi_analytic_deg = df;

  // Step 3: how long. The transient decays as r^n; then K whole periods of x tacts each.
  const double r = std::max(res.pole_radius, 1e-3);
  const double transient = std::ceil(std::log(1e-13) / std::log(r));
  const double periods = std::max(4.0, std::ceil(400.0 / opt.x));
  const auto fit_len = static_cast<std::size_t>(std::llround(periods * opt.x));
  if (transient + static_cast<double>(fit_len) > static_cast<double>(opt.max_tacts)) return res;
  const std::size_t total = static_cast<std::size_t>(transient) + fit_len;

  const Network& net = model->net;
  const auto fmt_out = *numeric_format(net.domain(model->output));
  Simulator sim(net, model->trace());
  sim.reset(true);
  std::vector<double> y(total);
  std::vector<Value> in(1);
  for (std::size_t k = 0; k < total; ++k) {
    const double f = std::sin(res.wc * static_cast<double>(k) * res.T);
    in[0] = from_double(fmt_out, f).code;
    const auto& it = sim.settle(in);
    if (it.status != IterationStatus::solved) {
      diags.error(codes::kOscillation, {}, fmt::format("tact {} of the sine run did not solve", k));
      return std::nullopt;
    }
    const State& s = sim.state();
    y[k] = to_double(fmt_out, s[model->output.index()]);
    if (!res.overflow_tact)
      for (VarId st : model->status)
        if (s[st.index()] != 0) {
          res.overflow_tact = k;
          res.overflow_node = net.name(st).substr(0, net.name(st).size() - 4);
          break;
        }
    for (VarId v : net.nodes())
      if (v != model->output && !(co.status_nodes && net.domain(v).size() == 3))
        res.max_abs_signal =
            std::max(res.max_abs_signal, std::fabs(to_double(fmt_out, s[v.index()])));
    if (!sim.clock()) return std::nullopt;
  }
  res.tacts = total;

  // Step 4: least squares y ~ a sin(phase) + b cos(phase) over the last fit_len tacts.
  double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0;
  for (std::size_t k = total - fit_len; k < total; ++k) {
    const double ph = res.wc * static_cast<double>(k) * res.T;
    const double s = std::sin(ph), c = std::cos(ph);
    ss += s * s, sc += s * c, cc += c * c, ys += y[k] * s, yc += y[k] * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
  const double amp = std::hypot(a, b);
  const std::complex<double> h_fit(a, b);  // y = Im(h e^{j ph}) : a sin + b cos
  adequacy_pair(w, h_fit, da, df);
  res.delA = da;
  res.dfi_deg = df;
  // Step 5: the settling time.
  std::size_t last = 0;
  for (std::size_t k = 0; k < total; ++k) {
    const double ph = res.wc * static_cast<double>(k) * res.T;
    if (std::fabs(y[k] - (a * std::sin(ph) + b * std::cos(ph))) > 0.02 * amp) last = k + 1;
  }
  res.settling_s = static_cast<double>(last) * res.T;
  if (opt.keep_series) {
    res.y = y;
    for (std::size_t k = 0; k < total; ++k) res.t.push_back(static_cast<double>(k) * res.T);
  }
  return res;
}

}  // namespace mvl::control
