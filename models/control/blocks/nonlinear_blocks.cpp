// The non-linear and clocking control blocks (issue 5 item 1):
//   num_mul(a, b) = a * b (exact product, one rounding; twin num_mul_ovf as in linear_blocks.cpp)
//   sat[lo,hi](x)     = min(max(x, lo), hi)               (output in x's format)
//   deadband[w](x)    = 0 when |x| <= w, else x - sign(x) w (w >= 0; output in x's format)
//   cmp[OP](a, b)     = a OP b into a 2-valued domain (1 = true); OP gt (default), ge, lt, le,
//                       eq, ne; q words of different formats are compared exactly
//   delay(x)          = x: the next-state equation of a unit-delay register (`register d =
//                       delay(x)`), any domain, output domain = argument domain
//   sample_hold(x, en, held) = x when en = 1, else held: with `register held = delay(y)` on its
//                       own output y it samples x while en is 1 and holds it otherwise.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/block_library.hpp"
#include "engine/domain.hpp"
#include "models/control/blocks/block_checks.hpp"
#include "models/control/fixed_point/real_domain.hpp"

namespace mvl::control {
namespace {

class MulBlock final : public Block {
 public:
  MulBlock(NumFormat a, NumFormat b, NumFormat out, std::uint64_t status_size)
      : a_(a), b_(b), out_(out), status_size_(status_size) {}
  Value eval(std::span<const Value> args) const override {
    QFit r;
    if (out_.real) {
      const double p = real_value(args[0]) * real_value(args[1]);
      r = {real_code(p), std::isfinite(p) ? QStatus::ok : QStatus::sat};
    } else {
      const Int128 p = static_cast<Int128>(a_.q.to_int(args[0])) * b_.q.to_int(args[1]);
      r = fit(p, static_cast<int>(a_.q.n + b_.q.n), out_.q);
    }
    if (status_size_ == 0) return r.code;
    if (status_size_ == 2) return r.status == QStatus::ok ? 0 : 1;
    return static_cast<Value>(r.status);
  }

 private:
  NumFormat a_, b_, out_;
  std::uint64_t status_size_;
};

std::unique_ptr<Block> make_mul(const BlockSpec& spec, Diagnostics& diags, bool status) {
  if (!require_params(spec, 0, "none", diags)) return nullptr;
  std::vector<NumFormat> in;
  std::optional<NumFormat> out;
  if (status) {
    if (!require_status_out(spec, diags)) return nullptr;
    BlockSpec v = spec;
    v.out_domain = spec.arg_domains.back();
    out = numeric_args_and_out(v, diags, in, 0, 2);
  } else {
    out = numeric_args_and_out(spec, diags, in);
  }
  if (!out) return nullptr;
  return std::make_unique<MulBlock>(in[0], in[1], *out, status ? spec.out_domain->size() : 0);
}

// x in the output's own format (sat, deadband, delay, sample_hold need no rounding).
std::optional<NumFormat> same_format(const BlockSpec& spec, std::size_t i, Diagnostics& diags) {
  std::vector<NumFormat> in;
  const auto out = numeric_args_and_out(spec, diags, in, i, i + 1);
  if (!out) return std::nullopt;
  if (!(in[0] == *out)) {
    domain_error(spec, diags,
                 fmt::format("argument {} ('{}') must have the output's domain '{}'", i + 1,
                             spec.arg_domains[i]->name(), spec.out_domain->name()));
    return std::nullopt;
  }
  return out;
}

// A constant parameter as a code of the format (rounded, saturated).
Value constant(const NumFormat& f, double v) {
  if (f.real) return real_code(v);
  QFormat sat = f.q;
  sat.overflow = Overflow::saturate;
  return fit_double(v, sat).code;
}

class SatBlock final : public Block {
 public:
  SatBlock(NumFormat f, Value lo, Value hi) : f_(f), lo_(lo), hi_(hi) {}
  Value eval(std::span<const Value> a) const override {
    if (f_.real) return real_code(std::clamp(real_value(a[0]), real_value(lo_), real_value(hi_)));
    return f_.q.to_code(std::clamp(f_.q.to_int(a[0]), f_.q.to_int(lo_), f_.q.to_int(hi_)));
  }

