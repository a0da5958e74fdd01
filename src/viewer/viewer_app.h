// The viewer's main loop: events, the two tabs, drawing, and the screenshot mode (wait until the renders
// are final, draw N more frames, save the window and its sidecar, exit).
#pragma once
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "viewer/viewer.h"

namespace rastray::viewer {

class Window;
class Gui;
class CompareTab;
class PlaygroundTab;
class LabTab;
class SceneState;
namespace gl {
struct Programs;
}

class SceneCatalog;
class LessonPlayer;

class ViewerApp {
 public:
  ViewerApp(const ViewerConfig& config, SceneState scene, int window_width, int window_height);
  ~ViewerApp();
  int run();
  // The scene menu's catalog: the built-in scene, assets/scenes (with its subfolders), --scenes folders.
  static SceneCatalog catalog_for(const ViewerConfig& config);

 private:
  void draw_frame(double dt_s);
  // Opens step `step` of lesson `index` (config_.lessons): a new side-by-side tab in the step's state (or only
  // its probe, when the step before rendered the same), the lab's or the playground's page, the tab shown; the
  // caption and call-out above (lesson_player.h). When its scene cannot be loaded: an InputError if `must_open`
  // (the lesson the command line asked for) or in screenshot mode; otherwise one warning line, and the lesson
  // open before stays.
  void open_lesson(int index, int step = 0, bool must_open = false);
  void draw_menu_bar();
  void handle_keys();
  // Where the next screenshot goes: FILE.png, with -NAME (every lesson), -PAGE[-stiff] (every lab page) and
  // -WxH[-present] (each of several layouts) before the extension.
  std::string shot_path() const;
  // Screenshot mode with several layouts: the window size and layout of shot_layouts[i].
  void apply_layout(size_t i);
  bool layout_ready() const;
  // Screenshot mode, after each frame: true when the program should exit (status in exit_status_).
  bool screenshot_step();
  void record_rate_sample();
  // Screenshot mode on the lab with page "all": the next shot's (page, stiff) and where it goes.
  bool lab_all() const { return config_.tab == "lab" && config_.lab_page == "all"; }
  nlohmann::json screenshot_sidecar(bool on_compare) const;

  ViewerConfig config_;
  std::unique_ptr<Window> window_;
  std::unique_ptr<Gui> gui_;
  std::unique_ptr<gl::Programs> programs_;
  std::unique_ptr<CompareTab> compare_;
  std::unique_ptr<PlaygroundTab> playground_;
  std::unique_ptr<LabTab> lab_;
  bool first_frame_ = true;
  int settled_frames_ = 0;
  int exit_status_ = 0;
  double waited_s_ = 0;
  int orbit_steps_left_ = 0;
  uint64_t sampled_generation_ = 0;
  std::vector<double> rate_samples_[2];
  int lab_shot_ = 0;  // lab "all": shots taken so far (two a page: default, stiff)
  std::string tab_;  // the tab shown: "compare", "playground" or "lab" (a lesson changes it)
  bool select_tab_ = true;  // select tab_ in the next frame (the first, and after a lesson opened)
  std::unique_ptr<LessonPlayer> lessons_;  // the lesson open and its step
  bool present_ = false;  // the projector layout
  size_t layout_ = 0;  // screenshot mode: the index in config_.shot_layouts of the layout shown
  double layout_wait_s_ = 0;  // how long the window has taken to get the layout's size
  bool menu_overflow_ = false;  // the menu bar's words ran past the window's edge this frame
};

}  // namespace rastray::viewer
