// The REPL interpreter (repl_session.hpp): a line is split into words ('#' at the start of a
// word begins a comment), its first word names a registered command (or an alias), the command
// fills a reply, and the reply is printed: its text lines, or one JSON line {"command", "ok",
// ...keys}. Errors are one line `error: [where: ]message` on the error stream (and with --json the
// JSON line on the output too); the session goes on after them.
#include "apps/repl_session.hpp"

#include <algorithm>
#include <ostream>

#include "engine/waveform/vcd_writer.hpp"

namespace mvl::cli {
namespace {

ReplArgs split_line(std::string_view text) {
  // Cut the comment: '#' at the start of a word (names such as a#b keep theirs).
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t')) {
      text = text.substr(0, i);
      break;
    }
  }
  ReplArgs args;
  std::size_t i = 0;
  bool first = true;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r')) ++i;
    std::size_t begin = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '\t' && text[i] != '\r') ++i;
    if (i == begin) break;
    std::string word(text.substr(begin, i - begin));
    if (first) {
      args.command = std::move(word);
      args.rest = trim(text.substr(i));
      first = false;
    } else {
      args.words.push_back(std::move(word));
    }
  }
  return args;
}

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.substr(0, prefix.size()) == prefix;
}

}  // namespace

std::string short_list(const Network& net, std::span<const VarId> vars, std::size_t shown) {
  if (vars.empty()) return "-";
  std::string s;
  for (std::size_t i = 0; i < vars.size() && i < shown; ++i)
    s.append(i ? ", " : "").append(net.name(vars[i]));
  if (vars.size() > shown) s += ", ... (" + std::to_string(vars.size()) + " in all)";
  return s;
}

ReplSession::ReplSession(const Network& net, Trace trace, IterationOptions options, bool json,
                         std::ostream& out, std::ostream& err)
    : net_(net), sim_(net, std::move(trace), options), json_(json), out_(out), err_(err) {}

ReplSession::~ReplSession() = default;

const Structure& ReplSession::structure() {
  if (!structure_) structure_ = Structure::compute(net_);
  return *structure_;
}

State ReplSession::view() const {
  if (in_tact_) return substate_;
  State s = sim_.state();
  const auto ins = net_.inputs();
  for (std::size_t i = 0; i < ins.size(); ++i) s[ins[i].index()] = sim_.inputs()[i];
  return s;
}

void ReplSession::execute(std::string_view text, const std::string& where, std::uint32_t line) {
  ReplArgs args = split_line(text);
  if (args.command.empty()) return;  // a blank line or a comment
  ReplReply reply;
  const ReplCommandInfo* info = ReplRegistry::builtin().find(args.command);
  if (info == nullptr) {
    std::string message = "unknown command '" + args.command + "'";
    std::string near = closest(args.command, ReplRegistry::builtin().spellings());
    if (!near.empty()) message += " (did you mean '" + near + "'?)";
    reply.fail(message + "; type help for the list");
  } else {
    args.command = info->name;
    info->handler(*this, args, reply);
  }
  print_reply(args, reply, where, line);
}

void ReplSession::print_reply(const ReplArgs& args, const ReplReply& reply,
                              const std::string& where, std::uint32_t line) {
  if (reply.failed()) {
    ++errors_;
    err_ << "error: " << (where.empty() ? "" : where + ": ") << reply.error() << "\n";
    err_.flush();
  }
  if (json_) {
    Json j;
    j["command"] = args.command;
    j["ok"] = !reply.failed();
    for (const auto& [key, value] : reply.json().items()) j[key] = value;
    if (reply.failed()) {
      j["error"] = reply.error();
      j["line"] = line == 0 ? Json() : Json(line);
    }
    out_ << j.dump(-1, ' ', false, Json::error_handler_t::replace) << "\n";
  } else {
    for (const auto& l : reply.lines()) out_ << l << "\n";
  }
  out_.flush();
}

std::vector<std::string> ReplSession::complete(std::string_view before_cursor,
                                               std::size_t* word_start) const {
  // The word: back to a space or an operator of NAME=VALUE and of conditions.
  std::size_t start = before_cursor.size();
  while (start > 0 &&
         std::string_view(" \t=!&,").find(before_cursor[start - 1]) == std::string_view::npos)
    --start;
  *word_start = start;
  std::string_view word = before_cursor.substr(start);
  std::string_view head = before_cursor.substr(0, start);
  std::vector<std::string> out;
  const bool first_word = trim(head).empty();
  auto add = [&](std::string_view candidate) {
    if (starts_with(candidate, word)) out.emplace_back(candidate);
  };
  if (first_word) {
    for (const auto& s : ReplRegistry::builtin().spellings()) add(s);
    return out;
  }
  const ReplCommandInfo* info = ReplRegistry::builtin().find(split_line(head).command);
  if (info == nullptr) return out;
  // After NAME= (or == and !=): the values of NAME's domain.
  if (start > 0 && before_cursor[start - 1] == '=') {
    std::size_t name_end = start - 1;
    while (name_end > 0 &&
           (before_cursor[name_end - 1] == '=' || before_cursor[name_end - 1] == '!'))
      --name_end;
    std::size_t name_begin = name_end;
    while (name_begin > 0 &&
           std::string_view(" \t&,").find(before_cursor[name_begin - 1]) == std::string_view::npos)
      --name_begin;
    auto v = net_.find(trim(before_cursor.substr(name_begin, name_end - name_begin)));
    if (!v) return out;
    const Domain& d = net_.domain(*v);
    constexpr std::uint64_t kMaxValues = 256;
    for (std::uint64_t i = 0; d.size() != 0 && i < d.size() && i < kMaxValues; ++i)
      add(d.format(i));
    return out;
  }
  switch (info->completion) {
    case ReplCompletion::variables:
      for (std::uint32_t i = 0; i < net_.var_count(); ++i) add(net_.name(VarId(i)));
      std::sort(out.begin(), out.end());
      break;
    case ReplCompletion::commands:
      for (const auto& s : ReplRegistry::builtin().spellings()) add(s);
      break;
    case ReplCompletion::traces:
      for (const char* t : {"event", "ranked", "seidel", "simple"}) add(t);
      break;
    case ReplCompletion::vcd:
      for (const char* t : {"start", "stop"}) add(t);
      break;
    case ReplCompletion::none:
      break;
  }
  return out;
}

}  // namespace mvl::cli
