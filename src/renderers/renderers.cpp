#include "renderers/renderers.h"

#include <chrono>

#include "renderers/registry.h"
#include "renderers/supersample.h"

namespace rastray {

std::vector<std::string> renderer_names() {
  std::vector<std::string> names;
  for (const RendererEntry& e : renderer_table()) names.emplace_back(e.name);
  return names;
}

bool is_renderer(const std::string& name) { return find_renderer(name) != nullptr; }

RenderRun render_with(const std::string& name, const Scene& scene, const RenderOptions& options) {
  const RendererEntry& entry = renderer_named(name);  // an unknown name is refused before any work
  if (options.samples_per_pixel > 1) return render_supersampled(name, scene, options);
  RenderRun run;
  run.renderer = name;
  auto start = std::chrono::steady_clock::now();
  entry.render(scene, options, run);
  run.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // What no stage holds (the frame's allocation, a renderer that times no stages) is said too.
  const double rest = run.time_s - stage_sum(run.frame.stages);
  if (run.frame.stages.empty())
    run.frame.stages.push_back({"the whole loop", run.time_s});
  else if (rest > 0)
    run.frame.stages.push_back({"other", rest});
  return run;
}

}  // namespace rastray
