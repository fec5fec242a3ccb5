// REPL commands around the session: help (every registered command, or one in full), quit, and
// vcd start/stop (a waveform of the tacts run from then on, engine/waveform/vcd_writer.hpp; with
// `steps` also the iteration steps inside each tact).
#include <fmt/format.h>

#include "apps/repl_session.hpp"
#include "engine/waveform/vcd_writer.hpp"

namespace mvl::cli {
namespace {

void cmd_help(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  const ReplRegistry& registry = ReplRegistry::builtin();
  if (a.words.empty()) {
    std::size_t width = 0;
    for (const auto* c : registry.sorted()) width = std::max(width, c->usage.size());
    Json list = Json::array();
    for (const auto* c : registry.sorted()) {
      r.line(fmt::format("  {:<{}}  {}", c->usage, width, c->summary));
      Json item;
      item["name"] = c->name;
      item["usage"] = c->usage;
      item["summary"] = c->summary;
      list.push_back(std::move(item));
    }
    r.line("help COMMAND shows more. Errors never end the session; quit (or end of input) does.");
    r.json()["commands"] = std::move(list);
    return;
  }
  if (a.words.size() != 1) return r.fail("usage: help [COMMAND]");
  const ReplCommandInfo* c = registry.find(a.words[0]);
  if (c == nullptr) {
    std::string near = closest(a.words[0], registry.spellings());
    return r.fail("no command '" + a.words[0] + "'" +
                  (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }
  r.line("usage: " + c->usage);
  r.line(c->summary);
  std::size_t begin = 0;
  while (begin < c->help.size()) {
    std::size_t end = c->help.find('\n', begin);
    if (end == std::string::npos) end = c->help.size();
    r.line(c->help.substr(begin, end - begin));
    begin = end + 1;
  }
  std::string aliases;
  for (const auto& alias : c->aliases) aliases += (aliases.empty() ? "" : ", ") + alias;
  if (!aliases.empty()) r.line("aliases: " + aliases);
  r.json()["name"] = c->name;
  r.json()["usage"] = c->usage;
  r.json()["summary"] = c->summary;
  r.json()["help"] = c->help;
  r.json()["aliases"] = c->aliases;
}

void cmd_quit(ReplSession& s, const ReplArgs& a, ReplReply& r) { s.quit(); }

void cmd_vcd(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  const char* usage = "usage: vcd start FILE [steps] | vcd stop";
  if (a.words.empty()) {
    r.line(s.vcd_open() ? "vcd: writing" : "vcd: off");
    r.json()["open"] = s.vcd_open();
    return;
  }
  if (a.words[0] == "stop") {
    if (a.words.size() != 1) return r.fail(usage);
    std::string path;
    bool good = true;
    if (!s.stop_vcd(&path, &good)) return r.fail("vcd stop: no VCD is being written");
    if (!good) return r.fail("vcd stop: writing '" + path + "' failed: the file is incomplete");
    r.line("vcd: wrote " + path);
    r.json()["file"] = path;
    return;
  }
  if (a.words[0] != "start" || a.words.size() < 2 || a.words.size() > 3 ||
      (a.words.size() == 3 && a.words[2] != "steps"))
    return r.fail(usage);
  VcdOptions options;
  options.steps = a.words.size() == 3;
  Diagnostics diags;
  auto writer = VcdWriter::create(a.words[1], s.net(), options, diags);
  if (!writer)
    return r.fail(diags.empty() ? "cannot write '" + a.words[1] + "'"
                                : diags.items().front().message);
  std::string closed, ignored_path;
  bool good = true;
  if (s.stop_vcd(&ignored_path, &good)) closed = " (closed " + ignored_path + ")";
  s.start_vcd(std::move(writer));
  r.line("vcd: writing " + a.words[1] + (options.steps ? " with iteration steps" : "") + closed);
  r.json()["file"] = a.words[1];
  r.json()["steps"] = options.steps;
}

const ReplRegistrar help_command({"help",
                                  {"h", "?"},
                                  "help [COMMAND]",
                                  "List the commands, or explain one",
                                  "",
                                  ReplCompletion::commands,
                                  cmd_help});
const ReplRegistrar quit_command({"quit",
                                  {"exit", "q"},
                                  "quit",
                                  "End the session (so does the end of input)",
                                  "A VCD being written is closed.",
                                  ReplCompletion::none,
                                  cmd_quit});
const ReplRegistrar vcd_command(
    {"vcd",
     {},
     "vcd start FILE [steps] | vcd stop",
     "Write a VCD waveform of the following tacts (steps: with the iteration steps)",
     "Every tact finished from then on is written at time tact * 100 (timescale 1ns); with\n"
     "steps, the iteration steps of each tact too (the quasi-timing diagram). Open it in\n"
     "GTKWave. vcd alone says whether a dump is open.",
     ReplCompletion::vcd,
     cmd_vcd});

}  // namespace
}  // namespace mvl::cli
