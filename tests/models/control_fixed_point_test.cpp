// Fixed-point words q(m,n), the real domain and the control blocks (models/control/fixed_point,
// models/control/blocks): rounding and saturation checked exhaustively on small words against an
// independent computation (exact small integers in doubles, std::round / std::floor).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/block_library.hpp"
#include "engine/domain_library.hpp"
#include "models/control/fixed_point/q_domain.hpp"
#include "models/control/fixed_point/real_domain.hpp"

namespace mvl::control {
namespace {

QFormat fmt_q(std::uint32_t m, std::uint32_t n, Rounding r = Rounding::nearest,
              Overflow o = Overflow::saturate) {
  return QFormat{m, n, r, o};
}

// The reference: v / 2^s as a word of f, by doubles (every value here is a small exact integer).
std::pair<std::int64_t, QStatus> reference_fit(double v, int s, const QFormat& f) {
  const double scaled = std::ldexp(v, static_cast<int>(f.n) - s);
  double q = f.rounding == Rounding::nearest ? std::round(scaled) : std::floor(scaled);
  const double lo = -std::ldexp(1.0, static_cast<int>(f.width()) - 1), hi = -lo - 1;
  if (q >= lo && q <= hi) return {static_cast<std::int64_t>(q), QStatus::ok};
  if (f.overflow == Overflow::saturate)
    return {static_cast<std::int64_t>(q > 0 ? hi : lo), QStatus::sat};
  const double span = 2 * -lo;
  double w = std::fmod(q - lo, span);
  if (w < 0) w += span;
  return {static_cast<std::int64_t>(w + lo), QStatus::wrap};
}

const QFormat kModes[] = {fmt_q(2, 3, Rounding::nearest, Overflow::saturate),
                          fmt_q(2, 3, Rounding::truncate, Overflow::saturate),
                          fmt_q(2, 3, Rounding::nearest, Overflow::wrap),
                          fmt_q(2, 3, Rounding::truncate, Overflow::wrap),
                          fmt_q(0, 4, Rounding::nearest, Overflow::saturate)};

TEST(ControlFixedPoint, FitMatchesIndependentRoundingAndOverflowExhaustively) {
  for (const QFormat& f : kModes)
    for (int s = 0; s <= 7; ++s)
      for (int v = -3000; v <= 3000; ++v) {
        const QFit got = fit(v, s, f);
        const auto [want, status] = reference_fit(v, s, f);
        ASSERT_EQ(f.to_int(got.code), want) << f.describe() << " v=" << v << " s=" << s;
        ASSERT_EQ(got.status, status) << f.describe() << " v=" << v << " s=" << s;
      }
}

TEST(ControlFixedPoint, FitOfDoublesIsExact) {
  const QFormat f = fmt_q(5, 10, Rounding::nearest, Overflow::saturate);
  EXPECT_EQ(f.to_int(fit_double(0.5, f).code), 512);
  EXPECT_EQ(f.to_int(fit_double(-0.5 / 1024, f).code), -1);  // a tie goes away from zero
  EXPECT_EQ(f.to_int(fit_double(0.4 / 1024, f).code), 0);
  EXPECT_EQ(fit_double(100.0, f).status, QStatus::sat);
  EXPECT_EQ(f.to_int(fit_double(100.0, f).code), f.max_int());
  EXPECT_EQ(f.to_int(fit_double(-1e300, f).code), f.min_int());
  const QFormat t = fmt_q(5, 10, Rounding::truncate, Overflow::saturate);
  EXPECT_EQ(t.to_int(fit_double(-0.4 / 1024, t).code), -1);  // floor
}

TEST(ControlFixedPoint, SixtyFourBitWordsKeepTheirExtremes) {
  const QFormat f = fmt_q(31, 32);
  EXPECT_EQ(f.width(), 64u);
  EXPECT_EQ(f.max_int(), INT64_MAX);
  EXPECT_EQ(f.min_int(), INT64_MIN);
  EXPECT_EQ(f.to_int(f.to_code(INT64_MIN)), INT64_MIN);
  EXPECT_EQ(fit(Int128{1} << 70, 0, f).status, QStatus::sat);
}

TEST(ControlFixedPoint, DomainKindFormatsAndParsesEveryCode) {
  Diagnostics d;
  const auto* kind = DomainLibrary::builtin().find_kind("q");
  ASSERT_NE(kind, nullptr);
  std::vector<DomainParam> p{{"2", {}}, {"3", {}}, {"truncate", {}}, {"wrap", {}}};
  auto dom = kind->make("s", p, {}, d);
  ASSERT_TRUE(dom) << d.to_string();
  EXPECT_EQ(dom->size(), 64u);
  const auto* q = dynamic_cast<const QDomain*>(dom.get());
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(q->qformat(), fmt_q(2, 3, Rounding::truncate, Overflow::wrap));
  for (Value c = 0; c < 64; ++c) {
    const std::string text = dom->format(c);
    EXPECT_EQ(std::stod(text), q->qformat().to_double(c)) << text;
    EXPECT_EQ(dom->parse(text), c) << text;
  }
  EXPECT_EQ(dom->format(q->qformat().to_code(-10)), "-1.25");
  EXPECT_EQ(dom->parse("4"), std::nullopt);  // out of range: max is 3.875
  EXPECT_EQ(dom->parse("abc"), std::nullopt);
}

TEST(ControlFixedPoint, BadDomainParametersAreE013) {
  const auto* kind = DomainLibrary::builtin().find_kind("q");
  struct Bad {
    std::vector<DomainParam> p;
    const char* message;
  };
  const Bad cases[] = {
      {{{"3", {}}}, "domain kind 'q' takes 2 to 4 parameters"},
      {{{"x", {}}, {"3", {}}}, "the integer bits M of 'w' is a number, not 'x'"},
      {{{"40", {}}, {"30", {}}}, "m + n + 1 <= 64 bits"},
      {{{"3", {}}, {"3", {}}, {"round", {}}}, "'round' of 'w' is neither a rounding"},
      {{{"3", {}}, {"3", {}}, {"wrap", {}}, {"saturate", {}}}, "is given twice"},
  };
  for (const auto& c : cases) {
    Diagnostics d;
    EXPECT_EQ(kind->make("w", c.p, {"f.mvl", 1, 1}, d), nullptr);
    ASSERT_EQ(d.items().size(), 1u);
    EXPECT_EQ(d.items()[0].code, "E013");
    EXPECT_NE(d.items()[0].message.find(c.message), std::string::npos) << d.items()[0].message;
  }
}

TEST(ControlFixedPoint, RealDomainRoundTripsDoubles) {
  auto r = DomainLibrary::builtin().find("real");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->size(), 0u);
  for (double v : {0.0, -1.5, 0.1, 1e-300, 6.02e23}) {
    EXPECT_EQ(r->parse(r->format(real_code(v))), real_code(v)) << v;
  }
  EXPECT_EQ(r->format(real_code(0.1)), "0.1");
  EXPECT_EQ(r->parse("x"), std::nullopt);
}

// ---- blocks, built by their factories over the given domains.

struct Built {
  std::unique_ptr<Block> block;
  Diagnostics diags;
};

Built build(const std::string& kind, std::vector<std::string> params,
            std::vector<const Domain*> args, const Domain* out) {
  BlockSpec s;
  s.kind = kind;
  for (auto& p : params) s.params.push_back({p, {}});
  s.arg_domains = std::move(args);
  s.out_domain = out;
  s.node = "y";
  Built b;
  const auto* k = BlockLibrary::builtin().find(kind);
  EXPECT_NE(k, nullptr) << kind;
  if (k) b.block = k->make(s, b.diags);
  return b;
}

TEST(ControlBlocks, LinearBlocksRoundOnceAfterExactSums) {
  for (const QFormat& out : kModes) {
    const auto a = make_q_domain("a", fmt_q(2, 3), nullptr);
    const auto y = make_q_domain("y", out, nullptr);
    const double k1 = 0.8125, k2 = -1.3;
    auto lin = build("lincomb", {"0.8125", "-1.3"}, {a.get(), a.get()}, y.get());
    auto ovf = build("lincomb_ovf", {"0.8125", "-1.3"}, {a.get(), a.get(), y.get()},
                     qstatus_domain().get());
    auto add = build("num_add", {}, {a.get(), a.get()}, y.get());
    auto sub = build("num_sub", {}, {a.get(), a.get()}, y.get());
    ASSERT_TRUE(lin.block && ovf.block && add.block && sub.block) << lin.diags.to_string();
    // The coefficients as the block holds them: round(k * 2^n_out) by the output's rounding.
    auto kq = [&](double k) {
      const double s = std::ldexp(k, static_cast<int>(out.n));
      return out.rounding == Rounding::nearest ? std::round(s) : std::floor(s);
    };
    const int scale = 3 + static_cast<int>(out.n);
    for (Value ca = 0; ca < 64; ++ca)
      for (Value cb = 0; cb < 64; ++cb) {
        const double xa = static_cast<double>(fmt_q(2, 3).to_int(ca));
        const double xb = static_cast<double>(fmt_q(2, 3).to_int(cb));
        const Value args[] = {ca, cb, 0};
        const auto [want, st] = reference_fit(xa * kq(k1) + xb * kq(k2), scale, out);
        ASSERT_EQ(out.to_int(lin.block->eval(args)), want) << out.describe() << ca << " " << cb;
        ASSERT_EQ(ovf.block->eval(args), static_cast<Value>(st));
        ASSERT_EQ(out.to_int(add.block->eval(args)), reference_fit(xa + xb, 3, out).first);
        ASSERT_EQ(out.to_int(sub.block->eval(args)), reference_fit(xa - xb, 3, out).first);
      }
  }
}

TEST(ControlBlocks, MultiplyIsExactThenRounded) {
  for (const QFormat& out : kModes) {
    const auto a = make_q_domain("a", fmt_q(2, 3), nullptr);
    const auto b = make_q_domain("b", fmt_q(1, 2), nullptr);
    const auto y = make_q_domain("y", out, nullptr);
    auto mul = build("num_mul", {}, {a.get(), b.get()}, y.get());
    auto ovf = build("num_mul_ovf", {}, {a.get(), b.get(), y.get()}, qstatus_domain().get());
    ASSERT_TRUE(mul.block && ovf.block) << mul.diags.to_string();
    for (Value ca = 0; ca < 64; ++ca)
      for (Value cb = 0; cb < 16; ++cb) {
        const double xa = static_cast<double>(fmt_q(2, 3).to_int(ca));
        const double xb = static_cast<double>(fmt_q(1, 2).to_int(cb));
        const Value args[] = {ca, cb, 0};
        const auto [want, st] = reference_fit(xa * xb, 5, out);
        ASSERT_EQ(out.to_int(mul.block->eval(args)), want);
        ASSERT_EQ(ovf.block->eval(args), static_cast<Value>(st));
      }
  }
}

TEST(ControlBlocks, SatDeadbandCmpDelaySampleHold) {
  const QFormat f = fmt_q(2, 3);
  const auto a = make_q_domain("a", f, nullptr);
  const auto b4 = make_q_domain("b", fmt_q(3, 1), nullptr);
  const auto bit = make_numbered_domain("bit", 2);
  auto sat = build("sat", {"-1.5", "2.25"}, {a.get()}, a.get());
  auto db = build("deadband", {"0.75"}, {a.get()}, a.get());
  auto gt = build("cmp", {}, {a.get(), b4.get()}, bit.get());
  auto le = build("cmp", {"le"}, {a.get(), b4.get()}, bit.get());
  auto dl = build("delay", {}, {a.get()}, a.get());
  auto sh = build("sample_hold", {}, {a.get(), bit.get(), a.get()}, a.get());
  ASSERT_TRUE(sat.block && db.block && gt.block && le.block && dl.block && sh.block);
  for (Value c = 0; c < 64; ++c) {
    const double x = f.to_double(c);
    const Value one[] = {c};
    EXPECT_EQ(f.to_double(sat.block->eval(one)), std::clamp(x, -1.5, 2.25));
    const double want_db = std::fabs(x) <= 0.75 ? 0 : (x > 0 ? x - 0.75 : x + 0.75);
    EXPECT_EQ(f.to_double(db.block->eval(one)), want_db);
    EXPECT_EQ(dl.block->eval(one), c);
    for (Value e = 0; e < 16; ++e) {
      const double z = fmt_q(3, 1).to_double(e);
      const Value two[] = {c, e};
      EXPECT_EQ(gt.block->eval(two), x > z ? 1u : 0u);
      EXPECT_EQ(le.block->eval(two), x <= z ? 1u : 0u);
    }
    const Value hold[] = {c, 0, 5}, sample[] = {c, 1, 5};
    EXPECT_EQ(sh.block->eval(hold), 5u);
    EXPECT_EQ(sh.block->eval(sample), c);
  }
}

TEST(ControlBlocks, RealBlocksComputeDoubles) {
  const auto r = real_domain();
  auto lin = build("lincomb", {"0.5", "2", "-1"}, {r.get(), r.get(), r.get()}, r.get());
  auto integ = build("integ", {"trap", "0.1"}, {r.get(), r.get(), r.get()}, r.get());
  auto solve = build("linsolve", {"2", "1", "2", "1", "1", "3"}, {r.get(), r.get()}, r.get());
  ASSERT_TRUE(lin.block && integ.block && solve.block) << solve.diags.to_string();
  const Value a3[] = {real_code(3), real_code(-1), real_code(0.25)};
  EXPECT_EQ(real_value(lin.block->eval(a3)), 1.5 - 2 - 0.25);
  // y[n-1] + T/2 (r[n] + r[n-1])
  EXPECT_DOUBLE_EQ(real_value(integ.block->eval(a3)), 3 + 0.05 * (-1 + 0.25));
  // [[2 1][1 3]] x = (5, 10): x = (1, 3).
  const Value e[] = {real_code(5), real_code(10)};
  EXPECT_NEAR(real_value(solve.block->eval(e)), 1.0, 1e-15);
}

TEST(ControlBlocks, Rk4BlocksAreTheSeedsEquations) {
  const auto r = real_domain();
  const std::vector<const Domain*> four(4, r.get());
  auto x1 = build("rk4_x1", {"0.5"}, four, r.get());
  auto x2 = build("rk4_x2", {"0.5"}, four, r.get());
  ASSERT_TRUE(x1.block && x2.block) << x1.diags.to_string() << x2.diags.to_string();
  // x1[k-2] = 1, x2[k-2] = 2, f[k-2] = 3, f[k-1] = 4: 1 + 2*0.5*2 + (2/3)(0.25)(3 + 8).
  const Value a1[] = {real_code(1), real_code(2), real_code(3), real_code(4)};
  EXPECT_DOUBLE_EQ(real_value(x1.block->eval(a1)), 1 + 2 + 2.0 / 3 * 0.25 * 11);
  // x2[k-2] = 1, f[k] = 2, f[k-1] = 3, f[k-2] = 4: 1 + (0.5/3)(2 + 12 + 4).
  EXPECT_DOUBLE_EQ(real_value(x2.block->eval(a1)), 1 + 0.5 / 3 * 18);
  EXPECT_FALSE(build("rk4_x1", {}, four, r.get()).block);
}

TEST(ControlBlocks, DomainAndParameterErrors) {
  const auto r = real_domain();
  const auto q = make_q_domain("w", fmt_q(3, 4), nullptr);
  const auto bit = make_numbered_domain("bit", 2);
  struct Bad {
    Built b;
    const char* code;
    const char* message;
  };
  Bad cases[] = {
      {build("num_add", {}, {r.get(), q.get()}, r.get()), "E007", "do not mix"},
      {build("gain", {"abc"}, {r.get()}, r.get()), "E008", "must be a finite decimal number"},
      {build("gain", {}, {r.get()}, r.get()), "E008", "takes 1 parameter"},
      {build("lincomb", {"1"}, {bit.get()}, bit.get()), "E007", "must be 'real' or a q(m,n)"},
      {build("integ", {"rk4", "0.1"}, {r.get(), r.get(), r.get()}, r.get()), "E008",
       "the blocks rk4_x1 and rk4_x2"},
      {build("integ", {"simp13", "0.1"}, {r.get(), r.get(), r.get()}, r.get()), "E006",
       "takes 4 arguments"},
      {build("linsolve", {"2", "1", "1", "2", "2", "4"}, {r.get(), r.get()}, r.get()), "E008",
       "singular"},
      {build("sat", {"2", "1"}, {r.get()}, r.get()), "E008", "must not exceed"},
      {build("delay", {}, {r.get()}, q.get()), "E007", "keeps its argument's domain"},
      {build("cmp", {}, {r.get(), r.get()}, r.get()), "E007", "2-valued"},
      {build("gain", {"1e30"}, {q.get()}, q.get()), "E008", "does not fit"},
      {build("num_add_ovf", {}, {q.get(), q.get(), q.get()}, q.get()), "E007", "status output"},
  };
  for (auto& c : cases) {
    EXPECT_EQ(c.b.block, nullptr) << c.message;
    ASSERT_FALSE(c.b.diags.items().empty()) << c.message;
    EXPECT_EQ(c.b.diags.items()[0].code, c.code) << c.b.diags.to_string();
    EXPECT_NE(c.b.diags.to_string().find(c.message), std::string::npos) << c.b.diags.to_string();
  }
}

}  // namespace
}  // namespace mvl::control
