#include "support/test_paths.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "netlists/netlist_reader.hpp"

namespace mvl::test {

std::string source_dir() { return MVLSIM_SOURCE_DIR; }
std::string example(std::string_view relative) {
  return source_dir() + "/netlists/examples/" + std::string(relative);
}
std::string shared_dir() { return MVLSIM_SHARED_DIR; }
bool has_shared() { return std::filesystem::is_directory(shared_dir() + "/netlists"); }

static std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string slurp_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json run_mvlsim_json(const std::string& args) {
  const CommandResult r = run_mvlsim(args);
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
  return nlohmann::json::parse(r.out);
}

CommandResult run_mvlsim(const std::string& args, const std::string& stdin_text) {
  auto dir = std::filesystem::temp_directory_path() /
             ("mvlsim-test-" + std::to_string(::getpid()) + "-" +
              std::to_string(reinterpret_cast<std::uintptr_t>(&stdin_text)));
  std::filesystem::create_directories(dir);
  std::string in = (dir / "in").string(), out = (dir / "out").string(),
              err = (dir / "err").string();
  std::ofstream(in) << stdin_text;
  std::string cmd = std::string(MVLSIM_BINARY) + " " + args + " <" + in + " >" + out + " 2>" + err;
  int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove_all(dir);
  return r;
}

Network parse_or_fail(std::string_view text, std::string_view format) {
  Diagnostics diags;
  auto net = parse_netlist(text, "test." + std::string(format), format, diags);
  EXPECT_TRUE(net.has_value()) << diags.to_string();
  EXPECT_TRUE(diags.empty()) << diags.to_string();
  if (!net) throw std::runtime_error("netlist did not parse:\n" + diags.to_string());
  return std::move(*net);
}

std::string errors_of(std::string_view text, const std::string& file) {
  Diagnostics diags;
  auto net = parse_netlist(text, file, "", diags);
  EXPECT_FALSE(net.has_value()) << text;
  EXPECT_TRUE(diags.has_errors()) << text;
  return diags.to_string();
}

std::string diagnostics_of(std::string_view text, const std::string& file) {
  Diagnostics diags;
  auto net = parse_netlist(text, file, "", diags);
  EXPECT_EQ(net.has_value(), !diags.has_errors()) << diags.to_string();
  return diags.to_string();
}

}  // namespace mvl::test
