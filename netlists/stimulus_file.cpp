#include "netlists/stimulus_file.hpp"

#include "netlists/file_text.hpp"

namespace mvl {

std::optional<Stimulus> load_stimulus(const std::string& path, const Network& net,
                                      Diagnostics& diags) {
  std::string error;
  const auto file = FileText::load(path, "stimulus file", error);
  if (!file) {
    diags.error(codes::kFile, SourceLoc{path}, error);
    return std::nullopt;
  }
  return parse_stimulus(file->text(), path, net, diags);
}

}  // namespace mvl
