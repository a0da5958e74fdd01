// The rasterizer's exact decisions (zbuffer.h) ask the raycaster's question: the side of the *source* edge the
// pixel's camera ray passes. Away from the edges the answer must be the rounded edge function's own sign, for
// unclipped and clipped triangles alike: that pins the screen-to-ray sign and the screen-to-source edge map.
// And the bound must hold: no rounded edge value outside its bound has the wrong sign.
#include <gtest/gtest.h>

#include <random>

#include "common/geometry/ray_exact.h"
#include "common/shading/primitive_hit.h"
#include "raster/triangle_setup.h"

namespace rastray::raster {
namespace {

CameraFrame camera() {
  Camera c;
  c.eye = {0.3, 0.2, 4};
  c.target = {0, 0, 0};
  c.width = 96;
  c.height = 64;
  c.near_plane = 1;
  return CameraFrame(c);
}

TEST(RasterExactDecisions, SourceEdgeSideMatchesTheEdgeFunctionAwayFromTheEdge) {
  const CameraFrame cam = camera();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  int checked = 0, clipped = 0;
  for (int n = 0; n < 300; ++n) {
    RasterTriangle tri{{{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng) + 2}}, 0};
    for (glm::dvec3& p : tri.p) p = glm::dvec3(glm::vec3(p));  // float vertices, as the scene holds them
    ScreenTriangle out[2];
    const int made = setup_triangle(tri, 0, cam, out);
    for (int k = 0; k < made; ++k) {
      const ScreenTriangle& t = out[k];
      for (int i = 0; i < 3; ++i) clipped += t.world_edge[i] < 0;
      for (int y = t.y0; y <= t.y1; ++y) {
        for (int x = t.x0; x <= t.x1; ++x) {
          Coverage c = coverage(t, {x + 0.5, y + 0.5});
          for (int i = 0; i < 3; ++i) {
            if (t.world_edge[i] < 0 || std::abs(c.e[i]) <= t.edge_bound) continue;
            glm::dvec3 a, b;
            world_edge_points(t, tri, i, a, b);
            int side = geometry::ray_edge_side(camera_ray(cam, x, y), a, b);
            ASSERT_EQ(c.e[i] > 0, t.sign * side > 0) << "triangle " << n << " pixel " << x << "," << y << " edge " << i;
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 10000);
  EXPECT_GT(clipped, 0) << "some triangles should cross the near plane";
}

}  // namespace
}  // namespace rastray::raster
