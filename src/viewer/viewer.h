// rastray view: the classroom viewer's entry point. This header has no GL, GLFW or ImGui in it, so the CLI
// can include it in every build; run_viewer is defined only when build::kViewer is true.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/shading/render_options.h"
#include "common/step/student_trace.h"
#include "viewer/lesson.h"

namespace rastray::viewer {

// The intersection lab's pages, in the lecture's order, by the short names `--tab lab:NAME` takes (the lab tab
// holds its pages in this order; the CLI checks names against it in every build).
inline constexpr std::array<std::string_view, 18> kLabPages = {
    "interval",   "lineline", "earcut", "tritri2d",     "rayplane", "raytri",     "raysphere", "raybox",  "raytorus",
    "planeplane", "tritri3d", "boxbox", "spheresphere", "tetra",    "polyhedron", "concave",   "capsule", "bounds"};
inline bool is_lab_page(std::string_view name) {
  for (std::string_view p : kLabPages)
    if (p == name) return true;
  return false;
}

struct ViewerConfig {
  std::string scene;  // .json or .obj; empty: the built-in default scene
  std::string left = "raster";  // renderer of the left panel
  std::string right = "raytrace";  // renderer of the right panel
  int width = 0, height = 0;  // frame size; 0: the scene camera's
  int window_width = 0, window_height = 0;  // 0: fitted to the panels and the screen
  std::array<RenderOptions, 2> render;  // the left and right panels' options (--left-set / --right-set)
  float ui_scale = 0;  // 0: the monitor's content scale
  std::string diff_mode = "depth";  // the diff panel's mode first: depth, colour, mismatch or referee (who is right)
  std::string show_left = "colour", show_right = "colour";  // what each panel shows first: colour, depth, ids, cost
  int structure_depth = -1;  // >= 0: the structure overlay on from the start, tree nodes at this depth

  // Screenshot mode: wait for the renders, draw `frames` frames, save the window as a PNG (and a JSON
  // sidecar beside it with the panel rectangles), then exit.
  std::string screenshot;
  std::vector<std::string> inputs;  // the run's input files (the scene's, the lessons'): no screenshot replaces one
  int frames = 3;
  int64_t step_outer = -1;  // >= 0: open in stepping mode, both loops advanced this many outer steps
  bool lockstep = false;  // stepping: the right loop follows the left by work
  // A student's trace (--left-trace FILE, read and checked by the CLI): the left panel replays it while
  // stepping, beside the right's naive loop of the same order (docs/grading.md).
  std::string left_trace;
  std::vector<TraceEvent> left_trace_events;
  std::string tab = "compare";  // "compare", "playground" or "lab": the tab shown first
  std::string playground_test;  // the playground's test shown first (its name, lower case; empty: the first)
  // The intersection lab's page shown first (kLabPages; empty: the first) and its preset. In
  // screenshot mode "all" shoots every page, default then stiff, to FILE-PAGE.png and FILE-PAGE-stiff.png.
  std::string lab_page;
  bool lab_stiff = false;
  // The rate check (screenshot mode): orbit the camera this many times by 5 degrees, as a mouse drag does,
  // waiting for each re-render, and report the renderers' times.
  int orbit_steps = 0;
  int pin_x = -1, pin_y = -1;  // >= 0: the probe pinned on this pixel from the start
  std::vector<std::string> scene_folders;  // more folders of scenes for the scene menu (--scenes)
  // The lessons (the Lessons menu; Page Down / Page Up walk them) and the one to open with (-1: none). In
  // screenshot mode `lesson_all` shoots every lesson to FILE-NAME.png.
  std::vector<Lesson> lessons;
  int lesson = -1;
  int lesson_step = 0;  // the step it opens at (0: the first)
  bool lesson_all = false;
  bool present = false;  // the projector layout: no controls, the panels fill the window (key P toggles it)
  // Screenshot mode: shoot each lesson (or the one view) once per layout, to FILE[-NAME]-WxH[-present].png,
  // without rendering again between them (empty: once, in the window and layout above).
  struct ShotLayout {
    int width = 0, height = 0;
    bool present = false;
  };
  std::vector<ShotLayout> shot_layouts;
};

// Opens the window and runs until it is closed (or the screenshot is written). Returns the exit status:
// 0, 1 when the window or GL context cannot be made, 2 for bad input (scene, renderer names).
int run_viewer(const ViewerConfig& config);

}  // namespace rastray::viewer
