#include "renderers/supersample.h"

#include <cmath>

#include "common/image/frame_limits.h"
#include "common/scene/scene_memory.h"
#include "common/util/errors.h"

namespace rastray {

RenderRun render_supersampled(const std::string& name, const Scene& scene, const RenderOptions& options) {
  int s = int(std::lround(std::sqrt(double(options.samples_per_pixel))));
  if (s * s != options.samples_per_pixel || s > 16)
    throw InputError("--spp " + std::to_string(options.samples_per_pixel) + ": expected 1, 4, 16, 64, 256");
  // The samples' frame and the scene's copy that renders it, refused before either is made: the pixel-centre
  // pass's frame and the scene are held beside them.
  const int w = scene.camera.width, h = scene.camera.height;
  const uint64_t held = bytes_plus(scene_bytes(scene), frame_bytes(w, h));
  const std::string at = "--spp " + std::to_string(options.samples_per_pixel) + " at " + std::to_string(w) + "x" +
                         std::to_string(h) + ": the samples' frame of " + std::to_string(w * s) + "x" +
                         std::to_string(h * s);
  if (std::string problem = frame_size_problem(w * s, h * s, options.memory); !problem.empty())
    throw InputError(at + " " + problem);
  options.memory.check(bytes_plus(frame_bytes(w * s, h * s), scene_bytes(scene)), at, "with its copy of the scene",
                       held);
  RenderOptions one = options;
  one.samples_per_pixel = 1;
  RenderRun run = render_with(name, scene, one);  // the pixel-centre pass: depth, ids, counters
  Scene fine = scene;
  fine.camera.width *= s;
  fine.camera.height *= s;
  RenderRun big = render_with(name, fine, one);
  // Box filter: each pixel is the mean of its s x s samples (sample (i, j) at (x + (i + 0.5)/s, ...)).
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      glm::vec3 sum(0);
      for (int j = 0; j < s; ++j)
        for (int i = 0; i < s; ++i) sum += big.frame.color[big.frame.index(x * s + i, y * s + j)];
      run.frame.color[run.frame.index(x, y)] = sum / float(s * s);
    }
  }
  run.frame.counters += big.frame.counters;
  run.time_s += big.time_s;
  for (StageTime& t : big.frame.stages) run.frame.stages.push_back({"samples: " + t.name, t.seconds});
  run.notes.push_back(std::to_string(options.samples_per_pixel) +
                      " samples per pixel (colour); depth and ids at centres");
  return run;
}

}  // namespace rastray
