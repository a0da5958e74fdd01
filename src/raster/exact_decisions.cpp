// The fast rasterizer's exact decisions (zbuffer.h): where its rounded edge values or depths are too close to
// call, it asks what the raycaster asks, on the same doubles and the same camera ray.
#include "common/geometry/ray_exact.h"
#include "common/shading/primitive_hit.h"
#include "raster/zbuffer.h"

namespace rastray::raster {

namespace {
// det[a - o, b - o, d] has the sign of the screen edge function (b - a) x (p - a): the screen's y runs down
// and the eye looks down -z, two flips that cancel (tests/raster/exact_decisions_test.cpp checks it).
constexpr int kScreenToRay = 1;

geometry::TrianglePoints points_of(const RasterTriangle& r) { return {r.p[0], r.p[1], r.p[2]}; }
}  // namespace

bool inside_exactly(const ScreenTriangle& t, const Coverage& c, int x, int y, const PixelPass& pass) {
  const RasterTriangle& source = pass.triangles[t.source];
  const geometry::Ray ray = camera_ray(*pass.exact_view, x, y);
  for (int i = 0; i < 3; ++i) {
    bool in;
    if (t.world_edge[i] >= 0 && std::abs(c.e[i]) <= t.edge_bound) {
      glm::dvec3 a, b;
      world_edge_points(t, source, i, a, b);
      // --no-top-left: a ray exactly on the edge counts for the triangle (for both of a shared edge), as the
      // variant says; otherwise the tie rule in ray form decides it.
      if (!pass.rules.top_left && geometry::ray_edge_orientation(ray.origin, ray.dir, a, b) == 0)
        in = true;
      else
        in = t.sign * kScreenToRay * geometry::ray_edge_side(ray, a, b) > 0;
    } else {
      in = c.e[i] > 0 || (c.e[i] == 0 && t.tie_inside[i]);
    }
    if (!in) return false;
  }
  return true;
}

bool in_front_exactly(const ScreenTriangle& t, uint32_t stored, int x, int y, const PixelPass& pass) {
  const RasterTriangle &mine = pass.triangles[t.source], &other = pass.triangles[stored];
  const geometry::Ray ray = camera_ray(*pass.exact_view, x, y);
  int order = geometry::compare_plane_hits(ray, points_of(mine), points_of(other));
  return order < 0 || (order == 0 && mine.prim < other.prim);
}

}  // namespace rastray::raster
