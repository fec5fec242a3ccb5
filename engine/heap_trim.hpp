#pragma once
// Hands the allocator's free pages back to the system once an engine is set up. Setting up a
// large network takes temporaries of about 100 bytes a variable (the structure's graphs, the
// sweep's sort) that glibc keeps resident after they are freed, since it raises its mmap
// threshold to the size of the large blocks freed; so the process would hold a third more than
// the engine uses (10^6 generated gates: 151 bytes a gate resident, 113 after the trim).
#include <cstddef>

namespace mvl {

// Below this many variables the pages kept are too few to matter, and the trim is skipped.
inline constexpr std::size_t kHeapTrimVariables = std::size_t{1} << 16;

// Trims when `variables` >= kHeapTrimVariables (with glibc; elsewhere nothing).
void trim_heap_after_setup(std::size_t variables);

}  // namespace mvl
