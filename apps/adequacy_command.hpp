#pragma once
// `mvlsim adequacy SUB`: the frame of the adequacy subcommands (issue 5, spec adequacy.md). Each
// subcommand lives in its own apps/adequacy_*.cpp and registers itself with a static
// AdequacySubRegistrar, as the top-level commands do (command.hpp). The frame adds `--json` to
// every subcommand (`mvlsim adequacy km --json ...`); the sub gets its value in run().
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/command.hpp"
#include "apps/output.hpp"
#include "engine/diagnostic.hpp"
#include "models/control/system/continuous_system.hpp"
#include "models/control/system/scheme.hpp"

namespace CLI {  // NOLINT(readability-identifier-naming): CLI11's namespace
class App;
class Option;
}  // namespace CLI

namespace mvl::cli {

class AdequacySub {  // one `mvlsim adequacy NAME`
 public:
  virtual ~AdequacySub() = default;
  virtual void setup(CLI::App& sub) = 0;   // its options (bind to members)
  virtual int run(bool json, Io& io) = 0;  // exit code 0/1/2 (apps/command.hpp)
};

struct AdequacySubInfo {
  std::string name, description;
  std::function<std::unique_ptr<AdequacySub>()> make;
};

std::vector<AdequacySubInfo>& adequacy_subs();  // registry (in registration order)

template <class T>
struct AdequacySubRegistrar {
  AdequacySubRegistrar(std::string name, std::string description) {
    adequacy_subs().push_back(
        {std::move(name), std::move(description), [] { return std::make_unique<T>(); }});
  }
};

// ---- Common options. They only bind strings/numbers; the checks run in run() through the
// resolve_/check_ functions below, so that bad values are input errors (exit 1, a clear
// message, with --json the error object), not usage errors.

// --system wh|FILE (default "wh").
CLI::Option* add_system_option(CLI::App& sub, std::string& system);
// --scheme NAME (rect, trap, simp13, simp38, weddle, rk4); default given by the caller's value.
CLI::Option* add_scheme_option(CLI::App& sub, std::string& scheme);
// --wkv W (angular sampling frequency, rad/s).
CLI::Option* add_wkv_option(CLI::App& sub, double& wkv);
// --x X (w_c = w_kv / x).
CLI::Option* add_x_option(CLI::App& sub, double& x);
// --plot FILE.svg.
CLI::Option* add_plot_option(CLI::App& sub, std::string& path);
// A comma-separated list of numbers (--wbar 0.1,0.5,1; --w 1,5,10).
CLI::Option* add_list_option(CLI::App& sub, const std::string& name, std::vector<double>& values,
                             const std::string& help);

// Diagnostic code of a bad adequacy argument (w_kv <= 0, x < 2, unknown scheme, ...).
inline constexpr const char* kBadArgument = codes::kBadParameter;

// load_system with its diagnostics.
std::optional<control::ContinuousSystem> resolve_system(const std::string& system,
                                                        Diagnostics& diags);
// The scheme of that name, or an error naming the known ones.
std::optional<control::Scheme> resolve_scheme(const std::string& scheme, Diagnostics& diags);
// w_kv > 0 and finite.
bool check_wkv(double wkv, Diagnostics& diags);
// x >= 2 (w_c at or below Nyquist) and finite.
bool check_x(double x, Diagnostics& diags);
// Writes an SVG (or any text) file; an E012 error when it cannot.
bool write_text_file(const std::string& path, const std::string& text, Diagnostics& diags);

// ---- JSON: a double as a number, or null when it is not finite (JSON has no inf/nan).
Json number_json(double v);
// Radians to degrees, wrapped to (-180, 180].
double wrap_degrees(double radians);

}  // namespace mvl::cli
