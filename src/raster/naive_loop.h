// The naive rasterizer's loop body, shared by render_naive, its cursor and its progressive rows: one primitive
// against the ray of one pixel, the z-buffer kept in the ray parameter t; after the loop, the visible surfaces,
// the shadow pass (loops swapped as well) and shading. The loops themselves are in raster_naive.cpp.
#pragma once
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/scene/camera.h"
#include "common/scene/scene.h"
#include "common/shading/frame_context.h"
#include "common/shading/primitive_hit.h"
#include "common/shading/render_options.h"
#include "common/shading/surface.h"

namespace rastray::raster {

// Per pixel, the closest hit so far: the naive rasterizer's z-buffer.
using HitBuffer = std::vector<std::optional<PrimitiveHit>>;

struct NaiveTest {
  bool hit = false;  // the ray hits the primitive within (near, the pixel's closest t so far)
  bool passed = false;  // and it is closer: it replaced the pixel's hit
  double t = std::numeric_limits<double>::quiet_NaN();
};

// The inner iteration: primitive `prim` against the ray of pixel (x, y), keeping the closer hit in `best`.
inline NaiveTest test_pixel(const FrameContext& f, uint32_t prim, int x, int y, std::optional<PrimitiveHit>& best,
                            Counters& k) {
  const PrimaryRay r = primary_ray(f.cam, x, y);
  const geometry::Ray& ray = r.ray;
  ++k.intersection_tests;
  // The whole near-far range, then the depth test in t by closer() (equal t: the lower id), as the raycasters:
  // the winner never depends on the order the primitives come in.
  auto h = intersect_primitive(f.scene, f.test, prim, ray, r.t_min, r.t_max);
  // The slide's slip --slip no-depth-write: the depth test reads a depth nobody wrote, so every hit passes.
  const bool depth_written = f.options.slip != LoopSlip::NoDepthWrite;
  if (h && (!best || !depth_written || closer(f.scene, f.test, ray, *h, *best))) {
    best = h;
    ++k.depth_tests_passed;
    return {true, true, h->t};
  }
  NaiveTest miss;
  if (h) miss = {true, false, h->t};
  return miss;
}

// The loop over primitives [first, count), for each pixel of rows [y0, y1), into `best` (raster_naive.cpp).
// With `primary_tests` (a cost map, one count per pixel), each pixel's ray tests are counted there too.
void naive_visibility_rows(const FrameContext& f, int y0, int y1, uint32_t first, HitBuffer& best, Counters& k,
                           uint32_t* primary_tests = nullptr);
// The same for every row: each worker owns a band of rows and runs the whole loop order on it.
void naive_visibility(const FrameContext& f, uint32_t first, HitBuffer& best, Counters& counters,
                      uint32_t* primary_tests = nullptr);

// Colour, depth and primitive of pixel i from its hit, its surface and the lights that reach it.
void write_pixel(const FrameContext& f, const PrimitiveHit& hit, const SurfaceHit& surface,
                 std::span<const float> light_visible, size_t i, FrameBuffer& frame);

// After the loop, for every covered pixel: the visible surface; the shadow pass (for each light, for each
// primitive, for each pixel still lit, rows in parallel); shading. Adds its counts to frame.counters.
// Returns the light visibility, pixel-major: [i * lights + l] is 1 when light l reaches pixel i, else 0.
// With `shadow_tests` (a cost map), each pixel's shadow-ray tests are counted there too.
std::vector<float> finish_naive(const FrameContext& f, const HitBuffer& best, FrameBuffer& frame,
                                uint32_t* shadow_tests = nullptr);

}  // namespace rastray::raster
