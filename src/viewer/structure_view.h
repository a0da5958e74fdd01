// The raycaster's acceleration structure as the overlay shows it: the same rung the raytrace panel was
// rendered with, built here once more over the same geometry (every build is deterministic, so its nodes
// and cells are the renderer's), its shapes at a chosen tree depth, and which of them the probed pixel's
// primary ray enters before its hit, by the structures' own conservative slab test (raytrace/box_test.h).
//
// The walk is the set of boxes a closest-hit traversal cannot skip once it knows the hit: the lower bound of
// the real traversal, which may open a few more before it has found the hit (the BVH's binary one: its fast
// path counts 8-wide nodes). The renderer's exact counts at the pixel are its cost map's (the probe shows both).
#pragma once
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/geometry/ray.h"
#include "common/image/framebuffer.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"

namespace rastray::raytrace {
class Bvh;
class KdTree;
class UniformGrid;
class ObjectBounds;
}  // namespace rastray::raytrace

namespace rastray::viewer {

// The fast rasterizer's tile side (raster/zbuffer.h's kTileSize, which tests/viewer holds this to), for its overlay.
inline constexpr int kRasterTileSize = 32;

struct StructureShape {
  glm::dvec3 lo{0}, hi{0};  // a box: a BVH node, a kd-tree cell, a grid cell, an object's box
  bool sphere = false;  // or an object's bounding sphere
  glm::dvec3 centre{0};
  double radius = 0;
  uint32_t id = 0;  // node, cell or object index: what RayWalk::entered lists
};

// The probed ray against the structure, up to its hit.
struct RayWalk {
  std::vector<uint32_t> entered;  // ids of the nodes, non-empty cells or objects it enters, in visit order
  uint64_t missed = 0;  // boxes (or spheres) tested and not entered: children of entered nodes, objects
  // Primitives listed in the leaves, cells or objects it enters (a grid's or kd-tree's primitive once per
  // cell that lists it; their queries test it once).
  uint64_t primitives = 0;
};

// How often each shape is entered by the frame's primary rays (a sample of them, on a regular pixel grid),
// each ray up to the frame's depth there: the "overall" colour of the overlay.
struct VisitCounts {
  std::unordered_map<uint32_t, uint32_t> entered;  // shape id -> rays that enter it
  uint32_t max = 0;  // the largest count
  size_t rays = 0;  // rays sampled
};

class StructureView {
 public:
  static constexpr size_t kMaxShapes = 4000;  // drawn at most (a grid's non-empty cells can be far more)

  StructureView();
  ~StructureView();
  // (Re)builds when the geometry or the rung changes (a camera move makes a new scene with the same
  // geometry: the structure stays). The scene it was built over is kept alive while the structure refers to it.
  void update(const std::shared_ptr<const Scene>& scene, AccelStructure accel, int threads);
  bool built() const { return scene_ != nullptr; }
  AccelStructure accel() const { return accel_; }
  // "BVH, 1 203 nodes, depth 17", "grid 48 x 31 x 40, 5 210 non-empty cells".
  std::string describe() const;
  // The shapes at tree depth `depth` (and the leaves above it), the grid's non-empty cells, the objects;
  // at most kMaxShapes of them.
  std::vector<StructureShape> shapes(int depth) const;
  // The ray in (t_min, t_end): t_end is its hit's t (or the far plane's) when known.
  RayWalk walk(const geometry::Ray& ray, double t_min, double t_end) const;
  // Walks about `max_rays` of `frame`'s primary rays (scene: the camera it was rendered with).
  VisitCounts visits(const Scene& scene, const FrameBuffer& frame, size_t max_rays) const;

 private:
  std::shared_ptr<const Scene> scene_;
  AccelStructure accel_ = AccelStructure::Bvh;
  std::unique_ptr<raytrace::Bvh> bvh_;
  std::unique_ptr<raytrace::KdTree> kd_;
  std::unique_ptr<raytrace::UniformGrid> grid_;
  std::unique_ptr<raytrace::ObjectBounds> objects_;
  std::vector<uint32_t> nonempty_;  // the grid's non-empty cells, as x + n.x (y + n.y z)
};

}  // namespace rastray::viewer
