// The fast rasterizer's shading, shared by render_fast and its cursor: cube shadow maps for the lights that
// cast shadows, then one shading per covered pixel of the visibility buffer.
#pragma once
#include <memory>
#include <span>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/scene/camera.h"
#include "common/scene/scene.h"
#include "common/shading/drawn_triangles.h"
#include "common/shading/primitive_hit.h"
#include "common/shading/render_options.h"
#include "raster/shadow_map.h"
#include "raster/zbuffer.h"

namespace rastray::raster {

using ShadowMaps = std::vector<std::unique_ptr<CubeShadowMap>>;  // per light; null: no shadow map

// The covered pixels of a visibility buffer and the camera they were seen by: the points shading looks up.
struct LookedUpFrom {
  const CameraFrame& cam;
  const VisibilityBuffer& vb;
};

// A shadow map for each light that casts shadows, when the scene has shadows; counts into `counters`. With
// `from`, each face is rendered only over the texels that shading of from.vb's covered pixels will look up
// (a face none looks up: not at all); those texels hold the depths of the whole maps, so the frame is the same.
ShadowMaps build_shadow_maps(const Scene& scene, const Features& features, const std::vector<RasterTriangle>& triangles,
                             const RenderOptions& options, Counters& counters, const LookedUpFrom* from = nullptr);

// Per light (those with faces[l]), per face, a rectangle of texels holding every texel that shading of the
// covered pixels of from.vb looks up in *faces[l] (the smallest one holding those of every covered pixel).
std::vector<FaceRects> looked_up_texels(const Scene& scene, const std::vector<RasterTriangle>& triangles,
                                        const RenderOptions& options, const std::vector<const CubeFaces*>& faces,
                                        const LookedUpFrom& from);

struct DeferredShading {
  const Scene& scene;
  const CameraFrame& cam;
  const Features& features;
  const RenderOptions& options;
  const std::vector<RasterTriangle>& triangles;
  const ShadowMaps& shadow_maps;  // a light without a map is taken as reaching every point
};

// The surface a visibility-buffer sample of triangle t shows (barycentrics `bary`), and the point its shadow
// maps are looked up from (in double: as a float it would be 0.5 off at 10^7).
struct ShadingPoint {
  SurfaceHit surface;
  glm::dvec3 point;
};
ShadingPoint shading_point(const Scene& scene, const CameraFrame& cam, const RasterTriangle& t, glm::dvec2 bary);

// Covered pixel i of the visibility buffer: its surface, shadow-map lookups into visible[l] (1 lit, 0 in
// shadow), shading, and the write of colour, depth and primitive into the frame.
void shade_pixel(const DeferredShading& s, const VisibilityBuffer& vb, size_t i, std::span<float> visible,
                 FrameBuffer& frame, Counters& counters);

// Every covered pixel, rows in parallel; counts into frame.counters. When `visibility` is given it receives
// visible[] of every pixel, pixel-major ([i * lights + l]; 1 for uncovered pixels).
void shade_visible_pixels(const DeferredShading& s, const VisibilityBuffer& vb, FrameBuffer& frame,
                          std::vector<float>* visibility = nullptr);

}  // namespace rastray::raster
