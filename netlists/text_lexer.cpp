// The shared netlist lexer (FORMAT.md, "Lexical structure"): one pass over the bytes, one token
// of look-ahead. Every byte ends up in exactly one token or is skipped as space or comment, so any
// byte sequence lexes; a newline token is produced for '\n' only, a '\r' is a space.
#include "netlists/text_lexer.hpp"

#include <fmt/format.h>

#include <limits>

namespace mvl {

TextLexer::TextLexer(std::string_view text, std::string file, LexerRules rules)
    : text_(text), file_(std::move(file)) {
  for (int b = 0; b < 256; ++b) {
    const auto byte = static_cast<unsigned char>(b);
    if (rules.is_word_byte(byte))
      class_[byte] = kWord;
    else if (rules.punct.find(static_cast<char>(byte)) != std::string_view::npos)
      class_[byte] = kPunct;
  }
  scan();
}

Token TextLexer::next() {
  Token t = current_;
  scan();
  return t;
}

void TextLexer::skip_line() {
  while (!current_.ends_line()) scan();
}

static std::uint32_t clamp32(std::size_t n) {
  return n > std::numeric_limits<std::uint32_t>::max() ? std::numeric_limits<std::uint32_t>::max()
                                                       : static_cast<std::uint32_t>(n);
}

void TextLexer::scan() {
  // Spaces and comments; a comment stops before its newline so that the newline is a token.
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++pos_;
    } else if (c == '#') {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else {
      break;
    }
  }
  current_.line = line_;
  current_.column = clamp32(pos_ - line_start_ + 1);
  if (pos_ >= text_.size()) {
    current_.kind = TokenKind::end;
    current_.text = {};
    return;
  }
  const std::size_t start = pos_;
  const auto byte = static_cast<unsigned char>(text_[pos_]);
  if (byte == '\n') {
    ++pos_;
    if (line_ < std::numeric_limits<std::uint32_t>::max()) ++line_;
    line_start_ = pos_;
    current_.kind = TokenKind::newline;
    current_.text = {};
    return;
  }
  if (class_[byte] == kWord) {
    while (pos_ < text_.size() && class_[static_cast<unsigned char>(text_[pos_])] == kWord) ++pos_;
    current_.kind = TokenKind::word;
  } else {
    ++pos_;
    current_.kind = class_[byte] == kPunct ? TokenKind::punct : TokenKind::invalid;
  }
  current_.text = text_.substr(start, pos_ - start);
}

std::string TextLexer::describe(const Token& t) {
  constexpr std::size_t kMaxShown = 40;
  switch (t.kind) {
    case TokenKind::newline:
      return "end of line";
    case TokenKind::end:
      return "end of file";
    case TokenKind::punct:
      return fmt::format("'{}'", t.text);
    case TokenKind::word:
      if (t.text.size() > kMaxShown) return fmt::format("'{}...'", t.text.substr(0, kMaxShown));
      return fmt::format("'{}'", t.text);
    case TokenKind::invalid:
      break;
  }
  const auto byte = static_cast<unsigned char>(t.text.empty() ? 0 : t.text[0]);
  if (byte > 0x20 && byte < 0x7f) return fmt::format("'{}'", static_cast<char>(byte));
  static constexpr char kHex[] = "0123456789abcdef";
  return std::string("byte 0x") + kHex[byte >> 4] + kHex[byte & 15];
}

}  // namespace mvl
