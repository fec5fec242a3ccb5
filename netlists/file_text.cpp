#include "netlists/file_text.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace mvl {
namespace {

// An open file descriptor, closed with its scope.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

// The rest of the file from fd; false on a read error (errno set).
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

std::optional<FileText> FileText::load(const std::string& path, std::string_view what,
                                       Diagnostics& diags) {
  auto fail = [&](const char* step) {
    const int reason = errno;  // before anything that allocates may change it
    diags.error(codes::kFile, SourceLoc{path},
                std::string(step) + " " + std::string(what) + ": " + std::strerror(reason));
    return std::nullopt;
  };
  const Fd file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) return fail("cannot open");
  FileText t;
  struct stat st {};
  if (::fstat(file.fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
    const auto size = static_cast<std::size_t>(st.st_size);
    void* map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, file.fd, 0);
    if (map != MAP_FAILED) {
      t.map_ = map;
      t.size_ = size;
      return t;
    }
  }
  if (!read_all(file.fd, t.copy_)) return fail("cannot read");
  return t;
}

FileText::FileText(FileText&& other) noexcept
    : map_(other.map_), size_(other.size_), copy_(std::move(other.copy_)) {
  other.map_ = nullptr;
}

FileText::~FileText() {
  if (map_ != nullptr) ::munmap(map_, size_);
}

}  // namespace mvl
