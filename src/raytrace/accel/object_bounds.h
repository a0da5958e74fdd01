// The ladder's first rung above nothing: one bounding volume per object, tested before the object's
// primitives (the lecture's "cheap test first"). An object is a mesh of the scene file (Scene::meshes), the
// triangles of no mesh together, or one analytic sphere. Two volumes:
//   box     the object's axis-aligned box, by the BVH's conservative slab test (box_test.h);
//   sphere  a sphere around the box's centre through its farthest vertex, padded so that rounding in the
//           test never rejects a ray that touches the object.
#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "raytrace/accel/accelerator.h"
#include "raytrace/bvh.h"

namespace rastray::raytrace {

class ObjectBounds : public Accelerator {
 public:
  enum class Volume { Sphere, Box };
  ObjectBounds(const Scene& scene, Volume volume);

  std::optional<PrimitiveHit> closest(const geometry::Ray& ray, double t_min, double t_max,
                                      const geometry::RayTriangleTest& test, Counters& counters) const override;
  bool occluded(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test,
                Counters& counters) const override;
  size_t memory_bytes() const override { return objects_.size() * sizeof(Object); }
  std::string describe() const override;

  struct Object {
    uint32_t first = 0, count = 0;  // primitives first .. first + count - 1 (ids: triangles, then spheres)
    Bounds box;
    glm::dvec3 center{0};  // the bounding sphere
    double radius = 0;
  };
  const std::vector<Object>& objects() const { return objects_; }
  Volume volume() const { return volume_; }

 private:
  // Is the object's volume entered within (t_min, t_max)? Counts a node visit.
  bool enters(const Object& o, const geometry::Ray& ray, const glm::dvec3& inv_dir, double t_min, double t_max,
              const geometry::RayTriangleTest& test) const;

  const Scene& scene_;
  Volume volume_;
  std::vector<Object> objects_;
};

}  // namespace rastray::raytrace
