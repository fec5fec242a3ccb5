// The compiled-network options of the adequacy subcommands (adequacy_control_options.hpp).
#include "apps/adequacy_control_options.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <sstream>

namespace mvl::cli {

void ControlModelOptions::setup(CLI::App& sub, bool with_word) {
  add_system_option(sub, system);
  sub.add_option("--realization", realization,
                 "companion (the seed's SpDr) or cascade (PSEZv, needs the product form)")
      ->capture_default_str();
  add_scheme_option(sub, scheme);
  sub.add_option("--policy", policy,
                 "jacobi (every state term delayed), seidel (in --order) or implicit (each "
                 "link's loop solved in the tact)")
      ->capture_default_str();
  sub.add_option("--order", order, "seidel: the order of the states, e.g. 7,6,5,4,3,2,1 (default)");
  sub.add_option("--rect-input", rect_input,
                 "rect: the input enters as f[n-1] (previous, the literal formula) or f[n] "
                 "(current)")
      ->capture_default_str();
  if (with_word)
    sub.add_option("--word", word,
                   "compute in fixed-point words q(M,N): M,N[,nearest|truncate][,saturate|wrap] "
                   "(default: real, IEEE double)");
}

static std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

std::optional<control::QFormat> parse_word(const std::string& text, Diagnostics& diags) {
  const auto parts = split(text);
  control::QFormat f;
  bool ok = parts.size() >= 2 && parts.size() <= 4;
  for (std::size_t i = 0; ok && i < 2; ++i) {
    std::uint32_t v = 0;
    const auto r = std::from_chars(parts[i].data(), parts[i].data() + parts[i].size(), v);
    ok = r.ec == std::errc() && r.ptr == parts[i].data() + parts[i].size();
    (i == 0 ? f.m : f.n) = v;
  }
  for (std::size_t i = 2; ok && i < parts.size(); ++i) {
    if (parts[i] == "nearest" || parts[i] == "truncate")
      f.rounding = parts[i] == "nearest" ? control::Rounding::nearest : control::Rounding::truncate;
    else if (parts[i] == "saturate" || parts[i] == "wrap")
      f.overflow = parts[i] == "saturate" ? control::Overflow::saturate : control::Overflow::wrap;
    else
      ok = false;
  }
  if (ok && f.m + f.n + 1 > 64) ok = false;
  if (!ok) {
    diags.error(kBadArgument, {},
                "--word is M,N[,nearest|truncate][,saturate|wrap] with M + N + 1 <= 64, not '" +
                    text + "'");
    return std::nullopt;
  }
  return f;
}

std::optional<control::CompileOptions> ControlModelOptions::resolve(Diagnostics& diags) const {
  control::CompileOptions o;
  bool ok = true;
  if (auto r = control::parse_realization(realization)) {
    o.realization = *r;
  } else {
    diags.error(kBadArgument, {},
                "unknown realization '" + realization + "' (known: companion, cascade)");
    ok = false;
  }
  if (auto s = resolve_scheme(scheme, diags)) {
    if (*s == control::Scheme::rk4) {
      diags.error(kBadArgument, {},
                  "rk4 is the double-integrator scheme x'' = f and compiles no system; use rect, "
                  "trap, simp13, simp38 or weddle");
      ok = false;
    }
    o.scheme = *s;
  } else {
    ok = false;
  }
  if (auto p = control::parse_policy(policy)) {
    o.policy = *p;
  } else {
    diags.error(kBadArgument, {},
                "unknown policy '" + policy + "' (known: jacobi, seidel, implicit)");
    ok = false;
  }
  for (const auto& item : split(order)) {
    std::size_t v = 0;
    const auto r = std::from_chars(item.data(), item.data() + item.size(), v);
    if (r.ec != std::errc() || r.ptr != item.data() + item.size()) {
      diags.error(kBadArgument, {}, "--order is a list of state numbers, e.g. 7,6,5,4,3,2,1");
      ok = false;
      break;
    }
    o.order.push_back(v);
  }
  if (rect_input == "previous" || rect_input == "current") {
    o.rect_input_current = rect_input == "current";
  } else {
    diags.error(kBadArgument, {}, "--rect-input is previous or current, not '" + rect_input + "'");
    ok = false;
  }
  if (!word.empty()) {
    o.word = parse_word(word, diags);
    ok = ok && o.word.has_value();
  }
  if (!ok) return std::nullopt;
  return o;
}

Json ControlModelOptions::json() const {
  Json j;
  j["system"] = system;
  j["realization"] = realization;
  j["scheme"] = scheme;
  j["policy"] = policy;
  if (!order.empty()) j["order"] = order;
  if (!word.empty()) j["word"] = word;
  return j;
}

std::string ControlModelOptions::describe() const {
  std::string s = system + ": " + realization + ", " + scheme + ", " + policy;
  if (!order.empty()) s += " (" + order + ")";
  if (!word.empty()) s += ", words q(" + word + ")";
  return s;
}

}  // namespace mvl::cli