 private:
  NumFormat f_;
  Value lo_, hi_;
};

std::unique_ptr<Block> make_sat(const BlockSpec& spec, Diagnostics& diags) {
  if (!require_params(spec, 2, "the limits lo, hi", diags)) return nullptr;
  const auto lo = param_real(spec, 0, "lo", diags);
  const auto hi = param_real(spec, 1, "hi", diags);
  const auto f = same_format(spec, 0, diags);
  if (!lo || !hi || !f) return nullptr;
  if (*lo > *hi) {
    param_error(spec, 0, diags, fmt::format("lo ({}) must not exceed hi ({})", *lo, *hi));
    return nullptr;
  }
  return std::make_unique<SatBlock>(*f, constant(*f, *lo), constant(*f, *hi));
}

class DeadbandBlock final : public Block {
 public:
  DeadbandBlock(NumFormat f, Value w) : f_(f), w_(w) {}
  Value eval(std::span<const Value> a) const override {
    if (f_.real) {
      const double x = real_value(a[0]), w = real_value(w_);
      return real_code(std::fabs(x) <= w ? 0.0 : (x > 0 ? x - w : x + w));
    }
    const std::int64_t x = f_.q.to_int(a[0]), w = f_.q.to_int(w_);
    return f_.q.to_code(x > w ? x - w : (x < -w ? x + w : 0));
  }

 private:
  NumFormat f_;
  Value w_;
};

std::unique_ptr<Block> make_deadband(const BlockSpec& spec, Diagnostics& diags) {
  if (!require_params(spec, 1, "the half-width w", diags)) return nullptr;
  const auto w = param_real(spec, 0, "w", diags);
  const auto f = same_format(spec, 0, diags);
  if (!w || !f) return nullptr;
  if (*w < 0) {
    param_error(spec, 0, diags, fmt::format("the half-width must be >= 0, not {}", *w));
    return nullptr;
  }
  return std::make_unique<DeadbandBlock>(*f, constant(*f, *w));
}

enum class CmpOp { gt, ge, lt, le, eq, ne };

class CmpBlock final : public Block {
 public:
  CmpBlock(NumFormat a, NumFormat b, CmpOp op) : a_(a), b_(b), op_(op) {}
  Value eval(std::span<const Value> args) const override {
    int c = 0;  // sign of a - b
    if (a_.real) {
      const double x = real_value(args[0]), y = real_value(args[1]);
      if (std::isnan(x) || std::isnan(y)) return op_ == CmpOp::ne ? 1 : 0;
      c = x < y ? -1 : (x > y ? 1 : 0);
    } else {
      // Exact: scale both to the larger fraction count (<= 63 + 63 bits).
      const int n = static_cast<int>(std::max(a_.q.n, b_.q.n));
      const Int128 x = static_cast<Int128>(a_.q.to_int(args[0])) << (n - static_cast<int>(a_.q.n));
      const Int128 y = static_cast<Int128>(b_.q.to_int(args[1])) << (n - static_cast<int>(b_.q.n));
      c = x < y ? -1 : (x > y ? 1 : 0);
    }
    switch (op_) {
      case CmpOp::gt:
        return c > 0;
      case CmpOp::ge:
        return c >= 0;
      case CmpOp::lt:
        return c < 0;
      case CmpOp::le:
        return c <= 0;
      case CmpOp::eq:
        return c == 0;
      case CmpOp::ne:
        return c != 0;
    }
    return 0;
  }

