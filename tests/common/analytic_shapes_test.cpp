// The analytic shapes as the scene holds them: their ray tests on rays with known answers (the open tube, the
// capsule's end spheres), their normals against the implicit function's gradient, their boxes, and their
// tessellations (every vertex on the surface, the auto level's chords within 0.02 px).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/scene/analytic_meshes.h"
#include "common/scene/analytic_shape.h"
#include "common/shading/drawn_triangles.h"

namespace rastray {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using geometry::Capsule;
using geometry::Cylinder;
using geometry::Ray;
using geometry::Torus;

TEST(AnalyticShapes, OpenAndClosedCylinders) {
  Cylinder closed{{0, 0, 0}, {0, 0, 2}, 0.5, true}, open{{0, 0, 0}, {0, 0, 2}, 0.5, false};
  const Ray down_the_axis{{0.1, 0, -3}, {0, 0, 1}};
  auto cap = intersect_shape({closed, 0}, down_the_axis, 0, kInf);
  ASSERT_TRUE(cap);
  EXPECT_DOUBLE_EQ(*cap, 3.0);  // the disc at z = 0
  EXPECT_FALSE(intersect_shape({open, 0}, down_the_axis, 0, kInf));  // through the open tube, never its side
  const Ray across{{-3, 0, 1}, {1, 0, 0}};
  auto side = intersect_shape({open, 0}, across, 0, kInf);
  ASSERT_TRUE(side);
  EXPECT_DOUBLE_EQ(*side, 2.5);
  auto inside = intersect_shape({open, 0}, across, 2.6, kInf);  // from within: the far wall, its inside
  ASSERT_TRUE(inside);
  EXPECT_DOUBLE_EQ(*inside, 3.5);
}

TEST(AnalyticShapes, CapsuleEndSpheresAndSide) {
  Capsule c{{0, 0, 0}, {0, 0, 2}, 0.5};
  auto end = intersect_shape({c, 0}, Ray{{0, 0, -3}, {0, 0, 1}}, 0, kInf);  // the pole of the end sphere at p0
  ASSERT_TRUE(end);
  EXPECT_DOUBLE_EQ(*end, 2.5);
  auto top = intersect_shape({c, 0}, Ray{{0, 0, 5}, {0, 0, -1}}, 0, kInf);  // the other pole
  ASSERT_TRUE(top);
  EXPECT_DOUBLE_EQ(*top, 2.5);
  auto side = intersect_shape({c, 0}, Ray{{-3, 0, 1}, {1, 0, 0}}, 0, kInf);
  ASSERT_TRUE(side);
  EXPECT_DOUBLE_EQ(*side, 2.5);
  // Beside the segment's end, through the hemisphere only: x = 0.3 at z = -0.2, |(0.3, -0.2)| < 0.5.
  auto cap = intersect_shape({c, 0}, Ray{{-3, 0, -0.2}, {1, 0, 0}}, 0, kInf);
  ASSERT_TRUE(cap);
  EXPECT_NEAR(*cap, 3 - std::sqrt(0.25 - 0.04), 1e-15);
  EXPECT_FALSE(intersect_shape({c, 0}, Ray{{-3, 0, -0.6}, {1, 0, 0}}, 0, kInf));
}

// The unit normal is the implicit function's gradient, normalized, at points on the surface.
TEST(AnalyticShapes, TorusNormalIsTheGradient) {
  const Torus t{{0.3, -0.2, 0.1}, glm::normalize(glm::dvec3(0.2, 1, 0.3)), 1.0, 0.3};
  for (int k = 0; k < 50; ++k) {
    glm::dvec3 p = t.center + glm::dvec3(std::cos(k * 0.7), std::sin(k * 1.3), std::cos(k * 2.1)) * 1.2;
    glm::dvec3 q = geometry::torus_project(t, p);
    EXPECT_NEAR(geometry::torus_distance(t, q), 0, 1e-14);
    const double h = 1e-6;
    glm::dvec3 g;
    for (int a = 0; a < 3; ++a) {
      glm::dvec3 e(0);
      e[a] = h;
      g[a] = (geometry::torus_implicit(t, q + e) - geometry::torus_implicit(t, q - e)) / (2 * h);
    }
    // Central differences: error ~h^2 times the third derivative, ~1e-11 relative; 1e-7 leaves room.
    EXPECT_NEAR(glm::dot(glm::normalize(g), geometry::torus_normal(t, q)), 1.0, 1e-7) << k;
  }
}

double surface_distance(const AnalyticShape& s, const glm::dvec3& p) {
  if (auto* t = std::get_if<Torus>(&s.shape)) return std::abs(geometry::torus_distance(*t, p));
  if (auto* c = std::get_if<Cylinder>(&s.shape)) return glm::length(geometry::cylinder_project(*c, p) - p);
  return glm::length(geometry::capsule_project(std::get<Capsule>(s.shape), p) - p);
}

TEST(AnalyticShapes, TessellationVerticesLieOnTheSurfaceInsideTheBox) {
  const AnalyticShape shapes[] = {{Torus{{1, 2, 3}, glm::normalize(glm::dvec3(1, 1, 0)), 0.8, 0.2}, 0},
                                  {Cylinder{{0, 0, 0}, {1, 2, 0.5}, 0.4, true}, 0},
                                  {Capsule{{-1, 0, 0}, {1, 0.5, 0.2}, 0.3}, 0}};
  for (const AnalyticShape& s : shapes) {
    geometry::Box3 box = shape_box(s);
    for (int n : {8, 64}) {
      MeshData m = shapes::analytic_mesh(s, n);
      ASSERT_FALSE(m.triangles.empty());
      for (const glm::dvec3& p : m.positions) {
        // Built from cos/sin of the angles around the surface: a few ulps of the shape's size.
        EXPECT_LT(surface_distance(s, p), 1e-14 * 8) << shape_kind(s) << " " << n;
        for (int a = 0; a < 3; ++a) {
          EXPECT_GE(p[a], box.lo[a] - 1e-14) << shape_kind(s);
          EXPECT_LE(p[a], box.hi[a] + 1e-14) << shape_kind(s);
        }
      }
    }
  }
}

// The auto level keeps the sagitta of the widest circle, R (1 - cos(pi / n)), within 0.02 px where the shape is
// nearest the eye; a level forced by --tessellation wins.
TEST(AnalyticShapes, AutoTessellationKeepsChordsWithinAFiftiethOfAPixel) {
  Camera cam;
  cam.eye = {0, 0, 5};
  cam.target = {0, 0, 0};
  cam.width = 640;
  cam.height = 480;
  const CameraFrame frame(cam);
  const AnalyticShape torus{Torus{{0, 0, 0}, {0, 1, 0}, 1.0, 0.25}, 0};
  RenderOptions o;
  const int n = analytic_segments(torus, frame, o);
  geometry::Box3 box = shape_box(torus);
  double radius = 0.5 * glm::length(box.hi - box.lo);
  double distance = glm::length(glm::clamp(frame.eye, box.lo, box.hi) - frame.eye);
  double px_per_unit = frame.height * 0.5 / (frame.tan_half_fovy * distance);
  EXPECT_LE(radius * (1 - std::cos(M_PI / n)) * px_per_unit, 0.02);
  o.tessellation = 12;
  EXPECT_EQ(analytic_segments(torus, frame, o), 12);
}

}  // namespace
}  // namespace rastray
