#pragma once
// The lexer both text readers share: words, one-byte punctuation, newlines and end of file, with
// the 1-based line and column of every token. '#' starts a comment to the end of the line; spaces,
// tabs and carriage returns (so CR LF files read like LF files) separate tokens. Which bytes make a
// word and which are punctuation is the reader's choice (LexerRules); any other byte is an
// `invalid` token of its own, which a parser reports as "expected ..., found byte 0x07". The lexer
// never fails and never allocates per token: token texts are views into the input.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "engine/diagnostic.hpp"

namespace mvl {

enum class TokenKind : std::uint8_t { word, punct, newline, end, invalid };

struct Token {
  TokenKind kind = TokenKind::end;
  std::string_view text;  // the word, the punctuation or invalid byte; empty for newline and end
  std::uint32_t line = 1;
  std::uint32_t column = 1;

  bool is(TokenKind k) const { return kind == k; }
  bool is_punct(char c) const { return kind == TokenKind::punct && text[0] == c; }
  // A newline or the end of the file.
  bool ends_line() const { return kind == TokenKind::newline || kind == TokenKind::end; }
};

struct LexerRules {
  bool (*is_word_byte)(unsigned char byte) = nullptr;
  std::string_view punct;  // bytes that are one-byte tokens
};

// A reader stops after this many errors: a binary file given by mistake gives a screenful, not
// one error per byte.
inline constexpr std::size_t kMaxReaderErrors = 50;

class TextLexer {
 public:
  TextLexer(std::string_view text, std::string file, LexerRules rules);

  const Token& peek() const { return current_; }
  // Returns the current token and moves to the next.
  Token next();

  SourceLoc loc(const Token& t) const { return SourceLoc{file_, t.line, t.column}; }
  SourceLoc loc() const { return loc(current_); }
  const std::string& file() const { return file_; }

  // Skips to the next newline or the end of file (leaving it current).
  void skip_line();

  // How a token reads in "expected ..., found X": 'name', ';', end of line, end of file,
  // byte 0x07.
  static std::string describe(const Token& t);

 private:
  void scan();

  // What each byte starts: a word, a punctuation token, or an invalid one. From the rules, once:
  // a call through is_word_byte for every byte of a word was a twentieth of a .bench load.
  enum ByteClass : std::uint8_t { kInvalid, kWord, kPunct };

  std::string_view text_;
  std::string file_;
  std::array<ByteClass, 256> class_{};
  std::size_t pos_ = 0;
  std::uint32_t line_ = 1;
  std::size_t line_start_ = 0;
  Token current_;
};

}  // namespace mvl
