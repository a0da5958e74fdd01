// The raycaster's tie rule for rays exactly through a shared edge: a camera ray nudged right, then down,
// as the rasterizer's top-left rule nudges the sample; so both loops give the pixel to the same triangle.
#include <gtest/gtest.h>

#include "common/geometry/ray_triangle.h"
#include "common/shading/primitive_hit.h"

namespace rastray {
namespace {

// Two triangles in the plane z = -1 sharing the edge on the axis x = 0 (vertical on the screen), and two
// sharing the edge y = 0 (horizontal on the screen); the camera at the origin looks down -z with up +y.
struct Case {
  glm::dvec3 a0, a1, a2, b0, b1, b2;
};

int owner(const geometry::Ray& ray, const Case& c) {
  bool a = bool(geometry::ray_triangle_watertight<double>(ray, c.a0, c.a1, c.a2, 0, 10));
  bool b = bool(geometry::ray_triangle_watertight<double>(ray, c.b0, c.b1, c.b2, 0, 10));
  return a && b ? 2 : a ? 0 : b ? 1 : -1;
}

CameraFrame centre_camera() {
  Camera c;
  c.eye = {0, 0, 0};
  c.target = {0, 0, -1};
  c.width = c.height = 2;  // pixel (x, y) centres at ndc +-0.5; we use the central ray below
  return CameraFrame(c);
}

TEST(RaytraceTieRule, VerticalEdgeGoesToTheRightTriangleLikeTheLeftEdgeRule) {
  Case c{{0, -1, -1}, {0, 1, -1},  {1, 0, -1},  // right of the edge
         {0, 1, -1},  {0, -1, -1}, {-1, 0, -1}};  // left of it
  CameraFrame cam = centre_camera();
  geometry::Ray ray{cam.eye, {0, 0, -1}, cam.right, -cam.up};
  EXPECT_EQ(owner(ray, c), 0);  // nudged right: inside the right triangle, whose left edge this is
}

TEST(RaytraceTieRule, HorizontalEdgeGoesToTheTriangleBelowLikeTheTopEdgeRule) {
  Case c{{-1, 0, -1}, {1, 0, -1},  {0, 1, -1},  // above the edge (y up)
         {1, 0, -1},  {-1, 0, -1}, {0, -1, -1}};  // below it
  CameraFrame cam = centre_camera();
  geometry::Ray ray{cam.eye, {0, 0, -1}, cam.right, -cam.up};
  // Nudged right: still on the edge (it is horizontal), so the second nudge, down, decides.
  EXPECT_EQ(owner(ray, c), 1);
}

TEST(RaytraceTieRule, SharedVertexOfAFanHitOnce) {
  // Six triangles around a vertex on the ray: exactly one owns it, whatever the nudge.
  glm::dvec3 centre(0, 0, -1);
  int hits = 0;
  for (int k = 0; k < 6; ++k) {
    double a0 = k * 3.14159265358979 / 3, a1 = (k + 1) * 3.14159265358979 / 3;
    glm::dvec3 p(std::cos(a0), std::sin(a0), -1), q(std::cos(a1), std::sin(a1), -1);
    geometry::Ray ray{{0, 0, 0}, {0, 0, -1}};
    hits += bool(geometry::ray_triangle_watertight<double>(ray, centre, p, q, 0, 10));
  }
  EXPECT_EQ(hits, 1);
}

}  // namespace
}  // namespace rastray
