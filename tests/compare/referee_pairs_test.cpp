// The referee on every kind of disagreement, and classes that follow from what each side is (compare/side.h):
// a tie only where both sides show a tied candidate (behind a shared edge the background is none, beyond a
// silhouette edge it is one); the same primitive at depths further apart than both rounding bounds judged by
// the exact depth; and a cause only where the wrong side has it (no tessellation between two raycasters, no
// depth buffer format without one). Before: the shared edge against the background was a "tie", and a
// depth disagreement on one primitive got no verdict and the class "depth buffer format" for any pair.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/scene/load/scene_loader.h"
#include "compare/mismatch.h"
#include "compare/referee.h"

namespace rastray {
namespace {

Scene parse(const std::string& json) { return parse_scene_json(json, ".", "t.json"); }

// A 5x5 camera looking down -z at the origin from z = 5: pixel (2, 2)'s centre ray is the axis x = y = 0.
const std::string kCamera = R"("camera": {"eye": [0,0,5], "target": [0,0,0], "width": 5, "height": 5})";

TEST(RefereeCandidates, BehindASharedEdgeTheBackgroundIsNoCandidateBeyondASilhouetteItIs) {
  // Triangle 0 alone: its edge x = 0 through the centre is a silhouette.
  Scene one =
      parse(R"({"meshes": [{"positions": [[0,-1,0],[0,1,0],[-1,0,0]], "triangles": [[0,1,2]]}], )" + kCamera + "}");
  VisibilityReferee r1(one, CameraFrame(one.camera));
  ExactHit h = r1.first_hit(2, 2);
  EXPECT_TRUE(h.edge_tie);
  EXPECT_EQ(h.candidates, (std::vector<uint32_t>{0, kNoPrim}));
  EXPECT_EQ(r1.judge(2, 2, 0, kNoPrim), Verdict::Tie);
  // Triangles 0 and 1 share that edge, and a third lies far off: the ray is inside the closed pair whichever
  // way a tie rule turns it.
  Scene two = parse(R"({"meshes": [{"positions": [[0,-1,0],[0,1,0],[-1,0,0],[1,0,0],[3,3,0],[4,3,0],[3,4,0]],
    "triangles": [[0,1,2],[1,0,3],[4,5,6]]}], )" +
                    kCamera + "}");
  VisibilityReferee r2(two, CameraFrame(two.camera));
  h = r2.first_hit(2, 2);
  EXPECT_TRUE(h.edge_tie);
  EXPECT_EQ(h.candidates, (std::vector<uint32_t>{0, 1}));
  EXPECT_EQ(r2.judge(2, 2, 0, 1), Verdict::Tie);
  EXPECT_EQ(r2.judge(2, 2, 0, kNoPrim), Verdict::LeftRight);
  EXPECT_EQ(r2.judge(2, 2, kNoPrim, 1), Verdict::RightRight);
  EXPECT_EQ(r2.judge(2, 2, 2, 1), Verdict::RightRight);  // triangle 2 is nowhere near the ray
  EXPECT_EQ(r2.judge(2, 2, 2, kNoPrim), Verdict::BothWrong);
}

SideDescription side(SideKind kind, void (*set)(RenderOptions&) = nullptr) {
  SideDescription s{kind, {}};
  if (set) set(s.options);
  return s;
}
const SideDescription kRaycaster = side(SideKind::RayCaster);

// 5x5 frames agreeing everywhere but pixel (2, 2), where the left shows `pa` at depth `za`, the right `pb` at `zb`.
MismatchReport centre(const Scene& s, const SideFacts& sides, uint32_t pa, float za, uint32_t pb, float zb) {
  FrameBuffer a(5, 5), b(5, 5);
  const size_t i = a.index(2, 2);
  a.prim[i] = pa, b.prim[i] = pb;
  a.depth[i] = za, b.depth[i] = zb;
  a.color[i] = b.color[i] = glm::vec3(0.5f);
  return classify_mismatches(s, a, b, sides, 1);
}
constexpr size_t kCentre = 12;

