#include "common/geometry/slabs.h"

#include <algorithm>
#include <limits>

namespace rastray::geometry {

Slabs ray_slabs(const Ray& ray, const Box3& box) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Slabs s;
  s.entry = -kInf;
  s.exit = kInf;
  for (int i = 0; i < 3; ++i) {
    double o = ray.origin[i], d = ray.dir[i];
    Interval<double> t{-kInf, kInf};
    if (d == 0) {
      if (o < box.lo[i] || o > box.hi[i]) t = {kInf, -kInf};  // parallel and outside: never inside
    } else {
      double t0 = (box.lo[i] - o) / d, t1 = (box.hi[i] - o) / d;
      t = {std::min(t0, t1), std::max(t0, t1)};
    }
    s.axis[size_t(i)] = t;
    s.entry = std::max(s.entry, t.lo);
    s.exit = std::min(s.exit, t.hi);
  }
  return s;
}

}  // namespace rastray::geometry
