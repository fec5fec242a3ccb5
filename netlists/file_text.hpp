#pragma once
// A text file's contents for a reader. A regular file is mapped read-only rather than copied: it
// is parsed where the page cache holds it, with no copy and no fresh pages to fault in (copying
// 30 MB took a third of the load of a million gates). It must not shrink while it is in use.
// Anything else (a pipe, an empty file) is read.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "engine/diagnostic.hpp"

namespace mvl {

class FileText {
 public:
  // The file's text, or nullopt with E012 in diags: "cannot open <what>: <reason>" or "cannot
  // read <what>: <reason>", at the path.
  static std::optional<FileText> load(const std::string& path, std::string_view what,
                                      Diagnostics& diags);
  FileText(FileText&& other) noexcept;
  FileText(const FileText&) = delete;
  FileText& operator=(const FileText&) = delete;
  FileText& operator=(FileText&&) = delete;
  ~FileText();

  std::string_view text() const {
    return map_ != nullptr ? std::string_view(static_cast<const char*>(map_), size_) : copy_;
  }

 private:
  FileText() = default;
  void* map_ = nullptr;  // the mapping of size_ bytes, or nullptr when the text was read
  std::size_t size_ = 0;
  std::string copy_;
};

}  // namespace mvl
