// mvlsim adequacy tf: the analog system's transfer function C(p)/D(p), the companion form b_i,
// the geometric-mean natural frequency Omega and the Nyquist choice for a threshold (spec
// adequacy.md, "The worked example" and "Nyquist choice").
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "apps/adequacy_command.hpp"

namespace mvl::cli {
namespace {

Json list_json(const std::vector<double>& v) {
  Json a = Json::array();
  for (double x : v) a.push_back(x);
  return a;
}

std::string list_text(const char* name, const std::vector<double>& v, int first) {
  std::string s;
  char buf[64];
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "  %s%-2d = %.12e\n", name, static_cast<int>(i) + first, v[i]);
    s += buf;
  }
  return s;
}

class Tf final : public AdequacySub {
 public:
  void setup(CLI::App& sub) override {
    add_system_option(sub, system_);
    sub.add_option("--threshold", threshold_,
                   "Nyquist choice: the smallest w beyond which |W(jw)| stays below this")
        ->type_name("A")
        ->capture_default_str();
  }

  int run(bool json, Io& io) override {
    Reporter rep(io, json);
    if (!(threshold_ > 0) || !std::isfinite(threshold_))
      rep.diags().error(kBadArgument, {}, "--threshold must be positive");
    auto sys = rep.diags().has_errors() ? std::nullopt : resolve_system(system_, rep.diags());
    if (!sys) return rep.fail();
    double omega = control::omega_mean(*sys);
    double wn = control::nyquist_w(*sys, threshold_);
    auto b = control::companion_b(*sys);
    if (json) {
      Json out;
      out["system"] = sys->name;
      out["order"] = sys->order();
      out["Omega"] = omega;
      out["threshold"] = threshold_;
      out["nyquist_w"] = number_json(wn);
      out["wkv"] = number_json(2 * wn);
      out["d"] = list_json(sys->d);
      out["c"] = list_json(sys->c);
      out["b"] = list_json(b);
      rep.print(out);
      return kExitOk;
    }
    std::ostream& o = rep.out();
    char buf[200];
    o << "system " << sys->name << ": W(p) = C(p)/D(p), order " << sys->order()
      << (sys->links.empty() ? "" : ", given as " + std::to_string(sys->links.size()) + " links")
      << "\n";
    std::snprintf(buf, sizeof buf, "Omega = (d0/dn)^(1/n) = %.6f rad/s\n", omega);
    o << buf;
    std::snprintf(buf, sizeof buf,
                  "Nyquist choice: |W(jw)| < %g for w > %.4f rad/s, so w_kv = %.4f rad/s\n",
                  threshold_, wn, 2 * wn);
    o << buf;
    o << "D(p) coefficients:\n" << list_text("d", sys->d, 0);
    o << "C(p) coefficients:\n" << list_text("c", sys->c, 0);
    o << "companion form (SpDr) b:\n" << list_text("b", b, 1);
    return kExitOk;
  }

 private:
  std::string system_ = "wh";
  double threshold_ = 0.004;
};

const AdequacySubRegistrar<Tf> kRegistrar(
    "tf", "Transfer function, companion form, Omega and the Nyquist choice of a system");

}  // namespace
}  // namespace mvl::cli
