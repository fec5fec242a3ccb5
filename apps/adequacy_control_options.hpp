#pragma once
// The options shared by `mvlsim adequacy sine`, `threshold` and `wordlength` (the compiled-network
// subcommands of helper "controlhw"): --system, --realization, --scheme, --policy, --order,
// --rect-input and (sine only) --word, checked in run() into control::CompileOptions.
#include <optional>
#include <string>

#include "apps/adequacy_command.hpp"
#include "models/control/compile/compiler.hpp"

namespace mvl::cli {

struct ControlModelOptions {
  std::string system = "wh";
  std::string realization = "companion";
  std::string scheme = "trap";
  std::string policy = "seidel";
  std::string order;  // "7,6,5,4,3,2,1"; empty = x_n first
  std::string rect_input = "previous";
  std::string word;  // "M,N[,nearest|truncate][,saturate|wrap]"; empty = real

  void setup(CLI::App& sub, bool with_word = true);
  // The compile options (T unset), or nullopt with E008 errors for unknown names.
  std::optional<control::CompileOptions> resolve(Diagnostics& diags) const;
  // {"system", "realization", "scheme", "policy"[, "order"][, "word"]}
  Json json() const;
  // "wh: companion, trap, seidel"
  std::string describe() const;
};

// "M,N[,ROUNDING][,OVERFLOW]" as a q format (E008 on error).
std::optional<control::QFormat> parse_word(const std::string& text, Diagnostics& diags);

}  // namespace mvl::cli
