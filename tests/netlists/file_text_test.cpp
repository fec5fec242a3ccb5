// netlists/file_text.hpp: a regular file is mapped, anything else read, and every failure says
// which step failed and why.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "netlists/file_text.hpp"

namespace mvl {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("mvlsim_file_text_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

TEST(FileText, RegularFileTextIsTheFileBytesAndSurvivesAMove) {
  const std::string path = temp_path("regular");
  const std::string bytes = std::string("INPUT(a)\r\n\0x", 12) + std::string(70000, 'z');
  std::ofstream(path, std::ios::binary) << bytes;
  Diagnostics diags;
  std::optional<FileText> file = FileText::load(path, "netlist", diags);
  ASSERT_TRUE(file.has_value()) << diags.to_string();
  EXPECT_EQ(file->text(), bytes);
  std::vector<FileText> moved;
  moved.push_back(std::move(*file));
  file.reset();
  EXPECT_EQ(moved[0].text(), bytes);
  std::filesystem::remove(path);
}

TEST(FileText, EmptyFileAndPipeAreRead) {
  const std::string empty = temp_path("empty");
  std::ofstream(empty, std::ios::binary).close();
  Diagnostics diags;
  auto file = FileText::load(empty, "netlist", diags);
  ASSERT_TRUE(file.has_value()) << diags.to_string();
  EXPECT_EQ(file->text(), "");
  std::filesystem::remove(empty);

  // A pipe cannot be mapped: more than the first read's 65536 bytes come through read().
  const std::string fifo = temp_path("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string bytes(200000, 'q');
  const pid_t writer = ::fork();
  ASSERT_GE(writer, 0);
  if (writer == 0) {
    std::ofstream(fifo, std::ios::binary) << bytes;
    ::_exit(0);
  }
  auto piped = FileText::load(fifo, "stimulus file", diags);
  ASSERT_TRUE(piped.has_value()) << diags.to_string();
  EXPECT_EQ(piped->text(), bytes);
  ::waitpid(writer, nullptr, 0);
  std::filesystem::remove(fifo);
}

TEST(FileText, FailuresNameTheStepTheWhatAndTheReason) {
  Diagnostics missing;
  EXPECT_FALSE(FileText::load("/nonexistent/x.stim", "stimulus file", missing).has_value());
  EXPECT_EQ(missing.to_string(),
            "/nonexistent/x.stim: error[E012]: cannot open stimulus file: No such file or "
            "directory\n");
  const std::string dir = temp_path("dir");
  std::filesystem::create_directory(dir);
  Diagnostics directory;
  EXPECT_FALSE(FileText::load(dir, "netlist", directory).has_value());
  EXPECT_EQ(directory.to_string(), dir + ": error[E012]: cannot read netlist: Is a directory\n");
  std::filesystem::remove(dir);
}

}  // namespace
}  // namespace mvl
