#pragma once
// How the values of one domain appear in a VCD file (IEEE 1364-2005 section 18), for VcdWriter:
//
//   domain                                   VCD variable              companion string
//   value names within 0 1 x z (any case),   wire 1: the names         no
//     0 and 1 among them (bit, verilog4,
//     tri, wand, wor, kleene3, {0, 1, Z})
//   any other 2 values ({lo, hi}, {F, T})    wire 1: code 0 -> 0,      yes
//                                              code 1 -> 1
//   more values, some named 0, 1, L, H or    wire 1: 0 and L -> 0,     yes
//     Z (std_logic, numbered k-valued)         1 and H -> 1, Z -> z,
//                                              every other name -> x
//   more values, none named so ({lo, mid,    wire 1: the first value   yes
//     hi}, named enums)                        -> 0, the last -> 1 (false
//                                              and true of k-valued
//                                              logic), the others -> x
//   word(w)                                  wire w: the bits          no
//   word4(w)                                 wire w: bits 0 1 x z      no
//   any other domain                         wire 1: x                 yes
//
// The companion (GTKWave's extension "s<text> <id>") carries the exact value name, so nothing is
// lost. A word domain is recognized by its interface alone (the engine knows no particular
// domain): not an EnumDomain, format(0) is w zeros, and size() is 2^w or 4^w.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/domain.hpp"
#include "engine/value.hpp"

namespace mvl::vcd {

// The identifier code of the n-th VCD variable: bijective base 94 over the printable ASCII
// characters '!' (33) .. '~' (126), least significant digit first: 0 -> "!", 93 -> "~",
// 94 -> "!!", 95 -> "\"!", ...
std::string identifier(std::uint64_t n);

// `text` with every byte outside '!'..'~' written as \xHH (and '\' as \x5c), so that it is one
// VCD token.
std::string escape_token(std::string_view text);

struct DomainEncoding {
  enum class Kind : std::uint8_t { scalar, vector };
  Kind kind = Kind::scalar;
  std::uint32_t width = 1;  // bits of the wire
  // scalar: the 0/1/x/z character of every code (for EnumDomains; empty: every code is 'x').
  std::vector<char> chars;
  // A companion string variable with the exact value name.
  bool text = false;
  // text: the escaped name of every code (EnumDomains; empty: escape_token(format(v))).
  std::vector<std::string> names;

  char scalar_char(Value v) const { return v < chars.size() ? chars[v] : 'x'; }
};

DomainEncoding encode_domain(const Domain& domain);

}  // namespace mvl::vcd
