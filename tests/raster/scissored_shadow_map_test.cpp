// The cube shadow maps rendered only over the texels the visible points look up (a scissor per face, faces
// nobody looks up not rendered): every lookup shading makes must read what the whole map holds there, so the
// shaded frame is bit for bit the frame of whole maps.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "common/shading/drawn_triangles.h"
#include "common/shading/primitive_hit.h"
#include "raster/deferred_shading.h"
#include "raster/raster.h"
#include "raster/zbuffer.h"
#include "support/scenes.h"

namespace rastray::raster {
namespace {

// A scene's camera pass, as render_fast draws it.
struct CameraPass {
  CameraFrame cam;
  Features features;
  std::vector<RasterTriangle> triangles;
  VisibilityBuffer vb;
};
CameraPass camera_pass(const Scene& scene, const RenderOptions& options) {
  CameraPass p{CameraFrame(scene.camera), scene.features(), {}, {}};
  p.triangles = raster_triangles(scene, p.cam, options);
  Counters k;
  p.vb = rasterize({p.triangles, p.cam, options.threads, false, pixel_rules(options)}, k);
  return p;
}

// Scenes with shadows at a few sizes and with options that move the lookups (the normal offset, the map size).
struct Case {
  std::string scene;
  int width, height;
  double normal_offset;
  int map_size;
};
std::vector<Case> cases() {
  std::vector<Case> out;
  for (const std::string& name : test::asset_scene_names()) {
    out.push_back({name, 96, 72, 1.5, 0});
    out.push_back({name, 61, 47, 0.0, 97});
    out.push_back({name, 128, 128, 6.0, 300});
  }
  return out;
}

RenderOptions options_of(const Case& c) {
  RenderOptions o;
  o.shadow_normal_offset = c.normal_offset;
  o.shadow_map_size = c.map_size;
  return o;
}

TEST(ScissoredShadowMaps, EveryLookupReadsWhatTheWholeMapHolds) {
  size_t lookups = 0, kept = 0, whole = 0;
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.scene + " " + std::to_string(c.width) + "x" + std::to_string(c.height));
    const Scene scene = test::asset_scene(c.scene, c.width, c.height);
    const RenderOptions options = options_of(c);
    const CameraPass p = camera_pass(scene, options);
    Counters k;
    const ShadowMaps full = build_shadow_maps(scene, p.features, p.triangles, options, k);
    const LookedUpFrom from{p.cam, p.vb};
    const ShadowMaps cut = build_shadow_maps(scene, p.features, p.triangles, options, k, &from);
    for (size_t i = 0; i < p.vb.source.size(); ++i) {
      if (p.vb.source[i] == kNoPrim) continue;
      auto [surface, point] = shading_point(scene, p.cam, p.triangles[p.vb.source[i]], p.vb.bary[i]);
      for (size_t l = 0; l < scene.lights.size(); ++l) {
        if (!full[l] || !needs_shadow_test(scene, p.features, surface, l)) continue;
        const glm::dvec3 n(surface.geometric_normal);
        const CubeShadowMap::Lookup a = full[l]->lookup(point, n, options.shadow_bias, options.shadow_normal_offset);
        const CubeShadowMap::Lookup b = cut[l]->lookup(point, n, options.shadow_bias, options.shadow_normal_offset);
        ASSERT_EQ(a.face, b.face) << "pixel " << i;
        ASSERT_EQ(a.x, b.x);
        ASSERT_EQ(a.y, b.y);
        ASSERT_EQ(a.stored, b.stored);
        ASSERT_EQ(a.lit, b.lit);
        ++lookups;
      }
    }
    for (size_t l = 0; l < scene.lights.size(); ++l)
      if (full[l]) {
        kept += cut[l]->texels_kept();
        whole += full[l]->texels_kept();
      }
  }
  EXPECT_GT(lookups, 10000u);  // the scenes do look shadows up
  EXPECT_LT(kept, whole / 2);  // and the scissor keeps well under half the texels (about a fifth today)
}

// The whole frame: the camera pass shaded with the scissored maps, and with whole maps (render_fast's).
TEST(ScissoredShadowMaps, FrameIsBitIdenticalToWholeMaps) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.scene + " " + std::to_string(c.width) + "x" + std::to_string(c.height));
    const Scene scene = test::asset_scene(c.scene, c.width, c.height);
    const RenderOptions options = options_of(c);
    const CameraPass p = camera_pass(scene, options);
    auto shaded = [&](const LookedUpFrom* from) {
      FrameBuffer f(c.width, c.height, scene.background);
      const ShadowMaps maps = build_shadow_maps(scene, p.features, p.triangles, options, f.counters, from);
      shade_visible_pixels({scene, p.cam, p.features, options, p.triangles, maps}, p.vb, f);
      return f;
    };
    const LookedUpFrom from{p.cam, p.vb};
    const FrameBuffer cut = shaded(&from), whole = shaded(nullptr);
    ASSERT_EQ(cut.color.size(), whole.color.size());
    EXPECT_EQ(0, std::memcmp(cut.color.data(), whole.color.data(), cut.color.size() * sizeof(glm::vec3)));
    EXPECT_EQ(0, std::memcmp(cut.depth.data(), whole.depth.data(), cut.depth.size() * sizeof(float)));
    // And render_fast's frame is that frame.
    const FrameBuffer fast = render_fast(scene, options);
    EXPECT_EQ(0, std::memcmp(fast.color.data(), whole.color.data(), fast.color.size() * sizeof(glm::vec3)));
  }
}

// The scissored pass itself: a rectangle of a view drawn alone holds, texel for texel, the whole view's depths.
TEST(ScissoredShadowMaps, ScissorKeepsTheWholeDrawsDepths) {
  const Scene scene = test::asset_scene("cornell_box", 90, 70);
  const CameraFrame cam(scene.camera);
  const std::vector<RasterTriangle> triangles = raster_triangles(scene, cam, RenderOptions{});
  Counters k;
  const VisibilityBuffer whole = rasterize({triangles, cam, 2, true}, k);
  for (const PixelRect r :
       {PixelRect{0, 0, 89, 69}, PixelRect{7, 3, 40, 61}, PixelRect{33, 33, 33, 33}, PixelRect{60, 10, 200, 300}}) {
    DrawJob job{triangles, cam, 2, true};
    job.scissor = &r;
    const VisibilityBuffer cut = rasterize(job, k);
    ASSERT_EQ(cut.x0, r.x0);
    ASSERT_EQ(cut.width, std::min(r.x1, 89) - r.x0 + 1);
    for (int y = cut.y0; y < cut.y0 + cut.height; ++y)
      for (int x = cut.x0; x < cut.x0 + cut.width; ++x) {
        ASSERT_EQ(whole.depth[whole.index(x, y)], cut.depth[cut.index(x, y)]) << x << "," << y;
        ASSERT_EQ(whole.source[whole.index(x, y)], cut.source[cut.index(x, y)]);
      }
  }
}

}  // namespace
}  // namespace rastray::raster
