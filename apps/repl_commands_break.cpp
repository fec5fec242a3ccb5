// REPL breakpoints: a condition on node values (repl_condition.hpp), checked in the settled state
// of every tact; `run` stops after a tact in which one holds. Numbered from 1 in the order set.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>

#include "apps/repl_session.hpp"

namespace mvl::cli {
namespace {

void cmd_break(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  if (a.rest.empty()) return r.fail("usage: break CONDITION (NODE=VALUE, NODE!=VALUE, &&)");
  std::string error;
  auto cond = parse_condition(s.net(), a.rest, &error);
  if (!cond) return r.fail(error);
  Breakpoint b{s.next_break_id(), std::move(*cond)};
  r.line(fmt::format("breakpoint {}: {}", b.id, b.condition.text(s.net())));
  r.json()["id"] = b.id;
  r.json()["condition"] = b.condition.text(s.net());
  s.breakpoints().push_back(std::move(b));
}

void cmd_delete(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  auto& breaks = s.breakpoints();
  if (a.words.empty()) {
    breaks.clear();
    r.line("deleted every breakpoint");
    r.json()["deleted"] = "all";
    return;
  }
  std::vector<std::uint32_t> ids;
  for (const auto& w : a.words) {
    std::uint32_t id = 0;
    auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), id);
    if (ec != std::errc() || end != w.data() + w.size())
      return r.fail("usage: delete [N ...] (breakpoint numbers; alone: all)");
    if (std::none_of(breaks.begin(), breaks.end(), [&](const Breakpoint& b) { return b.id == id; }))
      return r.fail(fmt::format("no breakpoint {} (breaks lists them)", id));
    ids.push_back(id);
  }
  for (std::uint32_t id : ids) {
    std::erase_if(breaks, [&](const Breakpoint& b) { return b.id == id; });
    r.line(fmt::format("deleted breakpoint {}", id));
  }
  r.json()["deleted"] = ids;
}

void cmd_breaks(ReplSession& s, const ReplArgs& a, ReplReply& r) {
  if (!a.words.empty()) return r.fail("usage: breaks");
  if (s.breakpoints().empty()) r.line("no breakpoints");
  Json list = Json::array();
  for (const auto& b : s.breakpoints()) {
    r.line(fmt::format("breakpoint {}: {}", b.id, b.condition.text(s.net())));
    Json item;
    item["id"] = b.id;
    item["condition"] = b.condition.text(s.net());
    list.push_back(std::move(item));
  }
  r.json()["breakpoints"] = std::move(list);
}

const ReplRegistrar break_command(
    {"break",
     {"b"},
     "break CONDITION",
     "Stop run after a tact whose settled state satisfies CONDITION",
     "CONDITION: NODE=VALUE, NODE==VALUE, NODE!=VALUE joined by &&, e.g. break x7=1 && x8!=0.",
     ReplCompletion::variables,
     cmd_break});
const ReplRegistrar delete_command({"delete",
                                    {"d"},
                                    "delete [N ...]",
                                    "Delete breakpoints by number (alone: all of them)",
                                    "",
                                    ReplCompletion::none,
                                    cmd_delete});
const ReplRegistrar breaks_command({"breaks",
                                    {"breakpoints"},
                                    "breaks",
                                    "List the breakpoints",
                                    "",
                                    ReplCompletion::none,
                                    cmd_breaks});

}  // namespace
}  // namespace mvl::cli
