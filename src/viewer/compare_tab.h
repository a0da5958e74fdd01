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
#include "viewer/gl/programs.h"
#include "viewer/loop_panel.h"
#include "viewer/panel_view.h"
#include "viewer/probe.h"
#include "viewer/scene_state.h"
#include "viewer/step_session.h"

struct ImFont;

namespace rastray::viewer {

class CompareTab {
 public:
  CompareTab(const gl::Programs& programs, SceneState scene, CompareSettings settings);

  // Draws the tab into the current ImGui window. Returns a requested UI scale, if the user changed it.
  std::optional<float> draw(float ui_scale, ImFont* mono, double dt_s);
  void open_dropped(const std::string& path);

  // Enters step mode with both loops advanced `outer` outer steps (the --step-outer preset).
  void start_stepping(uint64_t outer);
  void set_lockstep(bool on) { play_.lockstep = on; }
  // Orbits the camera by `degrees` about the up axis (the rate check drives it, as a mouse drag would).
  void orbit_by(double degrees);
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
  void draw_panels(ImFont* mono);
  void draw_overlays(int panel);
  void overlay_segments(int panel, const std::vector<ScreenSegment>& segments, unsigned colour);
  void overlay_box(int panel, const glm::ivec4& box, unsigned colour, float thickness);  // x0, y0, x1, y1 inclusive
  void handle_input(const PanelInput& in, const PanelRect& rect);
  void update_probes();
  void draw_below_panels(ImFont* mono);
  void draw_referee_probe() const;
  float panel_scale(float avail_w, float avail_h, int w, int h) const;
  void stop_stepping();

  const gl::Programs& programs_;
  SceneState scene_;
  CompareSettings settings_;
  std::array<std::unique_ptr<LoopPanel>, 2> panels_;
  DiffPanel diff_;
  std::array<PanelRect, 3> rects_;
  // What was drawn over each panel this frame, in frame pixels (for the sidecar: tests mask it out).
  struct Overlays {
    std::vector<ScreenSegment> segments;
    std::vector<glm::ivec4> boxes;  // x0, y0, x1, y1 inclusive
  };
  std::array<Overlays, 3> overlays_;
  uint64_t generation_ = 1;
  std::array<bool, 2> frame_changed_{true, true};

  Prober prober_;
  std::optional<glm::ivec2> hover_, pinned_;
  std::array<std::optional<PixelProbe>, 2> probes_;
  std::array<const FrameBuffer*, 2> probed_frames_{nullptr, nullptr};
  std::optional<glm::ivec2> probed_pixel_;

  bool controls_visible_ = true;
  std::unique_ptr<StepSession> stepping_;
  PlaySettings play_;
  int64_t preset_outer_steps_ = -1;
  double since_upload_s_ = 0;
  bool upload_pending_ = false;
  std::array<std::shared_ptr<const Scene>, 2> probe_scenes_;
};

}  // namespace rastray::viewer
