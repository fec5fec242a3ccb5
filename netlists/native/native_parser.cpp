// Recursive descent over the grammar of netlists/FORMAT.md, one token of look-ahead. Statements
// end at a newline or ';'; only table and resolution bodies span lines. A syntax error is
// reported as "expected X, found Y" at Y, and parsing resumes at the next statement (skipping a
// body the broken statement opened), so one run reports every broken statement. Domains are built
// at once (declared before use; kinds such as word(8) by their factory); variables go to
// NetworkBuilder, which resolves them after the whole file, so equations may name later nodes.
#include "netlists/native/native_parser.hpp"

#include <fmt/format.h>

#include <cctype>

#include "engine/domain.hpp"
#include "engine/domain_library.hpp"

namespace mvl::native {

bool is_word_byte(unsigned char b) {
  return (b >= 'a' && b <= 'z') || (b >= 'A' && b <= 'Z') || (b >= '0' && b <= '9') || b == '_' ||
         b == '.' || b == '$';
}

bool is_name(std::string_view word) {
  if (word.empty()) return false;
  const char c = word[0];
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

// Block names are case-insensitive; only table takes a body of rows.
static bool is_table_kind(std::string_view kind) {
  constexpr std::string_view kTable = "table";
  if (kind.size() != kTable.size()) return false;
  for (std::size_t i = 0; i < kind.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(kind[i])) != kTable[i]) return false;
  return true;
}

static constexpr LexerRules kRules{&is_word_byte, "=,:;(){}[]-"};

NativeParser::NativeParser(std::string_view text, const std::string& file, Diagnostics& diags)
    : lex_(text, file, kRules), diags_(diags), errors_before_(diags.error_count()) {}

bool NativeParser::too_many_errors() const {
  return diags_.error_count() - errors_before_ >= kMaxReaderErrors;
}

bool NativeParser::parse() {
  while (!lex_.peek().is(TokenKind::end)) {
    if (too_many_errors()) {
      diags_.add(Diagnostic{Severity::note,
                            "",
                            lex_.loc(),
                            fmt::format("stopped reading after {} errors", kMaxReaderErrors),
                            {}});
      break;
    }
    const Token& t = lex_.peek();
    if (t.is(TokenKind::newline) || t.is_punct(';')) {
      lex_.next();
      continue;
    }
    if (!statement()) recover();
  }
  return diags_.error_count() == errors_before_;
}

bool NativeParser::statement() {
  const Token& t = lex_.peek();
  if (t.is(TokenKind::word)) {
    if (t.text == "domain") return domain_decl();
    if (t.text == "input") return input_decl();
    if (t.text == "node") return node_decl(false);
    if (t.text == "register") return node_decl(true);
    if (t.text == "output") return output_decl();
  }
  return syntax_error("a statement (domain, input, node, register or output)");
}

bool NativeParser::syntax_error(const std::string& what, std::vector<std::string> notes) {
  diags_.error(codes::kSyntax, lex_.loc(),
               "expected " + what + ", found " + TextLexer::describe(lex_.peek()),
               std::move(notes));
  return false;
}

void NativeParser::recover() {
  int depth = 0;
  for (;;) {
    const Token& t = lex_.peek();
    if (t.is(TokenKind::end)) return;
    if (depth == 0 && (t.is(TokenKind::newline) || t.is_punct(';'))) {
      lex_.next();
      return;
    }
    if (t.is_punct('{')) ++depth;
    if (t.is_punct('}') && depth > 0) --depth;
    lex_.next();
  }
}

bool NativeParser::name(const char* what, Token& out) {
  const Token& t = lex_.peek();
  if (t.is(TokenKind::word) && is_name(t.text)) {
    out = lex_.next();
    return true;
  }
  if (t.is(TokenKind::word)) return syntax_error(what, {"names start with a letter or '_'"});
  return syntax_error(what);
}

bool NativeParser::end_of_statement(const char* after) {
  const Token& t = lex_.peek();
  if (t.is(TokenKind::end)) return true;
  if (t.is(TokenKind::newline) || t.is_punct(';')) {
    lex_.next();
    return true;
  }
  return syntax_error(fmt::format("end of line or ';' after {}", after));
}

bool NativeParser::optional_domain(DomainId& domain) {
  domain = builder_.bit_domain();
  if (!lex_.peek().is_punct(':')) return true;
  lex_.next();
  Token t;
  if (!name("a domain name after ':'", t)) return false;
  if (auto d = builder_.find_domain(t.text)) {
    domain = *d;
    return true;
  }
  std::string known;
  for (const auto& n : domain_names_) known += (known.empty() ? "" : ", ") + n;
  diags_.error(codes::kUnknownDomain, lex_.loc(t), fmt::format("unknown domain '{}'", t.text),
               {"known domains: " + known});
  return true;  // a semantic error: the statement's syntax goes on
}

void NativeParser::add_domain(std::shared_ptr<const Domain> domain, const Token& name_tok) {
  const std::string name(domain->name());
  const std::size_t before = diags_.error_count();
  builder_.add_domain(std::move(domain), lex_.loc(name_tok), diags_);
  if (diags_.error_count() == before) domain_names_.push_back(name);
}

// domain NAME = { v, ... } [resolve ...]  |  domain NAME = COUNT [resolve ...]
//   |  domain NAME = KIND ( p, ... )
bool NativeParser::domain_decl() {
  lex_.next();
  Token name_tok;
  if (!name("a domain name after 'domain'", name_tok)) return false;
  if (!lex_.peek().is_punct('=')) return syntax_error("'=' after the domain name");
  lex_.next();
  std::shared_ptr<EnumDomain> made;
  if (lex_.peek().is_punct('{')) {
    if (!domain_values(name_tok, made)) return false;
  } else if (lex_.peek().is(TokenKind::word) && is_name(lex_.peek().text)) {
    if (!domain_kind(name_tok)) return false;
    if (lex_.peek().is(TokenKind::word) && lex_.peek().text == "resolve")
      return syntax_error("end of line or ';' after the domain",
                          {"'resolve' follows the values or the count of a domain; a kind "
                           "brings its own resolution (word4 resolves as a wire)"});
    return end_of_statement("the domain");
  } else if (!domain_count(name_tok, made)) {
    return false;
  }
  // The resolution is set before the domain is shared with the builder, which keeps it const.
  if (lex_.peek().is(TokenKind::word) && lex_.peek().text == "resolve" && !resolution_clause(made))
    return false;
  if (made) add_domain(std::move(made), name_tok);
  return end_of_statement("the domain");
}

// KIND ( p, ... ): a parametric kind of the domain library (word(8)), whose factory checks the
// parameters (E013). A name that is no kind and has no '(' is reported as before kinds existed.
bool NativeParser::domain_kind(const Token& name_tok) {
  const Token kind_tok = lex_.next();
  const DomainKind* kind = DomainLibrary::builtin().find_kind(kind_tok.text);
  if (!lex_.peek().is_punct('(')) {
    if (kind != nullptr)
      return syntax_error(fmt::format("'(' after the domain kind '{}'", kind_tok.text),
                          {"write " + kind->signature});
    diags_.error(
        codes::kSyntax, lex_.loc(kind_tok),
        "expected '{' or a number of values after '=', found " + TextLexer::describe(kind_tok));
    return false;
  }
  lex_.next();  // '('
  std::vector<DomainParam> params;
  if (!lex_.peek().is_punct(')')) {
    for (;;) {
      if (!lex_.peek().is(TokenKind::word)) return syntax_error("a parameter of the domain kind");
      const Token p = lex_.next();
      params.push_back(DomainParam{std::string(p.text), lex_.loc(p)});
      if (lex_.peek().is_punct(')')) break;
      if (!lex_.peek().is_punct(','))
        return syntax_error("',' or ')' after a parameter of the domain kind");
      lex_.next();
    }
  }
  lex_.next();  // ')'
  if (kind == nullptr) {
    std::string known;
    for (const DomainKind* k : DomainLibrary::builtin().kinds())
      known += (known.empty() ? "" : ", ") + k->signature;
    diags_.error(codes::kUnknownDomain, lex_.loc(kind_tok),
                 fmt::format("unknown domain kind '{}'", kind_tok.text),
                 {"known domain kinds: " + (known.empty() ? std::string("none") : known)});
    return true;  // a semantic error: the statement's syntax goes on
  }
  if (auto d = kind->make(std::string(name_tok.text), params, lex_.loc(kind_tok), diags_))
    add_domain(std::move(d), name_tok);
  return true;
}

bool NativeParser::domain_values(const Token& name_tok, std::shared_ptr<EnumDomain>& made) {
  lex_.next();  // '{'
  std::vector<std::string> values;
  std::vector<Token> tokens;
  if (!lex_.peek().is_punct('}')) {
    for (;;) {
      if (!lex_.peek().is(TokenKind::word)) return syntax_error("a value name");
      tokens.push_back(lex_.next());
      values.emplace_back(tokens.back().text);
      if (lex_.peek().is_punct('}')) break;
      if (!lex_.peek().is_punct(',')) return syntax_error("',' or '}' after a value name");
      lex_.next();
    }
  }
  lex_.next();  // '}'
  std::string why;
  auto domain = make_enum_domain(std::string(name_tok.text), values, &why);
  if (!domain) {
    // Point at the second occurrence of a repeated value, else at the domain's name.
    SourceLoc where = lex_.loc(name_tok);
    bool found = false;
    for (std::size_t i = 1; i < tokens.size() && !found; ++i)
      for (std::size_t j = 0; j < i && !found; ++j)
        if (tokens[j].text == tokens[i].text) {
          where = lex_.loc(tokens[i]);
          found = true;
        }
    diags_.error(codes::kBadDomain, where, why);
    return true;
  }
  made = std::move(domain);
  return true;
}

bool NativeParser::domain_count(const Token& name_tok, std::shared_ptr<EnumDomain>& made) {
  const Token& t = lex_.peek();
  const bool digits =
      t.is(TokenKind::word) && t.text.find_first_not_of("0123456789") == std::string_view::npos;
  if (!digits) return syntax_error("'{' or a number of values after '='");
  const Token count = lex_.next();
  // At most 3 significant digits fit the range; longer numbers are reported as they are written.
  std::size_t n = 0;
  std::string_view sig =
      count.text.substr(std::min(count.text.find_first_not_of('0'), count.text.size()));
  if (sig.size() <= 3)
    for (char c : sig) n = n * 10 + static_cast<std::size_t>(c - '0');
  if (sig.size() > 3 || n < EnumDomain::kMinValues || n > EnumDomain::kMaxValues) {
    diags_.error(codes::kBadDomain, lex_.loc(count),
                 fmt::format("a domain has {} to {} values, '{}' has {}", EnumDomain::kMinValues,
                             EnumDomain::kMaxValues, name_tok.text, count.text));
    return true;
  }
  made = make_numbered_domain(std::string(name_tok.text), n);
  return true;
}

// input NAME, ... [: DOMAIN]
bool NativeParser::input_decl() {
  lex_.next();
  std::vector<Token> names;
  for (;;) {
    Token t;
    if (!name("an input name", t)) return false;
    names.push_back(t);
    if (!lex_.peek().is_punct(',')) break;
    lex_.next();
  }
  const Token& after = lex_.peek();
  if (!after.is_punct(':') && !after.ends_line() && !after.is_punct(';'))
    return syntax_error("',', ':', end of line or ';' after an input name");
  DomainId domain;
  if (!optional_domain(domain)) return false;
  if (!end_of_statement("the input's domain")) return false;
  for (const Token& t : names) builder_.add_input(std::string(t.text), domain, lex_.loc(t));
  return true;
}

// output NAME, ...
bool NativeParser::output_decl() {
  lex_.next();
  std::vector<Token> names;
  for (;;) {
    Token t;
    if (!name("an output name", t)) return false;
    names.push_back(t);
    if (!lex_.peek().is_punct(',')) break;
    lex_.next();
  }
  if (!lex_.peek().ends_line() && !lex_.peek().is_punct(';'))
    return syntax_error("',', end of line or ';' after an output name");
  lex_.next();
  for (const Token& t : names) builder_.add_output(std::string(t.text), lex_.loc(t));
  return true;
}

// node NAME [: DOMAIN] = KIND [ [params] ] ( args ) [ { rows } ]
// register NAME [: DOMAIN] = KIND [ [params] ] ( args ) [ { rows } ] [ init VALUE ]
bool NativeParser::node_decl(bool is_register) {
  lex_.next();
  Token name_tok;
  if (!name(is_register ? "a register name after 'register'" : "a node name after 'node'",
            name_tok))
    return false;
  if (!lex_.peek().is_punct(':') && !lex_.peek().is_punct('='))
    return syntax_error(is_register ? "':' or '=' after the register name"
                                    : "':' or '=' after the node name");
  DomainId domain;
  if (!optional_domain(domain)) return false;
  if (!lex_.peek().is_punct('=')) return syntax_error("'=' after the node's domain");
  lex_.next();
  Token kind;
  if (!name("a block name after '='", kind)) return false;
  EquationSpec eq;
  eq.kind = std::string(kind.text);
  eq.loc = lex_.loc(kind);
  const bool has_params = lex_.peek().is_punct('[');
  if (has_params && !params(eq)) return false;
  if (!lex_.peek().is_punct('('))
    return syntax_error(has_params ? "'(' after the parameters"
                                   : "'(' or '[' after the block name");
  if (!args(eq)) return false;
  const bool table = is_table_kind(kind.text);
  if (table) {
    if (!lex_.peek().is_punct('{')) return syntax_error("'{' and the rows of the table");
    const Token open = lex_.next();
    if (!table_body(eq, open)) return false;
  } else if (lex_.peek().is_punct('{')) {
    return syntax_error("end of line or ';' after the arguments",
                        {"only 'table' takes a '{ rows }' body"});
  }
  std::optional<BlockParam> init;
  if (is_register && lex_.peek().is(TokenKind::word) && lex_.peek().text == "init") {
    lex_.next();
    if (!lex_.peek().is(TokenKind::word) && !lex_.peek().is_punct('-'))
      return syntax_error("an initial value after 'init'");
    init = signed_value();
    if (!init) return false;
  }
  if (!end_of_statement(init ? "the initial value" : table ? "the table" : "the arguments"))
    return false;
  if (is_register)
    builder_.add_register(std::string(name_tok.text), domain, std::move(eq), std::move(init),
                          lex_.loc(name_tok));
  else
    builder_.add_node(std::string(name_tok.text), domain, std::move(eq), lex_.loc(name_tok));
  return true;
}

// A value that may hold '-' (the lexer's punctuation): words and '-' written without spaces
// between them read as one value, so `-0.5`, `1e-3` and `-2e-3` are parameters. The current
// token is a word or '-'; nullopt after reporting a '-' not followed at once by a word.
std::optional<BlockParam> NativeParser::signed_value() {
  auto adjacent_word = [](const Token& a, const Token& b) {
    return b.is(TokenKind::word) && b.line == a.line && b.column == a.column + a.text.size();
  };
  auto dash_error = [this]() -> std::optional<BlockParam> {
    syntax_error("a number right after '-' (a negative value is written without a space: -0.5)");
    return std::nullopt;
  };
  const Token first = lex_.peek();
  std::string text;
  if (first.is_punct('-')) {
    lex_.next();
    if (!adjacent_word(first, lex_.peek())) return dash_error();
    text = "-";
  }
  Token last = lex_.next();
  text += last.text;
  while (lex_.peek().is_punct('-')) {
    const Token dash = lex_.peek();
    if (dash.column != last.column + last.text.size() || dash.line != last.line) break;
    lex_.next();
    if (!adjacent_word(dash, lex_.peek())) return dash_error();
    last = lex_.next();
    text += '-';
    text += last.text;
  }
  return BlockParam{std::move(text), lex_.loc(first)};
}

// [ p, ... ]  (may be empty)
bool NativeParser::params(EquationSpec& eq) {
  lex_.next();  // '['
  if (lex_.peek().is_punct(']')) {
    lex_.next();
    return true;
  }
  for (;;) {
    if (!lex_.peek().is(TokenKind::word) && !lex_.peek().is_punct('-'))
      return syntax_error("a parameter");
    auto p = signed_value();
    if (!p) return false;
    eq.params.push_back(std::move(*p));
    if (lex_.peek().is_punct(']')) break;
    if (!lex_.peek().is_punct(',')) return syntax_error("',' or ']' after a parameter");
    lex_.next();
  }
  lex_.next();  // ']'
  return true;
}

// ( a, ... )  (may be empty)
bool NativeParser::args(EquationSpec& eq) {
  lex_.next();  // '('
  if (lex_.peek().is_punct(')')) {
    lex_.next();
    return true;
  }
  for (;;) {
    Token a;
    if (!name("an argument name", a)) return false;
    eq.args.push_back(ArgRef{std::string(a.text), lex_.loc(a)});
    if (lex_.peek().is_punct(')')) break;
    if (!lex_.peek().is_punct(',')) return syntax_error("',' or ')' after an argument");
    lex_.next();
  }
  lex_.next();  // ')'
  return true;
}

}  // namespace mvl::native
