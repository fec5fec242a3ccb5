#pragma once
// The one diagnostic type: severity, stable code, location, message and notes. Nothing under
// engine/, models/ or netlists/ prints or exits; they collect Diagnostics and return.
#include <cstdint>
#include <string>
#include <vector>

namespace mvl {

struct SourceLoc {
  std::string file;
  std::uint32_t line = 0;    // 1-based; 0 when there is no line
  std::uint32_t column = 0;  // 1-based; 0 when there is no column

  // "file:line:col", "file:line", "file" or "" as much as is known.
  std::string to_string() const;
};

enum class Severity { error, warning, note };

// Stable diagnostic codes. Every code has a test with its expected message.
namespace codes {
inline constexpr const char* kSyntax = "E001";          // malformed input text
inline constexpr const char* kUnknownDomain = "E002";   // domain name not declared
inline constexpr const char* kDuplicate = "E003";       // a name defined twice
inline constexpr const char* kUndefined = "E004";       // a variable used but never defined
inline constexpr const char* kUnknownBlock = "E005";    // no block kind of that name
inline constexpr const char* kArity = "E006";           // wrong number of arguments
inline constexpr const char* kDomainMismatch = "E007";  // argument/output domain not accepted
inline constexpr const char* kBadParameter = "E008";    // block parameter malformed
inline constexpr const char* kTruthTable = "E009";      // bad or incomplete truth table
inline constexpr const char* kValueOutsideDomain = "E010";
inline constexpr const char* kUnsupported = "E011";      // a construct not supported yet
inline constexpr const char* kFile = "E012";             // file cannot be read
inline constexpr const char* kBadDomain = "E013";        // malformed domain declaration
inline constexpr const char* kUnknownOutput = "E014";    // OUTPUT names no variable
inline constexpr const char* kMissingInput = "E020";     // an input without a value
inline constexpr const char* kUnknownVariable = "E021";  // --set/--init names no variable
inline constexpr const char* kBadTrace = "E022";         // trace specification malformed
inline constexpr const char* kLimit = "E023";            // an explicit limit would be passed
inline constexpr const char* kUnknownFormat = "E024";    // no reader for the file
inline constexpr const char* kForbidden = "E030";        // a block refused its arguments
inline constexpr const char* kConflict = "E031";         // drivers of a node conflict
inline constexpr const char* kOscillation = "E032";      // no solution: still changing at the limit
inline constexpr const char* kVcd = "E040";              // a VCD file cannot be written
}  // namespace codes

struct Diagnostic {
  Severity severity = Severity::error;
  std::string code;
  SourceLoc loc;
  std::string message;
  std::vector<std::string> notes;

  // "file:line:col: error[E004]: message" followed by "  note: ..." lines.
  std::string to_string() const;
};

class Diagnostics {
 public:
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  void error(const char* code, SourceLoc loc, std::string message,
             std::vector<std::string> notes = {});
  bool has_errors() const;
  std::size_t error_count() const;
  const std::vector<Diagnostic>& items() const { return items_; }
  bool empty() const { return items_.empty(); }
  // All diagnostics, one to_string() each, newline-terminated.
  std::string to_string() const;

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace mvl
