// Every builder of the raycaster's ladder on triangle soups at the ends of the float range (issue 30): whole
// soups of denormals (multiples of 2^-149), soups at 1e-38 and 1e-36 (normal floats whose differences are not
// all normal), at 1, 1e18, 1e30 and reaching FLT_MAX, each with signed zeros and repeated triangles. Before
// the fix the SAH's bin scale bins / extent overflowed to inf for a node narrower than about 5e-38, 0 * inf
// made a NaN bin index and the build wrote outside its bins (a segfault); near FLT_MAX a centroid lo + hi
// overflowed. Checked: the trees' invariants, and every rung's closest hit and shadow answer the brute-force
// loop's bit for bit, for rays aimed at vertices (the tie rule) and triangle centres.
#include <gtest/gtest.h>

#include <cfloat>
#include <cstring>
#include <random>

#include "raytrace/accel/accelerator.h"
#include "raytrace/accel/kd_tree.h"
#include "raytrace/accel/uniform_grid.h"
#include "raytrace/all_primitives.h"
#include "raytrace/bvh.h"
#include "raytrace/wide_bvh.h"

namespace rastray {
namespace {

// 96 triangles whose coordinates are scale * k / 16 (k in -16..16, so within +-scale, and -0 for k = 0 on
// odd draws), every fifth one a copy of an earlier one (equal centroids the median must still split).
Scene soup(float scale, uint32_t seed) {
  std::mt19937 rng(seed);
  Scene s;
  s.materials.push_back(Material{});
  auto coordinate = [&] {
    const int k = int(rng() % 33) - 16;
    return k == 0 && rng() % 2 ? -0.0f : scale * (float(k) / 16.0f);
  };
  for (uint32_t t = 0; t < 96; ++t) {
    const uint32_t base = uint32_t(s.positions.size());
    for (int v = 0; v < 3; ++v) {
      glm::vec3 p(coordinate(), coordinate(), coordinate());
      if (t % 5 == 4) p = s.positions[base - 3 + uint32_t(v)];  // a copy of the previous triangle
      s.positions.push_back(p);
    }
    s.triangles.push_back(Triangle{{base, base + 1, base + 2}, 0});
  }
  return s;
}

// Rays from outside the soup, normalized (so that the tiny soups take the wide AVX2 path too), aimed at a
// vertex or a triangle's centre.
std::vector<geometry::Ray> rays_into(const Scene& s, float scale, int n, uint32_t seed) {
  std::mt19937 rng(seed);
  auto unit = [&] { return double(rng()) / 4294967296.0 * 2 - 1; };
  std::vector<geometry::Ray> rays;
  for (int i = 0; i < n; ++i) {
    const Triangle& t = s.triangles[rng() % s.triangles.size()];
    glm::dvec3 target = glm::dvec3(s.positions[t.v[0]]);
    if (i % 2) target = (target + glm::dvec3(s.positions[t.v[1]]) + glm::dvec3(s.positions[t.v[2]])) / 3.0;
    const glm::dvec3 origin = double(scale) * glm::dvec3(unit(), unit(), 2.5 + unit());
    rays.push_back({origin, glm::normalize(target - origin)});
  }
  return rays;
}

bool same_hit(const std::optional<PrimitiveHit>& a, const std::optional<PrimitiveHit>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->prim == b->prim && std::memcmp(&a->t, &b->t, 8) == 0 && std::memcmp(&a->b1, &b->b1, 8) == 0 &&
                std::memcmp(&a->b2, &b->b2, 8) == 0);
}

const float kScales[] = {FLT_TRUE_MIN, 1e-38f, 1e-36f, 1e-30f, 1.0f, 1e18f, 1e30f, FLT_MAX};

class BuilderFloatSpecials : public ::testing::TestWithParam<float> {};

TEST_P(BuilderFloatSpecials, TreesAreWellFormed) {
  const Scene s = soup(GetParam(), 30);
  for (raytrace::BvhSplit split : {raytrace::BvhSplit::Sah, raytrace::BvhSplit::Median}) {
    std::vector<raytrace::BvhNode> nodes;
    std::vector<uint32_t> prims;
    const int depth = raytrace::build_bvh(s, 2, nodes, prims, split);
    EXPECT_LE(depth, raytrace::kBvhMaxDepth);
    std::vector<int> seen(s.primitive_count(), 0);
    for (const raytrace::BvhNode& n : nodes) {
      if (n.count == 0) continue;
      EXPECT_LE(n.count, 4);
      for (uint32_t i = n.first; i < n.first + n.count; ++i) {
        seen[prims[i]]++;
        const raytrace::Bounds b = raytrace::primitive_bounds(s, prims[i]);
        EXPECT_TRUE(glm::all(glm::lessThanEqual(n.bounds.lo, b.lo)) &&
                    glm::all(glm::greaterThanEqual(n.bounds.hi, b.hi)))
            << "a leaf's box misses its primitive";
      }
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), ptrdiff_t(seen.size())) << "every primitive in one leaf";
  }
  const raytrace::KdTree kd(s);
  EXPECT_LE(kd.depth(), 120);
  const raytrace::UniformGrid grid(s);
  EXPECT_TRUE(glm::all(glm::greaterThanEqual(grid.resolution(), glm::ivec3(1))) &&
              glm::all(glm::lessThanEqual(grid.resolution(), glm::ivec3(raytrace::UniformGrid::kMaxSide))));
}

