// Large arrays on 2 MB pages. This project's machines fault fresh memory in 4 KB pages at a cost that shows
// in a million-triangle build (a 70 MB array is 17 000 faults); Linux's transparent huge pages, asked for with
// madvise, make that 35. A hint only: without it, or off Linux, nothing changes but the speed.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace rastray::raytrace {

// Reserves `count` elements in `v` and asks for huge pages on the whole 2 MB pages inside the reservation,
// before anything touches them.
template <class T>
void reserve_on_huge_pages(std::vector<T>& v, size_t count) {
  v.reserve(count);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr uintptr_t kHuge = uintptr_t(2) << 20;
  uintptr_t begin = (reinterpret_cast<uintptr_t>(v.data()) + kHuge - 1) & ~(kHuge - 1);
  uintptr_t end = (reinterpret_cast<uintptr_t>(v.data() + v.capacity())) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

}  // namespace rastray::raytrace
