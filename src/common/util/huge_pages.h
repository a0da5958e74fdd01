// Large arrays on 2 MB pages. This project's machines fault fresh memory in 4 KB pages at a cost that shows
// in a million-triangle build (a 70 MB array is 17 000 faults) and in a single frame (a 1024x768 raster frame
// touches about 100 MB); Linux's transparent huge pages, asked for with madvise, make that a few dozen.
// A hint only: without it, or off Linux, nothing changes but the speed.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace rastray {

inline constexpr size_t kHugePageBytes = size_t(2) << 20;
// Below this a buffer is not worth the advice: it spans no whole 2 MB page, or only one.
inline constexpr size_t kHugePageMinBytes = size_t(4) << 20;

// Asks for huge pages on the whole 2 MB pages inside [p, p + bytes); it matters for the pages not touched yet.
inline void advise_huge_pages(const void* p, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes < kHugePageMinBytes) return;
  const uintptr_t huge = kHugePageBytes;
  uintptr_t begin = (reinterpret_cast<uintptr_t>(p) + huge - 1) & ~(huge - 1);  // round up to a 2 MB boundary
  uintptr_t end = (reinterpret_cast<uintptr_t>(p) + bytes) & ~(huge - 1);  // and down
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

// Asks for huge pages on [p, p + bytes), which starts on a 2 MB boundary and spans whole 2 MB pages
// (huge_page_allocator.h makes such blocks), however small.
inline void advise_whole_huge_pages(void* p, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  madvise(p, bytes, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

// Reserves `count` elements in `v`, the reservation on huge pages.
template <class T, class A>
void reserve_on_huge_pages(std::vector<T, A>& v, size_t count) {
  v.reserve(count);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

// v = count copies of value, written into memory advised onto huge pages first.
template <class T, class A>
void assign_on_huge_pages(std::vector<T, A>& v, size_t count, const T& value) {
  reserve_on_huge_pages(v, count);
  v.assign(count, value);
}

}  // namespace rastray