 private:
  NumFormat a_, b_;
  CmpOp op_;
};

std::unique_ptr<Block> make_cmp(const BlockSpec& spec, Diagnostics& diags) {
  CmpOp op = CmpOp::gt;
  if (spec.params.size() > 1) {
    require_params(spec, 1, "optionally the relation gt, ge, lt, le, eq or ne", diags);
    return nullptr;
  }
  if (spec.params.size() == 1) {
    static constexpr std::pair<const char*, CmpOp> kOps[] = {{"gt", CmpOp::gt}, {"ge", CmpOp::ge},
                                                             {"lt", CmpOp::lt}, {"le", CmpOp::le},
                                                             {"eq", CmpOp::eq}, {"ne", CmpOp::ne}};
    bool found = false;
    for (const auto& [name, o] : kOps)
      if (spec.params[0].text == name) op = o, found = true;
    if (!found) {
      param_error(
          spec, 0, diags,
          fmt::format("the relation is gt, ge, lt, le, eq or ne, not '{}'", spec.params[0].text));
      return nullptr;
    }
  }
  const auto a = numeric_format(*spec.arg_domains[0]);
  const auto b = numeric_format(*spec.arg_domains[1]);
  if (!a || !b || a->real != b->real) {
    domain_error(spec, diags, "both arguments must be real, or both q(m,n) words");
    return nullptr;
  }
  if (!spec.out_domain || spec.out_domain->size() != 2) {
    domain_error(spec, diags, "the output must be a 2-valued domain (0 = false, 1 = true)");
    return nullptr;
  }
  return std::make_unique<CmpBlock>(*a, *b, op);
}

class DelayBlock final : public Block {
 public:
  Value eval(std::span<const Value> a) const override { return a[0]; }
};

std::unique_ptr<Block> make_delay(const BlockSpec& spec, Diagnostics& diags) {
  if (!require_params(spec, 0, "none", diags)) return nullptr;
  if (spec.arg_domains[0] != spec.out_domain) {
    const auto a = numeric_format(*spec.arg_domains[0]);
    const auto o = spec.out_domain ? numeric_format(*spec.out_domain) : std::nullopt;
    if (!a || !o || !(*a == *o)) {
      domain_error(spec, diags,
                   fmt::format("a unit delay keeps its argument's domain: '{}' is not '{}'",
                               spec.arg_domains[0]->name(),
                               spec.out_domain ? spec.out_domain->name() : "?"));
      return nullptr;
    }
  }
  return std::make_unique<DelayBlock>();
}

class SampleHoldBlock final : public Block {
 public:
  Value eval(std::span<const Value> a) const override { return a[1] == 1 ? a[0] : a[2]; }
};

std::unique_ptr<Block> make_sample_hold(const BlockSpec& spec, Diagnostics& diags) {
  if (!require_params(spec, 0, "none", diags)) return nullptr;
  const auto x = same_format(spec, 0, diags);
  const auto h = same_format(spec, 2, diags);
  if (!x || !h) return nullptr;
  if (spec.arg_domains[1]->size() != 2) {
    domain_error(spec, diags, "the enable (argument 2) must be 2-valued (1 = sample)");
    return nullptr;
  }
  return std::make_unique<SampleHoldBlock>();
}

const BlockRegistrar kMul{
    {"num_mul", "a * b over real or q(m,n) words (exact, one rounding)", 2, 2,
     [](const BlockSpec& s, Diagnostics& d) { return make_mul(s, d, false); }}};
const BlockRegistrar kMulOvf{
    {"num_mul_ovf", "overflow status of num_mul (a, b, the result node)", 3, 3,
     [](const BlockSpec& s, Diagnostics& d) { return make_mul(s, d, true); }}};
const BlockRegistrar kSat{{"sat", "saturation min(max(x, lo), hi)", 1, 1, &make_sat}};
const BlockRegistrar kDeadband{
    {"deadband", "dead band: 0 within |x| <= w, else x -+ w", 1, 1, &make_deadband}};
const BlockRegistrar kCmp{
    {"cmp", "comparator a OP b (gt default) into a 2-valued domain", 2, 2, &make_cmp}};
const BlockRegistrar kDelay{
    {"delay", "x: the next state of a unit-delay register", 1, 1, &make_delay}};
const BlockRegistrar kSampleHold{
    {"sample_hold", "x when en = 1, else held", 3, 3, &make_sample_hold}};

}  // namespace
}  // namespace mvl::control
