// The side-by-side tab: the controls column, the two loops' panels and the diff panel, the probe, and the
// stepping controls. It owns the pieces and moves data between them; each piece is its own file.
#pragma once
#include <array>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "viewer/compare_settings.h"
#include "viewer/diff_panel.h"
#include "viewer/facts.h"
#include "viewer/gl/programs.h"
#include "viewer/loop_panel.h"
#include "viewer/panel_view.h"
#include "viewer/probe.h"
#include "viewer/scene_state.h"
#include "viewer/step_session.h"
#include "viewer/structure_view.h"

struct ImFont;

namespace rastray::viewer {

class Gui;
struct PanelLabel;
struct LoopFactsInput;
struct DiffFactsInput;

// The probed ray's walk through the structure overlay's structure, and what it was for. (At namespace scope:
// nested in CompareTab, clang cannot default-construct it inside std::optional while the class is defined.)
struct ProbedWalk {
  RayWalk walk;
  std::shared_ptr<const Scene> scene;
  glm::ivec2 pixel{-1};
  AccelStructure accel = AccelStructure::Bvh;
  double t_end = 0;  // how far it walked
  size_t shapes = 0;  // drawn, for the sidecar
  size_t entered_drawn = 0;  // of those, entered by the ray
};

class CompareTab {
 public:
  CompareTab(const gl::Programs& programs, SceneState scene, CompareSettings settings);

  // Draws the tab into the current ImGui window (the fonts and scale are the Gui's). Returns a requested UI
  // scale, if the user changed it.
  std::optional<float> draw(const Gui& gui, double dt_s);
  void open_dropped(const std::string& path);

  // Enters step mode with both loops advanced `outer` outer steps (the --step-outer preset).
  void start_stepping(uint64_t outer);
  void set_lockstep(bool on) { play_.lockstep = on; }
  // A student's trace for the left panel while stepping (nullptr: none); set before start_stepping. A
  // student's frame is small: the panels are enlarged by whole factors to fill the window, as a lesson's.
  void set_left_trace(std::shared_ptr<const std::vector<TraceEvent>> trace) {
    left_trace_ = std::move(trace);
    if (left_trace_) settings_.zoom = PanelZoom::Fill;
  }
  void set_lesson_keys(bool on) {
    play_.arrows_walk_lesson = on;
  }  // a lesson's steps take the arrows (lesson_player.h)
  const StepSession* stepping() const { return stepping_.get(); }  // the cursors while stepping (nullptr otherwise)
  // The projector layout: no controls; three columns, each a panel's label, its picture (the frame as it
  // is, scaled and letterboxed, never re-rendered at another size), its headline figure in large type and as
  // many of its figures as fit below. The frame size and every number stay what they are in the normal layout.
  void set_present(bool on) { present_ = on; }
  // The keys that drive the tab in the projector layout (stepping), for the menu bar; empty: none.
  std::string key_hint() const;
  // Orbits the camera by `degrees` about the up axis (the rate check drives it, as a mouse drag would).
  void orbit_by(double degrees);
  // Turns the camera about the up axis and up or down (degrees) and zooms by wheel clicks (a lesson's view).
  void turn_camera(double yaw, double pitch, double zoom_clicks);
  // Pins the probe on frame pixel (x, y), as a click there does.
  void pin(int x, int y) { pinned_ = glm::ivec2(x, y); }

  // Screenshot support: are both loops' frames and the diff final? (In step mode: always.)
  bool settled() const;
  // Where the panels are on screen and what they show, for the screenshot's sidecar.
  nlohmann::json describe() const;
  const LoopPanel& panel(int side) const { return *panels_[side]; }
  uint64_t generation() const { return generation_; }

