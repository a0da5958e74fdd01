// closer_exact (primitive_hit.h): which of two hits at nearly the same t comes first, decided exactly;
// triangle_points, the vertices it decides on.
#include "common/geometry/ray_exact.h"
#include "common/shading/primitive_hit.h"

namespace rastray {

geometry::TrianglePoints triangle_points(const Scene& scene, uint32_t prim) {
  const Triangle& t = scene.triangles[prim];
  return {glm::dvec3(scene.positions[t.v[0]]), glm::dvec3(scene.positions[t.v[1]]), glm::dvec3(scene.positions[t.v[2]])};
}

bool closer_exact(const Scene& scene, const geometry::Ray& ray, const PrimitiveHit& h, const PrimitiveHit& best) {
  const uint32_t triangles = uint32_t(scene.triangles.size());
  if (h.prim < triangles && best.prim < triangles) {
    int order = geometry::compare_plane_hits(ray, triangle_points(scene, h.prim), triangle_points(scene, best.prim));
    if (order != 0) return order < 0;
    return h.prim < best.prim;
  }
  return h.t < best.t || (h.t == best.t && h.prim < best.prim);
}

}  // namespace rastray
