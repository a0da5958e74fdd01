// rastray view: the classroom viewer, when this build has it (build::kViewer says so; no #ifdef here).
#include <cstdio>
#include <iostream>
#include <memory>
#include <tuple>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/output_dir.h"
#include "common/errors.h"
#include "rastray/build_features.h"
#include "viewer/viewer.h"

namespace rastray::cli {

namespace {
struct ViewArgs {
  std::string scene, left = "raster", right = "raytrace", window, screenshot, tab = "compare", probe;
  int frames = 3, orbit_steps = 0;
  long long step_outer = -1;
  float ui_scale = 0;
  bool lockstep = false;
  CommonOptions common;
};

int run_view(ViewArgs& a) {
  if constexpr (!build::kViewer) {
    std::cerr << "rastray view: this rastray was built without the viewer (it needs GLFW, Dear ImGui and epoxy when "
                 "it is configured: install libglfw3-dev libimgui-dev libepoxy-dev, configure with RASTRAY_VIEWER=ON "
                 "and rebuild)\n";
    return 1;
  } else {
    resolve_common_options(a.common);
    if (!a.screenshot.empty()) check_output_file(a.screenshot);  // before a window opens and renders
    viewer::ViewerConfig c;
    c.scene = a.scene;
    c.left = a.left;
    c.right = a.right;
    if (!a.common.size.empty()) std::tie(c.width, c.height) = parse_size(a.common.size);
    if (!a.window.empty()) std::tie(c.window_width, c.window_height) = parse_size(a.window);
    c.render = a.common.render;
    c.ui_scale = a.ui_scale;
    c.screenshot = a.screenshot;
    c.frames = a.frames;
    c.step_outer = a.step_outer;
    c.lockstep = a.lockstep;
    c.tab = a.tab.substr(0, a.tab.find(':'));
    if (a.tab.find(':') != std::string::npos) c.playground_test = a.tab.substr(a.tab.find(':') + 1);
    c.orbit_steps = a.orbit_steps;
    if (!a.probe.empty() && (std::sscanf(a.probe.c_str(), "%d,%d", &c.pin_x, &c.pin_y) != 2 || c.pin_x < 0 || c.pin_y < 0))
      throw InputError("--probe " + a.probe + ": expected X,Y (a pixel of the frame, e.g. 160,120)");
    return viewer::run_viewer(c);
  }
}
}  // namespace

Command add_view(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* sub = app.add_subcommand("view", "open the classroom viewer: two loops side by side, the diff, stepping");
  sub->add_option("scene", args->scene, "scene .json or bare .obj (default: the built-in scene)");
  sub->add_option("--left", args->left, "left renderer: raster, raster-naive, raytrace, raytrace-naive, gl");
  sub->add_option("--right", args->right, "right renderer");
  sub->add_option("--window", args->window, "window size WxH (default: fitted to the panels and the screen)");
  sub->add_option("--ui-scale", args->ui_scale, "UI scale for projectors (default: the monitor's)")->check(CLI::Range(0.5, 4.0));
  sub->add_option("--screenshot", args->screenshot,
                  "wait for the renders, draw --frames frames, save the window as this PNG (panel rectangles in a "
                  ".json beside it) and exit");
  sub->add_option("--frames", args->frames, "frames drawn before the screenshot, once the renders are final (default 3)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--step-outer", args->step_outer, "open in stepping mode with both loops this many outer steps in")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--lockstep", args->lockstep, "stepping: the right loop follows the left by work (as many tests)");
  sub->add_option("--tab", args->tab,
                  "tab shown first: compare, playground, or playground:TEST (segments, boxes, circles, triangles, polygons)")
      ->check([](const std::string& t) {
        std::string tab = t.substr(0, t.find(':'));
        return tab == "compare" || tab == "playground" ? std::string() : "expected compare, playground or playground:TEST";
      });
  sub->add_option("--orbit-steps", args->orbit_steps,
                  "with --screenshot: the rate check; orbit the camera N times by 5 degrees, waiting for each "
                  "re-render, and print the renderers' times")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--probe", args->probe, "pin the probe on frame pixel X,Y from the start (as a click there does)");
  add_common_options(*sub, args->common);
  return [sub, args] { return sub->parsed() ? run_view(*args) : -1; };
}

}  // namespace rastray::cli
