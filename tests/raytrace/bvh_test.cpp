// The BVH: a well-formed tree whatever the thread count, and its two traversals (the scalar teaching path
// and the 4-wide AVX2 path) giving the naive loop's answer bit for bit, also for rays aimed exactly at
// shared vertices and edges, where rounding is at its worst.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

#include "common/scene/load/scene_loader.h"
#include "common/scene/scene_builder.h"
#include "common/scene/shapes.h"
#include "raytrace/bvh.h"
#include "raytrace/wide_bvh.h"
#include "support/scenes.h"

namespace rastray {
namespace {

const geometry::RayTriangleTest kWatertight{RayTriangleMethod::Watertight, Precision::Double};

// The naive answer: every primitive in order, the closest kept (the raycaster's AllPrimitives).
std::optional<PrimitiveHit> naive_closest(const Scene& scene, const geometry::Ray& ray, double t_min, double t_max) {
  std::optional<PrimitiveHit> best;
  for (uint32_t p = 0; p < scene.primitive_count(); ++p) {
    auto h = intersect_primitive(scene, kWatertight, p, ray, t_min, t_max);
    if (h && (!best || closer(scene, kWatertight, ray, *h, *best))) best = h;
  }
  return best;
}

bool naive_occluded(const Scene& scene, const geometry::Ray& ray, double t_min, double t_max) {
  for (uint32_t p = 0; p < scene.primitive_count(); ++p)
    if (intersect_primitive(scene, kWatertight, p, ray, t_min, t_max)) return true;
  return false;
}

bool same_hit(const std::optional<PrimitiveHit>& a, const std::optional<PrimitiveHit>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->prim == b->prim && std::memcmp(&a->t, &b->t, sizeof(double)) == 0 &&
                std::memcmp(&a->b1, &b->b1, sizeof(double)) == 0 && std::memcmp(&a->b2, &b->b2, sizeof(double)) == 0);
}

// A grid of 32 x 32 cells (2048 triangles sharing every edge and vertex), tilted, and a sphere.
Scene grid_scene() {
  Scene scene;
  scene.materials.push_back(Material{});
  glm::dmat4 tilt = glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(1, 0.2, 0));
  append_mesh(scene, shapes::grid(32, 4.0), tilt, 0);
  scene.spheres.push_back(Sphere{glm::vec3(0.3f, 0.5f, 0.2f), 0.4f, 0});
  finish_scene(scene);
  frame_bare_mesh(scene, 64, 64);
  return scene;
}

// Rays from random origins at the scene's vertices and edge midpoints (and random points), as many as `n`.
std::vector<geometry::Ray> rays_at_vertices(const Scene& scene, int n, uint32_t seed) {
  std::mt19937 rng(seed);
  auto unit = [&] { return double(rng()) / 4294967296.0 * 2 - 1; };
  std::vector<geometry::Ray> rays;
  for (int i = 0; i < n; ++i) {
    const Triangle& t = scene.triangles[rng() % scene.triangles.size()];
    glm::dvec3 a(scene.positions[t.v[0]]), b(scene.positions[t.v[1]]);
    glm::dvec3 target = i % 3 == 0   ? a
                        : i % 3 == 1 ? 0.5 * (a + b)
                                     : a + 0.3 * (b - a) + glm::dvec3(unit(), unit(), unit()) * 0.01;
    glm::dvec3 origin = target + 5.0 * glm::dvec3(unit(), unit(), unit());
    rays.push_back({origin, target - origin});
  }
  return rays;
}

TEST(Bvh, TreeIsWellFormedAndTheSameForAnyThreadCount) {
  Scene scene = grid_scene();
  raytrace::Bvh one(scene, 1), two(scene, 2), four(scene, 4);
  ASSERT_EQ(one.nodes().size(), two.nodes().size());
  ASSERT_EQ(one.nodes().size(), four.nodes().size());
  EXPECT_EQ(0, std::memcmp(one.nodes().data(), two.nodes().data(), one.nodes().size() * sizeof(raytrace::BvhNode)));
  EXPECT_EQ(0, std::memcmp(one.nodes().data(), four.nodes().data(), one.nodes().size() * sizeof(raytrace::BvhNode)));
  EXPECT_EQ(one.prims(), two.prims());
  // Every primitive in exactly one leaf of at most 4, inside its leaf's box.
  std::vector<int> seen(scene.primitive_count(), 0);
  for (const raytrace::BvhNode& n : one.nodes()) {
    if (n.count == 0) continue;
    EXPECT_LE(n.count, 4);
    for (uint32_t i = n.first; i < n.first + n.count; ++i) seen[one.prims()[i]]++;
  }
  for (int s : seen) EXPECT_EQ(s, 1);
  EXPECT_LE(one.depth(), raytrace::kBvhMaxDepth);
}

