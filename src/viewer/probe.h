// The probe: what each loop computed at one pixel, recomputed for that pixel alone (cheap: one pixel's
// work) from the scene and camera the panel's frame was rendered with, by the renderer's own explainer
// (renderers/registry.h):
//   rasterizer (fast): the screen triangles whose edge functions cover the pixel centre, the three edge
//     values (opposite vertex 0, 1, 2, scaled so inside >= 0), the perspective-correct depth and barycentrics;
//   ray-testing loops (raytrace, raytrace-naive, raster-naive): the closest hit t, its barycentrics and depth,
//     and how many primitives (and BVH nodes) the ray was tested against;
//   and for each light the shadow test at the surface: the shadow ray (origin, its offset, t range, the
//     nearest occluder) or the shadow-map lookup (face, texel, stored and compared depth, bias, normal offset).
#pragma once
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>

#include "common/image/framebuffer.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"
#include "common/step/pixel_probe.h"

namespace rastray::viewer {

struct PixelProbe {
  int x = -1, y = -1;
  std::string renderer;
  // What the frame holds there.
  float depth = kNoDepth;
  uint32_t prim = kNoPrim;
  glm::vec3 color{0};
  // What the loop computed there, recomputed.
  std::optional<EdgeProbe> edges;
  std::optional<RayProbe> ray;
  std::vector<ShadowProbe> shadows;  // per light: the shadow ray or the shadow-map lookup at the surface
  // The frame's cost maps there (FrameBuffer::cost), per kind; nothing for a kind not recorded.
  std::array<std::optional<uint32_t>, kCostKinds> cost;
  std::string note;  // e.g. why nothing could be recomputed
};

class Prober {
 public:
  // The probe of `renderer`'s `frame`, rendered from `scene` with `options`, at pixel (x, y).
  PixelProbe probe(const std::string& renderer, const std::shared_ptr<const Scene>& scene, const RenderOptions& options,
                   const FrameBuffer& frame, int x, int y);

 private:
  // One explainer per renderer, kept while the scene object (each camera change makes a new one) and
  // the options stay: it may hold the renderer's triangles or BVH.
  struct Cached {
    std::string renderer;
    std::shared_ptr<const Scene> scene;
    RenderOptions options;
    std::unique_ptr<PixelExplainer> explainer;
  };
  std::vector<Cached> cache_;
};

}  // namespace rastray::viewer
