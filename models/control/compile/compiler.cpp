// ContinuousSystem -> Network of control blocks (compiler.hpp; spec adequacy.md, "The time-domain
// variants"). Steps: 1. the continuous realization (realization.cpp); 2. for each state, in the
// policy's order, which views are current and which delayed; 3. the nodes and registers through
// NetworkBuilder (the delayed views read registers, so the node graph is acyclic and the registers
// are its feedback cut); 4. the Seidel trace that evaluates every node after what it reads, so one
// sweep of the engine's iteration solves the tact.
#include "models/control/compile/compiler.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>

#include "engine/network_builder.hpp"
#include "models/control/fixed_point/q_domain.hpp"
#include "models/control/fixed_point/real_domain.hpp"

namespace mvl::control {

std::optional<Policy> parse_policy(std::string_view name) {
  if (name == "jacobi") return Policy::jacobi;
  if (name == "seidel") return Policy::seidel;
  if (name == "implicit") return Policy::implicit;
  return std::nullopt;
}

const char* policy_name(Policy p) {
  switch (p) {
    case Policy::jacobi:
      return "jacobi";
    case Policy::seidel:
      return "seidel";
    case Policy::implicit:
      return "implicit";
  }
  return "?";
}

namespace {

std::string num(double v) { return fmt::format("{}", v); }

class Emitter {
 public:
  Emitter(NetworkBuilder& b, DomainId dom, bool status) : b_(b), dom_(dom), status_(status) {}

  // NAME = KIND[params](args) as a node, plus NAME_ovf when status nodes are on.
  void node(const std::string& name, const std::string& kind, std::vector<std::string> params,
            std::vector<std::string> args) {
    b_.add_node(name, dom_, spec(kind, params, args), {});
    order.push_back(name);
    if (status_) {
      args.push_back(name);
      b_.add_node(name + "_ovf", status_dom_, spec(kind + "_ovf", params, args), {});
      order.push_back(name + "_ovf");
      status.push_back(name + "_ovf");
    }
  }
  void reg(const std::string& name, const std::string& of) {
    b_.add_register(name, dom_, spec("delay", {}, {of}), BlockParam{"0", {}}, {});
  }
  void set_status_domain(DomainId d) { status_dom_ = d; }

  std::vector<std::string> order, status;

