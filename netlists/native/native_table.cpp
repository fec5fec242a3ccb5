// The body of a truth table (FORMAT.md, "Truth tables"): rows of value names or '-' for the
// arguments, ':' and the output's value name. A row ends at a newline, ';' or the closing '}'.
// A broken row is reported and skipped, and the next row is read, so that every broken row of a
// table is reported at once; the cells themselves are checked against the domains later by the
// table block's factory (E009).
#include <fmt/format.h>

#include <functional>

#include "netlists/native/native_parser.hpp"

namespace mvl::native {

bool NativeParser::table_body(EquationSpec& eq, const Token& open) {
  return braced_rows(open, "table", [&] { return table_row(eq); });
}

// Shared by truth tables and resolutions (native_resolution.cpp): rows up to the '}'.
bool NativeParser::braced_rows(const Token& open, const char* what,
                               const std::function<bool()>& row) {
  bool ok = true;
  for (;;) {
    const Token& t = lex_.peek();
    if (t.is(TokenKind::newline) || t.is_punct(';')) {
      lex_.next();
      continue;
    }
    if (t.is_punct('}')) {
      lex_.next();
      return ok;
    }
    if (t.is(TokenKind::end))
      return syntax_error(
          fmt::format("'}}' to close the {} opened at {}:{}", what, open.line, open.column));
    if (too_many_errors()) return false;
    if (!row()) {
      ok = false;
      // Skip the rest of the row; a '}' on it still closes the body.
      while (!lex_.peek().ends_line() && !lex_.peek().is_punct(';') && !lex_.peek().is_punct('}'))
        lex_.next();
      if (lex_.peek().is(TokenKind::end)) return false;  // reported: "found end of file"
    }
  }
}

bool NativeParser::table_row(EquationSpec& eq) {
  TableRow row;
  row.loc = lex_.loc();
  for (;;) {
    const Token& t = lex_.peek();
    if (t.is(TokenKind::word) || t.is_punct('-')) {
      row.cells.emplace_back(lex_.next().text);
      continue;
    }
    if (t.is_punct(':')) break;
    return syntax_error("a value name, '-' or ':' in a table row");
  }
  lex_.next();  // ':'
  if (!lex_.peek().is(TokenKind::word)) return syntax_error("the output value after ':'");
  row.cells.emplace_back(lex_.next().text);
  const Token& t = lex_.peek();
  if (t.is(TokenKind::newline) || t.is_punct(';')) {
    lex_.next();
  } else if (!t.is_punct('}')) {
    return syntax_error("end of the row (end of line, ';' or '}') after the output value");
  }
  eq.rows.push_back(std::move(row));
  return true;
}

}  // namespace mvl::native
