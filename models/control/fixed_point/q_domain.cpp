// The parametric domain kind q(M,N[,ROUNDING][,OVERFLOW]) and the status domain qstatus
// (issue 5 item 1), registered like the word kinds (models/words/word_kinds.cpp): the factory
// checks the parameters and reports E013 at the parameter.
#include "models/control/fixed_point/q_domain.hpp"

#include <fmt/format.h>

#include <charconv>

#include "engine/domain_library.hpp"

namespace mvl::control {

std::optional<Value> QDomain::parse(std::string_view text) const {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double v = 0;
  const auto* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != end) return std::nullopt;
  const QFit q = fit_double(v, format_);
  if (q.status != QStatus::ok) return std::nullopt;
  return q.code;
}

std::shared_ptr<QDomain> make_q_domain(std::string name, QFormat format, std::string* why) {
  if (format.m + format.n + 1 > kMaxQWidth) {
    if (why)
      *why = fmt::format(
          "a q(m,n) word has m + n + 1 <= {} bits (sign, m integer, n fraction); "
          "'{}' has {}",
          kMaxQWidth, name, format.m + format.n + 1);
    return nullptr;
  }
  return std::make_shared<QDomain>(std::move(name), format);
}

std::shared_ptr<const Domain> qstatus_domain() {
  static const std::shared_ptr<const Domain> d =
      make_enum_domain("qstatus", {"ok", "sat", "wrap"}, nullptr);
  return d;
}

namespace {

std::optional<std::uint32_t> small_number(const DomainParam& p) {
  std::uint32_t v = 0;
  if (p.text.empty() || p.text.size() > 3) return std::nullopt;
  for (char c : p.text) {
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + static_cast<std::uint32_t>(c - '0');
  }
  return v;
}

std::shared_ptr<Domain> make_q(const std::string& name, std::span<const DomainParam> params,
                               const SourceLoc& loc, Diagnostics& diags) {
  if (params.size() < 2 || params.size() > 4) {
    diags.error(codes::kBadDomain, loc,
                fmt::format("domain kind 'q' takes 2 to 4 parameters "
                            "(q(M,N[,nearest|truncate][,saturate|wrap])); '{}' gives it {}",
                            name, params.size()));
    return nullptr;
  }
  QFormat f;
  const char* what[2] = {"integer bits M", "fraction bits N"};
  for (int i = 0; i < 2; ++i) {
    const auto v = small_number(params[i]);
    if (!v) {
      diags.error(
          codes::kBadDomain, params[i].loc.line ? params[i].loc : loc,
          fmt::format("the {} of '{}' is a number, not '{}'", what[i], name, params[i].text));
      return nullptr;
    }
    (i == 0 ? f.m : f.n) = *v;
  }
  bool rounding_seen = false, overflow_seen = false;
  for (std::size_t i = 2; i < params.size(); ++i) {
    const std::string& t = params[i].text;
    if (!rounding_seen && (t == "nearest" || t == "truncate")) {
      f.rounding = t == "nearest" ? Rounding::nearest : Rounding::truncate;
      rounding_seen = true;
    } else if (!overflow_seen && (t == "saturate" || t == "wrap")) {
      f.overflow = t == "saturate" ? Overflow::saturate : Overflow::wrap;
      overflow_seen = true;
    } else {
      diags.error(codes::kBadDomain, params[i].loc.line ? params[i].loc : loc,
                  fmt::format("'{}' of '{}' is neither a rounding (nearest, truncate) nor an "
                              "overflow mode (saturate, wrap), or it is given twice",
                              t, name));
      return nullptr;
    }
  }
  std::string why;
  auto d = make_q_domain(name, f, &why);
  if (!d) diags.error(codes::kBadDomain, loc, why);
  return d;
}

const DomainKindRegistrar kQ{{"q", "q(M,N[,nearest|truncate][,saturate|wrap])",
                              "signed fixed-point word Qm.n of m+n+1 <= 64 bits", &make_q}};
const DomainRegistrar kQStatus{
    {qstatus_domain(), "status of fixed-point arithmetic: ok, sat (saturated), wrap (wrapped)"}};

}  // namespace
}  // namespace mvl::control
