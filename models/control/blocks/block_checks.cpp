// Domain and parameter checks of the control blocks (block_checks.hpp).
#include "models/control/blocks/block_checks.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "engine/domain.hpp"

namespace mvl::control {

void domain_error(const BlockSpec& spec, Diagnostics& diags, const std::string& message) {
  diags.error(codes::kDomainMismatch, spec.loc,
              fmt::format("'{}' of node '{}': {}", spec.kind, spec.node, message));
}

void param_error(const BlockSpec& spec, std::size_t i, Diagnostics& diags,
                 const std::string& message) {
  const SourceLoc& at =
      i < spec.params.size() && spec.params[i].loc.line ? spec.params[i].loc : spec.loc;
  diags.error(codes::kBadParameter, at,
              fmt::format("'{}' of node '{}': {}", spec.kind, spec.node, message));
}

std::optional<NumFormat> numeric_out(const BlockSpec& spec, Diagnostics& diags) {
  auto f = spec.out_domain ? numeric_format(*spec.out_domain) : std::nullopt;
  if (!f)
    domain_error(spec, diags,
                 fmt::format("the output must be 'real' or a q(m,n) word, not '{}'",
                             spec.out_domain ? spec.out_domain->name() : "?"));
  return f;
}

std::optional<NumFormat> numeric_args_and_out(const BlockSpec& spec, Diagnostics& diags,
                                              std::vector<NumFormat>& in, std::size_t first,
                                              std::size_t last) {
  last = std::min(last, spec.arg_domains.size());
  const auto out = numeric_out(spec, diags);
  bool ok = out.has_value();
  for (std::size_t i = first; i < last; ++i) {
    const auto f = numeric_format(*spec.arg_domains[i]);
    if (!f) {
      domain_error(spec, diags,
                   fmt::format("argument {} must be 'real' or a q(m,n) word, not '{}'", i + 1,
                               spec.arg_domains[i]->name()));
      ok = false;
      continue;
    }
    if (out && f->real != out->real) {
      domain_error(spec, diags,
                   fmt::format("argument {} is {} but the output is {}: real and fixed-point "
                               "words do not mix (convert with a gain into the other domain is "
                               "not allowed either)",
                               i + 1, f->real ? "real" : "a fixed-point word",
                               out->real ? "real" : "a fixed-point word"));
      ok = false;
    }
    in.push_back(*f);
  }
  if (!ok) return std::nullopt;
  return out;
}

bool require_params(const BlockSpec& spec, std::size_t count, const char* what,
                    Diagnostics& diags) {
  if (spec.params.size() == count) return true;
  diags.error(codes::kBadParameter, spec.loc,
              fmt::format("'{}' takes {} parameter{} ({}); node '{}' gives it {}", spec.kind, count,
                          count == 1 ? "" : "s", what, spec.node, spec.params.size()));
  return false;
}

std::optional<double> param_real(const BlockSpec& spec, std::size_t i, const char* what,
                                 Diagnostics& diags) {
  std::string_view t = spec.params[i].text;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v)) {
    param_error(
        spec, i, diags,
        fmt::format("{} must be a finite decimal number, not '{}'", what, spec.params[i].text));
    return std::nullopt;
  }
  return v;
}

bool require_status_out(const BlockSpec& spec, Diagnostics& diags) {
  const auto n = spec.out_domain ? spec.out_domain->size() : 0;
  if (n == 2 || n == 3) return true;
  domain_error(spec, diags,
               fmt::format("the status output must be 'qstatus' {{ok, sat, wrap}} or a 2-valued "
                           "domain (0 = ok, 1 = overflow), not '{}'",
                           spec.out_domain ? spec.out_domain->name() : "?"));
  return false;
}

}  // namespace mvl::control
