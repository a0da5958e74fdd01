// Every renderer by name: raster, raster-naive, raytrace, raytrace-naive (and gl when built with OSMesa).
#pragma once
#include <string>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"

namespace rastray {

struct RenderRun {
  std::string renderer;
  FrameBuffer frame;
  double time_s = 0;  // the renderer's own work: acceleration structures and its loop
  std::vector<std::string> notes;  // what the renderer reports about itself (e.g. GL depth bits)
};

// The names `--renderer`, `--left`, `--right` accept in this build.
std::vector<std::string> renderer_names();
bool is_renderer(const std::string& name);
// Renders with the named renderer; throws InputError for an unknown or unavailable name.
RenderRun render_with(const std::string& name, const Scene& scene, const RenderOptions& options);

}  // namespace rastray
