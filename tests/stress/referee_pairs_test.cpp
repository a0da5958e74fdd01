// The referee between two raycasters, rendered: classes true for the pair (root finding, float arithmetic,
// traversal; never tessellation, a depth buffer format or float vertices, which neither side has), and a
// verdict on every disagreement, the same primitive at another depth included. The torus view of
// assets/scenes/torus.json scaled by 1e6 with the right side's root finder sturm (wrong roots there as the
// finder stands; the checks hold as well once it is fixed), newton (it lands on the far root of the tube: a
// depth disagreement on one primitive, whatever happens to sturm) and march with 16 steps; and
// stress/offset_1e7.json with the left side in float. Before: every one of these pixels on a curved
// surface was "tessellation" (sturm 3 991 at 160x120, newton 114 with no verdict), the float pair's
// same-primitive depths "depth buffer format" (6 998).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/scene/camera.h"
#include "common/scene/load/scene_loader.h"
#include "compare/mismatch.h"
#include "renderers/renderers.h"
#include "renderers/side_description.h"
#include "support/scenes.h"
#include "support/test_support.h"

namespace rastray {
namespace {

// assets/scenes/torus.json with every length scaled by k, at 160x120.
Scene torus_scaled(double k) {
  std::ifstream in(test::asset("scenes/torus.json"));
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json s = nlohmann::json::parse(text.str());
  auto scale = [k](nlohmann::json& v) {
    for (auto& c : v) c = c.get<double>() * k;
  };
  nlohmann::json& cam = s["camera"];
  scale(cam["eye"]), scale(cam["target"]);
  cam["near"] = cam["near"].get<double>() * k, cam["far"] = cam["far"].get<double>() * k;
  cam["width"] = 160, cam["height"] = 120;
  for (auto& m : s["meshes"]) scale(m["corner"]), scale(m["u"]), scale(m["v"]);
  for (auto& t : s["tori"]) {
    scale(t["center"]);
    t["major_radius"] = t["major_radius"].get<double>() * k, t["minor_radius"] = t["minor_radius"].get<double>() * k;
  }
  for (auto& l : s["lights"]) scale(l["position"]);
  return parse_scene_json(s.dump(), ".", "torus_1e6.json");
}

struct Pair {
  MismatchReport report;
  FrameBuffer left, right;
};
Pair raycasters(const Scene& s, const RenderOptions& left, const RenderOptions& right) {
  Pair p{{}, render_with("raytrace", s, left).frame, render_with("raytrace", s, right).frame};
  p.report = classify_mismatches(s, p.left, p.right,
                                 {side_description("raytrace", left), side_description("raytrace", right)}, 2);
  return p;
}

// What holds for every pair of raycasters: no class that needs what neither has, and every pixel where they
// show different primitives, or one at depths beyond both bounds, has a verdict.
void expect_raycaster_classes(const Pair& p, const char* what) {
  const MismatchReport& r = p.report;
  for (MismatchClass c : {MismatchClass::Tessellation, MismatchClass::DepthQuantization, MismatchClass::FloatTransform})
    EXPECT_EQ(r.count[size_t(c)], 0u) << what << ": " << kMismatchNames[size_t(c)];
  for (size_t i = 0; i < r.pixel.size(); ++i)
    if (p.left.prim[i] != p.right.prim[i] || r.kind[i] == Disagreement::Depth)
      EXPECT_NE(r.verdict[i], Verdict::None) << what << ": pixel " << i;
}

RenderOptions finder(geometry::RootFinder method, int steps = 256) {
  RenderOptions o;
  o.threads = 2;
  o.roots.method = method;
  o.roots.max_steps = steps;
  return o;
}

TEST(RefereePairs, TwoRootFindersAreToldApartByRootFinding) {
  const Scene s = torus_scaled(1e6);
  const RenderOptions isolate = finder(geometry::RootFinder::Isolate);
  Pair sturm = raycasters(s, isolate, finder(geometry::RootFinder::Sturm));
  expect_raycaster_classes(sturm, "sturm");
  // The default finder against the long-double reference: never the wrong side.
  EXPECT_EQ(sturm.report.verdicts[size_t(Verdict::RightRight)] + sturm.report.verdicts[size_t(Verdict::BothWrong)], 0u);
  Pair newton = raycasters(s, isolate, finder(geometry::RootFinder::Newton));
  expect_raycaster_classes(newton, "newton");
  EXPECT_GT(newton.report.depth_mismatch, 50u);  // 114 as measured: the far root of the tube
  EXPECT_EQ(newton.report.by_kind[size_t(Disagreement::Depth)][size_t(Verdict::LeftRight)],
            newton.report.depth_mismatch);
  EXPECT_EQ(newton.report.count[size_t(MismatchClass::RootFinding)], newton.report.depth_mismatch);
  Pair march = raycasters(s, isolate, finder(geometry::RootFinder::March, 16));
  expect_raycaster_classes(march, "march");
  EXPECT_GT(march.report.count[size_t(MismatchClass::RootFinding)], 100u);  // 1 899 as measured
  EXPECT_EQ(march.report.verdicts[size_t(Verdict::RightRight)], 0u);
}

TEST(RefereePairs, AFloatRaycasterFarFromTheOriginIsFloatArithmetic) {
  const Scene s = test::stress_scene("offset_1e7");
  RenderOptions in_float, in_double;
  in_float.threads = in_double.threads = 2;
  in_float.precision = Precision::Float;
  Pair p = raycasters(s, in_float, in_double);
  expect_raycaster_classes(p, "float");
  EXPECT_GT(p.report.count[size_t(MismatchClass::FloatArithmetic)], 1000u);  // 2 256 as measured
  EXPECT_EQ(p.report.count[size_t(MismatchClass::RootFinding)], 0u);  // the sphere is hit in double on both
  // Where they show different primitives the double side is right.
  for (Disagreement k : {Disagreement::Coverage, Disagreement::Primitive})
    EXPECT_EQ(p.report.by_kind[size_t(k)][size_t(Verdict::LeftRight)], 0u) << kDisagreementNames[size_t(k)];
}

}  // namespace
}  // namespace rastray
