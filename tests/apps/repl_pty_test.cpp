// mvlsim repl through a pseudo-terminal (issue 4, item 2: the interactive path): forkpty runs
// the binary with a terminal on its standard streams, so that it uses the line editor (libedit);
// the test types as a user would (set, step, print with a TAB completion of a node name prefix,
// a TAB completion of a command, the up arrow of the history, an error, quit) and reads the
// terminal's output. Every wait has a timeout of a few seconds; nothing sleeps.
#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "support/test_paths.hpp"

namespace mvl::test {
namespace {

using namespace std::chrono_literals;

// A child process on the master side of a pseudo-terminal.
class Terminal {
 public:
  explicit Terminal(const std::vector<std::string>& args) {
    pid_ = forkpty(&fd_, nullptr, nullptr, nullptr);
    if (pid_ == 0) {
      ::setenv("TERM", "xterm", 1);
      std::vector<char*> argv;
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  ~Terminal() {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (fd_ >= 0) ::close(fd_);
  }
  bool started() const { return pid_ > 0 && fd_ >= 0; }

  // Reads until `text` appears after the mark (then moves the mark past it) or the timeout.
  bool wait_for(const std::string& text, std::chrono::milliseconds timeout = 5s) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
      auto at = output_.find(text, mark_);
      if (at != std::string::npos) {
        mark_ = at + text.size();
        return true;
      }
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0 || !read_some(left)) return false;
    }
  }
  void send(const std::string& keys) {
    std::size_t done = 0;
    while (done < keys.size()) {
      ssize_t n = ::write(fd_, keys.data() + done, keys.size() - done);
      if (n <= 0) return;
      done += static_cast<std::size_t>(n);
    }
  }
  // Waits for the child to end; its exit code, or -1 on a timeout or a signal.
  int wait_exit(std::chrono::milliseconds timeout = 5s) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      read_some(20ms);  // drain, so that the child never blocks on a full terminal
    }
    return -1;
  }
  const std::string& output() const { return output_; }
  // What came after the mark (for messages).
  std::string rest() const { return output_.substr(mark_); }

 private:
  bool read_some(std::chrono::milliseconds timeout) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return false;
    char buffer[4096];
    ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n <= 0) return false;  // EIO once the child has closed the terminal
    output_.append(buffer, static_cast<std::size_t>(n));
    return true;
  }

  pid_t pid_ = -1;
  int fd_ = -1;
  bool exited_ = false;
  std::string output_;
  std::size_t mark_ = 0;
};

std::string write_netlist() {
  auto path = std::filesystem::temp_directory_path() /
              ("mvlsim-repl-pty-" + std::to_string(::getpid()) + ".mvl");
  std::ofstream(path) << "domain level = {low, high}\n"
                         "input request : level\n"
                         "node grant_signal : level = not(request)\n"
                         "output grant_signal\n";
  return path.string();
}

TEST(ReplPty, TypedSessionWithCompletionHistoryAndErrors) {
  const std::string netlist = write_netlist();
  Terminal t({MVLSIM_BINARY, "repl", netlist});
  ASSERT_TRUE(t.started());
  ASSERT_TRUE(t.wait_for("1 inputs, 1 nodes, 0 registers, 1 outputs")) << t.output();
  ASSERT_TRUE(t.wait_for("mvl> ")) << t.output();

  t.send("set request=low\r");
  ASSERT_TRUE(t.wait_for("mvl> ")) << t.rest();
  // TAB completes the command "ste" to "step ".
  t.send("ste\t\r");
  ASSERT_TRUE(t.wait_for("tact 0: solved in ")) << t.rest();
  ASSERT_TRUE(t.wait_for("mvl> ")) << t.rest();
  // TAB completes the node prefix "gra" (unique) to "grant_signal ": without the completion
  // the command would be an error on the unknown node 'gra'.
  t.send("print gra\t\r");
  ASSERT_TRUE(t.wait_for("grant_signal=high")) << t.rest();
  ASSERT_TRUE(t.wait_for("mvl> ")) << t.rest();
  // The up arrow recalls that line from the history.
  t.send("\x1b[A\r");
  ASSERT_TRUE(t.wait_for("grant_signal=high")) << t.rest();
  ASSERT_TRUE(t.wait_for("mvl> ")) << t.rest();
  // An error: one line, then the prompt again.
  t.send("stpe\r");
  ASSERT_TRUE(t.wait_for("error: unknown command 'stpe' (did you mean 'step'?)")) << t.rest();
  ASSERT_TRUE(t.wait_for("mvl> ")) << t.rest();
  t.send("set request=maybe\r");
  ASSERT_TRUE(
      t.wait_for("error: 'maybe' is not a value of domain 'level' of 'request' "
                 "(values: low, high)"))
      << t.rest();
  ASSERT_TRUE(t.wait_for("mvl> ")) << t.rest();
  // The session still works after the errors.
  t.send("set request=high\r");
  ASSERT_TRUE(t.wait_for("mvl> ")) << t.rest();
  t.send("step\r");
  ASSERT_TRUE(t.wait_for("tact 1: solved in ")) << t.rest();
  t.send("print grant_signal\r");
  ASSERT_TRUE(t.wait_for("grant_signal=low")) << t.rest();
  ASSERT_TRUE(t.wait_for("mvl> ")) << t.rest();
  t.send("quit\r");
  EXPECT_EQ(t.wait_exit(), 0) << t.output();
  std::filesystem::remove(netlist);
}

// Ctrl-D on an empty line ends the session with exit 0. libedit prints the prompt before it puts
// the terminal in raw mode, and a ^D typed in between is only echoed by the terminal in cooked
// mode: so a first command and its answer come first, and the key follows a pause after the
// prompt (and is sent again if the session has not ended within a second).
TEST(ReplPty, EndOfInputEndsCleanly) {
  const std::string netlist = write_netlist();
  Terminal t({MVLSIM_BINARY, "repl", netlist});
  ASSERT_TRUE(t.started());
  ASSERT_TRUE(t.wait_for("mvl> ")) << t.output();
  t.send("help quit\n");
  ASSERT_TRUE(t.wait_for("quit")) << t.output();
  ASSERT_TRUE(t.wait_for("mvl> ")) << t.output();
  int code = -1;
  for (int attempt = 0; attempt < 4 && code == -1; ++attempt) {
    std::this_thread::sleep_for(300ms);
    t.send("\x04");
    code = t.wait_exit(1s);
  }
  EXPECT_EQ(code, 0) << t.output();
  std::filesystem::remove(netlist);
}

TEST(ReplPty, TabListsTheCandidatesOfAnAmbiguousPrefix) {
  Terminal t({MVLSIM_BINARY, "repl", example("paper/fig1.mvl")});
  ASSERT_TRUE(t.started());
  ASSERT_TRUE(t.wait_for("mvl> ")) << t.output();
  // "x1" is a prefix of x1, x10, x11: the first TAB adds nothing (no longer common prefix), so
  // the candidates are listed under the line.
  t.send("print x1\t");
  ASSERT_TRUE(t.wait_for("x1  x10  x11")) << t.rest();
  t.send("0\r");  // the line is redrawn as "print x10": complete it to x10
  ASSERT_TRUE(t.wait_for("x10=0")) << t.rest();
  t.send("quit\r");
  EXPECT_EQ(t.wait_exit(), 0) << t.output();
}

}  // namespace
}  // namespace mvl::test