// The plane z = 0 seen head on at depth 5: the same triangle at two depths.
TEST(MismatchPairs, TheSamePrimitiveAtAnotherDepthIsJudgedByTheExactDepth) {
  Scene s =
      parse(R"({"meshes": [{"positions": [[-2,-2,0],[2,-2,0],[0,2,0]], "triangles": [[0,1,2]]}], )" + kCamera + "}");
  // One float step apart: within both sides' rounding (the stored float alone is half a step each).
  MismatchReport r = centre(s, {kRaycaster, kRaycaster}, 0, 5.0f, 0, std::nextafter(5.0f, 6.0f));
  EXPECT_EQ(r.depth_mismatch, 0u);
  EXPECT_EQ(r.pixel[kCentre], MismatchClass::None);
  // A thousandth off on the right: a depth disagreement, the left side right.
  r = centre(s, {kRaycaster, kRaycaster}, 0, 5.0f, 0, 5.001f);
  EXPECT_EQ(r.depth_mismatch, 1u);
  EXPECT_EQ(r.kind[kCentre], Disagreement::Depth);
  EXPECT_EQ(r.verdict[kCentre], Verdict::LeftRight);
  EXPECT_EQ(r.by_kind[size_t(Disagreement::Depth)][size_t(Verdict::LeftRight)], 1u);
  EXPECT_EQ(r.pixel[kCentre], MismatchClass::Other);  // two double raycasters: no cause they could have
  const SideDescription in_float = side(SideKind::RayCaster, [](RenderOptions& o) { o.precision = Precision::Float; });
  r = centre(s, {in_float, kRaycaster}, 0, 5.001f, 0, 5.0f);
  EXPECT_EQ(r.verdict[kCentre], Verdict::RightRight);
  EXPECT_EQ(r.pixel[kCentre], MismatchClass::FloatArithmetic);
}

// A unit sphere at the origin: depth 4 at the centre. The right side 0.01 off.
TEST(MismatchPairs, ACurvedSurfaceIsTessellationOnlyWhereTheWrongSideTessellates) {
  Scene s = parse(R"({"spheres": [{"center": [0,0,0], "radius": 1}], )" + kCamera + "}");
  MismatchReport r = centre(s, {kRaycaster, kRaycaster}, 0, 4.0f, 0, 4.01f);
  EXPECT_EQ(r.pixel[kCentre], MismatchClass::RootFinding);
  EXPECT_EQ(r.verdict[kCentre], Verdict::LeftRight);
  r = centre(s, {kRaycaster, side(SideKind::Rasterizer)}, 0, 4.0f, 0, 4.01f);
  EXPECT_EQ(r.pixel[kCentre], MismatchClass::Tessellation);
  EXPECT_EQ(r.verdict[kCentre], Verdict::LeftRight);
  // The sphere missed on the right: a coverage disagreement, judged, and classed by the side again.
  r = centre(s, {kRaycaster, kRaycaster}, 0, 4.0f, kNoPrim, INFINITY);
  EXPECT_EQ(r.kind[kCentre], Disagreement::Coverage);
  EXPECT_EQ(r.verdict[kCentre], Verdict::LeftRight);
  EXPECT_EQ(r.pixel[kCentre], MismatchClass::RootFinding);
}

// Two planes 1e-4 apart; the right side shows the farther one: an order decision, whose cause is the wrong
// side's depth buffer format, float arithmetic, float vertices, or (an exact raycaster) its traversal.
TEST(MismatchPairs, TheWrongOrderIsDepthQuantizationOnlyWithADepthFormat) {
  Scene s = parse(R"({"meshes": [{"positions": [[-2,-2,0],[2,-2,0],[0,2,0],[-2,-2,1e-4],[2,-2,1e-4],[0,2,1e-4]],
    "triangles": [[0,1,2],[3,4,5]]}], )" +
                  kCamera + "}");
  auto right_wrong = [&](const SideDescription& right) {
    MismatchReport r = centre(s, {kRaycaster, right}, 1, 4.9999f, 0, 5.0f);
    EXPECT_EQ(r.verdict[kCentre], Verdict::LeftRight);
    EXPECT_EQ(r.kind[kCentre], Disagreement::Primitive);
    return r.pixel[kCentre];
  };
  EXPECT_EQ(right_wrong(side(SideKind::Rasterizer, [](RenderOptions& o) { o.depth_format = DepthFormat::Float; })),
            MismatchClass::DepthQuantization);
  EXPECT_EQ(right_wrong(side(SideKind::Rasterizer)), MismatchClass::Other);
  EXPECT_EQ(right_wrong(side(SideKind::Gl)), MismatchClass::FloatTransform);
  EXPECT_EQ(right_wrong(side(SideKind::RayCaster, [](RenderOptions& o) { o.precision = Precision::Float; })),
            MismatchClass::FloatArithmetic);
  EXPECT_EQ(right_wrong(kRaycaster), MismatchClass::Traversal);
}

}  // namespace
}  // namespace rastray
