// The registry of netlist readers and the one entry point that loads a file.
#include "netlists/netlist_reader.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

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

namespace {

// An open file descriptor, closed with its scope.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

// A file mapped read-only, unmapped with its scope: a big netlist is parsed where the page cache
// holds it, with no copy and no fresh pages to fault in (copying 30 MB took a third of the load
// of a million gates).
struct Mapping {
  void* data;
  std::size_t size;
  ~Mapping() {
    if (data != MAP_FAILED) ::munmap(data, size);
  }
};

// The rest of the file from fd, for what cannot be mapped (a pipe, an empty file); false on a
// read error (errno set).
bool read_all(int fd, std::string& text) {
  std::size_t used = 0;
  text.resize(65536);
  for (;;) {
    const ssize_t got = ::read(fd, text.data() + used, text.size() - used);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return false;
    if (got == 0) break;
    used += static_cast<std::size_t>(got);
    if (used == text.size()) text.resize(2 * text.size());
  }
  text.resize(used);
  return true;
}

}  // namespace

std::optional<Network> load_netlist(const std::string& path, Diagnostics& diags,
                                    std::string_view format) {
  const Fd file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) {
    diags.error(codes::kFile, SourceLoc{path},
                "cannot open netlist: " + std::string(std::strerror(errno)));
    return std::nullopt;
  }
  struct stat st {};
  if (::fstat(file.fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
    const auto size = static_cast<std::size_t>(st.st_size);
    const Mapping map{::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, file.fd, 0), size};
    if (map.data != MAP_FAILED)
      return parse_netlist(std::string_view(static_cast<const char*>(map.data), size), path, format,
                           diags);
  }
  std::string text;
  if (!read_all(file.fd, text)) {
    diags.error(codes::kFile, SourceLoc{path},
                "cannot read netlist: " + std::string(std::strerror(errno)));
    return std::nullopt;
  }
  return parse_netlist(text, path, format, diags);
}

}  // namespace mvl
