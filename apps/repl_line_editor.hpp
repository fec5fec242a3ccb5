#pragma once
// The terminal side of `mvlsim repl`: line editing, history (up and down arrows, within the
// session) and tab completion, on libedit (BSD editline, its native histedit API). Used only when
// standard input is a terminal; the interpreter itself (ReplSession) knows nothing of it.
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mvl::cli {

class LineEditor {
 public:
  // The candidates for the word that ends `before_cursor`, and where that word begins.
  using Completer =
      std::function<std::vector<std::string>(std::string_view before_cursor, std::size_t* start)>;

  LineEditor(std::string prompt, Completer completer, std::FILE* in, std::FILE* out,
             std::FILE* err);
  ~LineEditor();
  LineEditor(const LineEditor&) = delete;
  LineEditor& operator=(const LineEditor&) = delete;

  // libedit could be set up on these streams.
  bool ok() const;
  // The next line without its newline, entered into the history when not blank; nullopt at the
  // end of input (Ctrl-D on an empty line).
  std::optional<std::string> read_line();

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace mvl::cli
