// The packet traversal (Bvh::closest_packet, wide_bvh_packets.cpp): for every ray of every packet the same
// hit as Bvh::closest gives that ray alone (primitive id, t, barycentrics, bit for bit), on whole frames of
// camera rays (eight pixels of a row a packet), on rays aimed at shared vertices and edges, and on packets
// where some rays miss, some are outside what the float slab test can bound, and some slots are unused.
#include <gtest/gtest.h>

#include <cmath>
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

bool same_hit(const std::optional<PrimitiveHit>& a, const std::optional<PrimitiveHit>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->prim == b->prim && std::memcmp(&a->t, &b->t, sizeof(double)) == 0 &&
                std::memcmp(&a->b1, &b->b1, sizeof(double)) == 0 && std::memcmp(&a->b2, &b->b2, sizeof(double)) == 0);
}

// Traces `packet` both ways; returns how many of its rays got another hit than closest() gives them one by one.
size_t packet_mismatches(const raytrace::Bvh& bvh, const raytrace::RayPacket& packet, size_t* hits = nullptr) {
  std::optional<PrimitiveHit> together[raytrace::RayPacket::kSize];
  Counters counters;
  bvh.closest_packet(packet, kWatertight, together, counters);
  size_t wrong = 0;
  for (int r = 0; r < packet.count; ++r) {
    auto alone = bvh.closest(packet.ray[r], packet.t_min[r], packet.t_max[r], kWatertight, counters);
    wrong += !same_hit(alone, together[r]);
    if (hits) *hits += alone.has_value();
  }
  return wrong;
}

// Every pixel of the scene's camera, eight pixels of a row a packet (the last of a row shorter when the width
// is not a multiple of eight). Returns the mismatches; `hits` counts the pixels that see something.
size_t frame_mismatches(const Scene& scene, size_t& hits) {
  raytrace::Bvh bvh(scene, 2);
  const CameraFrame cam(scene.camera);
  size_t wrong = 0;
  for (int y = 0; y < scene.camera.height; ++y)
    for (int x0 = 0; x0 < scene.camera.width; x0 += raytrace::RayPacket::kSize) {
      raytrace::RayPacket packet;
      for (int x = x0; x < std::min(x0 + raytrace::RayPacket::kSize, scene.camera.width); ++x) {
        PrimaryRay r = primary_ray(cam, x, y);
        packet.ray[packet.count] = r.ray;
        packet.t_min[packet.count] = r.t_min;
        packet.t_max[packet.count++] = r.t_max;
      }
      wrong += packet_mismatches(bvh, packet, &hits);
    }
  return wrong;
}

class PacketTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!raytrace::WideBvh::supported()) GTEST_SKIP() << "no AVX2 on this CPU: packets take the scalar path";
  }
};

TEST_F(PacketTest, EveryPixelOfEveryAssetSceneAsAlone) {
  for (const std::string& name : test::asset_scene_names()) {
    SCOPED_TRACE(name);
    size_t hits = 0;
    EXPECT_EQ(frame_mismatches(test::asset_scene(name, 203, 151), hits), 0u);  // 203: a short last packet a row
    EXPECT_GT(hits, 1000u);
  }
}

TEST_F(PacketTest, EveryPixelOfAGeneratedSphereAsAlone) {
  Scene scene;
  scene.materials.push_back(Material{});
  append_mesh(scene, shapes::uv_sphere(glm::dvec3(0), 1.0, 300), glm::dmat4(1.0), 0);  // about 180 k triangles
  finish_scene(scene);
  frame_bare_mesh(scene, 256, 256);
  size_t hits = 0;
  EXPECT_EQ(frame_mismatches(scene, hits), 0u);
  EXPECT_GT(hits, 10000u);  // the sphere covers about a quarter of the frame
}

