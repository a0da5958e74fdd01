// The shadow referee (compare/shadow_truth.h) against an answer that shares no code with rastray: the
// 50-digit shadows scripts/exact_shadows.py (mpmath) computes for two stress scenes, kept in
// tests/stress/exact/ (docs/stiff_cases.md, case 26). torus_self_shadow is a torus that shadows itself, which
// the referee must test against its own surface; far_light has its light 1.46e8 away, where a shadow ray that
// skips a fraction of its way skips the wall's foot. A table cell is L (lit), S (shadowed), . (no test) or ?
// (within 1e-9 of deciding otherwise: not judged).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include "common/shading/primitive_hit.h"
#include "compare/mismatch.h"
#include "compare/shadow_truth.h"
#include "renderers/renderers.h"
#include "support/scenes.h"
#include "support/test_support.h"

namespace rastray {
namespace {

std::vector<std::string> exact_table(const std::string& scene) {
  std::ifstream in(test::source_dir() / "tests" / "stress" / "exact" / (scene + ".txt"));
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  return rows;
}

char cell(const std::vector<std::string>& table, int x, int y) { return table.at(size_t(y)).at(size_t(x)); }

// The referee's answer at pixel (x, y) in the table's letters: from the pixel centre's exact point on its
// primitive (the watertight test in double, as compare's classifier finds it).
char referee_cell(const Scene& scene, const ShadowTruth& truth, const CameraFrame& cam, int x, int y) {
  const geometry::Ray ray{cam.eye, cam.direction(x + 0.5, y + 0.5)};
  const geometry::RayTriangleTest test{RayTriangleMethod::Watertight, Precision::Double};
  std::optional<PrimitiveHit> best;
  for (uint32_t p = 0; p < scene.primitive_count(); ++p) {
    auto h = intersect_primitive(scene, test, p, ray, 0, INFINITY);
    if (h && (!best || h->t < best->t)) best = h;
  }
  if (!best) return '.';
  SurfaceHit s = surface_at(scene, *best, ray, cam);
  if (!needs_shadow_test(scene, scene.features(), s, 0)) return '.';
  return truth.blocked(s, 0) ? 'S' : 'L';
}

struct Agreement {
  int judged = 0, lit = 0, shadowed = 0, wrong = 0;
};

Agreement referee_against_table(const std::string& name) {
  Scene scene = test::stress_scene(name);
  const std::vector<std::string> table = exact_table(name);
  EXPECT_EQ(int(table.size()), scene.camera.height) << name << ": run scripts/exact_shadows.py";
  const CameraFrame cam(scene.camera);
  const ShadowTruth truth(scene);
  Agreement a;
  for (int y = 0; y < scene.camera.height && y < int(table.size()); ++y) {
    for (int x = 0; x < scene.camera.width; ++x) {
      const char exact = cell(table, x, y);
      if (exact != 'L' && exact != 'S') continue;
      ++a.judged;
      (exact == 'S' ? a.shadowed : a.lit) += 1;
      const char got = referee_cell(scene, truth, cam, x, y);
      a.wrong += got != exact;
      EXPECT_EQ(got, exact) << name << " pixel " << x << ", " << y;
    }
  }
  std::printf("%s: the referee against the table at %d pixels (%d lit, %d shadowed): %d differ\n", name.c_str(),
              a.judged, a.lit, a.shadowed, a.wrong);
  return a;
}

// The referee at every decided pixel: the torus's own shadow (it used to skip the pixel's own primitive) and
// the wall's foot under the far light (it used to skip the first 1e-9 of the way: 0.146 units there).
TEST(ExactShadows, TheRefereeAgreesWithMpmathAtEveryPixel) {
  for (const char* name : {"torus_self_shadow", "far_light"}) {
    Agreement a = referee_against_table(name);
    EXPECT_GT(a.shadowed, 100) << name;  // both scenes have a shadow worth judging
    EXPECT_GT(a.lit, 100) << name;
    EXPECT_EQ(a.wrong, 0) << name;
  }
}

struct Verdicts {
  int disputed = 0;  // shadow-class pixels the table decides
  int sided_with_exact = 0;  // of them, the verdict blames the side whose shadow differs from the table
};

// Left and right rendered with their options; every pixel the classifier puts in a shadow class (acne, leak,
// edge) where the table decides: the side the verdict calls right must show the table's shadow, the other not.
Verdicts judge(const std::string& name, const std::string& left, const RenderOptions& lo, const std::string& right,
               const RenderOptions& ro, const std::string& label) {
  Scene scene = test::stress_scene(name);
  const std::vector<std::string> table = exact_table(name);
  FrameBuffer a = render_with(left, scene, lo).frame, b = render_with(right, scene, ro).frame;
  MismatchReport r = classify_mismatches(scene, a, b, 2);
  Verdicts v;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const size_t i = a.index(x, y);
      const MismatchClass c = r.pixel[i];
      if (c != MismatchClass::ShadowAcne && c != MismatchClass::LightLeak && c != MismatchClass::ShadowEdge) continue;
      const char exact = cell(table, x, y);
      if (exact != 'L' && exact != 'S') continue;
      ++v.disputed;
      const bool a_right = (a.shadowed[i] & 1) == (exact == 'S'), b_right = (b.shadowed[i] & 1) == (exact == 'S');
      const Verdict expected = a_right && !b_right   ? Verdict::LeftRight
                               : b_right && !a_right ? Verdict::RightRight
                                                     : Verdict::BothWrong;
      v.sided_with_exact += r.verdict[i] == expected;
      EXPECT_EQ(int(r.verdict[i]), int(expected)) << name << " " << label << " pixel " << x << ", " << y;
    }
  }
  std::printf("%s, %s against %s: %d disputed shadow pixels decided by the table, %d verdicts side with it\n",
              name.c_str(), left.c_str(), label.c_str(), v.disputed, v.sided_with_exact);
  return v;
}