 private:
  void rerender() { ++generation_; }
  void update_renders(double dt_s);
  void submit_if_due(int side);
  void draw_panels(const Gui& gui);
  void draw_present(const Gui& gui);
  void draw_overlays(int panel);
  void overlay_segments(int panel, const std::vector<ScreenSegment>& segments, unsigned colour);
  void overlay_box(int panel, const glm::ivec4& box, unsigned colour, float thickness);  // x0, y0, x1, y1 inclusive
  // The structure overlay (structure_overlay.cpp): the raycaster's structure, the rasterizer's tiles.
  void draw_structure(int panel);
  void draw_tiles(int panel);
  void update_walk(int side);
  // The cost maps are wanted by a cost view, and by the structure overlay's probe (the render's exact counts).
  bool cost_wanted() const {
    return settings_.show_left == ShowMode::Cost || settings_.show_right == ShowMode::Cost || settings_.structure.show;
  }
  void handle_input(const PanelInput& in, const PanelRect& rect);
  void update_probes();
  void draw_below_panels(ImFont* mono);
  void draw_panel_numbers(int panel, const Gui& gui, float width);
  // The figures of panel 0, 1 (the loops) or 2 (the diff), and its headline. `with_probe`: the probe's
  // short facts too (the normal layout shows its full readout below instead).
  FactList column_facts(int panel, bool with_probe) const;
  Fact column_callout(int panel) const;
  LoopFactsInput loop_input(int side) const;
  DiffFactsInput diff_input() const;
  FactList structure_facts(int side) const;
  void draw_callout(const Fact& callout, ImFont* font, float width) const;
  std::string side_words(int side) const;
  PanelLabel panel_label(int panel) const;  // the words over panel 0, 1 or 2
  // The sidecar's parts (compare_sidecar.cpp).
  nlohmann::json panel_geometry_json(int i) const;
  void describe_loop(int i, nlohmann::json& p) const;
  void describe_diff(nlohmann::json& p) const;
  nlohmann::json stepping_json() const;
  nlohmann::json numbers_json() const;
  nlohmann::json cli_json() const;
  void draw_referee_probe() const;
  float panel_scale(float avail_w, float avail_h, int w, int h) const;
  // The frame size the loops render at: the chosen one (0: the scene's), the same in every layout.
  glm::ivec2 frame_size() const { return glm::ivec2(settings_.width, settings_.height); }
  void stop_stepping();
  void upload_cursor_frames();

  const gl::Programs& programs_;
  SceneState scene_;
  CompareSettings settings_;
  std::array<std::unique_ptr<LoopPanel>, 2> panels_;
  DiffPanel diff_;
  std::array<PanelRect, 3> rects_;  // each panel's picture on screen
  std::array<PanelRect, 3> boxes_;  // the room each panel's picture was given (it is letterboxed inside)
  // What was drawn over each panel this frame, in frame pixels (for the sidecar: tests mask it out).
  struct Overlays {
    std::vector<ScreenSegment> segments;
    std::vector<glm::ivec4> boxes;  // x0, y0, x1, y1 inclusive
  };
  std::array<Overlays, 3> overlays_;
  // The structure overlay: the structure, the probed ray's walk through it per side (and what it was for).
  StructureView structure_;
  std::array<std::optional<ProbedWalk>, 2> walks_;
  struct Visits {
    VisitCounts counts;
    std::shared_ptr<const FrameBuffer> frame;  // what they were counted on
    AccelStructure accel = AccelStructure::Bvh;
  };
  std::array<Visits, 2> visits_;
  bool cost_rendering_ = false;  // renders ask for the cost maps (a panel shows its cost)
  uint64_t generation_ = 1;
  std::array<bool, 2> frame_changed_{true, true};

  Prober prober_;
  std::optional<glm::ivec2> hover_, pinned_;
  std::array<std::optional<PixelProbe>, 2> probes_;
  std::array<const FrameBuffer*, 2> probed_frames_{nullptr, nullptr};
  std::optional<glm::ivec2> probed_pixel_;

  bool controls_visible_ = true;
  bool present_ = false;
  float label_height_ = 0, label_needed_ = 0;  // the panels' label boxes: given, and needed by the longest label
  // What each column showed last frame: its figures and which of them were drawn, its headline.
  std::array<FactList, 3> shown_facts_;
  std::array<std::vector<bool>, 3> shown_lines_;
  std::array<Fact, 3> callouts_;
  std::array<std::vector<uint8_t>, 2> drawn_;  // stepping: the pixels each loop has drawn
  std::vector<uint8_t> both_drawn_;
  std::unique_ptr<StepSession> stepping_;
  std::shared_ptr<const std::vector<TraceEvent>> left_trace_;
  PlaySettings play_;
  int64_t preset_outer_steps_ = -1;
  double since_upload_s_ = 0;
  bool upload_pending_ = false;
  std::array<std::shared_ptr<const Scene>, 2> probe_scenes_;
};

}  // namespace rastray::viewer