TEST_P(BuilderFloatSpecials, EveryRungGivesTheBruteForceAnswer) {
  const float scale = GetParam();
  const Scene s = soup(scale, 30);
  const raytrace::AllPrimitives all{s};
  const std::vector<geometry::Ray> rays = rays_into(s, scale, 100, 31);
  for (const geometry::RayTriangleTest test :
       {geometry::RayTriangleTest{RayTriangleMethod::Watertight, Precision::Double},
        geometry::RayTriangleTest{RayTriangleMethod::Watertight, Precision::Float}}) {
    for (const auto& [accel, name] : kAccelNames) {
      const auto rung = raytrace::make_accelerator(s, accel, 2);
      Counters counters;
      int wrong = 0, hits = 0;
      for (const geometry::Ray& ray : rays) {
        const auto truth = all.closest(ray, 0, INFINITY, test, counters);
        hits += truth.has_value();
        wrong += !same_hit(truth, rung->closest(ray, 0, INFINITY, test, counters));
        wrong += all.occluded(ray, 0, INFINITY, test, counters) != rung->occluded(ray, 0, INFINITY, test, counters);
      }
      EXPECT_EQ(wrong, 0) << "--accel " << name << (test.precision == Precision::Float ? " float" : " double");
      // The float test rounds the ray and the vertices to float: at FLT_MAX the ray's origin is beyond it.
      if (test.precision == Precision::Double) EXPECT_GT(hits, 30) << "the rays are aimed at the triangles";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scales, BuilderFloatSpecials, ::testing::ValuesIn(kScales), [](const auto& info) {
  char name[32];
  std::snprintf(name, sizeof name, "%.0e", double(info.param));
  std::string s;  // 1e-30 -> 1e_minus_30, 1e+30 -> 1e30
  for (const char* c = name; *c; ++c) s += *c == '-' ? "_minus_" : *c == '+' ? "" : std::string(1, *c);
  return s;
});

}  // namespace
}  // namespace rastray

