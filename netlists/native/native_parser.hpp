#pragma once
// The recursive-descent parser of the native format (internal to netlists/native). One method per
// rule of the grammar in FORMAT.md; each returns false on a syntax error, which it has reported,
// and the statement loop then skips to the end of the statement.
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/diagnostic.hpp"
#include "engine/domain.hpp"
#include "engine/network_builder.hpp"
#include "netlists/text_lexer.hpp"

namespace mvl::native {

class NativeParser {
 public:
  NativeParser(std::string_view text, const std::string& file, Diagnostics& diags);

  // Reads every statement into the builder; false when any error was reported.
  bool parse();
  NetworkBuilder& builder() { return builder_; }

 private:
  bool statement();
  bool domain_decl();
  // Both build the domain into `made` (left null when the declaration is wrong, reported).
  bool domain_values(const Token& name, std::shared_ptr<EnumDomain>& made);
  bool domain_count(const Token& name, std::shared_ptr<EnumDomain>& made);
  // "resolve strict | wire | { rows }" after a domain's values (native_resolution.cpp): sets the
  // resolution of `domain`, or resets it when the clause is wrong (reported), so that the domain
  // is not declared. A null domain (its declaration failed) is only parsed.
  bool resolution_clause(std::shared_ptr<EnumDomain>& domain);
  // The rows of "{ rows }": each the tokens of its cells, then of its resolved value.
  bool resolution_rows(std::vector<std::vector<Token>>& rows, const Token& open);
  bool resolution_row(std::vector<std::vector<Token>>& rows);
  // Reads rows with `row` up to the '}' that closes `open` (a `what`: table or resolution);
  // a broken row is reported by `row`, skipped, and the next one read.
  bool braced_rows(const Token& open, const char* what, const std::function<bool()>& row);
  bool domain_kind(const Token& name);
  bool input_decl();
  bool node_decl(bool is_register);
  bool output_decl();
  bool params(EquationSpec& eq);
  std::optional<BlockParam> signed_value();
  bool args(EquationSpec& eq);
  bool table_body(EquationSpec& eq, const Token& open);  // native_table.cpp
  bool table_row(EquationSpec& eq);                      // native_table.cpp

  // ": domain" if present; E002 for an unknown name (parsing goes on with bit).
  bool optional_domain(DomainId& domain);
  // A name of a variable, a domain or a block: a word that starts with a letter or '_'.
  bool name(const char* what, Token& out);
  // A newline, ';' (both consumed) or the end of the file.
  bool end_of_statement(const char* after);
  // "expected <what>, found <current token>" at the current token; returns false.
  bool syntax_error(const std::string& what, std::vector<std::string> notes = {});
  // Skips to the end of the statement: a newline or ';' outside braces, or the end of file.
  void recover();
  bool too_many_errors() const;
  // Adds a domain to the builder (E003 for a duplicate) and remembers its name for E002's note.
  void add_domain(std::shared_ptr<const Domain> domain, const Token& name_tok);

  TextLexer lex_;
  Diagnostics& diags_;
  NetworkBuilder builder_;
  std::size_t errors_before_;
  std::vector<std::string> domain_names_{"bit"};
};

// Words: [A-Za-z0-9_.$]+; names are the words that do not start with a digit, '.' or '$'.
bool is_word_byte(unsigned char b);
bool is_name(std::string_view word);

}  // namespace mvl::native
