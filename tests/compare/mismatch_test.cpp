// The mismatch classes on hand-made frames: fill_rule_edge only for a pixel centre exactly on the shared
// screen edge; the shadow classes decided by the exact shadow rays (which side is wrong, and why).
#include <gtest/gtest.h>

#include <string>

#include "common/geometry/ray_triangle.h"
#include "common/geometry/triangle2d.h"
#include "common/scene/camera.h"
#include "common/scene/load/scene_loader.h"
#include "common/shading/primitive_hit.h"
#include "common/shading/shading.h"
#include "compare/mismatch.h"

namespace rastray {
namespace {

Scene parse(const std::string& json) { return parse_scene_json(json, ".", "t.json"); }

// Hand-made frames, said to come from two rasterizers with the default options (classes that need a
// raycaster, a tessellation or float arithmetic do not apply).
const SideFacts kRasterizers{{SideKind::Rasterizer, {}}, {SideKind::Rasterizer, {}}};

// Two triangles sharing the edge x = `x` (world), seen head on by a 5x5 camera: for x = 0 the edge is
// the screen column 2.5, the centre of pixel column 2, exactly.
Scene two_triangles(const std::string& x) {
  return parse(R"({"meshes": [{"positions": [[)" + x + R"(,-1,0],[)" + x + R"(,1,0],[-1,0,0],[1,0,0]],
    "triangles": [[0,1,2],[1,0,3]]}], "camera": {"eye": [0,0,5], "target": [0,0,0], "width": 5, "height": 5}})");
}

// Frames where pixel (x, 2) shows primitive pa on the left and pb on the right (kNoPrim: not covered): the
// class and the referee's verdict there.
MismatchReport report_at(const Scene& s, int x, uint32_t pa, uint32_t pb) {
  FrameBuffer a(5, 5), b(5, 5);
  size_t i = a.index(x, 2);
  a.prim[i] = pa, b.prim[i] = pb;
  a.depth[i] = b.depth[i] = 5.0f;
  if (pa == kNoPrim) a.depth[i] = INFINITY;
  if (pb == kNoPrim) b.depth[i] = INFINITY;
  a.color[i] = b.color[i] = glm::vec3(0.5f);
  return classify_mismatches(s, a, b, kRasterizers, 1);
}
MismatchClass class_at(const Scene& s, int x, uint32_t pa, uint32_t pb) { return report_at(s, x, pa, pb).pixel[x + 10]; }
Verdict verdict_at(const Scene& s, int x, uint32_t pa, uint32_t pb) { return report_at(s, x, pa, pb).verdict[x + 10]; }

TEST(MismatchClasses, FillRuleEdgeOnlyExactlyOnTheSharedEdge) {
  Scene s = two_triangles("0");
  EXPECT_EQ(class_at(s, 2, 0, 1), MismatchClass::FillRuleEdge);  // centre on the shared edge
  EXPECT_EQ(verdict_at(s, 2, 0, 1), Verdict::Tie);
  // A pixel away triangle 1 does not reach: neither an edge nor a depth decision, and the left is right.
  EXPECT_EQ(class_at(s, 1, 0, 1), MismatchClass::Other);
  EXPECT_EQ(verdict_at(s, 1, 0, 1), Verdict::LeftRight);
  // Covered by one side only, on the shared edge: no tie, since the ray is inside the closed pair of triangles
  // wherever a tie rule turns it; the background is no candidate, and the side showing it is wrong.
  EXPECT_EQ(class_at(s, 2, 0, kNoPrim), MismatchClass::EdgeRounding);
  EXPECT_EQ(verdict_at(s, 2, 0, kNoPrim), Verdict::LeftRight);
  EXPECT_EQ(verdict_at(s, 2, kNoPrim, 1), Verdict::RightRight);
  EXPECT_EQ(class_at(s, 1, 0, kNoPrim), MismatchClass::Other);
  EXPECT_EQ(verdict_at(s, 1, kNoPrim, 0), Verdict::RightRight);
  // The edge 1e-5 to the side is 6e-6 px from the centre: near, but not on it. No tie rule decided this
  // pixel: the right side's arithmetic put the centre on the wrong side of the edge (triangle 0 has it).
  Scene off = two_triangles("1e-5");
  EXPECT_EQ(class_at(off, 2, 0, 1), MismatchClass::EdgeRounding);
  EXPECT_EQ(verdict_at(off, 2, 0, 1), Verdict::LeftRight);
  EXPECT_EQ(class_at(off, 2, 1, 0), MismatchClass::EdgeRounding);
  EXPECT_EQ(verdict_at(off, 2, 1, 0), Verdict::RightRight);
  EXPECT_EQ(class_at(off, 2, 0, kNoPrim), MismatchClass::EdgeRounding);
}

// Two coplanar triangles overlapping (one plane z = 0, exactly): the exact answer is a depth tie, whichever
// id a side shows. Lift the second by 1e-6 toward the eye and it is not a tie: the nearer one is right.
TEST(MismatchClasses, DepthTieOnlyForExactlyEqualPlanes) {
  auto overlap = [](const std::string& z) {
    return parse(R"({"meshes": [{"positions": [[-2,-2,0],[2,-2,0],[0,2,0],[-2,-1,)" + z + R"(],[2,-1,)" + z +
                 R"(],[0,3,)" + z + R"(]], "triangles": [[0,1,2],[3,4,5]]}],
      "camera": {"eye": [0,0,5], "target": [0,0,0], "width": 5, "height": 5}})");
  };
  Scene flat = overlap("0");
  EXPECT_EQ(class_at(flat, 2, 0, 1), MismatchClass::DepthTie);
  EXPECT_EQ(verdict_at(flat, 2, 0, 1), Verdict::Tie);
  Scene lifted = overlap("1e-6");  // triangle 1 a millionth nearer the eye: it is in front
  EXPECT_EQ(class_at(lifted, 2, 0, 1), MismatchClass::DepthRounding);
  EXPECT_EQ(verdict_at(lifted, 2, 0, 1), Verdict::RightRight);
}

