#pragma once
// Room for a big array under transparent huge pages, asked for before it is written.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>

namespace mvl {

// Makes room for `count` elements and asks the kernel for transparent huge pages under them,
// before they are written: on a VM every fresh 4 kB page costs a fault of about 10 us, so the
// arrays of a million gates took a third of the load in page faults, where one 2 MB page stands
// for 512 of them (and a random access into a table of tens of MB misses the TLB far less).
// Small arrays are left alone; a partly used 2 MB page at an array's end keeps at most 2 MB
// resident that the array does not fill.
template <class Array>
void reserve_huge(Array& v, std::size_t count) {
  v.reserve(count);
#ifdef MADV_HUGEPAGE
  const std::size_t bytes = v.capacity() * sizeof(typename Array::value_type);
  if (bytes < (std::size_t{4} << 20)) return;
  const auto page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  char* const start = reinterpret_cast<char*>(v.data());
  const std::size_t into = reinterpret_cast<std::uintptr_t>(start) & (page - 1);
  char* const first = start + (into == 0 ? 0 : page - into);
  char* const last = start + bytes - ((into + bytes) & (page - 1));
  if (last > first) ::madvise(first, static_cast<std::size_t>(last - first), MADV_HUGEPAGE);
#endif
}

}  // namespace mvl
