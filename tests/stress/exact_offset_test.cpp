// Shading far from the origin (docs/stiff_cases.md, case 15): stress/exact_offset_0 is boxes on a floor whose
// every float and double (integer corners and light, a dyadic camera) stays exact when the scene is moved by an
// integer D below 2^24. Moved, it is the same geometry: the ray tests see the same numbers relative to the
// eye, so only the shading's own arithmetic at D may change a colour. Shading from the float hit position
// (half a unit off at 10^7) turned the directions to the light and the eye; from the double point it must not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/image/srgb.h"
#include "renderers/renderers.h"
#include "support/scenes.h"

namespace rastray {
namespace {

// The scene moved by (d, d, d): exact, since every coordinate is an integer (floats) or a multiple of 2^-3
// (the camera's doubles) and d + that is representable below 2^24.
Scene moved(Scene s, double d) {
  for (glm::vec3& p : s.positions) {
    const glm::dvec3 q = glm::dvec3(p) + d;
    p = glm::vec3(q);
    EXPECT_EQ(glm::dvec3(p), q) << "a vertex not exact at " << d;
  }
  for (PointLight& l : s.lights) l.position = glm::vec3(glm::dvec3(l.position) + d);
  s.camera.eye += d;
  s.camera.target += d;
  return s;
}

struct ColourChange {
  int largest = 0;  // 8-bit sRGB steps, the largest channel difference
  int pixels = 0, over_two = 0;  // pixels that differ at all, and by more than 2 steps
};

ColourChange colour_change(const FrameBuffer& a, const FrameBuffer& b) {
  ColourChange c;
  for (size_t i = 0; i < a.color.size(); ++i) {
    int d = 0;
    for (int k = 0; k < 3; ++k)
      d = std::max(d, std::abs(int(srgb_encode(a.color[i][k])) - int(srgb_encode(b.color[i][k]))));
    c.largest = std::max(c.largest, d);
    c.pixels += d > 0;
    c.over_two += d > 2;
  }
  return c;
}

// The committed exact_offset_1e7 is the in-memory move of exact_offset_0, vertex for vertex.
TEST(StressExactOffset, TheMovedFileIsTheSameSceneMoved) {
  Scene a = moved(test::stress_scene("exact_offset_0"), 1e7), b = test::stress_scene("exact_offset_1e7");
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (size_t i = 0; i < a.positions.size(); ++i) EXPECT_EQ(a.positions[i], b.positions[i]) << i;
  EXPECT_EQ(a.lights[0].position, b.lights[0].position);
  EXPECT_EQ(a.camera.eye, b.camera.eye);
  EXPECT_EQ(a.camera.target, b.camera.target);
}

// Moved by 10^6, 2^23 and 10^7, each loop draws the origin's image. The tolerance: the vertices, light and
// camera have no rounding at D, so all that moves is the double hit point, rounded to double's spacing there
// (2^-29 at 10^7, a turn of ~1e-10 of the directions it shades with): an 8-bit value can change only where the
// exact colour lies within that of a step's boundary, one step, at a few pixels at most (measured: none).
TEST(StressExactOffset, MovingByAnExactOffsetKeepsEveryColour) {
  const Scene origin = test::stress_scene("exact_offset_0");
  RenderOptions o;
  o.threads = 2;
  for (const char* renderer : {"raytrace", "raster"}) {
    const FrameBuffer at_origin = render_with(renderer, origin, o).frame;
    for (double d : {1e6, 8388608.0, 1e7}) {
      const ColourChange c = colour_change(at_origin, render_with(renderer, moved(origin, d), o).frame);
      std::printf("%-8s moved by %.0f: %d of %zu pixels differ (%d by more than 2/255), at most %d/255\n", renderer, d,
                  c.pixels, at_origin.color.size(), c.over_two, c.largest);
      EXPECT_LE(c.largest, 1) << renderer << " " << d;
      EXPECT_LE(c.pixels, 8) << renderer << " " << d;
    }
  }
}

}  // namespace
}  // namespace rastray