namespace rastray {
namespace {

// Two findings of fuzz_bvh_build, on scenes no loader lets through but code can build. A sphere with a NaN
// centre between a triangle and another sphere: its NaN bound made the min over the node's boxes forget the
// triangle (min(-5, NaN) is NaN, then min(NaN, 1) is 1), so the BVH's one leaf missed it. And a triangle reaching
// infinity: the grid's cells are then infinite, the float test's thick ray inf / inf = NaN cells wide, and
// converting that to int was undefined.
Scene nan_and_inf_scene() {
  Scene s;
  s.materials.push_back(Material{});
  s.positions = {{-5, 0, 0}, {-4, 0, 0}, {-5, 1, 0}};
  s.triangles = {Triangle{{0, 1, 2}, 0}};
  s.spheres.push_back(Sphere{glm::vec3(NAN, 0, 0), 1.0f, 0});  // primitives in order: triangle, NaN, sphere
  s.spheres.push_back(Sphere{glm::vec3(1.5f, 0.5f, 0), 0.5f, 0});
  return s;
}

TEST(BuilderFloatSpecialsFound, ANanBoundDropsNoOtherPrimitive) {
  const Scene s = nan_and_inf_scene();
  const raytrace::AllPrimitives all{s};
  const geometry::Ray ray{{-4.7, 0.2, 3}, {0, 0, -1}};  // straight down onto the first triangle
  Counters counters;
  const geometry::RayTriangleTest test;
  ASSERT_TRUE(all.closest(ray, 0, INFINITY, test, counters).has_value());
  for (const auto& [accel, name] : kAccelNames)
    EXPECT_TRUE(same_hit(all.closest(ray, 0, INFINITY, test, counters),
                         raytrace::make_accelerator(s, accel, 1)->closest(ray, 0, INFINITY, test, counters)))
        << "--accel " << name;
}

TEST(BuilderFloatSpecialsFound, AnInfiniteBoxGivesTheGridOneCell) {
  Scene s = nan_and_inf_scene();
  s.spheres.clear();
  s.positions.insert(s.positions.end(), {{1, 0, 0}, {2, 0, 0}, {1, 1, 0}});
  s.positions.push_back({INFINITY, INFINITY, INFINITY});  // every cell side infinite: inf / inf
  s.positions.push_back({0, 5, 0});
  s.positions.push_back({0, 5, 1});
  s.triangles.push_back(Triangle{{3, 4, 5}, 0});
  s.triangles.push_back(Triangle{{6, 7, 8}, 0});
  const raytrace::UniformGrid grid(s);
  EXPECT_EQ(grid.resolution(), glm::ivec3(1));
  const raytrace::AllPrimitives all{s};
  Counters counters;
  const geometry::RayTriangleTest test{RayTriangleMethod::Watertight, Precision::Float};
  for (const geometry::Ray& ray : {geometry::Ray{{-4.7, 0.2, 3}, {0, 0, -1}}, geometry::Ray{{1.2, 0.3, 3}, {0, 0, -1}}})
    EXPECT_TRUE(
        same_hit(all.closest(ray, 0, INFINITY, test, counters), grid.closest(ray, 0, INFINITY, test, counters)));
}

// A third finding: a soup about 1e-39 across (grid cells of 1e-40) and a ray from 2e-8 away, the watertight
// test in double. The ray's point of entry is rounded by ~1e-24, far more than a cell, so the cell the walk
// started in was any cell, and it missed the sphere brute force hits. The walk now widens such a ray by its
// rounding (then every cell).
TEST(BuilderFloatSpecialsFound, AGridFarSmallerThanTheRaysRoundingIsWalkedWhole) {
  Scene s;
  s.materials.push_back(Material{});
  const float a = -0x1.399a4p-131f, b = 0x1.45378p-132f;
  const glm::vec3 v[5][3] = {{{a, a, a}, {-0x1.a223p-132f, b, b}, {0x1.e7d38p-132f, a, a}},
                             {{a, a, -0x1.16c2p-129f}, {0x1.2p-145f, a, a}, {a, a, b}},
                             {{b, b, a}, {a, a, a}, {a, 0, 0x1.252528p-127f}},
                             {{b, b, b}, {0x1.e7d38p-131f, a, 0x1.2p-145f}, {a, b, a}},
                             {{0x1.2p-145f, b, b}, {a, a, a}, {a, b, b}}};
  for (const auto& t : v) {
    const uint32_t base = uint32_t(s.positions.size());
    s.positions.insert(s.positions.end(), {t[0], t[1], t[2]});
    s.triangles.push_back(Triangle{{base, base + 1, base + 2}, 0});
  }
  s.spheres.push_back(Sphere{glm::vec3(-0.0f), 0x1.16c2p-133f, 0});
  const geometry::Ray ray{{-0x1.636362p-26, 0x1.636362p-27, 0x1.636362p-27},
                          {0x1.a20bd700c2c3ep-1, -0x1.a20bd700c2c3ep-2, -0x1.a20bd700c2c3ep-2}};
  const raytrace::AllPrimitives all{s};
  const raytrace::UniformGrid grid(s);
  Counters counters;
  const geometry::RayTriangleTest test;
  const auto truth = all.closest(ray, 0, 1, test, counters);
  ASSERT_TRUE(truth.has_value());
  EXPECT_TRUE(same_hit(truth, grid.closest(ray, 0, 1, test, counters)));
}
}  // namespace
}  // namespace rastray
