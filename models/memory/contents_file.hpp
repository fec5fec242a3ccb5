#pragma once
// Memory contents from a file, as $readmemh reads them: one value per line (value names of the
// word domain, or whatever the domain parses: hex 0x.., binary, decimal), '#' or '//' comments
// and blank lines skipped, line k holding the word at address k. The format of rom[FILE]
// (models/logic/rom.cpp), so one file fills either.
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/block.hpp"
#include "engine/diagnostic.hpp"
#include "engine/domain.hpp"

namespace mvl::memory {

// Reads spec.params[0] (relative to the netlist's folder) into `depth` words of spec.out_domain;
// words past the end of the file are `fill`. E012 when the file cannot be opened, E010 for a
// value outside the domain, E008 for more lines than words (each at its file:line).
std::optional<std::vector<Value>> read_contents(const BlockSpec& spec, std::uint64_t depth,
                                                Value fill, const char* what, Diagnostics& diags);

}  // namespace mvl::memory
