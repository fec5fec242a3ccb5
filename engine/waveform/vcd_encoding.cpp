// The mapping of domains onto VCD variables (table in vcd_encoding.hpp): standard viewers see 0,
// 1, x and z, and every domain that is not exactly that gets a companion string variable with
// the value's name. Word domains are recognized through the Domain interface (format and size),
// so that engine/ depends on no model.
#include "engine/waveform/vcd_encoding.hpp"

#include <algorithm>
#include <cctype>

namespace mvl::vcd {
namespace {

constexpr std::uint64_t kDigits = 94;  // '!' .. '~'

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

// The width of a word domain (format(0) is w zeros and size() is 2^w, or 4^w four-state), else 0.
std::uint32_t word_width(const Domain& domain) {
  const std::string zero = domain.format(0);
  if (zero.empty() || zero.size() > 64 || zero.find_first_not_of('0') != std::string::npos)
    return 0;
  const auto w = static_cast<std::uint32_t>(zero.size());
  const std::uint64_t size = domain.size();
  const std::uint64_t binary = w >= 64 ? 0 : std::uint64_t{1} << w;
  const std::uint64_t four = 2 * w >= 64 ? 0 : std::uint64_t{1} << (2 * w);
  return size == binary || size == four ? w : 0;
}

// 0 1 x z for names within {0, 1, x, z} (any case, no two alike), else 0.
bool four_state_names(const std::vector<std::string>& names) {
  std::string seen;
  for (const auto& n : names) {
    if (n.size() != 1) return false;
    const char c = lower(n[0]);
    if (std::string_view("01xz").find(c) == std::string_view::npos) return false;
    if (seen.find(c) != std::string::npos) return false;
    seen += c;
  }
  return true;
}

char level_char(const std::string& name) {
  if (name == "0" || name == "L" || name == "l") return '0';
  if (name == "1" || name == "H" || name == "h") return '1';
  if (name == "Z" || name == "z") return 'z';
  return 'x';
}

// Whether some value is named as a level (0, 1, L, H, Z): then the names decide, else the
// extremes (code 0 is 0, the last code 1, as false and true of k-valued logic).
bool names_levels(const std::vector<std::string>& names) {
  return std::any_of(names.begin(), names.end(),
                     [](const std::string& n) { return level_char(n) != 'x'; });
}

}  // namespace

std::string identifier(std::uint64_t n) {
  std::string id;
  while (true) {
    id += static_cast<char>('!' + n % kDigits);
    n /= kDigits;
    if (n == 0) break;
    --n;  // bijective: every length uses every digit string
  }
  return id;
}

std::string escape_token(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string s;
  s.reserve(text.size());
  for (char c : text) {
    const auto b = static_cast<unsigned char>(c);
    if (b >= '!' && b <= '~' && b != '\\') {
      s += c;
    } else {
      s += "\\x";
      s += kHex[b >> 4];
      s += kHex[b & 15];
    }
  }
  return s.empty() ? "\\x" : s;  // never an empty token
}

DomainEncoding encode_domain(const Domain& domain) {
  DomainEncoding e;
  if (const auto* en = dynamic_cast<const EnumDomain*>(&domain)) {
    const auto& names = en->value_names();
    if (four_state_names(names) && std::count(names.begin(), names.end(), "0") == 1 &&
        std::count(names.begin(), names.end(), "1") == 1) {
      for (const auto& n : names) e.chars.push_back(lower(n[0]));
      return e;
    }
    e.text = true;
    const bool by_name = names.size() > 2 && names_levels(names);
    for (std::size_t i = 0; i < names.size(); ++i) {
      const char extreme = i == 0 ? '0' : i + 1 == names.size() ? '1' : 'x';
      e.chars.push_back(by_name ? level_char(names[i]) : extreme);
      e.names.push_back(escape_token(names[i]));
    }
    return e;
  }
  if (const std::uint32_t w = word_width(domain)) {
    e.kind = DomainEncoding::Kind::vector;
    e.width = w;
    return e;
  }
  e.text = true;
  return e;
}

}  // namespace mvl::vcd
