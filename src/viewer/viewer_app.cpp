#include "viewer/viewer_app.h"

#include <imgui.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <thread>

#include "common/util/errors.h"
#include "rastray/build_features.h"
#include "viewer/compare_tab.h"
#include "viewer/gl/gl_include.h"
#include "viewer/gl/programs.h"
#include "viewer/gui.h"
#include "viewer/lab/lab_tab.h"
#include "viewer/lesson_player.h"
#include "viewer/playground/playground_tab.h"
#include "viewer/scene_catalog.h"
#include "viewer/scene_state.h"
#include "viewer/screenshot.h"
#include "viewer/text_geometry.h"
#include "viewer/window.h"

namespace rastray::viewer {

namespace {
constexpr double kFrameInterval_s = 1.0 / 60;  // the UI's pace; the loops render on their own threads
constexpr double kScreenshotTimeout_s = 600;  // screenshot mode gives up when the renders take longer
constexpr double kOrbitStepDegrees = 5;

// The side-by-side tab's settings from the command line's words, or a lesson's (the same fields).
template <class Config>
CompareSettings settings_from(const Config& c) {
  CompareSettings s;
  s.left = c.left;
  s.right = c.right;
  s.width = c.width;
  s.height = c.height;
  s.options = c.render;
  s.variants_for = c.render[0] == c.render[1] ? 2 : 0;
  s.diff.mode = diff_mode_from_word(c.diff_mode);
  s.show_left = show_mode_from_word(c.show_left);
  s.show_right = show_mode_from_word(c.show_right);
  if (c.structure_depth >= 0) {
    s.structure.show = true;
    s.structure.depth = std::min(c.structure_depth, kMaxStructureDepth);
  }
  return s;
}

bool key_pressed(ImGuiKey key) { return !ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed(ImGui::GetKeyIndex(key)); }

// The re-renders after camera moves (the first render, at the home view, is left out: it warms up).
nlohmann::json rate_json(std::vector<double> samples) {
  if (samples.size() > 1) samples.erase(samples.begin());
  if (samples.empty()) return nullptr;
  double sum = std::accumulate(samples.begin(), samples.end(), 0.0);
  auto [lo, hi] = std::minmax_element(samples.begin(), samples.end());
  return {{"renders", samples.size()},
          {"mean_ms", 1e3 * sum / samples.size()},
          {"min_ms", 1e3 * *lo},
          {"max_ms", 1e3 * *hi}};
}
}  // namespace

SceneCatalog ViewerApp::catalog_for(const ViewerConfig& config) {
  SceneCatalog catalog(std::filesystem::path(build::kSourceDir) / "assets" / "scenes");
  for (const std::string& folder : config.scene_folders) catalog.add_folder(folder);
  return catalog;
}

ViewerApp::ViewerApp(const ViewerConfig& config, SceneState scene, int window_width, int window_height)
    : config_(config), tab_(config.tab), present_(config.present) {
  window_ = std::make_unique<Window>(window_width, window_height, "rastray view: one scene, two loops");
  float scale = config.ui_scale > 0 ? config.ui_scale : window_->content_scale();
  gui_ = std::make_unique<Gui>(*window_, scale);
  programs_ = std::make_unique<gl::Programs>();
  compare_ = std::make_unique<CompareTab>(*programs_, std::move(scene), settings_from(config));
  playground_ = std::make_unique<PlaygroundTab>();
  if (!config.playground_test.empty() && !playground_->select(config.playground_test))
    std::cerr << one_line("rastray view: no playground test named " + config.playground_test + "; showing the first")
              << "\n";
  lab_ = std::make_unique<LabTab>();
  if (!config.lab_page.empty() && config.lab_page != "all") lab_->select(config.lab_page, config.lab_stiff);
  compare_->set_lockstep(config.lockstep);
  if (!config.left_trace.empty())
    compare_->set_left_trace(std::make_shared<const std::vector<TraceEvent>>(config.left_trace_events));
  if (config.step_outer >= 0) compare_->start_stepping(uint64_t(config.step_outer));
  if (config.pin_x >= 0 && config.pin_y >= 0) compare_->pin(config.pin_x, config.pin_y);
  orbit_steps_left_ = config.screenshot.empty() ? 0 : config.orbit_steps;
  lessons_ = std::make_unique<LessonPlayer>(config_.lessons);
  if (!config.screenshot.empty() && !config.shot_layouts.empty()) present_ = config.shot_layouts[0].present;
  compare_->set_present(present_);  // --present alone, without a lesson, too
  if (config.lesson >= 0) open_lesson(config.lesson, config.lesson_step, true);
}

void ViewerApp::open_lesson(int index, int step, bool must_open) {
  if (index < 0 || index >= int(config_.lessons.size())) return;
  const Lesson& lesson = config_.lessons[size_t(index)];
  step = std::clamp(step, 0, int(lesson.steps.size()) - 1);
  const LessonStep& l = lesson.steps[size_t(step)];
  // The same renders as the step open before (only the words, the probe or the highlight change): kept.
  const bool same = lessons_->playing() && lessons_->lesson() == index && lessons_->state().same_render(l);
  lessons_->moved_to(index, step);
  if (same) {
    if (l.pin_x >= 0 && l.pin_y >= 0) compare_->pin(l.pin_x, l.pin_y);
    return;
  }
  SceneState scene(catalog_for(config_));
  bool opened = l.scene.empty() ? scene.open(0) : scene.open_path(l.scene);
  if (!opened) {
    // As on the command line: the lesson file and its field, then the scene's own one-line error.
    std::string message = lesson.file + ": field \"scene\": " + scene.error();
    if (must_open || !config_.screenshot.empty()) throw InputError(message);
    std::cerr << one_line("warning: " + message + " (the lesson is not opened)") << "\n";
    return;
  }
  CompareSettings settings = settings_from(l);
  settings.zoom = PanelZoom::Fill;  // a lesson's small frame enlarged to fill the window
  compare_ = std::make_unique<CompareTab>(*programs_, std::move(scene), settings);
  compare_->set_lockstep(l.lockstep);
  compare_->set_lesson_keys(true);
  compare_->turn_camera(l.camera_yaw, l.camera_pitch, l.camera_zoom);
  if (l.step_outer >= 0) compare_->start_stepping(uint64_t(l.step_outer));
  if (l.pin_x >= 0 && l.pin_y >= 0) compare_->pin(l.pin_x, l.pin_y);
  compare_->set_present(present_);
  if (l.tab == "lab") {
    lab_->select(l.page, l.lab_stiff);
    lab_->set_handles(l.lab_inputs);
  }
  if (l.tab == "playground" && !l.page.empty()) playground_->select(l.page);
  tab_ = l.tab;
  select_tab_ = true;
}

ViewerApp::~ViewerApp() = default;

int ViewerApp::run() {
  using Clock = std::chrono::steady_clock;
  Clock::time_point last = Clock::now();
  while (!window_->should_close()) {
    glfwPollEvents();
    for (const std::string& path : window_->take_dropped_files()) compare_->open_dropped(path);
    Clock::time_point now = Clock::now();
    double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    draw_frame(dt);
    if (!config_.screenshot.empty()) {
      waited_s_ += dt;
      if (screenshot_step()) return exit_status_;
    }
    window_->swap_buffers();
    // Keep to the UI's pace (software GL under Xvfb has no vsync, and the CPU is the renderers').
    double spent = std::chrono::duration<double>(Clock::now() - now).count();
    if (spent < kFrameInterval_s) std::this_thread::sleep_for(std::chrono::duration<double>(kFrameInterval_s - spent));
  }
  return 0;
}

void ViewerApp::draw_frame(double dt_s) {
  // The type: in the projector layout sized from the window's height, else from the UI scale.
  const float height = float(window_->window_size().y);
  gui_->request_type(present_ && height > 0 ? present_type(height) : normal_type(gui_->scale()));
  gui_->begin_frame(config_.screenshot.empty());
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(viewport->Pos);
  ImGui::SetNextWindowSize(viewport->Size);
  ImGui::Begin("rastray", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_MenuBar);
  handle_keys();
  draw_menu_bar();
  lessons_->update(*compare_, *lab_);
  lessons_->draw(present_);
  std::optional<float> new_scale;
  const float sizes = gui_->style_scale();  // the tabs' sizes follow the type
  if (present_) {
    // The projector layout: the tab shown, without the tab bar (P brings the controls back).
    if (tab_ == "playground")
      playground_->draw(sizes, gui_->mono_font());
    else if (tab_ == "lab")
      lab_->draw(sizes, gui_->mono_font(), gui_->callout_font(), true);
    else
      new_scale = compare_->draw(*gui_, dt_s);
    select_tab_ = true;  // back in the tab bar: the same tab
  } else if (ImGui::BeginTabBar("tabs")) {
    ImGuiTabItemFlags compare_flags = 0, playground_flags = 0, lab_flags = 0;
    if (select_tab_)
      (tab_ == "playground" ? playground_flags
       : tab_ == "lab"      ? lab_flags
                            : compare_flags) = ImGuiTabItemFlags_SetSelected;
    select_tab_ = false;
    if (ImGui::BeginTabItem("Loops side by side", nullptr, compare_flags)) {
      tab_ = "compare";
      new_scale = compare_->draw(*gui_, dt_s);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Geometry playground", nullptr, playground_flags)) {
      tab_ = "playground";
      playground_->draw(sizes, gui_->mono_font());
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Intersection lab", nullptr, lab_flags)) {
      tab_ = "lab";
      lab_->draw(sizes, gui_->mono_font(), gui_->callout_font(), false);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  if (tab_ == "compare") lessons_->draw_highlight(*compare_);
  ImGui::End();
  if (new_scale) gui_->request_scale(*new_scale);
  first_frame_ = false;

  glm::ivec2 fb = window_->framebuffer_size();
  glViewport(0, 0, fb.x, fb.y);
  glClearColor(0.08f, 0.08f, 0.09f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  gui_->end_frame();
}

void ViewerApp::handle_keys() {
  // ImGui 1.86 names no letter keys but A, C, V, X, Y, Z: its GLFW back end indexes keys by GLFW's codes,
  // and GLFW_KEY_P is 'P'.
  if (!ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed('P')) {
    present_ = !present_;
    compare_->set_present(present_);
  }
  const int n = int(config_.lessons.size()), lesson = lessons_->lesson();
  if (n == 0 || !config_.screenshot.empty()) return;
  if (key_pressed(ImGuiKey_PageDown)) open_lesson(lesson < 0 ? 0 : std::min(lesson + 1, n - 1));
  if (key_pressed(ImGuiKey_PageUp)) open_lesson(lesson < 0 ? 0 : std::max(lesson - 1, 0));
  if (std::optional<int> step = lessons_->step_key()) open_lesson(lesson, *step);
}

void ViewerApp::draw_menu_bar() {
  if (!ImGui::BeginMenuBar()) return;
  if (ImGui::BeginMenu("Lessons")) {
    for (size_t i = 0; i < config_.lessons.size(); ++i) {
      std::string item = std::to_string(i + 1) + ". " + config_.lessons[i].title;
      if (ImGui::MenuItem(item.c_str(), nullptr, int(i) == lessons_->lesson())) open_lesson(int(i));
    }
    if (config_.lessons.empty()) ImGui::TextDisabled("no lessons in assets/lessons");
    ImGui::EndMenu();
  }
  if (ImGui::MenuItem("Present", "P", present_)) {
    present_ = !present_;
    compare_->set_present(present_);
  }
  // The keys, shorter in the projector layout, where the stepping controls are keys too.
  std::string hint;
  if (lessons_->playing())
    hint = "  lesson " + std::to_string(lessons_->lesson() + 1) + " of " + std::to_string(config_.lessons.size()) +
           (present_ ? "   PgDn / PgUp" : "   Page Down: next   Page Up: previous");
  else if (!config_.lessons.empty())
    hint = "  Page Down: the first lesson";
  if (present_ && tab_ == "compare" && !compare_->key_hint().empty()) hint += "   " + compare_->key_hint();
  ImGui::TextDisabled("%s", hint.c_str());
  // The words must end inside the window (ImGui would cut them at its edge).
  menu_overflow_ = ImGui::GetItemRectMax().x > ImGui::GetWindowPos().x + ImGui::GetWindowWidth() + 0.5f;
  ImGui::EndMenuBar();
}

void ViewerApp::record_rate_sample() {
  if (compare_->generation() == sampled_generation_) return;
  sampled_generation_ = compare_->generation();
  for (int side = 0; side < 2; ++side) rate_samples_[side].push_back(compare_->panel(side).result().time_s);
}

bool ViewerApp::screenshot_step() {
  bool on_compare = tab_ == "compare";
  bool settled = (!on_compare || compare_->settled()) && lessons_->settled();
  if (waited_s_ > kScreenshotTimeout_s) {
    std::cerr << "rastray view: the renders did not finish within " << kScreenshotTimeout_s << " s; no screenshot\n";
    exit_status_ = 1;
    return true;
  }
  if (!settled) {
    settled_frames_ = 0;
    return false;
  }
  if (on_compare && config_.step_outer < 0) record_rate_sample();
  if (orbit_steps_left_ > 0) {
    compare_->orbit_by(kOrbitStepDegrees);  // as a mouse drag would; the loops re-render in the background
    --orbit_steps_left_;
    return false;
  }
  if (++settled_frames_ < std::max(config_.frames, 1)) return false;

  if (!layout_ready()) {  // the window has not taken the layout's size yet
    settled_frames_ = 0;
    return false;
  }
  glm::ivec2 fb = window_->framebuffer_size();
  Image8 image = read_framebuffer(fb.x, fb.y);
  nlohmann::json sidecar = screenshot_sidecar(on_compare);
  if (config_.orbit_steps > 0) {
    sidecar["rate_check"] = {
        {"orbit_steps", config_.orbit_steps},
        {"left", {{"renderer", compare_->panel(0).result().renderer}, {"times", rate_json(rate_samples_[0])}}},
        {"right", {{"renderer", compare_->panel(1).result().renderer}, {"times", rate_json(rate_samples_[1])}}}};
    std::cout << "rate check: " << sidecar["rate_check"].dump() << "\n";
  }
  std::string path = shot_path();
  write_screenshot(path, image, sidecar, config_.inputs);
  std::cout << "wrote " << path << " (" << fb.x << "x" << fb.y << ") and " << sidecar_path(path).string() << "\n";
  exit_status_ = 0;
  settled_frames_ = 0;
  if (layout_ + 1 < config_.shot_layouts.size()) {  // the same state in the next layout: nothing re-rendered
    apply_layout(layout_ + 1);
    return false;
  }
  if (!config_.shot_layouts.empty()) apply_layout(0);
  if (config_.lesson_all && lessons_->lesson() + 1 < int(config_.lessons.size())) {  // the next lesson
    open_lesson(lessons_->lesson() + 1);
    return false;
  }
  if (lab_all() && ++lab_shot_ < 2 * lab_->page_count()) {  // the next page (or this one's stiff preset)
    lab_->select(lab_->page_name(lab_shot_ / 2), lab_shot_ % 2 == 1);
    return false;
  }
  return true;
}

void ViewerApp::apply_layout(size_t i) {
  layout_ = i;
  layout_wait_s_ = 0;
  const ViewerConfig::ShotLayout& l = config_.shot_layouts[i];
  window_->set_size(l.width, l.height);
  present_ = l.present;
  compare_->set_present(present_);
}

bool ViewerApp::layout_ready() const {
  if (config_.shot_layouts.empty()) return true;
  const ViewerConfig::ShotLayout& l = config_.shot_layouts[layout_];
  return window_->window_size() == glm::ivec2(l.width, l.height) &&
         gui_->type() == (present_ ? present_type(float(l.height)) : normal_type(gui_->scale()));
}

nlohmann::json ViewerApp::screenshot_sidecar(bool on_compare) const {
  nlohmann::json sidecar = on_compare ? compare_->describe() : nlohmann::json::object();
  if (tab_ == "lab") sidecar["lab"] = lab_->describe();
  sidecar["tab"] = tab_;
  sidecar["present"] = present_;
  if (lessons_->playing()) sidecar["lesson"] = lessons_->describe();
  glm::ivec2 ws = window_->window_size(), fb = window_->framebuffer_size();
  sidecar["window"] = {{"width", ws.x}, {"height", ws.y}};
  // Every text drawn (its rectangle, its font's pixel height, whether it was cut) and what overflowed.
  sidecar["text"] = describe_text();
  if (menu_overflow_) sidecar["text"]["overflow"]["windows"].push_back({{"name", "menu bar"}});
  sidecar["type"] = {{"body_px", gui_->type().body}, {"callout_px", gui_->type().callout}, {"font", gui_->font_name()}};
  sidecar["framebuffer"] = {{"width", fb.x}, {"height", fb.y}};
  sidecar["frames_after_settled"] = settled_frames_;
  sidecar["ui_scale"] = gui_->scale();
  sidecar["gl"] = window_->gl_version();
  return sidecar;
}

std::string ViewerApp::shot_path() const {
  std::filesystem::path p(config_.screenshot);
  std::string stem = p.stem().string();
  if (config_.lesson_all) stem += "-" + lessons_->current().name;
  if (lab_all()) stem += "-" + lab_->page_name(lab_shot_ / 2) + (lab_shot_ % 2 ? "-stiff" : "");
  if (!config_.shot_layouts.empty()) {
    const ViewerConfig::ShotLayout& l = config_.shot_layouts[layout_];
    stem += "-" + std::to_string(l.width) + "x" + std::to_string(l.height) + (l.present ? "-present" : "");
  }
  return (p.parent_path() / (stem + p.extension().string())).string();
}

}  // namespace rastray::viewer
