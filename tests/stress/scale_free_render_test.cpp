// One view at three scales (assets/scenes/stress/torus_scale_*.json: torus.json's ring, thin torus and floor
// scaled by 1e-6, 1 and 1e6 about the origin) drawn by the raycaster with each root finder (issue 30). The
// finders work in each torus's own frame scaled to unit size, so the scene's unit does not reach them: each
// draws the three alike, and sturm at 1e6 draws what the default finder draws. Before, sturm's Sturm
// sequence dropped the quartic's leading coefficient at 1e6 (1e-24 of the constant) and the tori vanished.
#include <gtest/gtest.h>

#include <string>

#include "renderers/renderers.h"
#include "support/scenes.h"

namespace rastray {
namespace {

// The first primitive per pixel is what is compared: shadows off, they change only the colours.
FrameBuffer draw(const std::string& scene, const geometry::RootFinding& roots) {
  RenderOptions o;
  o.threads = 2;
  o.roots = roots;
  Scene s = test::stress_scene(scene, 160, 120);
  for (PointLight& l : s.lights) l.casts_shadows = false;
  return render_with("raytrace", s, o).frame;
}

// Pixels whose first primitive differs (the torus ids, the floor's, or none).
int differing(const FrameBuffer& a, const FrameBuffer& b) {
  int n = 0;
  for (size_t i = 0; i < a.prim.size(); ++i) n += a.prim[i] != b.prim[i];
  return n;
}
int covered(const FrameBuffer& f, uint32_t first_torus) {
  int n = 0;
  for (uint32_t p : f.prim) n += p != kNoPrim && p >= first_torus;
  return n;
}

TEST(ScaleFreeRender, SturmAt1e6WithinThreePixelsOfTheDefault) {
  const FrameBuffer isolate = draw("torus_scale_1e6", {});
  const FrameBuffer sturm = draw("torus_scale_1e6", {geometry::RootFinder::Sturm});
  // 3: the acceptance of issue 30. Measured: 0 (before the scaled frame: 3 473, the tori drawn on 607 of their
  // 4 080 pixels).
  EXPECT_LE(differing(isolate, sturm), 3);
  EXPECT_GT(covered(isolate, 2), 2000);  // the two tori (ids 2 and 3, after the floor's two triangles) are there
}

// Every finder and bound draws the view alike at 1e-6, 1 and 1e6, within 3 pixels of 19 200 (measured: 0).
// The scenes' float coordinates round differently at each scale, which moves a root by its condition times
// 2^-24 at most: no pixel centre of this view is that close to a silhouette. Newton without a bound is the
// exception it is there to show: started at the eye, it converges to whichever root its path leads to, and the
// rounding changes the path (measured: 2 and 3 pixels; allowed 10).
TEST(ScaleFreeRender, EveryFinderDrawsTheViewAlikeAtEveryScale) {
  for (const auto& [finder, name] : kRootFinderNames)
    for (const auto& [bound, bound_name] : kRootBoundNames) {
      const geometry::RootFinding roots{finder, bound};
      const FrameBuffer unit = draw("torus_scale_1", roots);
      const bool chaotic = finder == geometry::RootFinder::Newton && bound == geometry::RootBound::None;
      for (const char* scale : {"torus_scale_1e-6", "torus_scale_1e6"})
        EXPECT_LE(differing(unit, draw(scale, roots)), chaotic ? 10 : 3) << name << " " << bound_name << " " << scale;
    }
}

}  // namespace
}  // namespace rastray
