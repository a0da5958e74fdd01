// The controls column of the side-by-side tab: scene, loops, image size, every renderer variant, the diff,
// and the classroom scale. It edits CompareSettings and says what changed; the tab acts on it.
#pragma once
#include <optional>
#include <string>

#include "common/scene/scene.h"
#include "viewer/compare_settings.h"
#include "viewer/scene_catalog.h"

namespace rastray::viewer {

struct OptionsChange {
  std::optional<size_t> scene;  // the picker chose this catalog entry
  bool rerender = false;  // loops, size or a renderer option changed
  bool reset_camera = false;
  bool show_changed = false;  // how panels are shown (no re-render needed)
  std::optional<float> ui_scale;
};

struct SceneSummary {
  size_t current = 0;  // catalog index of the open scene
  const Scene* scene = nullptr;
  std::string error;  // the last load failed: why
  bool camera_moved = false;
};

// depth_scale: the diff's depth scale in use (shown by the scale slider while it is automatic).
OptionsChange draw_options_panel(CompareSettings& settings, const SceneCatalog& catalog, const SceneSummary& summary,
                                 double depth_scale, float ui_scale);

}  // namespace rastray::viewer
