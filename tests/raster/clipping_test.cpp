// Near-plane clipping: triangles crossing the plane or behind the eye.
#include <gtest/gtest.h>

#include "raster/triangle_setup.h"

namespace rastray::raster {
namespace {

CameraFrame camera() {
  Camera c;
  c.eye = {0, 0, 0};
  c.target = {0, 0, -1};
  c.width = c.height = 64;
  c.fovy_deg = 90;
  c.near_plane = 1;
  c.far_plane = 100;
  return CameraFrame(c);
}

TEST(RasterClipping, BehindTheEyeDrawsNothing) {
  RasterTriangle t{{{-1, -1, 2}, {1, -1, 2}, {0, 1, 2}}, 0};
  ScreenTriangle out[2];
  EXPECT_EQ(setup_triangle(t, 0, camera(), out), 0);
}

TEST(RasterClipping, CrossingTheNearPlaneGivesTwoTrianglesWithExactSourceBarycentrics) {
  // One vertex behind the eye, two in front: the clipped quad becomes two triangles.
  RasterTriangle t{{{-1, -1, -5}, {1, -1, -5}, {0, 1, 3}}, 0};
  ScreenTriangle out[2];
  ASSERT_EQ(setup_triangle(t, 0, camera(), out), 2);
  for (const ScreenTriangle& s : out) {
    for (int i = 0; i < 3; ++i) {
      // Every clipped vertex is a convex combination of the source vertices, on or beyond the near plane.
      // (ScreenTriangle keeps b1 and b2; b0 = 1 - b1 - b2.)
      glm::dvec3 b(1.0 - s.source_bary[i].x - s.source_bary[i].y, s.source_bary[i].x, s.source_bary[i].y);
      EXPECT_GE(b.x, -1e-15);
      EXPECT_GE(b.y, 0.0);
      EXPECT_GE(b.z, 0.0);
      glm::dvec3 p = b.x * t.p[0] + b.y * t.p[1] + b.z * t.p[2];
      EXPECT_GE(1.0 / s.inv_depth[i], 1.0 - 1e-12);
      EXPECT_NEAR(-p.z, 1.0 / s.inv_depth[i], 1e-12);
    }
  }
}

TEST(RasterClipping, OffScreenTriangleIsCulled) {
  RasterTriangle t{{{100, 100, -5}, {101, 100, -5}, {100, 101, -5}}, 0};
  ScreenTriangle out[2];
  EXPECT_EQ(setup_triangle(t, 0, camera(), out), 0);
}

}  // namespace
}  // namespace rastray::raster
