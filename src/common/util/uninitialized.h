// Large buffers that a parallel loop fills: std::vector with an allocator whose resize() leaves the new
// elements uninitialized, so the buffer is written once, by all threads, instead of zeroed on one thread
// and then written again; a large one starts on whole huge pages (common/util/huge_page_allocator.h), so
// that first write faults 2 MB at a time. Used as std::vector<T, Uninitialized<T>>.
#pragma once
#include <memory>
#include <new>
#include <utility>

#include "common/util/huge_page_allocator.h"

namespace rastray {

template <class T>
struct Uninitialized : OnHugePages<T> {
  template <class U>
  struct rebind {
    using other = Uninitialized<U>;
  };
  Uninitialized() = default;
  template <class U>
  Uninitialized(const Uninitialized<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace rastray
