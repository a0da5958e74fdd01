// An allocator for the large buffers a frame writes once and reads back: a block of 1 MB or more starts on a
// 2 MB boundary and spans whole 2 MB pages, all of them asked onto huge pages (huge_pages.h), so its first
// touch faults 2 MB at a time from its first byte to its last (a 1024x768 depth array, 3 MB: two faults, not
// 768; the rounding up costs at most one page's worth of memory a buffer). Through plain malloc, so a heap that keeps its
// memory (the bench's and the viewer's mallopt) hands the same block back frame after frame, already faulted.
// Smaller blocks are std::allocator's. Used as std::vector<T, OnHugePages<T>>.
#pragma once
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>

#include "common/util/huge_pages.h"

namespace rastray {

template <class T>
struct OnHugePages : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = OnHugePages<U>;
  };
  OnHugePages() = default;
  template <class U>
  OnHugePages(const OnHugePages<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kMinBytes) return std::allocator<T>::allocate(n);
    const std::size_t span = round_up(bytes);  // whole huge pages
    void* raw = std::malloc(span + kHugePageBytes + kHeader);
    if (!raw) throw std::bad_alloc();
    // The first 2 MB boundary with room for the header below it; the header keeps malloc's pointer.
    const uintptr_t start = round_up(reinterpret_cast<uintptr_t>(raw) + kHeader);
    reinterpret_cast<void**>(start)[-1] = raw;
    advise_whole_huge_pages(reinterpret_cast<void*>(start), span);
    return reinterpret_cast<T*>(start);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kMinBytes) return std::allocator<T>::deallocate(p, n);
    std::free(reinterpret_cast<void**>(p)[-1]);
  }
  template <class U>
  bool operator==(const OnHugePages<U>&) const noexcept {
    return true;
  }

 private:
  static constexpr std::size_t kMinBytes = std::size_t(1) << 20;
  static constexpr std::size_t kHeader = sizeof(void*);
  static constexpr std::size_t round_up(std::size_t x) { return (x + kHugePageBytes - 1) & ~(kHugePageBytes - 1); }
};

}  // namespace rastray
