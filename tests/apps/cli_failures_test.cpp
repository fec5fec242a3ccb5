// mvlsim run on a block that refuses its arguments and on drivers that conflict: exit 1 and a
// diagnostic naming the tact, the node, its block and its arguments.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/test_paths.hpp"

namespace mvl {
namespace {

TEST(ForbiddenCombination, CliNamesTactBlockAndArguments) {
  auto dir = std::filesystem::temp_directory_path();
  std::ofstream(dir / "sr_cli.mvl") << "input s, r\nnode q = sr(s, r, q)\noutput q\n";
  std::ofstream(dir / "sr_cli.stim") << "10\n00\n11\n";
  auto r = test::run_mvlsim("run " + (dir / "sr_cli.mvl").string() + " --stimulus " +
                            (dir / "sr_cli.stim").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "0 1\n1 1\n");
  EXPECT_EQ(r.err, (dir / "sr_cli.mvl").string() +
                       ":2:6: error[E030]: tact 2: the block 'sr' of 'q' refuses its arguments: S "
                       "and R are both 1\n  note: arguments: s=1, r=1, q=1\n  note: state: q=1\n");
}

}  // namespace
}  // namespace mvl
