#include "viewer/viewer.h"

#include <malloc.h>
#include <algorithm>
#include <exception>
#include <iostream>

#include "common/util/errors.h"
#include "rastray/build_features.h"
#include "renderers/registry.h"
#include "viewer/scene_state.h"
#include "viewer/viewer_app.h"
#include "viewer/window.h"

namespace rastray::viewer {

namespace {
// Big enough for the controls and three panels at 1:1 with the probe below them, within the screen.
glm::ivec2 window_size_for(const ViewerConfig& config, const Scene& scene) {
  if (!config.shot_layouts.empty()) return {config.shot_layouts[0].width, config.shot_layouts[0].height};
  if (config.window_width > 0 && config.window_height > 0) return {config.window_width, config.window_height};
  float s = config.ui_scale > 0 ? config.ui_scale : 1.0f;
  int w = config.width > 0 ? config.width : scene.camera.width;
  int h = config.height > 0 ? config.height : scene.camera.height;
  glm::ivec2 want(int(360 * s) + 3 * w + 60, h + int(640 * s));
  want = glm::max(want, glm::ivec2(1200, 800));
  glm::ivec2 screen = Window::work_area();
  if (screen.x > 0 && screen.y > 0) want = glm::min(want, screen);
  return want;
}

// Every re-render allocates its frame, visibility buffer and shadow maps anew (tens of MB at 512x512).
// glibc hands blocks that large back to the kernel when freed, so each frame page-faults them in again
// (134 k faults over a 20-step orbit); kept in the heap instead, the next frame reuses them (35 k).
void keep_frame_buffers_in_the_heap() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest: blocks up to 32 MB come from the heap
  mallopt(M_TRIM_THRESHOLD, 512 << 20);  // and freed memory is not trimmed back below 512 MB of slack
}
}  // namespace

int run_viewer(const ViewerConfig& config) {
  for (const std::string& r : {config.left, config.right}) renderer_named(r);  // an unknown name: the CLI's InputError
  SceneState scene(ViewerApp::catalog_for(config));
  bool opened = config.scene.empty() ? scene.open(0) : scene.open_path(config.scene);
  if (!opened) throw InputError(scene.error());
  for (const std::string& w : scene.base()->warnings) std::cerr << one_line("warning: " + w) << "\n";
  glm::ivec2 size = window_size_for(config, *scene.base());
  keep_frame_buffers_in_the_heap();
  try {
    ViewerApp app(config, std::move(scene), size.x, size.y);
    return app.run();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    std::cerr << one_line(std::string("rastray view: ") + e.what()) << "\n";
    return 1;
  }
}

}  // namespace rastray::viewer
