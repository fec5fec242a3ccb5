#include "netlists/stimulus_file.hpp"

#include "netlists/file_text.hpp"

namespace mvl {

std::optional<Stimulus> load_stimulus(const std::string& path, const Network& net,
                                      Diagnostics& diags) {
  const auto file = FileText::load(path, "stimulus file", diags);
  if (!file) return std::nullopt;
  return parse_stimulus(file->text(), path, net, diags);
}

}  // namespace mvl
