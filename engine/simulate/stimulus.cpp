// Stimulus parsing (format in stimulus.hpp). Values are parsed by the input's domain, so any
// value system works; the one-character-per-input form is tried first when a line is one token
// as long as there are inputs. One-character values go through a 256-entry table per input
// domain, filled once by the domain's own parse, so a tact costs no string and no virtual call.
#include "engine/simulate/stimulus.hpp"

#include <fmt/format.h>

#include <array>
#include <memory>

namespace mvl {
namespace {

// As the netlist readers: one run reports many bad lines, but not a whole file of them.
constexpr std::size_t kMaxErrors = 20;

struct Token {
  std::string_view text;
  std::uint32_t column;
};

void split(std::string_view line, std::vector<Token>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > begin)
      out.push_back({line.substr(begin, i - begin), static_cast<std::uint32_t>(begin + 1)});
  }
}

// Per input: the code of every one-character text (kNoCode where the domain's parse refuses
// it), one table per distinct domain.
constexpr Value kNoCode = ~Value{0};
using CharTable = std::array<Value, 256>;

class CharCodes {
 public:
  explicit CharCodes(const Network& net) {
    std::vector<const Domain*> seen;
    for (VarId in : net.inputs()) {
      const Domain* d = &net.domain(in);
      std::size_t k = 0;
      while (k < seen.size() && seen[k] != d) ++k;
      if (k == seen.size()) {
        seen.push_back(d);
        auto& t = tables_.emplace_back(std::make_unique<CharTable>());
        for (int c = 0; c < 256; ++c) {
          const char ch = static_cast<char>(c);
          (*t)[static_cast<std::size_t>(c)] = d->parse(std::string_view(&ch, 1)).value_or(kNoCode);
        }
      }
      of_input_.push_back(tables_[k].get());
    }
    if (tables_.size() == 1) uniform_ = tables_[0].get();
  }
  // Appends the codes of a line of one character per input; false, with nothing appended, when
  // a character is not a value of its input's domain (a space included).
  bool append_row(std::string_view line, std::vector<Value>& out) const {
    const std::size_t base = out.size();
    out.resize(base + line.size());
    Value* row = out.data() + base;
    bool bad = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const CharTable& t = uniform_ != nullptr ? *uniform_ : *of_input_[i];
      row[i] = t[static_cast<unsigned char>(line[i])];
      bad |= row[i] == kNoCode;
    }
    if (bad) out.resize(base);
    return !bad;
  }
  Value code(std::size_t input, char c) const {
    return (*of_input_[input])[static_cast<unsigned char>(c)];
  }

 private:
  std::vector<std::unique_ptr<CharTable>> tables_;
  std::vector<const CharTable*> of_input_;
  const CharTable* uniform_ = nullptr;  // every input's table, when they share one
};

std::string wrong_count(std::size_t inputs, std::size_t found) {
  if (inputs == 0)
    return fmt::format("the network has no inputs: a stimulus line must be empty, found {} value{}",
                       found, found == 1 ? "" : "s");
  if (inputs == 1) return fmt::format("expected 1 input value, found {}", found);
  return fmt::format(
      "expected {} input values (one per input, or one string of {} characters), found {}", inputs,
      inputs, found);
}

}  // namespace

std::optional<Stimulus> parse_stimulus(std::string_view text, const std::string& file,
                                       const Network& net, Diagnostics& diags) {
  const auto inputs = net.inputs();
  Stimulus stim;
  stim.width = inputs.size();
  const std::size_t errors_before = diags.error_count();
  const CharCodes chars(net);
  std::vector<Token> tokens;
  // About one line per tact: the values grow once, not line by line.
  if (inputs.size() > 1) stim.values.reserve(text.size() / (inputs.size() + 1) * inputs.size());
  std::uint32_t line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    if (diags.error_count() - errors_before >= kMaxErrors) {
      Diagnostic note;
      note.severity = Severity::note;
      note.loc = SourceLoc{file, line_no + 1, 1};
      note.message = fmt::format("stopped reading after {} errors", kMaxErrors);
      diags.add(std::move(note));
      break;
    }
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    // The usual line, one character per input, without splitting it into tokens; a line that
    // does not fit is read again below, which says what is wrong with it.
    if (inputs.size() > 1 && line.size() == inputs.size() && line[0] != '#' &&
        chars.append_row(line, stim.values))
      continue;
    split(line, tokens);
    if (tokens.empty() || tokens[0].text[0] == '#') continue;

    auto bad_value = [&](std::string_view value, std::size_t input, std::uint32_t column) {
      diags.error(codes::kValueOutsideDomain, {file, line_no, column},
                  fmt::format("'{}' is not a value of domain '{}' of input '{}'", value,
                              net.domain(inputs[input]).name(), net.name(inputs[input])));
    };
    // One character per input (gen_stim.py's 0/1 strings).
    if (tokens.size() == 1 && tokens[0].text.size() == inputs.size() && inputs.size() > 1) {
      for (std::size_t i = 0; i < inputs.size(); ++i) {
        const Value v = chars.code(i, tokens[0].text[i]);
        if (v == kNoCode) {
          bad_value(tokens[0].text.substr(i, 1), i,
                    tokens[0].column + static_cast<std::uint32_t>(i));
          break;
        }
        stim.values.push_back(v);
      }
      continue;
    }
    if (tokens.size() != inputs.size()) {
      diags.error(codes::kSyntax, {file, line_no, tokens[0].column},
                  wrong_count(inputs.size(), tokens.size()));
      continue;
    }
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      auto v = tokens[i].text.size() == 1 ? std::optional<Value>(chars.code(i, tokens[i].text[0]))
                                          : net.domain(inputs[i]).parse(tokens[i].text);
      if (!v || *v == kNoCode) {
        bad_value(tokens[i].text, i, tokens[i].column);
        break;
      }
      stim.values.push_back(*v);
    }
  }
  if (diags.error_count() != errors_before) return std::nullopt;
  return stim;
}

}  // namespace mvl
