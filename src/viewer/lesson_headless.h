// A lab or playground page drawn without a window, for `rastray lesson`'s handout: a Dear ImGui context of
// its own, the viewer's fonts and style, the page drawn as the viewer's tab draws it, and the draw data
// rasterized on the CPU (soft_imgui.h). No GL, no display.
#pragma once
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "common/image/framebuffer.h"
#include "common/image/image8.h"
#include "common/scene/scene.h"
#include "common/step/loop_cursor.h"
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

// The step's camera as the viewer turns it (CompareTab::turn_camera: the orbit camera turned 180 degrees
// across the frame's height, zoomed by wheel clicks), keeping the frame size.
Camera lesson_camera(const Camera& home, const LessonStep& step);
// The two loops of a stepping step advanced as the viewer's stepping session advances them (lockstep by
// work when the step says so); `use` sees both cursors (null for a renderer without one).
void step_loops_headless(std::shared_ptr<const Scene> scene, const LessonStep& step,
                         const std::function<void(const LoopCursor*, const LoopCursor*)>& use);
// The diff panel's "shadows" view (shadow_view.h): lit or in shadow on each side.
Image8 shadow_diff_picture(const FrameBuffer& left, const FrameBuffer& right);

}  // namespace rastray::viewer
