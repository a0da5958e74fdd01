#include "renderers/renderers.h"
#include "renderers/supersample.h"

#include <algorithm>
#include <chrono>

#include "common/util/errors.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"
#include "rastray/build_features.h"
#ifdef RASTRAY_HAVE_GLREF
#include "glref/glref.h"
#endif

namespace rastray {

std::vector<std::string> renderer_names() {
  std::vector<std::string> names = {"raster", "raster-naive", "raytrace", "raytrace-naive"};
  if (build::kGlRef) names.push_back("gl");
  return names;
}

bool is_renderer(const std::string& name) {
  auto names = renderer_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

RenderRun render_with(const std::string& name, const Scene& scene, const RenderOptions& options) {
  if (options.samples_per_pixel > 1) return render_supersampled(name, scene, options);
  RenderRun run;
  run.renderer = name;
  auto start = std::chrono::steady_clock::now();
  if (name == "raster") {
    run.frame = raster::render_fast(scene, options);
  } else if (name == "raster-naive") {
    run.frame = raster::render_naive(scene, options);
  } else if (name == "raytrace") {
    run.frame = raytrace::render_fast(scene, options);
  } else if (name == "raytrace-naive") {
    run.frame = raytrace::render_naive(scene, options);
  } else if (name == "gl") {
#ifdef RASTRAY_HAVE_GLREF
    glref::GlFrame gl = glref::render(scene, options);
    run.frame = std::move(gl.frame);
    run.notes = std::move(gl.notes);
#else
    throw InputError("renderer 'gl': this build has no OSMesa (install libosmesa6-dev and rebuild)");
#endif
  } else {
    std::string list;
    for (const auto& n : renderer_names()) list += (list.empty() ? "" : ", ") + n;
    throw InputError("unknown renderer '" + name + "': expected one of " + list);
  }
  run.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace rastray
