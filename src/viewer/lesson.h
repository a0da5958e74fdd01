// A lesson: one part of the lecture as a script of steps (docs/lessons.md). Each step is the whole state
// of the viewer at that point -- the one before, changed where the step's fields say -- with one or two
// sentences and a call-out: the number that matters, in large type. The command line reads the files
// (cli/lessons.h); the viewer plays them (lesson_player.h); `rastray lesson` renders them headless.
// No GL, GLFW or ImGui here: the CLI includes it in every build.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "common/shading/render_options.h"

namespace rastray::viewer {

// The number that matters at a step: a named quantity of the step's numbers (lesson_numbers.h), shown with
// its words and unit, and with `before` the previous step's value first ("54 271 → 12").
struct Callout {
  std::string value;  // the quantity's name, a path: "mismatch_classes.shadow_acne", "lab.textbook error (ulps)"
  std::string words;  // what it is, for the class: "acne pixels"
  std::string unit;  // after the number ("px", "ulps"); may be empty
  bool before = false;
};

// A part of the picture to look at: a rectangle of frame pixels (x0, y0, x1, y1 inclusive) and/or one
// mismatch class of the referee, drawn over the panels.
struct Highlight {
  int x0 = -1, y0 = -1, x1 = -1, y1 = -1;  // x0 < 0: no rectangle
  std::string mismatch_class;  // empty: none (kMismatchNames otherwise)
  bool any() const { return x0 >= 0 || !mismatch_class.empty(); }
  bool operator==(const Highlight&) const = default;
};

// One step's state, complete (inherited fields resolved).
struct LessonStep {
  std::string caption;  // one or two sentences
  bool has_callout = false;
  Callout callout;
  std::string tab = "compare";  // "compare", "playground" or "lab"
  std::string page;  // the playground's test or the lab's page
  bool lab_stiff = false;
  // Lab handles set after the preset: (name, coordinates), as the page's sidecar "inputs" names them.
  std::vector<std::pair<std::string, std::vector<double>>> lab_inputs;
  std::string scene;  // a path; empty: the built-in default scene
  std::string left = "raster", right = "raytrace";
  int width = 0, height = 0;  // 0: the scene camera's
  std::array<RenderOptions, 2> render;  // left, right
  std::vector<std::string> set, left_set, right_set;  // the settings as written (for `rastray compare`)
  std::string diff_mode = "depth", show_left = "colour", show_right = "colour";
  int structure_depth = -1;
  int64_t step_outer = -1;  // >= 0: stepping, both loops advanced this many outer steps
  bool lockstep = false;
  int pin_x = -1, pin_y = -1;  // >= 0: the probe pinned there
  // The camera from the scene's home view: turned about the up axis and up or down (degrees), and moved
  // toward the target by this many mouse-wheel clicks (negative: away).
  double camera_yaw = 0, camera_pitch = 0, camera_zoom = 0;
  Highlight highlight;

  bool camera_turned() const { return camera_yaw != 0 || camera_pitch != 0 || camera_zoom != 0; }
  // Does going from this step to `next` need new renders (not only a new caption, call-out, probe or highlight)?
  bool same_render(const LessonStep& next) const;
};

struct Lesson {
  std::string name;  // what --lesson takes: the file's name without its number and .json
  std::string title;  // a short title, for the menu and the caption line
  std::string file;  // where it was read from
  std::vector<LessonStep> steps;  // at least one
};

// The quantities a caption quotes: each "{PATH}" in it ("{diff.covered_a}"), in order (lesson_numbers.h's
// filled_caption puts the step's numbers in their place).
inline std::vector<std::string> caption_quantities(const std::string& caption) {
  std::vector<std::string> out;
  for (size_t open = caption.find('{'); open != std::string::npos; open = caption.find('{', open + 1)) {
    size_t close = caption.find('}', open);
    if (close == std::string::npos) break;
    out.push_back(caption.substr(open + 1, close - open - 1));
  }
  return out;
}

inline bool LessonStep::same_render(const LessonStep& n) const {
  return tab == n.tab && page == n.page && lab_stiff == n.lab_stiff && lab_inputs == n.lab_inputs && scene == n.scene &&
         left == n.left && right == n.right && width == n.width && height == n.height && render == n.render &&
         diff_mode == n.diff_mode && show_left == n.show_left && show_right == n.show_right &&
         structure_depth == n.structure_depth && step_outer == n.step_outer && lockstep == n.lockstep &&
         camera_yaw == n.camera_yaw && camera_pitch == n.camera_pitch && camera_zoom == n.camera_zoom;
}

}  // namespace rastray::viewer
