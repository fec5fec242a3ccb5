#include "engine/heap_trim.hpp"

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace mvl {

void trim_heap_after_setup(std::size_t variables) {
  if (variables < kHeapTrimVariables) return;
#ifdef __GLIBC__
  malloc_trim(0);
#endif
}

}  // namespace mvl
