// mvlsim adequacy wordlength (issue 5 item 7): the sine experiment with fixed-point words q(m,n)
// of increasing width. m is sized from the real run (the largest |signal| of any node: m integer
// bits hold it); for width w = m + n + 1 from m + 2 up to 64, the shortest word whose delA and dfi
// stay within --bounds of the real model's, without overflow, is reported. Then, at that n, m is
// lowered until the status nodes (*_ovf) first report an overflow: where and when it occurs.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "apps/adequacy_control_options.hpp"
#include "models/control/experiment/sine_experiment.hpp"

namespace mvl::cli {
namespace {

class WordLength final : public AdequacySub {
 public:
  void setup(CLI::App& sub) override {
    model_.setup(sub, false);
    add_wkv_option(sub, wkv_)->capture_default_str();
    add_x_option(sub, x_)->capture_default_str();
    add_list_option(sub, "--bounds", bounds_,
                    "the largest |delA - delA_real| and |dfi - dfi_real| (degrees) accepted")
        ->capture_default_str();
    sub.add_option("--rounding", rounding_, "nearest or truncate")->capture_default_str();
    sub.add_option("--overflow", overflow_, "saturate or wrap")->capture_default_str();
  }

  int run(bool json, Io& io) override {
    Reporter rep(io, json);
    auto sys = resolve_system(model_.system, rep.diags());
    auto co = model_.resolve(rep.diags());
    check_wkv(wkv_, rep.diags());
    check_x(x_, rep.diags());
    if (bounds_.size() != 2 || !(bounds_[0] >= 0) || !(bounds_[1] >= 0))
      rep.diags().error(kBadArgument, {}, "--bounds is two numbers >= 0: delA,dfi");
    const auto base = parse_word("0,1," + rounding_ + "," + overflow_, rep.diags());
    if (rep.diags().has_errors() || !sys || !co || !base) return rep.fail();
    control::SineOptions so;
    so.wkv = wkv_;
    so.x = x_;
    so.compile = *co;
    auto real = control::run_sine(*sys, so, rep.diags());
    if (!real) return rep.fail();
    Json out = model_.json();
    out["wkv"] = wkv_;
    out["x"] = x_;
    out["stable"] = real->stable;
    out["pole_radius"] = real->pole_radius;
    if (!real->stable || !real->delA) {
      out["real"] = nullptr;
      out["shortest"] = nullptr;
      return finish(rep, json, out, !real->stable ? "the real model diverges" : "no steady state");
    }
    out["real"] = {{"delA", *real->delA}, {"dfi_deg", *real->dfi_deg}};
    out["bounds"] = {{"delA", bounds_[0]}, {"dfi_deg", bounds_[1]}};
    out["max_abs_signal"] = real->max_abs_signal;
    const std::uint32_t m =
        real->max_abs_signal < 1
            ? 0
            : static_cast<std::uint32_t>(std::floor(std::log2(real->max_abs_signal))) + 1;
    out["m"] = m;
    auto run_q = [&](std::uint32_t mm, std::uint32_t n) {
      control::SineOptions q = so;
      control::QFormat f = *base;
      f.m = mm;
      f.n = n;
      q.compile.word = f;
      return control::run_sine(*sys, q, rep.diags());
    };
    Json rows = Json::array();
    std::optional<std::uint32_t> best_n;
    for (std::uint32_t w = m + 2; w <= 64 && !best_n; ++w) {
      const std::uint32_t n = w - 1 - m;
      auto r = run_q(m, n);
      if (!r) return rep.fail();
      const bool within = r->delA && !r->overflow_tact &&
                          std::fabs(*r->delA - *real->delA) <= bounds_[0] &&
                          std::fabs(*r->dfi_deg - *real->dfi_deg) <= bounds_[1];
      rows.push_back({{"width", w},
                      {"m", m},
                      {"n", n},
                      {"delA", r->delA ? number_json(*r->delA) : Json(nullptr)},
                      {"dfi_deg", r->dfi_deg ? number_json(*r->dfi_deg) : Json(nullptr)},
                      {"overflow", r->overflow_tact.has_value()},
                      {"within", within}});
      if (within) best_n = n;
    }
    out["rows"] = rows;
    if (!best_n) {
      out["shortest"] = nullptr;
      out["overflow_first"] = nullptr;
      return finish(rep, json, out, "no word of at most 64 bits is within the bounds");
    }
    out["shortest"] = {
        {"width", m + *best_n + 1}, {"m", m}, {"n", *best_n}, {"word", fmt_word(m, *best_n)}};
    Json first = nullptr;
    for (std::uint32_t mm = m; mm-- > 0;) {
      auto r = run_q(mm, *best_n);
      if (!r) return rep.fail();
      if (r->overflow_tact) {
        first = {{"m", mm},
                 {"n", *best_n},
                 {"width", mm + *best_n + 1},
                 {"node", r->overflow_node},
                 {"tact", *r->overflow_tact}};
        break;
      }
    }
    out["overflow_first"] = first;
    return finish(rep, json, out, "");
  }

 private:
  std::string fmt_word(std::uint32_t m, std::uint32_t n) const {
    return "q(" + std::to_string(m) + "," + std::to_string(n) + "," + rounding_ + "," + overflow_ +
           ")";
  }

  int finish(Reporter& rep, bool json, const Json& out, const std::string& why) {
    if (json) {
      rep.print(out);
      return kExitOk;
    }
    std::ostream& o = rep.out();
    o << model_.describe() << ", w_kv = " << wkv_ << ", x = " << x_ << "\n";
    if (!why.empty() && out["real"].is_null()) {
      o << why << " (pole radius " << out["pole_radius"].get<double>() << ")\n";
      return kExitOk;
    }
    char line[200];
    std::snprintf(line, sizeof line, "real model: delA = %.6f  dfi = %.4f deg; bounds %g, %g deg\n",
                  out["real"]["delA"].get<double>(), out["real"]["dfi_deg"].get<double>(),
                  bounds_[0], bounds_[1]);
    o << line;
    o << "  width  m   n   delA        dfi (deg)   overflow\n";
    for (const auto& r : out["rows"]) {
      std::snprintf(
          line, sizeof line, "  %-6d %-3d %-3d %-11s %-11s %s\n", r["width"].get<int>(),
          r["m"].get<int>(), r["n"].get<int>(),
          r["delA"].is_null() ? "-" : std::to_string(r["delA"].get<double>()).c_str(),
          r["dfi_deg"].is_null() ? "-" : std::to_string(r["dfi_deg"].get<double>()).c_str(),
          r["overflow"].get<bool>() ? "yes" : "no");
      o << line;
    }
    if (!why.empty()) {
      o << why << "\n";
      return kExitOk;
    }
    o << "shortest word: " << out["shortest"]["word"].get<std::string>() << " ("
      << out["shortest"]["width"].get<int>() << " bits)\n";
    if (!out["overflow_first"].is_null())
      o << "overflow first with m = " << out["overflow_first"]["m"].get<int>() << " (node "
        << out["overflow_first"]["node"].get<std::string>() << ", tact "
        << out["overflow_first"]["tact"].get<int>() << ")\n";
    return kExitOk;
  }

  ControlModelOptions model_;
  double wkv_ = 300, x_ = 50;
  std::vector<double> bounds_{0.01, 0.5};
  std::string rounding_ = "nearest", overflow_ = "saturate";
};

const AdequacySubRegistrar<WordLength> kRegistrar(
    "wordlength", "The shortest fixed-point word q(m,n) whose sine experiment stays within bounds");

}  // namespace
}  // namespace mvl::cli
