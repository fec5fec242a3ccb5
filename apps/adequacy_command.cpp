// The shared parts of `mvlsim adequacy SUB`: the sub registry, the common options and their
// checks (issue 5 "Bad input": unknown scheme, w_kv <= 0, x < 2 are input errors, exit 1).
#include "apps/adequacy_command.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <fstream>

namespace mvl::cli {

std::vector<AdequacySubInfo>& adequacy_subs() {
  static std::vector<AdequacySubInfo> subs;
  return subs;
}

CLI::Option* add_system_option(CLI::App& sub, std::string& system) {
  return sub.add_option("--system", system, "The analog system: 'wh' (built in) or a .tf file")
      ->type_name("wh|FILE")
      ->capture_default_str();
}

CLI::Option* add_scheme_option(CLI::App& sub, std::string& scheme) {
  return sub
      .add_option("--scheme", scheme, std::string("Integration scheme: ") + control::scheme_names())
      ->type_name("S")
      ->capture_default_str();
}

CLI::Option* add_wkv_option(CLI::App& sub, double& wkv) {
  return sub.add_option("--wkv", wkv, "Angular sampling frequency w_kv (rad/s), T = 2 pi / w_kv")
      ->type_name("W")
      ->capture_default_str();
}

CLI::Option* add_x_option(CLI::App& sub, double& x) {
  return sub.add_option("--x", x, "Ratio w_kv / w_c of the test sine (>= 2)")
      ->type_name("X")
      ->capture_default_str();
}

CLI::Option* add_plot_option(CLI::App& sub, std::string& path) {
  return sub.add_option("--plot", path, "Also draw the result into this SVG file")
      ->type_name("FILE.svg");
}

CLI::Option* add_list_option(CLI::App& sub, const std::string& name, std::vector<double>& values,
                             const std::string& help) {
  return sub.add_option(name, values, help)->delimiter(',')->type_name("V1,V2,...");
}

std::optional<control::ContinuousSystem> resolve_system(const std::string& system,
                                                        Diagnostics& diags) {
  return control::load_system(system, diags);
}

std::optional<control::Scheme> resolve_scheme(const std::string& scheme, Diagnostics& diags) {
  auto s = control::parse_scheme(scheme);
  if (!s)
    diags.error(kBadArgument, {},
                "unknown scheme '" + scheme + "' (known: " + control::scheme_names() + ")");
  return s;
}

bool check_wkv(double wkv, Diagnostics& diags) {
  if (std::isfinite(wkv) && wkv > 0) return true;
  diags.error(kBadArgument, {},
              "--wkv must be a positive sampling frequency (rad/s), got " + std::to_string(wkv));
  return false;
}

bool check_x(double x, Diagnostics& diags) {
  if (std::isfinite(x) && x >= 2) return true;
  diags.error(
      kBadArgument, {},
      "--x must be at least 2 (w_c = w_kv / x at or below Nyquist), got " + std::to_string(x));
  return false;
}

bool write_text_file(const std::string& path, const std::string& text, Diagnostics& diags) {
  std::ofstream out(path, std::ios::binary);
  if (out) out << text;
  if (!out) {
    diags.error(codes::kFile, SourceLoc{path, 0, 0}, "cannot write the file");
    return false;
  }
  return true;
}

Json number_json(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

double wrap_degrees(double radians) {
  double d = std::remainder(radians * 180.0 / M_PI, 360.0);  // [-180, 180]
  if (d <= -180.0) d += 360.0;
  return d;
}

}  // namespace mvl::cli
