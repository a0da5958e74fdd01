#include "raytrace/accel/object_bounds.h"

#include <algorithm>
#include <cmath>

#include "raytrace/all_primitives.h"
#include "raytrace/box_test.h"

namespace rastray::raytrace {

namespace {

// The sphere's radius grows by this much, relatively, and by this much of the magnitudes involved: far more
// than the rounding of the distances below (a few ulps), so the sphere test can only err on the side of
// testing the object.
constexpr double kSpherePad = 1e-9;

ObjectBounds::Object object_over(const Scene& scene, uint32_t first, uint32_t count) {
  ObjectBounds::Object o{first, count, {}, {}, 0};
  for (uint32_t p = first; p < first + count; ++p) o.box.grow(primitive_bounds(scene, p));
  o.center = 0.5 * (glm::dvec3(o.box.lo) + glm::dvec3(o.box.hi));
  if (count == 1 && scene.sphere_of(first)) o.center = glm::dvec3(scene.sphere_of(first)->center);
  // The farthest vertex (or sphere surface) from the centre: every point of the object is within it.
  double r = 0;
  for (uint32_t p = first; p < first + count; ++p) {
    if (p < scene.triangles.size()) {
      for (uint32_t v : scene.triangles[p].v) r = std::max(r, glm::length(glm::dvec3(scene.positions[v]) - o.center));
    } else if (const Sphere* s = scene.sphere_of(p)) {
      // Room for the rounding of the analytic root, as the BVH's sphere boxes have (primitive_bounds).
      r = std::max(r, glm::length(glm::dvec3(s->center) - o.center) + double(s->radius) * (1 + 1e-5));
    } else {  // a torus, cylinder or capsule: the farthest corner of its padded box
      Bounds b = primitive_bounds(scene, p);
      for (int c = 0; c < 8; ++c) {
        glm::dvec3 corner(c & 1 ? b.hi.x : b.lo.x, c & 2 ? b.hi.y : b.lo.y, c & 4 ? b.hi.z : b.lo.z);
        r = std::max(r, glm::length(corner - o.center));
      }
    }
  }
  o.radius = r * (1 + kSpherePad);
  return o;
}

}  // namespace

ObjectBounds::ObjectBounds(const Scene& scene, Volume volume) : scene_(scene), volume_(volume) {
  // The meshes in order; triangles that belong to none (scenes built in code, a bare OBJ) form one object.
  std::vector<bool> in_mesh(scene.triangles.size(), false);
  for (const MeshRange& m : scene.meshes) {
    objects_.push_back(object_over(scene, m.first, m.count));
    std::fill(in_mesh.begin() + m.first, in_mesh.begin() + m.first + m.count, true);
  }
  // Runs of triangles outside every mesh, each run one object.
  for (uint32_t t = 0; t < scene.triangles.size();) {
    if (in_mesh[t]) {
      ++t;
      continue;
    }
    uint32_t end = t;
    while (end < scene.triangles.size() && !in_mesh[end]) ++end;
    objects_.push_back(object_over(scene, t, end - t));
    t = end;
  }
  for (size_t s = 0; s < scene.spheres.size(); ++s) objects_.push_back(object_over(scene, scene.sphere_prim(s), 1));
  for (size_t a = 0; a < scene.analytic.size(); ++a)
    objects_.push_back(object_over(scene, scene.analytic_prim(a), 1));
}

std::string ObjectBounds::describe() const {
  return std::to_string(objects_.size()) + (volume_ == Volume::Box ? " object boxes" : " object spheres");
}

bool ObjectBounds::enters(const Object& o, const geometry::Ray& ray, const glm::dvec3& inv_dir, double t_min,
                          double t_max, const geometry::RayTriangleTest& test) const {
  const BoxSlack slack = box_slack(test);
  const double growth = box_growth(slack, ray.origin, o.box);
  t_max *= slack.t_scale;
  if (volume_ == Volume::Box) return ray_box(ray.origin, inv_dir, o.box, t_min, t_max, growth);
  // Sphere: the ray's closest approach to the centre, |oc - t_c d| with t_c = (oc . d) / (d . d) (the
  // stable form: no difference of large squares), against the radius; then the entry and exit distances.
  const glm::dvec3 oc = o.center - ray.origin;
  const double dd = glm::dot(ray.dir, ray.dir);
  const double tc = glm::dot(oc, ray.dir) / dd;
  const glm::dvec3 closest = oc - tc * ray.dir;
  // The rounding of oc - t_c d is a few ulps of |oc|: padded by far more.
  const double r = o.radius + growth + kSpherePad * glm::length(oc);
  const double miss2 = r * r - glm::dot(closest, closest);
  if (!(miss2 >= 0)) return false;
  const double half = std::sqrt(miss2 / dd) * (1 + kSpherePad) + kSpherePad * std::abs(tc);
  return tc + half >= t_min && tc - half <= t_max;
}

std::optional<PrimitiveHit> ObjectBounds::closest(const geometry::Ray& ray, double t_min, double t_max,
                                                  const geometry::RayTriangleTest& test, Counters& counters) const {
  const glm::dvec3 inv_dir = 1.0 / ray.dir;
  const AllPrimitives all{scene_};
  std::optional<PrimitiveHit> best;
  for (const Object& o : objects_) {
    ++counters.bvh_nodes_visited;
    // Skip the object when its volume is not entered before the closest hit so far.
    if (!enters(o, ray, inv_dir, t_min, best ? best->t : t_max, test)) continue;
    for (uint32_t p = o.first; p < o.first + o.count; ++p) all.test_one(p, ray, t_min, t_max, test, best, counters);
  }
  return best;
}

bool ObjectBounds::occluded(const geometry::Ray& ray, double t_min, double t_max,
                            const geometry::RayTriangleTest& test, Counters& counters) const {
  const glm::dvec3 inv_dir = 1.0 / ray.dir;
  for (const Object& o : objects_) {
    ++counters.bvh_nodes_visited;
    if (!enters(o, ray, inv_dir, t_min, t_max, test)) continue;
    for (uint32_t p = o.first; p < o.first + o.count; ++p) {
      ++counters.intersection_tests;
      if (occludes(scene_, test, p, ray, t_min, t_max)) return true;
    }
  }
  return false;
}

}  // namespace rastray::raytrace
