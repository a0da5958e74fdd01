#include "viewer/structure_view.h"

#include <algorithm>
#include <cmath>

#include "common/geometry/ray_sphere.h"
#include "common/shading/primitive_hit.h"
#include "raytrace/accel/kd_tree.h"
#include "raytrace/accel/object_bounds.h"
#include "raytrace/accel/uniform_grid.h"
#include "raytrace/box_test.h"
#include "raytrace/bvh.h"

namespace rastray::viewer {

using raytrace::Bounds;

namespace {

StructureShape box_shape(const Bounds& b, uint32_t id) {
  StructureShape s;
  s.lo = glm::dvec3(b.lo);
  s.hi = glm::dvec3(b.hi);
  s.id = id;
  return s;
}

std::string thousands(size_t n) {
  std::string s = std::to_string(n);
  for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(size_t(i), " ");
  return s;
}

// The slab test with the closest-hit window of box_test.h: is the box entered in (t_min, t_end)?
bool enters(const geometry::Ray& ray, const glm::dvec3& inv_dir, const Bounds& b, double t_min, double t_end) {
  return raytrace::ray_box(ray.origin, inv_dir, b, t_min, t_end * raytrace::BoxSlack{}.t_scale);
}

// Do the two scenes have the same primitives (a copy with another camera)? The structures depend on nothing else.
bool same_geometry(const Scene& a, const Scene& b) {
  auto same_triangle = [](const Triangle& s, const Triangle& t) {
    return s.v[0] == t.v[0] && s.v[1] == t.v[1] && s.v[2] == t.v[2];
  };
  auto same_sphere = [](const Sphere& s, const Sphere& t) { return s.center == t.center && s.radius == t.radius; };
  auto same_mesh = [](const MeshRange& s, const MeshRange& t) { return s.first == t.first && s.count == t.count; };
  return a.positions == b.positions &&
         std::equal(a.triangles.begin(), a.triangles.end(), b.triangles.begin(), b.triangles.end(), same_triangle) &&
         std::equal(a.spheres.begin(), a.spheres.end(), b.spheres.begin(), b.spheres.end(), same_sphere) &&
         a.analytic == b.analytic &&
         std::equal(a.meshes.begin(), a.meshes.end(), b.meshes.begin(), b.meshes.end(), same_mesh);
}

}  // namespace

StructureView::StructureView() = default;
StructureView::~StructureView() = default;

void StructureView::update(const std::shared_ptr<const Scene>& scene, AccelStructure accel, int threads) {
  if (scene_ && scene && accel == accel_ && (scene == scene_ || same_geometry(*scene, *scene_))) return;
  bvh_.reset();
  kd_.reset();
  grid_.reset();
  objects_.reset();
  nonempty_.clear();
  scene_ = scene;
  accel_ = accel;
  if (!scene_) return;
  switch (accel) {
    case AccelStructure::None:
      break;
    case AccelStructure::Sphere:
    case AccelStructure::Box:
      objects_ = std::make_unique<raytrace::ObjectBounds>(*scene_, accel == AccelStructure::Sphere
                                                                       ? raytrace::ObjectBounds::Volume::Sphere
                                                                       : raytrace::ObjectBounds::Volume::Box);
      break;
    case AccelStructure::Grid: {
      grid_ = std::make_unique<raytrace::UniformGrid>(*scene_);
      const glm::ivec3 n = grid_->resolution();
      for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
          for (int x = 0; x < n.x; ++x)
            if (grid_->cell_count({x, y, z})) nonempty_.push_back(uint32_t((z * n.y + y) * n.x + x));
      break;
    }
    case AccelStructure::KdTree:
      kd_ = std::make_unique<raytrace::KdTree>(*scene_);
      break;
    case AccelStructure::BvhMedian:
    case AccelStructure::Bvh:
      // The teaching path's tree: the renderer's, node for node (the wide path is a collapse of it).
      bvh_ = std::make_unique<raytrace::Bvh>(
          *scene_, threads, raytrace::Bvh::Traversal::Scalar,
          accel == AccelStructure::Bvh ? raytrace::BvhSplit::Sah : raytrace::BvhSplit::Median);
      break;
  }
}

std::string StructureView::describe() const {
  if (bvh_)
    return std::string(accel_ == AccelStructure::Bvh ? "BVH (SAH)" : "BVH (object median)") + ", " +
           thousands(bvh_->nodes().size()) + " nodes, depth " + std::to_string(bvh_->depth());
  if (kd_) return "kd-tree, " + thousands(kd_->nodes().size()) + " nodes, depth " + std::to_string(kd_->depth());
  if (grid_) {
    glm::ivec3 n = grid_->resolution();
    return "grid " + std::to_string(n.x) + " x " + std::to_string(n.y) + " x " + std::to_string(n.z) + ", " +
           thousands(nonempty_.size()) + " non-empty cells";
  }
  if (objects_)
    return thousands(objects_->objects().size()) +
           (accel_ == AccelStructure::Sphere ? " bounding spheres" : " bounding boxes") + " (one per object)";
  return "no structure: every primitive";
}

std::vector<StructureShape> StructureView::shapes(int depth) const {
  std::vector<StructureShape> out;
  auto room = [&] { return out.size() < kMaxShapes; };
  if (bvh_ && !bvh_->nodes().empty()) {
    const auto& nodes = bvh_->nodes();
    // Depth first: an inner node's first child is the next node, its second at `first`.
    std::vector<std::pair<uint32_t, int>> stack = {{0, 0}};
    while (!stack.empty() && room()) {
      auto [n, d] = stack.back();
      stack.pop_back();
      if (d == depth || nodes[n].count > 0) {
        out.push_back(box_shape(nodes[n].bounds, n));
        continue;
      }
      stack.push_back({nodes[n].first, d + 1});
      stack.push_back({n + 1, d + 1});
    }
  } else if (kd_ && !kd_->nodes().empty()) {
    const auto& nodes = kd_->nodes();
    struct Item {
      uint32_t n;
      int d;
      Bounds cell;
    };
    std::vector<Item> stack = {{0, 0, kd_->bounds()}};
    while (!stack.empty() && room()) {
      Item it = stack.back();
      stack.pop_back();
      const raytrace::KdTree::Node& node = nodes[it.n];
      if (it.d == depth || node.leaf()) {
        out.push_back(box_shape(it.cell, it.n));
        continue;
      }
      stack.push_back({node.first, it.d + 1, raytrace::KdTree::child_cell(it.cell, node, true)});
      stack.push_back({it.n + 1, it.d + 1, raytrace::KdTree::child_cell(it.cell, node, false)});
    }
  } else if (grid_) {
    const glm::ivec3 n = grid_->resolution();
    for (uint32_t i : nonempty_) {
      if (!room()) break;
      glm::ivec3 c(int(i % n.x), int(i / n.x % n.y), int(i / (n.x * n.y)));
      out.push_back(box_shape(grid_->cell_bounds(c), i));
    }
  } else if (objects_) {
    const auto& objects = objects_->objects();
    for (uint32_t i = 0; i < objects.size() && room(); ++i) {
      StructureShape s = box_shape(objects[i].box, i);
      if (accel_ == AccelStructure::Sphere) {
        s.sphere = true;
        s.centre = objects[i].center;
        s.radius = objects[i].radius;
      }
      out.push_back(s);
    }
  }
  return out;
}

RayWalk StructureView::walk(const geometry::Ray& ray, double t_min, double t_end) const {
  RayWalk w;
  const glm::dvec3 inv = 1.0 / ray.dir;
  if (bvh_ && !bvh_->nodes().empty()) {
    const auto& nodes = bvh_->nodes();
    std::vector<uint32_t> stack = {0};
    while (!stack.empty()) {
      uint32_t n = stack.back();
      stack.pop_back();
      if (!enters(ray, inv, nodes[n].bounds, t_min, t_end)) {
        ++w.missed;
        continue;
      }
      w.entered.push_back(n);
      if (nodes[n].count > 0) {
        w.primitives += nodes[n].count;
        continue;
      }
      stack.push_back(nodes[n].first);
      stack.push_back(n + 1);
    }
  } else if (kd_ && !kd_->nodes().empty()) {
    const auto& nodes = kd_->nodes();
    std::vector<std::pair<uint32_t, Bounds>> stack = {{0, kd_->bounds()}};
    while (!stack.empty()) {
      auto [n, cell] = stack.back();
      stack.pop_back();
      if (!enters(ray, inv, cell, t_min, t_end)) {
        ++w.missed;
        continue;
      }
      w.entered.push_back(n);
      if (nodes[n].leaf()) {
        w.primitives += nodes[n].count;
        continue;
      }
      stack.push_back({nodes[n].first, raytrace::KdTree::child_cell(cell, nodes[n], true)});
      stack.push_back({n + 1, raytrace::KdTree::child_cell(cell, nodes[n], false)});
    }
  } else if (grid_) {
    const glm::ivec3 n = grid_->resolution();
    for (uint32_t i : nonempty_) {
      glm::ivec3 c(int(i % n.x), int(i / n.x % n.y), int(i / (n.x * n.y)));
      if (!enters(ray, inv, grid_->cell_bounds(c), t_min, t_end)) continue;
      w.entered.push_back(i);
      w.primitives += grid_->cell_count(c);
    }
  } else if (objects_) {
    const auto& objects = objects_->objects();
    for (uint32_t i = 0; i < objects.size(); ++i) {
      const auto& o = objects[i];
      bool in = false;
      if (accel_ == AccelStructure::Sphere) {
        std::optional<glm::dvec2> roots = geometry::ray_sphere_roots_fast(ray, o.center, o.radius);
        in = roots && roots->y > t_min && roots->x < t_end * raytrace::BoxSlack{}.t_scale;
      } else {
        in = enters(ray, inv, o.box, t_min, t_end);
      }
      if (!in) {
        ++w.missed;
        continue;
      }
      w.entered.push_back(i);
      w.primitives += o.count;
    }
  }
  return w;
}

}  // namespace rastray::viewer

namespace rastray::viewer {

VisitCounts StructureView::visits(const Scene& scene, const FrameBuffer& frame, size_t max_rays) const {
  VisitCounts v;
  if (!built() || frame.width <= 0 || frame.height <= 0) return v;
  const CameraFrame cam(scene.camera);
  // Every stride-th pixel each way: about max_rays of them.
  const int stride = std::max(
      1, int(std::ceil(std::sqrt(double(frame.width) * frame.height / double(std::max<size_t>(1, max_rays))))));
  for (int y = stride / 2; y < frame.height; y += stride)
    for (int x = stride / 2; x < frame.width; x += stride) {
      PrimaryRay r = primary_ray(cam, x, y);
      const float depth = frame.depth[frame.index(x, y)];
      // The hit's t from its eye depth (t * forward = depth), a little beyond for the float rounding of the depth.
      double t_end = std::isfinite(depth) ? double(depth) / glm::dot(r.ray.dir, cam.forward) * (1 + 1e-6) : r.t_max;
      for (uint32_t id : walk(r.ray, r.t_min, t_end).entered) v.max = std::max(v.max, ++v.entered[id]);
      ++v.rays;
    }
  return v;
}

}  // namespace rastray::viewer
