#include "viewer/naive_bands.h"

#include "common/util/parallel.h"
#include "raster/naive_loop.h"
#include "raytrace/pixel_loop.h"

namespace rastray::viewer {

NaiveBands::NaiveBands(const Scene& scene, const RenderOptions& options, bool rasterizer)
    : scene_(scene),
      options_(options),
      rasterizer_(rasterizer),
      cam_(scene.camera),
      features_(scene.features()),
      workers_(resolve_threads(options.threads)),
      frame_(scene.camera.width, scene.camera.height, scene.background) {
  if (rasterizer_) best_.resize(size_t(frame_.width) * frame_.height);
}

void NaiveBands::render_rows(int y0, int y1) {
  std::vector<Counters> counters(static_cast<size_t>(workers_));
  const int width = frame_.width;
  if (rasterizer_) {
    geometry::RayTriangleTest test{options_.ray_triangle, options_.precision};
    const uint32_t prims = uint32_t(scene_.primitive_count());
    const std::vector<float> all_lit(scene_.lights.size(), 1.0f);
    parallel_for(size_t(y1 - y0), 1, workers_, [&](size_t r0, size_t r1, int worker) {
      for (size_t r = r0; r < r1; ++r) {
        const int y = y0 + int(r);
        // render_naive's loop on a band of one row: for each primitive, each pixel of the row.
        for (uint32_t p = 0; p < prims; ++p)
          for (int x = 0; x < width; ++x)
            raster::test_pixel(scene_, test, cam_, p, x, y, best_[size_t(y) * width + x], counters[size_t(worker)]);
        // A preview of the row: every light reaching it (the shadow pass comes after the loop).
        for (int x = 0; x < width; ++x) {
          size_t i = size_t(y) * width + x;
          if (!best_[i]) continue;
          SurfaceHit surface = surface_at(scene_, *best_[i], camera_ray(cam_, x, y), cam_);
          raster::write_pixel(scene_, cam_, options_.texture_filter, *best_[i], surface, all_lit, i, frame_);
        }
      }
    });
  } else {
    raytrace::AllPrimitives every{scene_};
    parallel_for(size_t(y1 - y0), 1, workers_, [&](size_t r0, size_t r1, int worker) {
      std::vector<float> visible(scene_.lights.size());
      for (size_t r = r0; r < r1; ++r)
        for (int x = 0; x < width; ++x)
          raytrace::trace_pixel(scene_, features_, cam_, every, options_, x, y0 + int(r), frame_,
                                counters[size_t(worker)], visible);
    });
  }
  for (const Counters& k : counters) frame_.counters += k;
}

void NaiveBands::finish() {
  if (rasterizer_) raster::finish_naive(scene_, options_, best_, frame_);
}

}  // namespace rastray::viewer