// The default raycaster against the naive root finders, which stop at the torus's own surface or wander off:
// the referee must side with the exact shadow at every disputed pixel (it blamed the default side at all of
// them when it skipped the pixel's own primitive).
TEST(ExactShadows, SelfShadowVerdictsSideWithMpmath) {
  RenderOptions exact;
  exact.threads = 2;
  for (geometry::RootFinder finder : {geometry::RootFinder::March, geometry::RootFinder::Newton}) {
    RenderOptions naive = exact;
    naive.roots.method = finder;
    const std::string label = "raytrace root-finder=" + std::string(name_of(finder, kRootFinderNames));
    Verdicts v = judge("torus_self_shadow", "raytrace", exact, "raytrace", naive, label);
    EXPECT_GT(v.disputed, 20) << label;
    EXPECT_EQ(v.sided_with_exact, v.disputed) << label;
  }
}

// The far light: the raycaster lights no pixel the exact shadow finds blocked, and the verdicts against the
// shadow map (which a light this far defeats) and against a 1e-7 fixed epsilon side with the exact shadow.
TEST(ExactShadows, FarLightLeaksNothingAndVerdictsSideWithMpmath) {
  Scene scene = test::stress_scene("far_light");
  const std::vector<std::string> table = exact_table("far_light");
  RenderOptions o;
  o.threads = 2;
  FrameBuffer rt = render_with("raytrace", scene, o).frame;
  int leaks = 0, acne = 0;
  for (int y = 0; y < rt.height; ++y) {
    for (int x = 0; x < rt.width; ++x) {
      const bool dark = rt.shadowed[rt.index(x, y)] & 1;
      leaks += cell(table, x, y) == 'S' && !dark;
      acne += cell(table, x, y) == 'L' && dark;
    }
  }
  std::printf("far_light, raytrace: %d pixels lit where the table is shadowed, %d dark where it is lit\n", leaks, acne);
  EXPECT_EQ(leaks, 0);
  EXPECT_EQ(acne, 0);
  RenderOptions fixed = o;
  fixed.shadow_offset = ShadowOffset::Epsilon;
  fixed.shadow_epsilon = 1e-7;
  fixed.shadow_epsilon_scaled = false;
  for (const auto& [name, right, label] : {std::tuple<std::string, RenderOptions, std::string>{"raster", o, "raster"},
                                           {"raytrace", fixed, "raytrace shadow-epsilon=1e-7 (fixed)"}}) {
    Verdicts v = judge("far_light", "raytrace", o, name, right, label);
    EXPECT_EQ(v.sided_with_exact, v.disputed) << label;
  }
}

}  // namespace
}  // namespace rastray
