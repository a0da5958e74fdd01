// A lab or playground page drawn without a window, for `rastray lesson`'s handout: a Dear ImGui context of
// its own, the viewer's fonts and style, the page drawn as the viewer's tab draws it, and the draw data
// rasterized on the CPU (soft_imgui.h). No GL, no display.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "common/image/image8.h"
#include "viewer/lesson.h"

namespace rastray::viewer {

struct PageShot {
  Image8 image;
  nlohmann::json numbers = nlohmann::json::object();  // the lab page's readout (lab tab only)
  nlohmann::json inputs = nlohmann::json::object();  // its handles
  std::string title;
};

// The step's page (tab "lab" or "playground") in a `width` x `height` picture at UI scale `ui_scale`. Throws
// InputError when the step sets a handle the page does not have.
PageShot draw_page_headless(const LessonStep& step, int width, int height, float ui_scale);

}  // namespace rastray::viewer
