#include "common/geometry/tri_tri_line.h"

#include <algorithm>

namespace rastray::geometry {

namespace {
std::array<double, 3> distances(const std::array<glm::dvec3, 3>& t, const Plane& p) {
  return {glm::dot(p.n, t[0]) - p.d, glm::dot(p.n, t[1]) - p.d, glm::dot(p.n, t[2]) - p.d};
}

bool straddles(const std::array<double, 3>& d) {
  return std::min({d[0], d[1], d[2]}) <= 0 && std::max({d[0], d[1], d[2]}) >= 0;
}

// Where the edges that cross the plane (distances of opposite sign, or zero) meet it, projected on the line.
Interval<double> interval_on_line(const std::array<glm::dvec3, 3>& t, const std::array<double, 3>& d,
                                  const PlanePlaneLine& line) {
  double lo = 1e300, hi = -1e300;
  auto add = [&](const glm::dvec3& p) {
    double s = glm::dot(p - line.point, line.dir) / glm::dot(line.dir, line.dir);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  };
  for (int i = 0; i < 3; ++i) {
    int j = (i + 1) % 3;
    if (d[i] == 0) add(t[i]);
    if ((d[i] < 0 && d[j] > 0) || (d[i] > 0 && d[j] < 0))
      add(t[i] + (t[j] - t[i]) * (d[i] / (d[i] - d[j])));  // the edge's point at distance zero
  }
  return {lo, hi};
}
}  // namespace

TriTriLine tri_tri_line(const std::array<glm::dvec3, 3>& a, const std::array<glm::dvec3, 3>& b) {
  TriTriLine r;
  Plane pa = plane_from_points(a[0], a[1], a[2]), pb = plane_from_points(b[0], b[1], b[2]);
  r.dist_a = distances(a, pb);
  r.dist_b = distances(b, pa);
  r.line = plane_plane(pa, pb);
  if (r.line && straddles(r.dist_a) && straddles(r.dist_b)) {
    r.on_a = interval_on_line(a, r.dist_a, *r.line);
    r.on_b = interval_on_line(b, r.dist_b, *r.line);
  }
  return r;
}

}  // namespace rastray::geometry
