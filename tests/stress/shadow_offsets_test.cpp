// Shadows far from the origin (docs/stiff_cases.md, case 15): the shadow_offset_* stress scenes are one scene
// (a torus, a box and a sphere mesh on a floor, a low side light) moved by (D, D, D), D = 0 to 1e7, and
// shadow_scale_* the same scene scaled about the origin. The shadow must follow the numbers, not the
// coordinates: far away it may differ from D = 0 only where the float rounding of the moved vertices moves it.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "renderers/renderers.h"
#include "support/scenes.h"

namespace rastray {
namespace {

// Pixels in shadow: where the frame changes when the lights stop casting shadows.
std::vector<bool> shadow_mask(Scene scene, const std::string& renderer) {
  RenderOptions o;
  o.threads = 2;
  FrameBuffer with = render_with(renderer, scene, o).frame;
  for (PointLight& l : scene.lights) l.casts_shadows = false;
  FrameBuffer without = render_with(renderer, scene, o).frame;
  std::vector<bool> mask(with.color.size());
  for (size_t i = 0; i < mask.size(); ++i) mask[i] = with.color[i] != without.color[i];
  return mask;
}

size_t count(const std::vector<bool>& m) {
  size_t n = 0;
  for (bool b : m) n += b;
  return n;
}

size_t differing(const std::vector<bool>& a, const std::vector<bool>& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

// The D = 0 scene with the rounding of the scene moved by D: the moved scene's vertices, light and camera
// moved back by D in double. Exact: a float near D minus D is a small multiple of float's spacing at D,
// representable in float, and the camera's doubles are multiples of double's spacing there.
Scene moved_back(Scene s, double d) {
  const glm::dvec3 offset(d);
  for (glm::vec3& p : s.positions) p = glm::vec3(glm::dvec3(p) - offset);
  for (PointLight& l : s.lights) l.position = glm::vec3(glm::dvec3(l.position) - offset);
  s.camera.eye -= offset;
  s.camera.target -= offset;
  return s;
}

struct Figures {
  size_t shadowed = 0;  // pixels in shadow in the moved scene
  size_t vs_origin = 0;  // pixels whose shadow differs from D = 0
  size_t explained = 0;  // pixels the vertex rounding alone changes: D = 0 rounded as at D, against D = 0
  size_t vs_rounded = 0;  // the moved scene against D = 0 rounded as at D
};

Figures measure(const std::string& name, double d, const std::string& renderer) {
  Scene origin = test::stress_scene("shadow_offset_0"), moved = test::stress_scene(name);
  EXPECT_TRUE(moved.spheres.empty());  // moved_back moves vertices and lights only
  std::vector<bool> at_origin = shadow_mask(origin, renderer), at_d = shadow_mask(moved, renderer);
  std::vector<bool> rounded = shadow_mask(moved_back(moved, d), renderer);
  Figures f{count(at_d), differing(at_d, at_origin), differing(rounded, at_origin), differing(at_d, rounded)};
  std::printf("%-8s %-22s shadowed %5zu (D=0: %zu), differs from D=0 %5zu, rounding explains %5zu, vs rounded %5zu\n",
              renderer.c_str(), name.c_str(), f.shadowed, count(at_origin), f.vs_origin, f.explained, f.vs_rounded);
  return f;
}

// Slack: the moved scene is the rounded one translated by D, so only the rays' own rounding can tell them
// apart: camera and shadow rays start ~D * 2^-53 from where they would at D = 0 (1e-10 at 1e6), which flips
// a pixel only when its ray passes that close to an edge or a silhouette. Measured: 0 to 2 pixels of the
// ~1 500-pixel shadow; 8 leaves room for other tie cases without hiding a lost shadow (with the scaled
// epsilon the moved scenes differed from the rounded ones by 24, 168, 1 515 and 1 663 pixels).
constexpr size_t kSlack = 8;

TEST(StressShadowOffsets, RaytracedShadowFollowsTheRoundedGeometryUpTo1e6) {
  const std::pair<const char*, double> offsets[] = {
      {"shadow_offset_1e3", 1e3}, {"shadow_offset_1e4", 1e4}, {"shadow_offset_1e5", 1e5}, {"shadow_offset_1e6", 1e6}};
  for (const auto& [name, d] : offsets) {
    Figures f = measure(name, d, "raytrace");
    EXPECT_LE(f.vs_origin, f.explained + kSlack) << name;
    EXPECT_LE(f.vs_rounded, kSlack) << name;
  }
}

// At 1e7 float's spacing is 1.0: the mesh collapses (960 of its triangles to zero area) and no shadow can look
// like D = 0's. What still holds: the scene casts the shadows of its own rounded geometry, but for rays that
// graze it. Vertices and the light all snap to the integer lattice there, so some faces' planes pass exactly
// through the light and their shadow rays run along neighbouring faces, a tie the rays' rounding decides:
// measured 16 pixels of 2 128; at most 2 % asserted.
TEST(StressShadowOffsets, At1e7TheShadowIsTheRoundedGeometrys) {
  Figures f = measure("shadow_offset_1e7", 1e7, "raytrace");
  EXPECT_GT(f.shadowed, 1000u);
  EXPECT_LE(f.vs_rounded, f.shadowed / 50);
}

// Scaled about the origin by 1e-6 or 1e6, float's relative rounding is the same as at scale 1: only rounding
// may move the shadow (1e6 and 1e-6 are not powers of two, so the vertices round differently: measured 0).
// Main's scaled epsilon, 1e-4 at least, was longer than the whole 1e-6 scene: every shadow lost.
TEST(StressShadowOffsets, ScaledScenesKeepTheirShadow) {
  for (const char* name : {"shadow_scale_1e-6", "shadow_scale_1e6"}) {
    Figures f = measure(name, 0.0, "raytrace");
    EXPECT_LE(f.vs_origin, kSlack) << name;
  }
}

// The rasterizer's shadow map at every offset, looked up from the point in double: as the raycaster, the
// moved scene's shadow is the rounded scene's (the same slack; measured 0 to 2 up to 1e6, 14 of 2 159 at 1e7,
// where the lattice ties of the raycaster's test occur for texels too). From the float point, main's lookup
// differed by 51 at 1e6 and 977 at 1e7.
TEST(StressShadowOffsets, ShadowMapFollowsTheRoundedGeometry) {
  const std::pair<const char*, double> offsets[] = {
      {"shadow_offset_1e3", 1e3}, {"shadow_offset_1e4", 1e4}, {"shadow_offset_1e5", 1e5}, {"shadow_offset_1e6", 1e6}};
  for (const auto& [name, d] : offsets) {
    Figures f = measure(name, d, "raster");
    EXPECT_LE(f.vs_origin, f.explained + kSlack) << name;
    EXPECT_LE(f.vs_rounded, kSlack) << name;
  }
  Figures far = measure("shadow_offset_1e7", 1e7, "raster");
  EXPECT_LE(far.vs_rounded, far.shadowed / 50);
  for (const char* name : {"shadow_scale_1e-6", "shadow_scale_1e6"}) EXPECT_LE(measure(name, 0.0, "raster").vs_origin, kSlack) << name;
}

}  // namespace
}  // namespace rastray
