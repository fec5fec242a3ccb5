#pragma once
// The commands of `mvlsim repl` register themselves (one static ReplRegistrar per command, as the
// subcommands of mvlsim do in command.hpp), so that adding one touches no central list. A command
// is a function of the session, its arguments and the reply it fills: text lines for the terminal
// and keys of the one JSON line of --json.
#include <string>
#include <string_view>
#include <vector>

#include "apps/output.hpp"

namespace mvl::cli {

class ReplSession;

// A command line split into words (whitespace-separated; '#' starts a comment).
struct ReplArgs {
  std::string command;             // the first word, as typed
  std::vector<std::string> words;  // the other words
  std::string rest;                // everything after the command word, trimmed
};

// What a command answers. Text lines go to the output in text mode; the JSON keys are written
// after "command" and "ok" in --json mode. An error ends the command with one line `error: ...`.
class ReplReply {
 public:
  void line(std::string text) { lines_.push_back(std::move(text)); }
  Json& json() { return json_; }
  const Json& json() const { return json_; }
  void fail(std::string message) {
    failed_ = true;
    error_ = std::move(message);
  }
  bool failed() const { return failed_; }
  const std::string& error() const { return error_; }
  const std::vector<std::string>& lines() const { return lines_; }

 private:
  std::vector<std::string> lines_;
  Json json_ = Json::object();
  bool failed_ = false;
  std::string error_;
};

// What the words after the command name complete to (tab completion).
enum class ReplCompletion { none, variables, commands, traces, vcd };

using ReplHandler = void (*)(ReplSession& session, const ReplArgs& args, ReplReply& reply);

struct ReplCommandInfo {
  std::string name;
  std::vector<std::string> aliases;
  std::string usage;    // "set NAME=VALUE ..."
  std::string summary;  // one line, for `help`
  std::string help;     // the rest of `help NAME`, lines separated by '\n'
  ReplCompletion completion = ReplCompletion::none;
  ReplHandler handler = nullptr;
};

class ReplRegistry {
 public:
  static ReplRegistry& builtin();
  void add(ReplCommandInfo info) { commands_.push_back(std::move(info)); }
  // By name or alias; nullptr when none.
  const ReplCommandInfo* find(std::string_view name) const;
  // Sorted by name, so that help does not depend on the order of static initialization.
  std::vector<const ReplCommandInfo*> sorted() const;
  // Every name and alias, sorted (for completion and suggestions).
  std::vector<std::string> spellings() const;

 private:
  std::vector<ReplCommandInfo> commands_;
};

struct ReplRegistrar {
  explicit ReplRegistrar(ReplCommandInfo info) { ReplRegistry::builtin().add(std::move(info)); }
};

}  // namespace mvl::cli
