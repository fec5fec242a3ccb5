// The registry of netlist readers and the one entry point that loads a file.
#include "netlists/netlist_reader.hpp"

#include "netlists/file_text.hpp"

namespace mvl {

NetlistReaders& NetlistReaders::builtin() {
  static NetlistReaders readers;
  return readers;
}

void NetlistReaders::add(NetlistReader reader) { readers_.push_back(std::move(reader)); }

const NetlistReader* NetlistReaders::find_by_name(std::string_view name) const {
  for (const auto& r : readers_)
    if (r.name == name) return &r;
  return nullptr;
}

const NetlistReader* NetlistReaders::find_by_path(std::string_view path) const {
  for (const auto& r : readers_)
    for (const auto& ext : r.extensions)
      if (path.size() >= ext.size() && path.substr(path.size() - ext.size()) == ext) return &r;
  return nullptr;
}

static std::string known_formats() {
  std::string s;
  for (const auto& r : NetlistReaders::builtin().all()) {
    if (!s.empty()) s += ", ";
    s += r.name + " (";
    for (std::size_t i = 0; i < r.extensions.size(); ++i) s += (i ? " " : "") + r.extensions[i];
    s += ")";
  }
  return s;
}

std::optional<Network> parse_netlist(std::string_view text, const std::string& file,
                                     std::string_view format, Diagnostics& diags) {
  const NetlistReader* reader = format.empty() ? NetlistReaders::builtin().find_by_path(file)
                                               : NetlistReaders::builtin().find_by_name(format);
  if (reader == nullptr) {
    diags.error(codes::kUnknownFormat, SourceLoc{file},
                format.empty() ? "no netlist reader for this file's extension"
                               : "unknown netlist format '" + std::string(format) + "'",
                {"known formats: " + known_formats()});
    return std::nullopt;
  }
  return reader->read(text, file, diags);
}

std::optional<Network> load_netlist(const std::string& path, Diagnostics& diags,
                                    std::string_view format) {
  const auto file = FileText::load(path, "netlist", diags);
  if (!file) return std::nullopt;
  return parse_netlist(file->text(), path, format, diags);
}

}  // namespace mvl