 private:
  static EquationSpec spec(const std::string& kind, const std::vector<std::string>& params,
                           const std::vector<std::string>& args) {
    EquationSpec e;
    e.kind = kind;
    for (const auto& p : params) e.params.push_back({p, {}});
    for (const auto& a : args) e.args.push_back({a, {}});
    return e;
  }
  NetworkBuilder& b_;
  DomainId dom_, status_dom_;
  bool status_;
};

std::string xname(std::size_t i) { return fmt::format("x{}", i + 1); }

bool check_period(double t, Diagnostics& diags) {
  if (t > 0 && std::isfinite(t)) return true;
  diags.error(codes::kBadParameter, {}, fmt::format("the sampling period must be > 0, not {}", t));
  return false;
}

// The value domain of every node (the word format, or `real`), the status domain, the input f.
std::optional<Emitter> start_network(NetworkBuilder& b, const CompileOptions& opt,
                                     Diagnostics& diags) {
  DomainId dom;
  if (opt.word) {
    std::string why;
    auto qd = make_q_domain("word", *opt.word, &why);
    if (!qd) {
      diags.error(codes::kBadDomain, {}, why);
      return std::nullopt;
    }
    dom = b.add_domain(qd, {}, diags);
  } else {
    dom = b.add_domain(real_domain(), {}, diags);
  }
  std::optional<Emitter> e(std::in_place, b, dom, opt.status_nodes);
  if (opt.status_nodes) e->set_status_domain(b.add_domain(qstatus_domain(), {}, diags));
  b.add_input("f", dom, {});
  return e;
}

// Builds the network (output `y`, input `f`) and names its trace, states x1..xn and status nodes.
std::optional<CompiledModel> finish(NetworkBuilder& b, const Emitter& e, RealizedStateSpace ss,
                                    const CompileOptions& opt, Diagnostics& diags) {
  b.add_output("y", {});
  auto net = b.build(diags);
  if (!net) return std::nullopt;
  CompiledModel cm{std::move(*net), {}, {}, {}, {}, {}, std::move(ss), opt};
  for (const auto& name : e.order) cm.order.push_back(*cm.net.find(name));
  for (const auto& name : e.status) cm.status.push_back(*cm.net.find(name));
  cm.input = *cm.net.find("f");
  cm.output = *cm.net.find("y");
  for (std::size_t i = 0; i < cm.continuous.n; ++i) cm.states.push_back(*cm.net.find(xname(i)));
  return cm;
}

}  // namespace

std::optional<CompiledModel> compile_system(const ContinuousSystem& sys, const CompileOptions& opt,
                                            Diagnostics& diags) {
  if (opt.scheme == Scheme::rk4) {
    diags.error(codes::kBadParameter, {},
                "rk4 is the double-integrator scheme x'' = f; a system is compiled with rect, "
                "trap, simp13, simp38 or weddle");
    return std::nullopt;
  }
  if (!check_period(opt.T, diags)) return std::nullopt;
  // Step 1: the continuous realization.
  auto ss = realize(sys, opt.realization, diags);
  if (!ss) return std::nullopt;
  const std::size_t n = ss->n;

  // Step 2: the order of the states and the views.
  std::vector<std::size_t> order;
  if (opt.policy == Policy::implicit) {
    for (const auto& g : ss->groups) order.insert(order.end(), g.begin(), g.end());
  } else if (opt.order.empty()) {
    for (std::size_t i = 0; i < n; ++i) order.push_back(n - 1 - i);
  } else {
    std::vector<int> seen(n, 0);
    for (std::size_t k : opt.order) {
      if (k < 1 || k > n || seen[k - 1]++) {
        diags.error(codes::kBadParameter, {},
                    fmt::format("the Seidel order must list every state 1..{} once", n));
        return std::nullopt;
      }
      order.push_back(k - 1);
    }
    if (order.size() != n) {
      diags.error(codes::kBadParameter, {},
                  fmt::format("the Seidel order must list every state 1..{} once", n));
      return std::nullopt;
    }
  }
  std::vector<std::size_t> pos(n), group_of(n);
  for (std::size_t k = 0; k < n; ++k) pos[order[k]] = k;
  for (std::size_t g = 0; g < ss->groups.size(); ++g)
    for (std::size_t i : ss->groups[g]) group_of[i] = g;
  // Whether state i sees state j current.
  auto current = [&](std::size_t i, std::size_t j) {
    switch (opt.policy) {
      case Policy::jacobi:
        return false;
      case Policy::seidel:
        return pos[j] < pos[i];
      case Policy::implicit:
        return group_of[j] <= group_of[i];
    }
    return false;
  };

  // The integrator: rect is the literal y[n-1] + T r with r formed from the latest views.
  const bool rect = opt.scheme == Scheme::rect;
  const SchemeCoefficients sc = rect ? SchemeCoefficients{1, {1.0}} : coefficients(opt.scheme);
  const std::size_t k = static_cast<std::size_t>(sc.k), m = sc.b.size() - 1;
  const std::string f_in = rect && !opt.rect_input_current ? "f_d1" : "f";

  // Step 3: the network.
  NetworkBuilder b;
  auto emitter = start_network(b, opt, diags);
  if (!emitter) return std::nullopt;
  Emitter& e = *emitter;
  if (f_in == "f_d1") e.reg("f_d1", "f");
  auto xd = [](std::size_t i, std::size_t l) { return fmt::format("x{}_d{}", i + 1, l); };
  auto rd = [](std::size_t i, std::size_t l) { return fmt::format("r{}_d{}", i + 1, l); };
  auto view = [&](std::size_t i, std::size_t j) { return current(i, j) ? xname(j) : xd(j, 1); };
  for (std::size_t i = 0; i < n; ++i) {
    e.reg(xd(i, 1), xname(i));
    for (std::size_t l = 2; l <= k; ++l) e.reg(xd(i, l), xd(i, l - 1));
    if (!rect)
      for (std::size_t l = 1; l <= m; ++l)
        e.reg(rd(i, l), l == 1 ? fmt::format("r{}", i + 1) : rd(i, l - 1));
  }
  // r_i = sum_j a_ij view_j + b_i f_in.
  auto integrand = [&](std::size_t i) {
    std::vector<std::string> p, a;
    for (std::size_t j = 0; j < n; ++j)
      if (ss->at(i, j) != 0) p.push_back(num(ss->at(i, j))), a.push_back(view(i, j));
    p.push_back(num(ss->b[i]));
    a.push_back(f_in);
    e.node(fmt::format("r{}", i + 1), "lincomb", p, a);
  };
  auto integ_args = [&](std::size_t i) {
    std::vector<std::string> a{xd(i, k), fmt::format("r{}", i + 1)};
    for (std::size_t l = 1; l <= m; ++l) a.push_back(rect ? fmt::format("r{}", i + 1) : rd(i, l));
    if (rect) a.push_back(fmt::format("r{}", i + 1));
    return a;
  };
  const std::string scheme = scheme_name(rect ? Scheme::rect : opt.scheme);
  if (opt.policy != Policy::implicit) {
    for (std::size_t i : order) {
      integrand(i);
      e.node(xname(i), "integ", {scheme, num(opt.T)}, integ_args(i));
    }
  } else {
    const double tb0 = opt.T * sc.b[0];
    for (const auto& g : ss->groups) {
      // e_i: everything of x_i[n] but the loop through the group's own current states.
      for (std::size_t i : g) {
        std::vector<std::string> p{"1"}, a{xd(i, k)};
        for (std::size_t l = 1; l <= m; ++l)
          p.push_back(num(opt.T * sc.b[l])), a.push_back(rd(i, l));
        for (std::size_t j = 0; j < n; ++j)
          if (ss->at(i, j) != 0 && group_of[j] != group_of[i])
            p.push_back(num(tb0 * ss->at(i, j))), a.push_back(view(i, j));
        p.push_back(num(tb0 * ss->b[i]));
        a.push_back(f_in);
        e.node(fmt::format("e{}", i + 1), "lincomb", p, a);
      }
      // (I - T b0 A_gg) x_g = e_g.
      std::vector<std::string> mat{num(static_cast<double>(g.size())), "0"}, args;
      for (std::size_t r : g) {
        args.push_back(fmt::format("e{}", r + 1));
        for (std::size_t c : g) mat.push_back(num((r == c ? 1.0 : 0.0) - tb0 * ss->at(r, c)));
      }
      for (std::size_t q = 0; q < g.size(); ++q) {
        mat[1] = num(static_cast<double>(q + 1));
        e.node(xname(g[q]), "linsolve", mat, args);
      }
      if (!rect)
        for (std::size_t i : g) integrand(i);
    }
  }
  {
    std::vector<std::string> p, a;
    for (std::size_t j = 0; j < n; ++j)
      if (ss->c[j] != 0) p.push_back(num(ss->c[j])), a.push_back(xname(j));
    p.push_back(num(ss->d));
    a.push_back("f");
    e.node("y", "lincomb", p, a);
  }
  // Step 4: the trace (the emission order is already topological) and the named variables.
  return finish(b, e, std::move(*ss), opt, diags);
}

std::optional<CompiledModel> compile_double_integrator(const CompileOptions& opt,
                                                       Diagnostics& diags) {
  if (opt.scheme != Scheme::rk4) {
    diags.error(
        codes::kBadParameter, {},
        fmt::format("the double integrator is compiled with rk4, not {}", scheme_name(opt.scheme)));
    return std::nullopt;
  }
  if (!check_period(opt.T, diags)) return std::nullopt;
  NetworkBuilder b;
  auto emitter = start_network(b, opt, diags);
  if (!emitter) return std::nullopt;
  Emitter& e = *emitter;
  for (const char* v : {"f", "x1", "x2"}) {
    e.reg(fmt::format("{}_d1", v), v);
    e.reg(fmt::format("{}_d2", v), fmt::format("{}_d1", v));
  }
  e.node("x2", "rk4_x2", {num(opt.T)}, {"x2_d2", "f", "f_d1", "f_d2"});
  e.node("x1", "rk4_x1", {num(opt.T)}, {"x1_d2", "x2_d2", "f_d2", "f_d1"});
  e.node("y", "lincomb", {"1"}, {"x1"});
  RealizedStateSpace ss;
  ss.n = 2;
  ss.a = {0, 1, 0, 0};
  ss.b = {0, 1};
  ss.c = {1, 0};
  ss.groups = {{0, 1}};
  return finish(b, e, std::move(ss), opt, diags);
}

}  // namespace mvl::control
