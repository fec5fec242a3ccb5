// Memory contents file reader (see contents_file.hpp): line by line, stripping comments and
// blanks, each remaining line parsed by the output domain. Errors point at the file's own line.
#include "models/memory/contents_file.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

namespace mvl::memory {

std::optional<std::vector<Value>> read_contents(const BlockSpec& spec, std::uint64_t depth,
                                                Value fill, const char* what, Diagnostics& diags) {
  const BlockParam& p = spec.params[0];
  std::filesystem::path path(p.text);
  if (path.is_relative() && !spec.loc.file.empty())
    path = std::filesystem::path(spec.loc.file).parent_path() / path;
  std::ifstream in(path);
  if (!in) {
    diags.error(
        codes::kFile, p.loc.line ? p.loc : spec.loc,
        fmt::format("cannot open the contents '{}' of {} '{}'", path.string(), what, spec.node));
    return std::nullopt;
  }
  std::vector<Value> words(depth, fill);
  std::string line;
  std::uint64_t address = 0;
  for (std::uint32_t line_no = 1; std::getline(in, line); ++line_no) {
    const auto cut = std::min(line.find('#'), line.find("//"));
    if (cut != std::string::npos) line.resize(cut);
    const auto b = line.find_first_not_of(" \t\r"), e = line.find_last_not_of(" \t\r");
    if (b == std::string::npos) continue;
    const std::string text = line.substr(b, e - b + 1);
    if (address == depth) {
      diags.error(codes::kBadParameter, SourceLoc{path.string(), line_no, 1},
                  fmt::format("{} '{}' has {} words, the file has more", what, spec.node, depth));
      return std::nullopt;
    }
    const auto v = spec.out_domain->parse(text);
    if (!v) {
      diags.error(codes::kValueOutsideDomain,
                  SourceLoc{path.string(), line_no, static_cast<std::uint32_t>(b + 1)},
                  fmt::format("'{}' is not a value of domain '{}' of {} '{}'", text,
                              spec.out_domain->name(), what, spec.node));
      return std::nullopt;
    }
    words[address++] = *v;
  }
  return words;
}

}  // namespace mvl::memory