// A floor, a horizontal triangle above it and a light above that: the triangle's shadow on the floor,
// decided here independently by where the segment from a floor point to the light crosses y = 1.
const char* kShadowScene = R"({"meshes": [
    {"positions": [[-4,0,-4],[4,0,-4],[4,0,4],[-4,0,4]], "triangles": [[0,2,1],[0,3,2]]},
    {"positions": [[-1,1,-1],[1,1,-1],[0,1,1]], "triangles": [[0,2,1]]}],
  "lights": [{"position": [0,4,0], "shadows": true}],
  "camera": {"eye": [0,7,7], "target": [0,0,0], "width": 96, "height": 72}})";

bool in_shadow(const glm::dvec3& p) {
  glm::dvec3 light(0, 4, 0);
  double t = (1 - p.y) / (light.y - p.y);  // where the segment reaches y = 1
  glm::dvec3 q = p + t * (light - p);
  return geometry::point_in_triangle_2d({q.x, q.z}, {-1, -1}, {1, -1}, {0, 1});
}

struct ShadowFrames {
  FrameBuffer truth, wrong;
};

// Both frames see the floor where it is not hidden; `truth` shades with the shadow, `wrong` with the
// light everywhere (lit = true) or nowhere (lit = false).
ShadowFrames shadow_frames(const Scene& s, bool lit) {
  CameraFrame cam(s.camera);
  ShadowFrames f{FrameBuffer(cam.width, cam.height), FrameBuffer(cam.width, cam.height)};
  geometry::RayTriangleTest test;
  for (int y = 0; y < cam.height; ++y) {
    for (int x = 0; x < cam.width; ++x) {
      geometry::Ray ray = camera_ray(cam, x, y);
      std::optional<PrimitiveHit> best;
      for (uint32_t p = 0; p < s.triangles.size(); ++p)
        if (auto h = intersect_primitive(s, test, p, ray, 0, 1e9); h && (!best || h->t < best->t)) best = h;
      if (!best || best->prim == 2) continue;  // the occluder itself: both agree, left out
      SurfaceHit hit = surface_at(s, *best, ray, cam);
      float truth_visible = in_shadow(ray.origin + best->t * ray.dir) ? 0.0f : 1.0f, wrong_visible = lit ? 1.0f : 0.0f;
      size_t i = f.truth.index(x, y);
      for (FrameBuffer* fb : {&f.truth, &f.wrong}) {
        fb->prim[i] = best->prim;
        fb->depth[i] = float(hit.depth);
      }
      f.truth.color[i] = shade(s, hit, cam.eye, std::span<const float>(&truth_visible, 1), TextureFilter::Bilinear);
      f.wrong.color[i] = shade(s, hit, cam.eye, std::span<const float>(&wrong_visible, 1), TextureFilter::Bilinear);
    }
  }
  return f;
}

// One side lights the whole floor: inside the shadow that is a light leak, along its outline a shadow
// edge; the lit side is the one found wrong every time, and nothing is called acne.
TEST(MismatchClasses, LitWhereTheOccluderBlocksIsALightLeakOnTheWrongSide) {
  Scene s = parse(kShadowScene);
  ShadowFrames f = shadow_frames(s, true);
  MismatchReport r = classify_mismatches(s, f.truth, f.wrong, kRasterizers, 1);
  EXPECT_GT(r.count[size_t(MismatchClass::LightLeak)], 10u);
  EXPECT_GT(r.count[size_t(MismatchClass::ShadowEdge)], 20u);
  EXPECT_EQ(r.count[size_t(MismatchClass::ShadowAcne)], 0u);
  EXPECT_EQ(r.count[size_t(MismatchClass::Other)], 0u);
  EXPECT_EQ(r.shadow_wrong_left, 0u);
  EXPECT_EQ(r.shadow_wrong_right,
            r.count[size_t(MismatchClass::LightLeak)] + r.count[size_t(MismatchClass::ShadowEdge)]);
  // With the sides swapped, the same pixels, the left side wrong.
  MismatchReport swapped = classify_mismatches(s, f.wrong, f.truth, kRasterizers, 1);
  EXPECT_EQ(swapped.count, r.count);
  EXPECT_EQ(swapped.shadow_wrong_left, r.shadow_wrong_right);
}

// One side shadows the whole floor: dark where the point is lit, away from the shadow's outline, is acne.
TEST(MismatchClasses, DarkWhereThePointIsLitIsAcne) {
  Scene s = parse(kShadowScene);
  ShadowFrames f = shadow_frames(s, false);
  MismatchReport r = classify_mismatches(s, f.truth, f.wrong, kRasterizers, 1);
  EXPECT_GT(r.count[size_t(MismatchClass::ShadowAcne)], 1000u);
  EXPECT_GT(r.count[size_t(MismatchClass::ShadowEdge)], 20u);
  EXPECT_EQ(r.count[size_t(MismatchClass::LightLeak)], 0u);
  EXPECT_EQ(r.shadow_wrong_left, 0u);
  nlohmann::json j = to_json(r);
  EXPECT_EQ(j["shadow_acne"], r.count[size_t(MismatchClass::ShadowAcne)]);
  EXPECT_EQ(j["shadow_wrong_side"]["right"], r.shadow_wrong_right);
  EXPECT_FALSE(j.contains("shadow_tolerance"));
}

}  // namespace
}  // namespace rastray
