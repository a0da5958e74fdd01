// The raycaster's acceleration ladder: what stands between a ray and the scene's primitives, from nothing at
// all to the binned-SAH BVH. Every rung answers the same two questions as the naive loop -- the closest hit
// (ties by closer(), so the order primitives are tested in never matters) and "any hit" for shadow rays --
// and gives raytrace-naive's image, depth and ids bit for bit: a rung may skip a primitive only when a
// conservative test (slab, bounding sphere, cell walk) proves the ray cannot hit it before the closest hit.
//
//   none        every primitive (the naive inner loop inside the fast pixel loop)
//   sphere/box  one bounding sphere or box per object (a mesh of the scene file, a sphere) tested first:
//               "commonest case: no intersection, so use a cheap test first"
//   grid        a uniform grid walked cell by cell along the ray (3D-DDA, uniform_grid.h)
//   kdtree      an SAH kd-tree, near cell first, an explicit stack (kd_tree.h)
//   bvh-median  a BVH split at the object median (bvh.h, BvhSplit::Median)
//   bvh         the binned-SAH BVH (bvh.h), the default
//
// Counters: a primitive test is an intersection_test; a box, sphere, cell or node visited is a
// bvh_nodes_visited.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "common/image/framebuffer.h"
#include "common/scene/scene.h"
#include "common/shading/primitive_hit.h"
#include "common/shading/render_options.h"

namespace rastray::raytrace {

class Accelerator {
 public:
  virtual ~Accelerator() = default;
  // The closest primitive hit in (t_min, t_max), as AllPrimitives::closest finds it.
  virtual std::optional<PrimitiveHit> closest(const geometry::Ray& ray, double t_min, double t_max,
                                              const geometry::RayTriangleTest& test, Counters& counters) const = 0;
  // Any primitive hit in (t_min, t_max): the shadow-ray query.
  virtual bool occluded(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test,
                        Counters& counters) const = 0;
  // Bytes the structure holds (nodes, cells, lists), for the sweep's memory column.
  virtual size_t memory_bytes() const = 0;
  // One line: its shape ("1 203 nodes, depth 17", "48 x 31 x 40 cells"), for the bench and the probe.
  virtual std::string describe() const = 0;
};

// Builds the rung `accel` over `scene` (which must outlive it) with up to `threads` threads.
std::unique_ptr<Accelerator> make_accelerator(const Scene& scene, AccelStructure accel, int threads);

}  // namespace rastray::raytrace
