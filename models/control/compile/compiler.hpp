#pragma once
// The compiler of a continuous system into a network of control blocks (issue 5 item 3; spec
// adequacy.md, "The time-domain variants"). Every state x_i is an integrator block (`integ`) of the
// chosen scheme with its history registers x_i[n-1..n-k] and r_i[n-1..n-m]; its integrand r_i is a
// `lincomb` of views of the other states and of the input f. A view is the state's node (current:
// already computed in this tact) or its register x_j[n-1] (delayed). The update policy decides
// which, by the engine's own means: the delayed views ARE the feedback cut of the structure (the
// registers), and the evaluation order is the Trace returned with the network:
//   jacobi   every state term delayed (all registers clock together); rect + jacobi = forward
//   Euler; seidel   in the given order (default x_n first, down to x_1): states earlier in the
//   order are
//            seen current, the others and the own term delayed (the seed's TrapSpDr, TrapPSEZv);
//   implicit within each link (realization group) no delay: the link's algebraic loop
//            (I - T b_0 A_gg) x_g = e_g is solved in the tact by `linsolve` blocks; earlier links
//            are seen current. For trap this is exactly the bilinear (Tustin) transform.
// rect follows the literal formula y[n] = y[n-1] + T x[n-1], whose integrand is formed from the
// latest views and the input f[n-1] (or f[n] with rect_input_current).
// The network's input is `f`, its output `y` (= C x + D f). With status nodes (q words), every
// arithmetic node N gets a node N_ovf in `qstatus`.
#include <optional>
#include <string>
#include <vector>

#include "engine/diagnostic.hpp"
#include "engine/domain.hpp"
#include "engine/iterate/trace.hpp"
#include "engine/network.hpp"
#include "models/control/compile/realization.hpp"
#include "models/control/fixed_point/q_format.hpp"
#include "models/control/system/continuous_system.hpp"
#include "models/control/system/scheme.hpp"

namespace mvl::control {

enum class Policy { jacobi, seidel, implicit };
std::optional<Policy> parse_policy(std::string_view name);
const char* policy_name(Policy p);

struct CompileOptions {
  Realization realization = Realization::companion;
  Scheme scheme = Scheme::trap;  // rect, trap, simp13, simp38, weddle; rk4: double integrator
  Policy policy = Policy::seidel;
  // seidel: the order of the states, 1-based numbers (x_7 = 7); empty = n, n-1, .., 1.
  std::vector<std::size_t> order;
  double T = 0;                     // sampling period 2 pi / w_kv
  std::optional<QFormat> word;      // nullopt: the network computes in `real`
  bool status_nodes = false;        // add N_ovf nodes (meaningful for q words)
  bool rect_input_current = false;  // rect: T b_i f[n] instead of the literal f[n-1]
};

struct CompiledModel {
  Network net;
  std::vector<VarId> order;  // every node once: the Seidel trace of the policy
  VarId input, output;
  std::vector<VarId> states;  // x_1 .. x_n
  std::vector<VarId> status;  // the *_ovf nodes
  RealizedStateSpace continuous;
  CompileOptions options;
  Trace trace() const { return Trace::seidel(order); }
};

// nullopt + diagnostics (E008) for a form that cannot be built (see realize), rk4, T <= 0, or
// a seidel order that does not list every state once.
std::optional<CompiledModel> compile_system(const ContinuousSystem& sys,
                                            const CompileOptions& options, Diagnostics& diags);

// The double integrator x'' = f (x1' = x2, x2' = f, y = x1) by classic Runge-Kutta 4 (scheme
// rk4; options.realization, policy and order do not apply): the blocks rk4_x1 and rk4_x2 with
// the history registers x1_d1, x1_d2, x2_d1, x2_d2, f_d1, f_d2 (the step is 2T, so x[k] is
// computed from x[k-2]). nullopt + E008 for another scheme or T <= 0.
std::optional<CompiledModel> compile_double_integrator(const CompileOptions& options,
                                                       Diagnostics& diags);

}  // namespace mvl::control