// The wide tree collapsed on one thread and on two (the root's subtrees in parallel, appended in order):
// the same nodes and leaves, field by field. 180 k triangles: well above the parallel collapse's threshold.
TEST(Bvh, WideTreeIsTheSameForAnyThreadCount) {
  Scene scene;
  scene.materials.push_back(Material{});
  append_mesh(scene, shapes::grid(300, 4.0), glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(1, 0.2, 0)), 0);
  finish_scene(scene);
  raytrace::Bvh binary(scene, 2, raytrace::Bvh::Traversal::Scalar);
  ASSERT_GT(binary.nodes().size(), 65536u);
  raytrace::WideBvh one(scene, binary.nodes(), binary.prims(), 1), two(scene, binary.nodes(), binary.prims(), 2);
  ASSERT_EQ(one.nodes().size(), two.nodes().size());
  ASSERT_EQ(one.leaves().size(), two.leaves().size());
  size_t different = 0;
  for (size_t i = 0; i < one.nodes().size(); ++i) {
    const auto &a = one.nodes()[i], &b = two.nodes()[i];
    different +=
        std::memcmp(a.bounds, b.bounds, sizeof a.bounds) != 0 || std::memcmp(a.child, b.child, sizeof a.child) != 0;
  }
  for (size_t i = 0; i < one.leaves().size(); ++i) {
    const auto &a = one.leaves()[i], &b = two.leaves()[i];
    different += std::memcmp(a.p, b.p, sizeof a.p) != 0 || std::memcmp(a.prim, b.prim, sizeof a.prim) != 0 ||
                 a.count != b.count || a.scalar_lanes != b.scalar_lanes;
  }
  EXPECT_EQ(different, 0u);
  // Every primitive in exactly one wide leaf.
  std::vector<int> seen(scene.primitive_count(), 0);
  for (const auto& leaf : two.leaves())
    for (int lane = 0; lane < leaf.count; ++lane) seen[leaf.prim[lane]]++;
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), ptrdiff_t(seen.size()));
}

TEST(Bvh, BothPathsGiveTheNaiveAnswerBitForBit) {
  Scene scene = grid_scene();
  raytrace::Bvh fast(scene, 2), scalar(scene, 2, raytrace::Bvh::Traversal::Scalar);
  if (!raytrace::WideBvh::supported()) GTEST_SKIP() << "no AVX2 on this CPU: only the scalar path exists";
  ASSERT_TRUE(fast.uses_wide_path(kWatertight));
  ASSERT_FALSE(scalar.uses_wide_path(kWatertight));
  Counters counters;
  size_t hits = 0, occluded = 0, mismatches = 0;
  for (const geometry::Ray& ray : rays_at_vertices(scene, 20000, 7)) {
    // t = 1 is the target itself: closest hits at it, shadow rays stop just before it (as shadow rays do).
    auto expected = naive_closest(scene, ray, 1e-3, 2.0);
    auto a = fast.closest(ray, 1e-3, 2.0, kWatertight, counters);
    auto b = scalar.closest(ray, 1e-3, 2.0, kWatertight, counters);
    mismatches += !same_hit(expected, a) || !same_hit(expected, b);
    hits += expected.has_value();
    bool blocked = naive_occluded(scene, ray, 1e-3, 1.0 - 1e-9);
    mismatches += blocked != fast.occluded(ray, 1e-3, 1.0 - 1e-9, kWatertight, counters);
    mismatches += blocked != scalar.occluded(ray, 1e-3, 1.0 - 1e-9, kWatertight, counters);
    occluded += blocked;
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_GT(hits, 10000u);  // aimed at the mesh: most rays hit it
  EXPECT_GT(occluded, 1000u);  // something (the sphere, a fold of the grid) before the target
}

TEST(Bvh, AxisParallelRaysAndRaysOnBoxFaces) {
  // Directions with zero components and origins exactly on node bounds: the NaN cases of the slab tests.
  Scene scene = grid_scene();
  raytrace::Bvh fast(scene, 1);
  Counters counters;
  size_t mismatches = 0;
  for (const glm::vec3& p : scene.positions) {
    for (glm::dvec3 d : {glm::dvec3(0, 0, -1), glm::dvec3(0, -1, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 1)}) {
      geometry::Ray ray{glm::dvec3(p) - 3.0 * d, d};
      mismatches += !same_hit(naive_closest(scene, ray, 0, 10), fast.closest(ray, 0, 10, kWatertight, counters));
    }
  }
  EXPECT_EQ(mismatches, 0u);
}

TEST(Bvh, FarFromTheOriginShortRays) {
  // Float box tests against double rays: a mesh 2e4 from the world origin (float spacing there ~2e-3) and
  // short rays (length ~0.05) toward its vertices and edges, as shadow rays from a surface are.
  const glm::dvec3 c(1e4, -2e4, 3e3);
  Scene scene;
  scene.materials.push_back(Material{});
  append_mesh(scene, shapes::uv_sphere(glm::dvec3(0), 1.0, 48), glm::translate(glm::dmat4(1.0), c), 0);
  finish_scene(scene);
  raytrace::Bvh fast(scene, 1);
  Counters counters;
  size_t mismatches = 0, hits = 0;
  for (const geometry::Ray& ray : rays_at_vertices(scene, 5000, 11)) {
    glm::dvec3 target = ray.origin + ray.dir;
    geometry::Ray short_ray{target - 0.01 * ray.dir, 0.01 * ray.dir};
    auto expected = naive_closest(scene, short_ray, 0, 2);
    mismatches += !same_hit(expected, fast.closest(short_ray, 0, 2, kWatertight, counters));
    mismatches += naive_occluded(scene, short_ray, 0, 2) != fast.occluded(short_ray, 0, 2, kWatertight, counters);
    hits += expected.has_value();
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_GT(hits, 3000u);
}

}  // namespace
}  // namespace rastray
