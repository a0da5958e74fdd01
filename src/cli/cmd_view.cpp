// rastray view: the classroom viewer, when this build has it (build::kViewer says so; no #ifdef here).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <tuple>

#include "cli/cli_common.h"
#include "cli/commands.h"
#include "cli/input_identity.h"
#include "cli/lessons.h"
#include "cli/option_checks.h"
#include "cli/output_dir.h"
#include "common/scene/load/scene_loader.h"
#include "common/step/student_trace.h"
#include "common/util/errors.h"
#include "rastray/build_features.h"
#include "viewer/viewer.h"

namespace rastray::cli {

namespace {
struct ViewArgs {
  std::string scene, left, right = "raytrace", window, screenshot, tab = "compare", probe, left_trace;
  std::string diff_mode = "depth", show_left = "colour", show_right = "colour";
  int frames = 3, orbit_steps = 0, structure = -1;
  long long step_outer = -1;
  float ui_scale = 0;
  bool lockstep = false;
  std::string lesson;  // a lesson's name, or "all" (with --screenshot)
  int lesson_step = 1;  // the step it opens at, from 1
  std::vector<std::string> shot_layouts;  // --screenshot-layouts: WxH or WxH:present, each
  bool list_lessons = false, present = false;
  std::vector<std::string> scene_folders;
  CommonOptions common;
  SideSettings sides;
};

// The files a lesson reads: the lesson file and its steps' scenes' files. The scenes are loaded here (the
// viewer loads its own), so a broken one is the lesson's error before any window opens: one line naming the
// lesson file, the step and its field "scene", then the scene's own error.
std::vector<std::string> lesson_inputs(const viewer::Lesson& l) {
  std::vector<std::string> files = {l.file};
  std::vector<std::string> loaded;
  for (size_t i = 0; i < l.steps.size(); ++i) {
    const std::string& scene = l.steps[i].scene;
    if (scene.empty() || std::find(loaded.begin(), loaded.end(), scene) != loaded.end()) continue;  // built in, or read
    loaded.push_back(scene);
    try {
      std::vector<std::string> scene_files = load_scene(scene).input_files;
      files.insert(files.end(), scene_files.begin(), scene_files.end());
    } catch (const InputError& e) {
      std::string step = l.steps.size() > 1 ? ": step " + std::to_string(i + 1) : "";
      throw InputError(l.file + step + ": field \"scene\": " + e.what());
    }
  }
  return files;
}

// What the viewer reads: the scene on the command line (loaded here only for a screenshot: a large mesh
// is not read twice to be looked at) and the lessons it opens (the one chosen, or every one with --lesson
// all). Paging to the other lessons by hand opens them as they come.
std::vector<std::string> view_inputs(const ViewArgs& a, const viewer::ViewerConfig& c) {
  std::vector<std::string> inputs;
  if (!a.scene.empty() && !a.screenshot.empty()) inputs = load_scene(a.scene, a.common.render.memory).input_files;
  for (size_t i = 0; i < c.lessons.size(); ++i) {
    if (!c.lesson_all && int(i) != c.lesson) continue;
    std::vector<std::string> files = lesson_inputs(c.lessons[i]);
    inputs.insert(inputs.end(), files.begin(), files.end());
  }
  return inputs;
}

// Every file --screenshot FILE.png can write: FILE.png, or FILE-NAME.png for each lesson (--lesson all), or
// FILE-PAGE.png and FILE-PAGE-stiff.png for each lab page (--tab lab:all); each with its .json sidecar.
std::vector<std::string> screenshot_files(const ViewArgs& a, const viewer::ViewerConfig& c) {
  const std::filesystem::path p(a.screenshot);
  auto named = [&](const std::string& suffix) {
    return (p.parent_path() / (p.stem().string() + suffix + p.extension().string())).string();
  };
  std::vector<std::string> pngs = {a.screenshot};
  if (c.lesson_all)
    for (const viewer::Lesson& l : c.lessons) pngs.push_back(named("-" + l.name));
  if (c.tab == "lab" && c.lab_page == "all")
    for (std::string_view page : viewer::kLabPages)
      for (const char* preset : {"", "-stiff"}) pngs.push_back(named("-" + std::string(page) + preset));
  std::vector<std::string> files;
  for (const std::string& png : pngs)
    files.insert(files.end(), {png, std::filesystem::path(png).replace_extension(".json").string()});
  return files;
}

// --screenshot's files may be none of the files the run reads (by identity: the same name, a hard link or a
// symbolic link), and their folder must be writable; both before a window opens and renders.
void refuse_screenshot_onto_input(const ViewArgs& a, const viewer::ViewerConfig& c) {
  if (a.screenshot.empty()) return;
  for (const std::string& file : screenshot_files(a, c)) refuse_output_onto_input("--screenshot", file, c.inputs);
  check_output_file(a.screenshot);
}

// --left-trace FILE: the student's trace replaces the left loop while stepping (the viewer opens stepping);
// read and checked against the scene at the frame size here, so a broken trace is one line before any window.
void add_left_trace(const ViewArgs& a, viewer::ViewerConfig& c) {
  if (a.left_trace.empty()) return;
  if (!a.left.empty()) throw InputError("--left-trace: the trace is the left side; give --right, not --left");
  if (a.right != "raster-naive" && a.right != "raytrace-naive")
    throw InputError(
        "--left-trace: --right must be raster-naive or raytrace-naive (the loop your trace is set beside)");
  double load_s = 0;
  Scene scene = load_scene_for(a.scene, a.common.size, load_s, a.common.render.memory);
  c.left_trace_events = read_trace(a.left_trace);
  check_trace_fits(c.left_trace_events, a.left_trace, scene.camera.width, scene.camera.height,
                   uint32_t(scene.primitive_count()));
  c.left_trace = a.left_trace;
  c.left = a.right;  // the full renders (Back to full renders) are ours on both sides
  c.step_outer = std::max<long long>(c.step_outer, 0);
  c.inputs.push_back(a.left_trace);
}

// --screenshot-layouts: each WxH or WxH:present ("" when it is; CLI11 prints the message otherwise).
std::string check_shot_layout(const std::string& l) {
  const std::string size = l.substr(0, l.find(':'));
  const bool form = l.find(':') == std::string::npos || l.substr(l.find(':')) == ":present";
  const size_t x = size.find('x');
  return form && x != std::string::npos && x > 0 && x + 1 < size.size() &&
                 size.find_first_not_of("0123456789x") == std::string::npos
             ? std::string()
             : "expected WxH or WxH:present, got " + l;
}

// --lessons: one line per lesson, in order.
int print_lessons(const std::vector<viewer::Lesson>& lessons) {
  for (size_t i = 0; i < lessons.size(); ++i)
    std::printf("%2zu  %-22s %s\n", i + 1, lessons[i].name.c_str(), lessons[i].title.c_str());
  return 0;
}

// --lesson NAME: its index among the lessons (or "all" with --screenshot); throws InputError naming the choices,
// or the named lesson file's own error.
void choose_lesson(const ViewArgs& a, viewer::ViewerConfig& c, const std::vector<LessonProblem>& problems) {
  if (a.lesson.empty()) return;
  if (a.lesson == "all") {
    if (a.screenshot.empty()) throw InputError("--lesson all: shoots every lesson, so it needs --screenshot FILE.png");
    c.lesson_all = true;
    c.lesson = 0;
    return;
  }
  // An instructor's own lesson file, by its path: added after the lessons that come with rastray.
  if (a.lesson.ends_with(".json") || a.lesson.find('/') != std::string::npos) {
    c.lessons.push_back(read_lesson(a.lesson, scenes_folder(), a.common.render));
    c.lesson = int(c.lessons.size()) - 1;
    return;
  }
  for (const LessonProblem& p : problems)
    if (p.name == a.lesson) throw InputError(p.error);
  std::string names;
  for (size_t i = 0; i < c.lessons.size(); ++i) {
    if (c.lessons[i].name == a.lesson) {
      c.lesson = int(i);
      return;
    }
    names += (names.empty() ? "" : ", ") + c.lessons[i].name;
  }
  throw InputError("--lesson " + a.lesson + ": no such lesson (expected one of " + names + ")");
}

int run_view(ViewArgs& a) {
  // Every argument is checked first, also where this rastray has no viewer.
  resolve_common_options(a.common);
  viewer::ViewerConfig c;
  c.scene = a.scene;
  c.left = a.left.empty() ? "raster" : a.left;
  c.right = a.right;
  if (!a.common.size.empty()) std::tie(c.width, c.height) = parse_size(a.common.size);
  if (!a.window.empty()) std::tie(c.window_width, c.window_height) = parse_size(a.window, "--window");
  c.render = side_options(a.common.render, a.sides);
  c.ui_scale = a.ui_scale;
  c.diff_mode = a.diff_mode;
  c.show_left = a.show_left;
  c.show_right = a.show_right;
  c.structure_depth = a.structure;
  c.screenshot = a.screenshot;
  c.frames = a.frames;
  c.step_outer = a.step_outer;
  c.lockstep = a.lockstep;
  c.tab = a.tab.substr(0, a.tab.find(':'));
  std::string page = a.tab.find(':') != std::string::npos ? a.tab.substr(a.tab.find(':') + 1) : "";
  if (c.tab == "lab") {
    c.lab_stiff = page.ends_with(":stiff");  // lab:PAGE:stiff (the form was checked as it was parsed)
    c.lab_page = page.substr(0, page.find(':'));
  } else {
    c.playground_test = page;
  }
  c.orbit_steps = a.orbit_steps;
  c.present = a.present;
  for (const std::string& l : a.shot_layouts) {
    viewer::ViewerConfig::ShotLayout shot;
    shot.present = l.ends_with(":present");
    std::tie(shot.width, shot.height) = parse_size(l.substr(0, l.find(':')), "--screenshot-layouts");
    c.shot_layouts.push_back(shot);
  }
  if (!c.shot_layouts.empty() && a.screenshot.empty())
    throw InputError("--screenshot-layouts: shoots in each layout, so it needs --screenshot FILE.png");
  for (const std::string& f : a.scene_folders) {
    if (!std::filesystem::is_directory(f)) throw InputError("--scenes " + f + ": expected a folder of scene files");
    c.scene_folders.push_back(f);
  }
  std::vector<LessonProblem> problems;
  c.lessons = read_lessons(lessons_folder(), scenes_folder(), a.common.render, problems);
  for (const LessonProblem& p : problems)
    if (p.name != a.lesson) std::cerr << one_line("warning: " + p.error + " (left out of the Lessons menu)") << "\n";
  if (a.list_lessons) return print_lessons(c.lessons);
  choose_lesson(a, c, problems);
  if (c.lesson >= 0 && !c.lesson_all) {
    const size_t steps = c.lessons[size_t(c.lesson)].steps.size();
    if (size_t(a.lesson_step) > steps)
      throw InputError("--lesson-step " + std::to_string(a.lesson_step) + ": the lesson " +
                       c.lessons[size_t(c.lesson)].name + " has " + std::to_string(steps) + " step(s)");
    c.lesson_step = a.lesson_step - 1;
  } else if (a.lesson_step != 1) {
    throw InputError("--lesson-step: give the lesson too (--lesson NAME)");
  }
  if (!a.probe.empty())
    std::sscanf(a.probe.c_str(), "%d,%d", &c.pin_x, &c.pin_y);  // its form was checked as it was parsed
  c.inputs = view_inputs(a, c);  // a broken lesson or scene is refused here, before any window
  add_left_trace(a, c);
  refuse_screenshot_onto_input(a, c);
  if constexpr (!build::kViewer) {
    std::cerr << "rastray view: this rastray was built without the viewer (it needs GLFW, Dear ImGui and epoxy when "
                 "it is configured: install libglfw3-dev libimgui-dev libepoxy-dev, configure with RASTRAY_VIEWER=ON "
                 "and rebuild)\n";
    return 1;
  } else {
    return viewer::run_viewer(c);
  }
}
}  // namespace

namespace {
// --tab's form: compare, playground[:TEST], lab[:PAGE[:stiff|:default]] with PAGE a lab page or "all".
std::string check_tab(const std::string& t) {
  std::string tab = t.substr(0, t.find(':'));
  if (tab == "compare" || tab == "playground") return {};
  if (tab != "lab") return "expected compare, playground[:TEST] or lab[:PAGE[:stiff]], got " + t;
  if (t.size() == 3) return {};
  std::string rest = t.substr(4), page = rest.substr(0, rest.find(':'));
  std::string preset = rest.find(':') == std::string::npos ? "default" : rest.substr(rest.find(':') + 1);
  if (page != "all" && !viewer::is_lab_page(page)) {
    std::string names;
    for (std::string_view p : viewer::kLabPages) names += std::string(names.empty() ? "" : ", ") + std::string(p);
    return "no lab page " + page + " (expected all or one of " + names + ")";
  }
  if (preset != "default" && preset != "stiff") return "expected lab:PAGE:stiff or lab:PAGE:default, got " + t;
  return {};
}
}  // namespace

Command add_view(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* sub = app.add_subcommand("view", "open the classroom viewer: two loops side by side, the diff, stepping");
  sub->add_option("scene", args->scene,
                  "scene .json or a bare mesh (.obj, .ply, .stl, .off, .gltf, .glb; default: the built-in scene)");
  sub->add_option("--left", args->left, "left renderer: raster, raster-naive, raytrace, raytrace-naive, gl");
  sub->add_option("--right", args->right, "right renderer");
  sub->add_option("--left-trace", args->left_trace,
                  "a student's trace.jsonl on the left, stepped beside --right (raster-naive or raytrace-naive)");
  sub->add_option("--window", args->window, "window size WxH (default: fitted to the panels and the screen)");
  sub->add_option("--ui-scale", args->ui_scale, "UI scale for projectors, 0.5 to 4 (default: the monitor's)")
      ->check(number_in(0.5, 4.0));
  sub->add_option("--diff-mode", args->diff_mode,
                  "the diff panel's mode first: depth (signed), colour, mismatch, referee (who is right: the "
                  "exact referee's classes and verdicts) or shadows (lit or shadowed on each side)")
      ->check([](const std::string& m) {
        return m == "depth" || m == "colour" || m == "mismatch" || m == "referee" || m == "shadows"
                   ? std::string()
                   : "expected depth, colour, mismatch, referee or shadows, got " + m;
      });
  auto show_check = [](const std::string& m) {
    return m == "colour" || m == "depth" || m == "ids" || m == "cost" ? std::string()
                                                                      : "expected colour, depth, ids or cost, got " + m;
  };
  sub->add_option("--show-left", args->show_left,
                  "what the left panel shows first: colour, depth, ids (primitive ids) or cost (the work per pixel, "
                  "viridis on a log scale; renders with the cost maps on)")
      ->check(show_check);
  sub->add_option("--show-right", args->show_right, "what the right panel shows first (as --show-left)")
      ->check(show_check);
  sub->add_option("--structure", args->structure,
                  "the structure overlay on from the start: the raycaster's --accel structure over its panel (BVH "
                  "and kd-tree nodes at this depth, 0 to 12), the rasterizer's 32x32 tiles over its panel")
      ->check(integer_in(0, 12));
  sub->add_option("--screenshot", args->screenshot,
                  "wait for the renders, draw --frames frames, save the window as this PNG (panel rectangles in a "
                  ".json beside it) and exit");
  sub->add_option("--frames", args->frames,
                  "frames drawn before the screenshot, once the renders are final (default 3)")
      ->check(integer_in(1, 100000));
  sub->add_option("--step-outer", args->step_outer, "open in stepping mode with both loops this many outer steps in")
      ->check(integer_in(0, kMaxSteps));
  sub->add_flag("--lockstep", args->lockstep, "stepping: the right loop follows the left by work (as many tests)");
  sub->add_option("--tab", args->tab,
                  "tab shown first: compare, playground, playground:TEST (segments, boxes, circles, triangles, "
                  "polygons), lab, lab:PAGE or lab:PAGE:stiff (the intersection lab's page, its stiff preset; "
                  "with --screenshot, lab:all shoots every page, default and stiff, to FILE-PAGE[-stiff].png)")
      ->check(check_tab);
  sub->add_option("--orbit-steps", args->orbit_steps,
                  "with --screenshot: the rate check; orbit the camera N times by 5 degrees, waiting for each "
                  "re-render, and print the renderers' times")
      ->check(integer_in(0, 10000));
  sub->add_option("--probe", args->probe, "pin the probe on frame pixel X,Y from the start (as a click there does)")
      ->check(pixel_pair());
  sub->add_option("--lesson", args->lesson,
                  "open a lesson: a prepared scene, renderers, variants, view and caption for one part of the "
                  "lecture, by name (--lessons lists them) or as a lesson file of your own (PATH.json; "
                  "docs/lessons.md); Page Down / Page Up walk through them; with --screenshot, all shoots every "
                  "lesson to FILE-NAME.png");
  sub->add_option("--lesson-step", args->lesson_step,
                  "with --lesson: open it at this step (from 1; the arrow keys walk the steps)")
      ->check(integer_in(1, 1000));
  sub->add_flag("--lessons", args->list_lessons, "list the lessons in their order and exit");
  sub->add_flag("--present", args->present,
                "the projector layout: no controls, type sized from the window (body 2.8 % of its height, headline "
                "figures 5 %), each panel's picture scaled (never re-rendered) with its figures below (key P "
                "toggles it)");
  sub->add_option("--screenshot-layouts", args->shot_layouts,
                  "with --screenshot: shoot each lesson (or the view) in each of these layouts, WxH or "
                  "WxH:present, to FILE[-NAME]-WxH[-present].png, rendering once")
      ->delimiter(',')
      ->check(check_shot_layout);
  sub->add_option("--scenes", args->scene_folders, "a folder of scenes for the scene menu (repeatable)")
      ->allow_extra_args(false)
      ->take_all();
  add_common_options(*sub, args->common);
  add_side_options(*sub, args->sides);
  return [sub, args] { return sub->parsed() ? run_view(*args) : -1; };
}

}  // namespace rastray::cli
