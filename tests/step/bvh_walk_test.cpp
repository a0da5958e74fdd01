// The fast raycaster's cursor shows the BVH walk node by node with its own replay of Bvh::closest_scalar (the
// teaching path; Bvh::closest takes it too on a CPU without AVX2): for every
// pixel the replay visits as many nodes, tests as many primitives and finds the same hit. If the traversal in
// bvh.cpp changes, this test says the replay must follow.
#include "raytrace/bvh.h"
#include "raytrace/cursor_bvh_walk.h"
#include "raytrace/pixel_loop.h"
#include "step_test_util.h"

namespace rastray {
namespace {

TEST(StepBvhWalk, ReplaysClosestNodeForNode) {
  for (const auto& [name, scene] : step_test::test_scenes()) {
    SCOPED_TRACE(name);
    raytrace::Bvh bvh(scene);
    raytrace::BvhWalk walk(scene, bvh);
    CameraFrame cam(scene.camera);
    geometry::RayTriangleTest test{RayTriangleMethod::Watertight, Precision::Double};
    size_t mismatches = 0, hits = 0;
    for (int y = 0; y < scene.camera.height; ++y) {
      for (int x = 0; x < scene.camera.width; ++x) {
        PrimaryRay r = primary_ray(cam, x, y);
        Counters closest_counts, walk_counts;
        // The walk replays the teaching path; closest() may take the 4-wide path, which counts its own nodes.
        auto hit = bvh.closest_scalar(r.ray, r.t_min, r.t_max, test, closest_counts);
        walk.start(r.ray, r.t_min, r.t_max, test);
        while (!walk.done()) walk.step(walk_counts);
        const auto& replayed = walk.closest();
        bool same = hit.has_value() == replayed.has_value() &&
                    (!hit || (hit->prim == replayed->prim && hit->t == replayed->t)) &&
                    std::memcmp(&closest_counts, &walk_counts, sizeof(Counters)) == 0;
        mismatches += !same;
        hits += hit.has_value();
      }
    }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_GT(hits, 0u);
  }
}

}  // namespace
}  // namespace rastray
