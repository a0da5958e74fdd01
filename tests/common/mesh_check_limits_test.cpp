// rastray check's engine at its limits: copies of one triangle are one group, pairs are counted exactly
// while only the first kMaxExamplePairs are kept, and the sweep stops at its budget and says so.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/scene/mesh_check.h"
#include "common/scene/scene_builder.h"

namespace rastray {
namespace {

Scene with_mesh(const MeshData& mesh) {
  Scene s;
  s.materials.push_back(Material{});
  append_mesh(s, mesh, glm::dmat4(1), 0);
  return s;
}

// n triangles in n vertical planes through the z axis (angles pi i / n), each holding the axis from
// z = -1 to above z = 1: every two cross along it, and exactly so in floats (each triangle's vertices are
// (l cos, l sin, z) for one rounded (cos, sin), so its plane holds the axis whatever the rounding).
MeshData through_one_axis(int n) {
  MeshData m;
  for (int i = 0; i < n; ++i) {
    double angle = 3.14159265358979 * i / n;
    glm::dvec2 d(float(std::cos(angle)), float(std::sin(angle)));
    uint32_t first = uint32_t(m.positions.size());
    m.positions.insert(m.positions.end(), {glm::dvec3(-d, -1), glm::dvec3(d, -1), glm::dvec3(0.5 * d, 2)});
    m.triangles.push_back({first, first + 1, first + 2});
  }
  return m;
}

TEST(MeshCheckLimits, CopiesInAnyVertexOrderAreOneGroup) {
  MeshData m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {5, 5, 5}, {6, 5, 5}, {5, 6, 5}};
  m.triangles = {{0, 1, 2}, {2, 1, 3}, {4, 5, 6}, {1, 2, 0}};  // 3 is 0's position again: welded
  MeshCheck c = check_mesh(with_mesh(m));
  EXPECT_EQ(c.duplicate_groups, 1u);
  EXPECT_EQ(c.duplicate_triangles, 3u);
  ASSERT_EQ(c.duplicate_examples.size(), 1u);
  EXPECT_EQ(c.duplicate_examples[0].size, 3u);
  EXPECT_EQ(c.duplicate_examples[0].examples, (std::vector<uint32_t>{0, 1, 3}));
  EXPECT_EQ(c.self_intersection_count, 0u);
  EXPECT_EQ(c.involved, (std::vector<bool>{true, true, false, true}));
}

TEST(MeshCheckLimits, PairsAreCountedExactlyAndTheFirstOnesKept) {
  const int n = 100;  // 4 950 crossing pairs, more than kMaxExamplePairs
  MeshCheck c = check_mesh(with_mesh(through_one_axis(n)));
  EXPECT_EQ(c.self_intersection_count, size_t(n * (n - 1) / 2));
  EXPECT_FALSE(c.stopped_at_budget);
  // The kept examples are the smallest pairs in (first, second) order: (0, 1) .. (0, 99), (1, 2) ...
  std::vector<std::array<uint32_t, 2>> expected;
  for (uint32_t i = 0; i < n && expected.size() < kMaxExamplePairs; ++i)
    for (uint32_t j = i + 1; j < n && expected.size() < kMaxExamplePairs; ++j) expected.push_back({i, j});
  EXPECT_EQ(c.self_intersections, expected);
  EXPECT_EQ(std::count(c.involved.begin(), c.involved.end(), true), n);
}

TEST(MeshCheckLimits, TheSweepStopsAtItsBudgetAndSaysSo) {
  MeshCheck c = check_mesh(with_mesh(through_one_axis(100)), 1000);
  EXPECT_TRUE(c.stopped_at_budget);
  EXPECT_EQ(c.pairs_examined, 1000u);
  EXPECT_LE(c.self_intersection_count, 1000u);
  EXPECT_GT(c.self_intersection_count, 0u);
  MeshCheck whole = check_mesh(with_mesh(through_one_axis(100)), 4950);  // exactly the pairs there are
  EXPECT_FALSE(whole.stopped_at_budget);
  EXPECT_EQ(whole.self_intersection_count, 4950u);
}

}  // namespace
}  // namespace rastray
