// The system file reader (.tf; format in netlists/FORMAT.md, "Continuous systems"): either the
// coefficient lists `c` and `d` (ascending powers of p) or `link NUM / DEN` lines in order from the
// input. Errors carry file:line:column and name what is wrong (spec adequacy.md, issue 5 "Bad
// input": a non-proper W, a zero leading coefficient).
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "models/control/system/continuous_system.hpp"

namespace mvl::control {
namespace {

struct Token {
  std::string text;
  std::uint32_t column;
};

std::vector<Token> tokens_of(const std::string& line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    char ch = line[i];
    if (ch == '#') break;
    if (ch == ' ' || ch == '\t' || ch == ',' || ch == '\r') {
      ++i;
      continue;
    }
    std::size_t start = i;
    if (ch == '/') {
      ++i;
    } else {
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != ',' &&
             line[i] != '#' && line[i] != '/' && line[i] != '\r')
        ++i;
    }
    out.push_back({line.substr(start, i - start), static_cast<std::uint32_t>(start + 1)});
  }
  return out;
}

class Parser {
 public:
  Parser(const std::string& file, Diagnostics& diags) : file_(file), diags_(diags) {}

  std::optional<ContinuousSystem> parse(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
      ++line_no_;
      auto toks = tokens_of(line);
      if (toks.empty()) continue;
      const std::string& key = toks[0].text;
      if (key == "name") {
        if (toks.size() != 2) {
          error(toks[0].column, codes::kSyntax, "'name' takes one word");
          continue;
        }
        name_ = toks[1].text;
      } else if (key == "c" || key == "d") {
        Poly& p = key == "c" ? c_ : d_;
        auto& seen = key == "c" ? c_line_ : d_line_;
        if (seen != 0) {
          error(toks[0].column, codes::kDuplicate,
                "'" + key + "' given twice (first on line " + std::to_string(seen) + ")");
          continue;
        }
        seen = line_no_;
        key_column_[key == "c" ? 0 : 1] = toks[0].column;
        if (!numbers(toks, 1, toks.size(), p)) continue;
        if (p.empty()) error(toks[0].column, codes::kSyntax, "'" + key + "' needs coefficients");
      } else if (key == "link") {
        parse_link(toks);
      } else {
        error(toks[0].column, codes::kSyntax,
              "unknown keyword '" + key + "' (expected name, c, d or link)");
      }
    }
    if (diags_.has_errors()) return std::nullopt;
    return finish();
  }

 private:
  void error(std::uint32_t column, const char* code, std::string message, std::uint32_t line = 0) {
    diags_.error(code, SourceLoc{file_, line != 0 ? line : line_no_, column}, std::move(message));
  }

  bool numbers(const std::vector<Token>& toks, std::size_t from, std::size_t to, Poly& out) {
    for (std::size_t i = from; i < to; ++i) {
      const std::string& t = toks[i].text;
      double v = 0;
      auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
      if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v)) {
        error(toks[i].column, codes::kSyntax, "expected a number, found '" + t + "'");
        return false;
      }
      out.push_back(v);
    }
    return true;
  }

  void parse_link(const std::vector<Token>& toks) {
    std::size_t slash = 0;
    for (std::size_t i = 1; i < toks.size(); ++i)
      if (toks[i].text == "/") slash = i;
    if (slash == 0) {
      error(toks[0].column, codes::kSyntax,
            "a link is 'link n0 n1 ... / d0 d1 ...' (ascending powers of p)");
      return;
    }
    Link l;
    if (!numbers(toks, 1, slash, l.num) || !numbers(toks, slash + 1, toks.size(), l.den)) return;
    if (l.num.empty() || l.den.empty()) {
      error(toks[0].column, codes::kSyntax, "a link needs a numerator and a denominator");
      return;
    }
    if (l.den.back() == 0.0 || l.num.back() == 0.0) {
      error(toks[l.den.back() == 0.0 ? toks.size() - 1 : slash - 1].column, codes::kBadParameter,
            "zero leading coefficient in a link (write the polynomial without it)");
      return;
    }
    int dn = degree(l.den), nm = degree(l.num);
    if (dn < 1 || dn > 2) {
      error(toks[slash].column, codes::kBadParameter,
            "a link's denominator must be of degree 1 or 2, not " + std::to_string(dn));
      return;
    }
    if (nm > dn) {
      error(toks[0].column, codes::kBadParameter,
            "non-proper link: numerator degree " + std::to_string(nm) +
                " exceeds denominator degree " + std::to_string(dn));
      return;
    }
    links_.push_back(std::move(l));
    link_lines_.push_back(line_no_);
  }

  std::optional<ContinuousSystem> finish() {
    bool has_cd = c_line_ != 0 || d_line_ != 0;
    if (has_cd && !links_.empty()) {
      error(1, codes::kSyntax, "give either 'c' and 'd' or 'link' lines, not both",
            link_lines_.front());
      return std::nullopt;
    }
    if (!links_.empty()) return from_links(name_, std::move(links_));
    if (c_line_ == 0 || d_line_ == 0) {
      diags_.error(codes::kSyntax, SourceLoc{file_, 0, 0},
                   "no system: expected 'c' and 'd' lines or 'link' lines");
      return std::nullopt;
    }
    if (d_.back() == 0.0) {
      error(key_column_[1], codes::kBadParameter,
            "zero leading coefficient d_" + std::to_string(d_.size() - 1) +
                " (write the polynomial without it)",
            d_line_);
      return std::nullopt;
    }
    if (c_.back() == 0.0) {
      error(key_column_[0], codes::kBadParameter,
            "zero leading coefficient c_" + std::to_string(c_.size() - 1) +
                " (write the polynomial without it)",
            c_line_);
      return std::nullopt;
    }
    if (d_.size() < 2) {
      error(key_column_[1], codes::kBadParameter,
            "D(p) must be of degree 1 or more (a static gain is not a dynamic system)", d_line_);
      return std::nullopt;
    }
    if (c_.size() > d_.size()) {
      error(key_column_[0], codes::kBadParameter,
            "non-proper transfer function: deg C = " + std::to_string(c_.size() - 1) +
                " exceeds deg D = " + std::to_string(d_.size() - 1),
            c_line_);
      return std::nullopt;
    }
    ContinuousSystem sys;
    sys.name = name_;
    sys.c = std::move(c_);
    sys.d = std::move(d_);
    return sys;
  }

  std::string file_;
  Diagnostics& diags_;
  std::uint32_t line_no_ = 0;
  std::string name_ = "system";
  Poly c_, d_;
  std::uint32_t c_line_ = 0, d_line_ = 0;
  std::uint32_t key_column_[2] = {1, 1};
  std::vector<Link> links_;
  std::vector<std::uint32_t> link_lines_;
};

}  // namespace

std::optional<ContinuousSystem> parse_system(const std::string& text, const std::string& file,
                                             Diagnostics& diags) {
  return Parser(file, diags).parse(text);
}

std::optional<ContinuousSystem> load_system(const std::string& name_or_path, Diagnostics& diags) {
  if (name_or_path == "wh") return wh_system();
  std::ifstream in(name_or_path, std::ios::binary);
  if (!in) {
    diags.error(codes::kFile, SourceLoc{name_or_path, 0, 0},
                "cannot read the system file (and it is not a built-in system; known: wh)");
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_system(text.str(), name_or_path, diags);
}

}  // namespace mvl::control
