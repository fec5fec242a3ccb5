#pragma once
// Loading a stimulus file (format in engine/simulate/stimulus.hpp) for a network; a file that
// cannot be read is E012.
#include <optional>
#include <string>

#include "engine/diagnostic.hpp"
#include "engine/network.hpp"
#include "engine/simulate/stimulus.hpp"

namespace mvl {

std::optional<Stimulus> load_stimulus(const std::string& path, const Network& net,
                                      Diagnostics& diags);

}  // namespace mvl
