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
  // The codes of a line of one character per input, into row (as many entries); false when a
  // character is not a value of its input's domain (a space included).
  bool decode(std::string_view line, std::vector<Value>& row) const {
    bool bad = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const CharTable& t = uniform_ != nullptr ? *uniform_ : *of_input_[i];
      row[i] = t[static_cast<unsigned char>(line[i])];
      bad |= row[i] == kNoCode;
    }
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

bool Stimulus::fits_bytes(const Network& net) {
  for (VarId in : net.inputs())
    if (net.domain(in).size() == 0 || net.domain(in).size() > 256) return false;  // 0: 2^64
  return true;
}

std::span<const Value> Stimulus::tact(std::size_t t) const {
  if (!bytes_) return {wide_.data() + t * width_, width_};
  row_.resize(width_);
  // Through locals: a store through row_ might change width_, as far as the compiler knows, which
  // kept the loop from being vectorized.
  const std::size_t n = width_;
  const std::uint8_t* const v = narrow_.data() + t * n;
  Value* const row = row_.data();
  for (std::size_t i = 0; i < n; ++i) row[i] = v[i];
  return row_;
}

void Stimulus::append(std::span<const Value> row) {
  if (bytes_) {
    // push_back, not resize: resizing a row's worth cleared it first, a memset call per tact.
    for (const Value v : row) narrow_.push_back(static_cast<std::uint8_t>(v));
  } else {
    wide_.insert(wide_.end(), row.begin(), row.end());
  }
}

void Stimulus::reserve_tacts(std::size_t tacts) {
  if (bytes_)
    narrow_.reserve(tacts * width_);
  else
    wide_.reserve(tacts * width_);
}

std::optional<Stimulus> parse_stimulus(std::string_view text, const std::string& file,
                                       const Network& net, Diagnostics& diags) {
  const auto inputs = net.inputs();
  Stimulus stim(inputs.size(), Stimulus::fits_bytes(net));
  const std::size_t errors_before = diags.error_count();
  const CharCodes chars(net);
  std::vector<Token> tokens;
  std::vector<Value> row(inputs.size());
  // About one line per tact: the values grow once, not line by line.
  if (inputs.size() > 1) stim.reserve_tacts(text.size() / (inputs.size() + 1));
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
        chars.decode(line, row)) {
      stim.append(row);
      continue;
    }
    split(line, tokens);
    if (tokens.empty() || tokens[0].text[0] == '#') continue;

    auto bad_value = [&](std::string_view value, std::size_t input, std::uint32_t column) {
      diags.error(codes::kValueOutsideDomain, {file, line_no, column},
                  fmt::format("'{}' is not a value of domain '{}' of input '{}'", value,
                              net.domain(inputs[input]).name(), net.name(inputs[input])));
    };
    // One character per input (gen_stim.py's 0/1 strings), with blanks around it, or with a
    // character that is not a value: say which.
    if (tokens.size() == 1 && tokens[0].text.size() == inputs.size() && inputs.size() > 1) {
      if (chars.decode(tokens[0].text, row)) {
        stim.append(row);
        continue;
      }
      for (std::size_t i = 0; i < inputs.size(); ++i) {
        if (row[i] != kNoCode) continue;
        bad_value(tokens[0].text.substr(i, 1), i, tokens[0].column + static_cast<std::uint32_t>(i));
        break;
      }
      continue;
    }
    if (tokens.size() != inputs.size()) {
      diags.error(codes::kSyntax, {file, line_no, tokens[0].column},
                  wrong_count(inputs.size(), tokens.size()));
      continue;
    }
    bool good = true;
    for (std::size_t i = 0; i < inputs.size() && good; ++i) {
      auto v = tokens[i].text.size() == 1 ? std::optional<Value>(chars.code(i, tokens[i].text[0]))
                                          : net.domain(inputs[i]).parse(tokens[i].text);
      good = v && *v != kNoCode;
      if (good)
        row[i] = *v;
      else
        bad_value(tokens[i].text, i, tokens[i].column);
    }
    if (good) stim.append(row);
  }
  if (diags.error_count() != errors_before) return std::nullopt;
  return stim;
}

}  // namespace mvl
