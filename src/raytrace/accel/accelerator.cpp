#include "raytrace/accel/accelerator.h"

#include <utility>

#include "raytrace/accel/kd_tree.h"
#include "raytrace/accel/object_bounds.h"
#include "raytrace/accel/uniform_grid.h"
#include "raytrace/all_primitives.h"
#include "raytrace/bvh.h"

namespace rastray::raytrace {

namespace {

// A structure with closest() and occluded() of its own, behind Accelerator's virtual functions.
template <class Inner>
class Forwarding : public Accelerator {
 public:
  template <class... Args>
  explicit Forwarding(Args&&... args) : inner_(std::forward<Args>(args)...) {}
  std::optional<PrimitiveHit> closest(const geometry::Ray& ray, double t_min, double t_max,
                                      const geometry::RayTriangleTest& test, Counters& counters) const override {
    return inner_.closest(ray, t_min, t_max, test, counters);
  }
  bool occluded(const geometry::Ray& ray, double t_min, double t_max, const geometry::RayTriangleTest& test,
                Counters& counters) const override {
    return inner_.occluded(ray, t_min, t_max, test, counters);
  }

 protected:
  Inner inner_;
};

// The bottom rung: no structure, every primitive.
class NoAccel : public Forwarding<AllPrimitives> {
 public:
  explicit NoAccel(const Scene& scene) : Forwarding(AllPrimitives{scene}) {}
  size_t memory_bytes() const override { return 0; }
  std::string describe() const override { return "every primitive"; }
};

// The two BVH rungs.
class BvhAccel : public Forwarding<Bvh> {
 public:
  BvhAccel(const Scene& scene, int threads, BvhSplit split)
      : Forwarding(scene, threads, Bvh::Traversal::Fastest, split) {}
  size_t memory_bytes() const override {
    return inner_.nodes().size() * sizeof(BvhNode) + inner_.prims().size() * sizeof(uint32_t);
  }
  std::string describe() const override {
    return std::to_string(inner_.nodes().size()) + " nodes, depth " + std::to_string(inner_.depth());
  }
};

}  // namespace

std::unique_ptr<Accelerator> make_accelerator(const Scene& scene, AccelStructure accel, int threads) {
  switch (accel) {
    case AccelStructure::None: return std::make_unique<NoAccel>(scene);
    case AccelStructure::Sphere: return std::make_unique<ObjectBounds>(scene, ObjectBounds::Volume::Sphere);
    case AccelStructure::Box: return std::make_unique<ObjectBounds>(scene, ObjectBounds::Volume::Box);
    case AccelStructure::Grid: return std::make_unique<UniformGrid>(scene);
    case AccelStructure::KdTree: return std::make_unique<KdTree>(scene);
    case AccelStructure::BvhMedian: return std::make_unique<BvhAccel>(scene, threads, BvhSplit::Median);
    case AccelStructure::Bvh: break;
  }
  return std::make_unique<BvhAccel>(scene, threads, BvhSplit::Sah);
}

}  // namespace rastray::raytrace
