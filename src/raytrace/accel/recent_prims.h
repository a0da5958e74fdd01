// A ray's memory of the primitives it has tested, for structures that list a primitive in several places
// (grid cells, kd-tree leaves): a direct-mapped cache of the last ids, so a repeat is usually skipped. It can
// only forget (a repeat then is tested again, with the same answer), never skip a primitive not yet tested.
#pragma once
#include <algorithm>
#include <cstdint>

#include "common/image/framebuffer.h"

namespace rastray::raytrace {

struct RecentPrims {
  static constexpr uint32_t kSlots = 64;
  uint32_t slot[kSlots];
  RecentPrims() { std::fill(slot, slot + kSlots, kNoPrim); }
  // True when p was tested already; otherwise remembers p.
  bool seen(uint32_t p) {
    uint32_t& s = slot[p % kSlots];
    if (s == p) return true;
    s = p;
    return false;
  }
};

}  // namespace rastray::raytrace
