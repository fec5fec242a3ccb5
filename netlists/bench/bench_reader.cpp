// The ISCAS .bench reader (FORMAT.md, "ISCAS .bench"). A .bench file is one statement per line:
// INPUT(x), OUTPUT(x) or x = GATE(a, ...). Net names are any run of bytes other than spaces,
// control bytes and ( ) , = #, so ISCAS names such as G1gat, 1 or N_12.3 read as they are. Gate
// keywords are case-insensitive (ISCAS-85 writes them in lower case, ISCAS-89 in upper case) and
// map to the binary blocks of models/logic; BUFF is buf; DFF(d) is a register whose next state is
// d, starting at 0 (one implicit clock). Every net is in the domain bit. A line
// with a syntax error is reported and skipped; the network is built only when no line had one.
// Files are in any order and may have combinational feedback: NetworkBuilder resolves the names.
#include "netlists/bench/bench_reader.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "engine/network_builder.hpp"
#include "netlists/netlist_reader.hpp"
#include "netlists/text_lexer.hpp"

namespace mvl {
namespace {

bool is_bench_word_byte(unsigned char b) {
  if (b >= 0x80) return true;  // UTF-8 in names
  if (b <= 0x20 || b == 0x7f) return false;
  return b != '(' && b != ')' && b != ',' && b != '=' && b != '#';
}

constexpr LexerRules kRules{&is_bench_word_byte, "(),="};

// a == b but for the case of a's ASCII letters (b is in lower case; std::tolower, a call per
// byte that asks the locale, was a fiftieth of a .bench load).
bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const char c = a[i] >= 'A' && a[i] <= 'Z' ? static_cast<char>(a[i] - 'A' + 'a') : a[i];
    if (c != b[i]) return false;
  }
  return true;
}

// Gate keyword (lower case) -> block kind.
struct GateKind {
  std::string_view keyword;
  const char* kind;
};
constexpr GateKind kGates[] = {{"and", "and"}, {"nand", "nand"}, {"or", "or"},
                               {"nor", "nor"}, {"xor", "xor"},   {"xnor", "xnor"},
                               {"not", "not"}, {"buf", "buf"},   {"buff", "buf"}};

class BenchParser {
 public:
  BenchParser(std::string_view text, const std::string& file, Diagnostics& diags)
      : lex_(text, file, kRules), diags_(diags), errors_before_(diags.error_count()) {
    // One variable a line at most; gates of ISCAS and generated netlists have a few arguments;
    // the names are some of the text.
    const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
    builder_.reserve(lines, 3 * lines, text.size());
  }

  bool parse() {
    while (!lex_.peek().is(TokenKind::end)) {
      if (diags_.error_count() - errors_before_ >= kMaxReaderErrors) {
        diags_.add(Diagnostic{Severity::note,
                              "",
                              lex_.loc(),
                              fmt::format("stopped reading after {} errors", kMaxReaderErrors),
                              {}});
        break;
      }
      if (!line()) {
        lex_.skip_line();
        if (lex_.peek().is(TokenKind::newline)) lex_.next();
      }
    }
    return diags_.error_count() == errors_before_;
  }
  NetworkBuilder& builder() { return builder_; }

 private:
  // One line; false after reporting an error (the caller skips the rest of the line).
  bool line() {
    if (lex_.peek().is(TokenKind::newline)) {
      lex_.next();
      return true;
    }
    if (!lex_.peek().is(TokenKind::word))
      return syntax_error("INPUT(name), OUTPUT(name) or 'name = GATE(...)'");
    const Token first = lex_.next();
    const bool input = iequal(first.text, "input"), output = iequal(first.text, "output");
    if ((input || output) && lex_.peek().is_punct('(')) return declaration(input);
    if (lex_.peek().is_punct('=')) return gate(first);
    if (input || output) return syntax_error(fmt::format("'(' after '{}'", first.text));
    return syntax_error(fmt::format("'=' after the net name '{}'", first.text));
  }

  // INPUT ( name )  |  OUTPUT ( name )
  bool declaration(bool input) {
    lex_.next();  // '('
    if (!lex_.peek().is(TokenKind::word)) return syntax_error("a net name after '('");
    const Token name = lex_.next();
    if (!lex_.peek().is_punct(')')) return syntax_error("')' after the net name");
    lex_.next();
    if (!end_of_line()) return false;
    if (input)
      builder_.add_input(std::string(name.text), builder_.bit_domain(), lex_.loc(name));
    else
      builder_.add_output(std::string(name.text), lex_.loc(name));
    return true;
  }

  // name = GATE ( a, ... ), given to the builder's fast path: no string or vector per gate.
  bool gate(const Token& out) {
    lex_.next();  // '='
    if (!lex_.peek().is(TokenKind::word)) return syntax_error("a gate name after '='");
    const Token gate = lex_.next();
    // DFF(d): a register on the one implicit clock, next state d, initial value 0 (the peers'
    // convention, ../shared/peers/README.md).
    const bool dff = iequal(gate.text, "dff");
    std::string_view kind = gate.text;  // an unknown gate is the builder's E005, at this location
    for (const GateKind& g : kGates)
      if (iequal(gate.text, g.keyword)) kind = g.kind;
    if (dff) kind = "buf";
    if (!lex_.peek().is_punct('(')) return syntax_error("'(' after the gate name");
    lex_.next();
    args_.clear();
    if (lex_.peek().is_punct(')')) {
      lex_.next();
    } else {
      for (;;) {
        if (!lex_.peek().is(TokenKind::word)) return syntax_error("a net name");
        const Token a = lex_.next();
        args_.push_back({a.text, pos(a)});
        if (lex_.peek().is_punct(')')) break;
        if (!lex_.peek().is_punct(',')) return syntax_error("',' or ')' after a net name");
        lex_.next();
      }
      lex_.next();  // ')'
    }
    if (!end_of_line()) return false;
    // Checked here, not by the builder, so that the message names DFF rather than its buf.
    if (dff && args_.size() != 1) {
      diags_.error(codes::kArity, lex_.loc(gate),
                   fmt::format("'DFF' takes 1 argument, '{}' gives it {}", out.text, args_.size()));
      return true;  // the line is read to its end
    }
    builder_.add_gate(out.text, builder_.bit_domain(), kind, args_, lex_.file(), pos(out),
                      pos(gate),
                      dff ? std::optional<BlockParam>(BlockParam{"0", {}}) : std::nullopt);
    return true;
  }

  static NetworkBuilder::GatePos pos(const Token& t) { return {t.line, t.column}; }

  bool end_of_line() {
    if (lex_.peek().is(TokenKind::end)) return true;
    if (lex_.peek().is(TokenKind::newline)) {
      lex_.next();
      return true;
    }
    return syntax_error("end of line after ')'");
  }

  bool syntax_error(const std::string& what) {
    diags_.error(codes::kSyntax, lex_.loc(),
                 "expected " + what + ", found " + TextLexer::describe(lex_.peek()));
    return false;
  }

  TextLexer lex_;
  Diagnostics& diags_;
  NetworkBuilder builder_;
  std::size_t errors_before_;
  std::vector<NetworkBuilder::GateArg> args_;  // of the current gate
};

}  // namespace

std::optional<Network> read_bench(std::string_view text, const std::string& file,
                                  Diagnostics& diags) {
  BenchParser parser(text, file, diags);
  if (!parser.parse()) return std::nullopt;
  return parser.builder().build(diags);
}

namespace {
const NetlistRegistrar kBenchReader{{"bench", {".bench"}, &read_bench}};
}  // namespace

}  // namespace mvl
