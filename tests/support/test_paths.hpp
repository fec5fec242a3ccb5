#pragma once
// Where tests find the source tree, ../shared and the mvlsim binary, and how they run it.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "engine/network.hpp"

namespace mvl::test {

std::string source_dir();
std::string example(std::string_view relative);  // netlists/examples/<relative>
std::string shared_dir();
bool has_shared();  // ../shared is present (absent in a user's clone)

struct CommandResult {
  int exit_code = -1;
  std::string out;  // standard output
  std::string err;  // standard error
};
// Runs build/bin/mvlsim with the given argument string (shell syntax) and captures both streams.
CommandResult run_mvlsim(const std::string& args, const std::string& stdin_text = "");
// run_mvlsim that must succeed (a test failure naming the command and its stderr otherwise),
// with its standard output parsed as JSON.
nlohmann::json run_mvlsim_json(const std::string& args);

// The bytes of a file; throws std::runtime_error when it cannot be read.
std::string slurp_file(const std::string& path);

// Parses netlist text with the reader of `format`, failing the test on any diagnostic.
Network parse_or_fail(std::string_view text, std::string_view format = "native");

// The diagnostics of netlist text that must not load, read as `file` by the reader of its
// extension ("t.bench", "t.blif", ...); the test fails if a network comes out or no error does.
std::string errors_of(std::string_view text, const std::string& file);
// The diagnostics of netlist text that may load (warnings) or not; the test fails unless a
// network comes out exactly when there is no error.
std::string diagnostics_of(std::string_view text, const std::string& file);

}  // namespace mvl::test

#define MVL_REQUIRE_SHARED()                                                              \
  do {                                                                                    \
    if (!::mvl::test::has_shared())                                                       \
      GTEST_SKIP() << "../shared is absent (a user's clone): benchmark netlists skipped"; \
  } while (0)
