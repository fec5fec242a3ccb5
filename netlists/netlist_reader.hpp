#pragma once
// Netlist readers register themselves (one static NetlistRegistrar per reader, Yosys-style), and
// load_netlist picks one by the file's extension or by name.
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/diagnostic.hpp"
#include "engine/network.hpp"

namespace mvl {

struct NetlistReader {
  std::string name;                     // "native", "bench", ...
  std::vector<std::string> extensions;  // with the dot: ".mvl"
  // Parses text (the contents of `file`, used in locations) and builds the network.
  std::function<std::optional<Network>(std::string_view text, const std::string& file,
                                       Diagnostics& diags)>
      read;
};

class NetlistReaders {
 public:
  static NetlistReaders& builtin();
  void add(NetlistReader reader);
  const NetlistReader* find_by_name(std::string_view name) const;
  const NetlistReader* find_by_path(std::string_view path) const;
  const std::vector<NetlistReader>& all() const { return readers_; }

 private:
  std::vector<NetlistReader> readers_;
};

struct NetlistRegistrar {
  explicit NetlistRegistrar(NetlistReader reader) {
    NetlistReaders::builtin().add(std::move(reader));
  }
};

// Reads the file and builds its network with the reader for `format` ("" = by extension).
// A missing or unreadable file is E012, an unknown extension or format E024. A regular file is
// mapped into memory rather than copied (it must not shrink while it loads); others are read.
std::optional<Network> load_netlist(const std::string& path, Diagnostics& diags,
                                    std::string_view format = "");

// The same from text in memory, for tests and the REPL.
std::optional<Network> parse_netlist(std::string_view text, const std::string& file,
                                     std::string_view format, Diagnostics& diags);

}  // namespace mvl
