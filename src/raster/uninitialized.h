// Large buffers that a parallel loop fills: std::vector with an allocator whose resize() leaves the new
// elements uninitialized, so the buffer is written once, by all threads, instead of zeroed on one thread
// and then written again. Used as std::vector<T, Uninitialized<T>>; index it like any vector.
#pragma once
#include <memory>
#include <new>
#include <utility>

namespace rastray::raster {

template <class T>
struct Uninitialized : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = Uninitialized<U>;
  };
  Uninitialized() = default;
  template <class U>
  Uninitialized(const Uninitialized<U>&) noexcept {}
  // resize(n) constructs with no arguments: default-initialize (for double, uint32_t, glm vectors: nothing).
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace rastray::raster
