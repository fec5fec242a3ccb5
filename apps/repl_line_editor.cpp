// libedit behind LineEditor (repl_line_editor.hpp). TAB is bound to our own completion function,
// which asks the Completer for the candidates and then acts as shells do: one candidate is
// inserted with a space after it; several are extended to their longest common prefix, and when
// that adds nothing they are listed under the line (at most kListed), which is then redrawn.
// The EditLine's client data points back at the Impl, so no global state is needed.
#include "apps/repl_line_editor.hpp"

#include <histedit.h>

#include <algorithm>

namespace mvl::cli {

struct LineEditor::Impl {
  EditLine* el = nullptr;
  History* history = nullptr;
  HistEvent event{};
  std::string prompt;
  Completer completer;
  std::FILE* out = nullptr;
};

namespace {

constexpr int kHistorySize = 1000;
constexpr std::size_t kListed = 100;

LineEditor::Impl* impl_of(EditLine* el) {
  void* data = nullptr;
  el_get(el, EL_CLIENTDATA, &data);
  return static_cast<LineEditor::Impl*>(data);
}

char* prompt_of(EditLine* el) { return impl_of(el)->prompt.data(); }

unsigned char complete(EditLine* el, int /*key*/) {
  LineEditor::Impl* impl = impl_of(el);
  const LineInfo* li = el_line(el);
  std::string_view before(li->buffer, static_cast<std::size_t>(li->cursor - li->buffer));
  std::size_t start = 0;
  std::vector<std::string> candidates = impl->completer(before, &start);
  std::string_view word = before.substr(std::min(start, before.size()));
  if (candidates.empty()) return CC_REFRESH_BEEP;
  std::string common = candidates.front();
  for (const auto& c : candidates) {
    std::size_t n = 0;
    while (n < common.size() && n < c.size() && common[n] == c[n]) ++n;
    common.resize(n);
  }
  if (candidates.size() == 1) {
    std::string insert = common.substr(word.size()) + " ";
    return el_insertstr(el, insert.c_str()) == 0 ? CC_REFRESH : CC_ERROR;
  }
  if (common.size() > word.size()) {
    std::string insert = common.substr(word.size());
    return el_insertstr(el, insert.c_str()) == 0 ? CC_REFRESH : CC_ERROR;
  }
  std::fputc('\n', impl->out);
  for (std::size_t i = 0; i < candidates.size() && i < kListed; ++i)
    std::fprintf(impl->out, "%s%s", i ? "  " : "", candidates[i].c_str());
  if (candidates.size() > kListed) std::fprintf(impl->out, "  ... (%zu in all)", candidates.size());
  std::fputc('\n', impl->out);
  std::fflush(impl->out);
  return CC_REDISPLAY;
}

// Ctrl-D ends the input on an empty line (as in shells); elsewhere it does nothing.
unsigned char end_of_file(EditLine* el, int /*key*/) {
  const LineInfo* li = el_line(el);
  return li->buffer == li->lastchar ? CC_EOF : CC_NORM;
}

}  // namespace

LineEditor::LineEditor(std::string prompt, Completer completer, std::FILE* in, std::FILE* out,
                       std::FILE* err)
    : impl_(std::make_unique<Impl>()) {
  impl_->prompt = std::move(prompt);
  impl_->completer = std::move(completer);
  impl_->out = out;
  impl_->el = el_init("mvlsim", in, out, err);
  if (impl_->el == nullptr) return;
  impl_->history = history_init();
  if (impl_->history != nullptr) {
    history(impl_->history, &impl_->event, H_SETSIZE, kHistorySize);
    history(impl_->history, &impl_->event, H_SETUNIQUE, 1);
    el_set(impl_->el, EL_HIST, history, impl_->history);
  }
  el_set(impl_->el, EL_CLIENTDATA, impl_.get());
  el_set(impl_->el, EL_EDITOR, "emacs");
  el_set(impl_->el, EL_PROMPT, prompt_of);
  el_set(impl_->el, EL_ADDFN, "mvl-complete", "Complete a command, node or value name", complete);
  el_set(impl_->el, EL_BIND, "^I", "mvl-complete", nullptr);
  el_set(impl_->el, EL_ADDFN, "mvl-eof", "End of input on an empty line", end_of_file);
  el_set(impl_->el, EL_BIND, "^D", "mvl-eof", nullptr);
}

LineEditor::~LineEditor() {
  if (impl_->el != nullptr) el_end(impl_->el);
  if (impl_->history != nullptr) history_end(impl_->history);
}

bool LineEditor::ok() const { return impl_->el != nullptr; }

std::optional<std::string> LineEditor::read_line() {
  int count = 0;
  const char* text = el_gets(impl_->el, &count);
  if (text == nullptr || count <= 0) return std::nullopt;
  std::string line(text, static_cast<std::size_t>(count));
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  if (impl_->history != nullptr && line.find_first_not_of(" \t") != std::string::npos)
    history(impl_->history, &impl_->event, H_ENTER, line.c_str());
  return line;
}

}  // namespace mvl::cli