// Packets of rays from one origin, each aimed at a vertex, an edge midpoint or near an edge of a tilted grid
// (2048 triangles sharing every edge and vertex, and a sphere), grouped by the signs of their directions so
// that whole packets take the packet walk; and the same rays in mixed packets, which go ray by ray.
TEST_F(PacketTest, RaysAtSharedVerticesAndEdges) {
  Scene scene;
  scene.materials.push_back(Material{});
  append_mesh(scene, shapes::grid(32, 4.0), glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(1, 0.2, 0)), 0);
  scene.spheres.push_back(Sphere{glm::vec3(0.3f, 0.5f, 0.2f), 0.4f, 0});
  finish_scene(scene);
  raytrace::Bvh bvh(scene, 1);
  std::mt19937 rng(5);
  auto unit = [&] { return double(rng()) / 4294967296.0 * 2 - 1; };
  size_t wrong = 0, hits = 0;
  for (int origin = 0; origin < 40; ++origin) {
    const glm::dvec3 eye = 6.0 * glm::dvec3(unit(), unit(), unit());
    std::vector<raytrace::RayPacket> by_signs(8), mixed(1);
    auto add = [&](raytrace::RayPacket& p, const geometry::Ray& ray) {
      p.ray[p.count] = ray;
      p.t_min[p.count] = 1e-3;
      p.t_max[p.count++] = 2.0;  // t = 1 is the target itself
    };
    for (int i = 0; i < 400; ++i) {
      const Triangle& t = scene.triangles[rng() % scene.triangles.size()];
      glm::dvec3 a(scene.positions[t.v[0]]), b(scene.positions[t.v[1]]);
      glm::dvec3 target = i % 3 == 0 ? a : i % 3 == 1 ? 0.5 * (a + b) : a + 0.3 * (b - a);
      geometry::Ray ray{eye, target - eye};
      const int signs = (ray.dir.x < 0) | (ray.dir.y < 0) << 1 | (ray.dir.z < 0) << 2;
      for (raytrace::RayPacket* p : {&by_signs[size_t(signs)], &mixed[0]}) {
        add(*p, ray);
        if (p->count == raytrace::RayPacket::kSize) {
          wrong += packet_mismatches(bvh, *p, &hits);
          p->count = 0;
        }
      }
    }
    for (const raytrace::RayPacket& p : by_signs) wrong += packet_mismatches(bvh, p, &hits);
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_GT(hits, 20000u);  // aimed at the mesh: most rays hit it
}

// One packet mixing a hit, misses (away from the scene, and a range that ends before it), rays the float
// slab test cannot bound (a tiny direction component, an origin beyond 1e30, a negative t_min: they take
// closest_scalar) and unused slots.
TEST_F(PacketTest, RaysThatMissOrAreNotTraceable) {
  Scene scene;
  scene.materials.push_back(Material{});
  append_mesh(scene, shapes::grid(8, 4.0), glm::dmat4(1.0), 0);
  finish_scene(scene);
  raytrace::Bvh bvh(scene, 1);
  const glm::dvec3 down(0.01, -1, 0.02);  // the grid lies in y = 0
  const geometry::Ray rays[] = {
      {glm::dvec3(0.1, 5, 0.2), down},  // hits
      {glm::dvec3(0.1, 5, 0.2), -down},  // points away
      {glm::dvec3(0.3, 5, -0.4), glm::dvec3(1e-40, -1, 1e-40)},  // not traceable: 1/d overflows a float; hits
      {glm::dvec3(0.3, 5, 0.4), down},  // its range (below) ends before the grid
      {glm::dvec3(-0.5, 5, 0.5), down},  // a negative t_min (below): not traceable; hits
      {glm::dvec3(2e30, 5, 0), glm::dvec3(-1, -1e-30, 0)},  // origin beyond 1e30: not traceable; misses
      {glm::dvec3(-0.2, 5, -0.1), down},  // hits
  };

  for (int count : {7, 5, 3}) {
    raytrace::RayPacket packet;
    for (int r = 0; r < count; ++r) {
      packet.ray[r] = rays[r];
      packet.t_min[r] = r == 4 ? -1.0 : 0.0;
      packet.t_max[r] = r == 3 ? 2.0 : 100.0;
    }
    packet.count = count;
    size_t hits = 0;
    EXPECT_EQ(packet_mismatches(bvh, packet, &hits), 0u) << count << " rays";
    EXPECT_EQ(hits, count == 7 ? 4u : count == 5 ? 3u : 2u) << count << " rays";
  }
  EXPECT_FALSE(raytrace::WideBvh::traceable(rays[2], 0));
  EXPECT_FALSE(raytrace::WideBvh::traceable(rays[4], -1));
  EXPECT_FALSE(raytrace::WideBvh::traceable(rays[5], 0));
}

}  // namespace
}  // namespace rastray
