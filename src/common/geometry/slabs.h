// The slab test's quantities, axis by axis, for showing them: where the ray o + t d enters and leaves each
// pair of parallel planes (t = (lo - o) / d and (hi - o) / d, ordered), the largest entry and the smallest
// exit. The box is hit iff max entry <= min exit (boxes.h's ray_box adds the rounding margin and t range).
// A direction component that is zero gives the whole line (-inf, inf) when the origin is inside that slab
// and an empty slab otherwise, never the textbook's 0 * inf = NaN.
#pragma once
#include <array>

#include "common/geometry/boxes.h"
#include "common/geometry/interval.h"

namespace rastray::geometry {

struct Slabs {
  std::array<Interval<double>, 3> axis{};  // entry and exit per axis (lo > hi: the slab is missed entirely)
  double entry = 0, exit = 0;  // max of the entries, min of the exits
};
Slabs ray_slabs(const Ray& ray, const Box3& box);

}  // namespace rastray::geometry
