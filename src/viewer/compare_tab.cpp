#include "viewer/compare_tab.h"

#include <imgui.h>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/image/cost_image.h"
#include "common/shading/option_settings.h"
#include "compare/mismatch_words.h"
#include "renderers/loop_cursors.h"
#include "renderers/registry.h"
#include "viewer/colour_bar.h"
#include "viewer/compare_colours.h"
#include "viewer/drawn_pixels.h"
#include "viewer/gui.h"
#include "viewer/options_panel.h"

namespace rastray::viewer {

namespace {
constexpr double kUploadInterval_s = 1.0 / 30;  // stepping: frames uploaded at most this often while playing

}  // namespace

CompareTab::CompareTab(const gl::Programs& programs, SceneState scene, CompareSettings settings)
    : programs_(programs), scene_(std::move(scene)), settings_(std::move(settings)), diff_(programs) {
  auto cpu_gate = std::make_shared<std::mutex>();  // the two panels' renders take turns on the cores
  for (auto& p : panels_) p = std::make_unique<LoopPanel>(programs, cpu_gate);
}

void CompareTab::open_dropped(const std::string& path) {
  if (!SceneCatalog::loadable(path)) return;
  stop_stepping();
  if (scene_.open_path(path)) rerender();
}

void CompareTab::orbit_by(double degrees) {
  double h = scene_.base() ? scene_.base()->camera.height : 480;
  scene_.camera().orbit(degrees / 180.0 * h, 0, h);
  scene_.camera_changed();
  rerender();
}

void CompareTab::turn_camera(double yaw, double pitch, double zoom_clicks) {
  if (yaw == 0 && pitch == 0 && zoom_clicks == 0) return;
  double h = scene_.base() ? scene_.base()->camera.height : 480;
  scene_.camera().orbit(yaw / 180.0 * h, pitch / 180.0 * h, h);  // 180 degrees across the panel's height
  scene_.camera().zoom(zoom_clicks);
  scene_.camera_changed();
  rerender();
}

// ---- rendering --------------------------------------------------------------------------------------

void CompareTab::submit_if_due(int side) {
  LoopPanel& panel = *panels_[side];
  if (panel.submitted_generation() == generation_) return;
  // A fast render under way finishes first (it takes a fraction of a second); then the newest request goes.
  // A progressive one is cut short at its next chunk.
  if (panel.busy() && !panel.progressive_running()) return;
  std::shared_ptr<const Scene> scene = scene_.render_scene(frame_size().x, frame_size().y);
  if (!scene) return;
  const std::string& renderer = side == 0 ? settings_.left : settings_.right;
  RenderRequest request;
  request.scene = std::move(scene);
  request.renderer = renderer;
  request.options = settings_.options[size_t(side)];
  request.options.cost_map |= cost_rendering_;
  const RendererEntry* entry = find_renderer(renderer);
  request.progressive = settings_.progressive && entry && entry->make_rows;
  request.generation = generation_;
  panel.submit(std::move(request));
}

void CompareTab::update_renders(double dt_s) {
  panels_[0]->set_show_mode(settings_.show_left);
  panels_[1]->set_show_mode(settings_.show_right);
  // A cost view needs the cost maps: render once more with them on (they stay on while one is shown).
  if (cost_wanted() != cost_rendering_) {
    cost_rendering_ = cost_wanted();
    if (cost_rendering_) rerender();
  }
  if (stepping_) {
    stepping_->tick(dt_s, play_);
    since_upload_s_ += dt_s;
    upload_pending_ = stepping_->take_changed() || upload_pending_;
    bool moving = stepping_->playing() || stepping_->running_to_end();
    if (upload_pending_ && (!moving || since_upload_s_ >= kUploadInterval_s)) upload_cursor_frames();
  } else {
    for (int side = 0; side < 2; ++side) {
      submit_if_due(side);
      frame_changed_[side] = panels_[side]->poll() || frame_changed_[side];
    }
  }
  // One colour scale for both cost views (as compare's cost images): the larger of the two maxima.
  const uint32_t cost_scale = std::max(panels_[0]->cost_max(), panels_[1]->cost_max());
  for (auto& p : panels_) p->set_cost_scale(cost_scale);
  diff_.update(*panels_[0], *panels_[1], settings_.diff, frame_changed_[0] || frame_changed_[1],
               stepping_ ? &both_drawn_ : nullptr);
}

// Stepping: each cursor's frame to its panel, the pixels it has not reached yet marked, and which pixels
// both have drawn (the diff compares those only).
void CompareTab::upload_cursor_frames() {
  for (int side = 0; side < 2; ++side)
    if (const LoopCursor* c = stepping_->cursor(side)) {
      drawn_[side] = drawn_pixels(*c);
      panels_[side]->show_external(c->frame(), drawn_[side]);
      frame_changed_[side] = true;
    } else if (const FrameBuffer* f = panels_[side]->frame()) {
      drawn_[side].assign(size_t(f->width) * f->height, 1);  // a loop that cannot be stepped: its whole frame
    }
  both_drawn_ = drawn_by_both(drawn_[0], drawn_[1]);
  upload_pending_ = false;
  since_upload_s_ = 0;
}

bool CompareTab::settled() const {
  if (stepping_) return !stepping_->running_to_end() && !stepping_->playing();
  for (const auto& p : panels_)
    if (!p->complete() || p->submitted_generation() != generation_ || p->result().generation != generation_)
      return false;
  bool judged = settings_.diff.mode != DiffMode::Referee || diff_.referee();
  return diff_.report() && diff_.report_final() && judged;
}

// ---- stepping ---------------------------------------------------------------------------------------

void CompareTab::start_stepping(uint64_t outer) {
  stop_stepping();
  std::shared_ptr<const Scene> scene = scene_.render_scene(frame_size().x, frame_size().y);
  if (!scene) return;
  stepping_ = std::make_unique<StepSession>(scene, settings_.left, settings_.right, settings_.options, left_trace_);
  if (outer > 0) stepping_->step(StepUnit::Outer, outer, play_);
  preset_outer_steps_ = int64_t(outer);
  upload_pending_ = true;
  since_upload_s_ = kUploadInterval_s;
}

void CompareTab::stop_stepping() {
  if (!stepping_) return;
  for (auto& p : panels_) p->stop_external();
  stepping_.reset();
  drawn_ = {};
  both_drawn_.clear();
  frame_changed_ = {true, true};
  preset_outer_steps_ = -1;
}

// ---- the probe --------------------------------------------------------------------------------------

void CompareTab::update_probes() {
  std::optional<glm::ivec2> target = pinned_ ? pinned_ : hover_;
  std::array<const FrameBuffer*, 2> frames = {panels_[0]->frame(), panels_[1]->frame()};
  bool stale = target != probed_pixel_ || frames != probed_frames_ || frame_changed_[0] || frame_changed_[1];
  if (!stale) return;
  probed_pixel_ = target;
  probed_frames_ = frames;
  for (int side = 0; side < 2; ++side) {
    probes_[side].reset();
    probe_scenes_[side].reset();
    if (!target || !frames[side]) continue;
    std::shared_ptr<const Scene> scene = stepping_ ? stepping_->scene() : panels_[side]->result().scene;
    const RenderOptions& options = stepping_ ? settings_.options[size_t(side)] : panels_[side]->result().options;
    const std::string& renderer = stepping_ ? stepping_->renderer(side) : panels_[side]->result().renderer;
    probes_[side] = prober_.probe(renderer, scene, options, *frames[side], target->x, target->y);
    probe_scenes_[side] = scene;
  }
}

// ---- drawing ----------------------------------------------------------------------------------------

std::optional<float> CompareTab::draw(const Gui& gui, double dt_s) {
  update_renders(dt_s);
  OptionsChange change;
  if (present_) {
    // The projector layout: no controls column at all (P brings it back).
  } else if (controls_visible_) {
    ImGui::BeginChild("controls", ImVec2(std::round(330 * gui.style_scale()), 0), true);
    if (ImGui::SmallButton("◀ hide controls")) controls_visible_ = false;
    SceneSummary summary{scene_.current(), scene_.base(), scene_.error(), scene_.camera().moved()};
    change = draw_options_panel(settings_, scene_.catalog(), summary, diff_.scale(), gui.scale());
    ImGui::EndChild();
  } else {
    // Hidden (more room for the panels on a projector): a narrow strip with the button that brings them back.
    ImGui::BeginChild("controls", ImVec2(ImGui::GetFrameHeight() * 1.4f, 0), true, ImGuiWindowFlags_NoScrollbar);
    if (ImGui::SmallButton("▶")) controls_visible_ = true;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("show the controls");
    ImGui::EndChild();
  }
  if (present_) {
    ImGui::BeginChild("panels", ImVec2(0, 0), false, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    draw_present(gui);
    ImGui::EndChild();
  } else {
    ImGui::SameLine();
    ImGui::BeginChild("panels", ImVec2(0, 0), false, ImGuiWindowFlags_HorizontalScrollbar);
    draw_panels(gui);
    draw_below_panels(gui.mono_font());
    ImGui::EndChild();
  }

  bool restart_stepping = false;
  if (change.scene && scene_.open(*change.scene)) {
    pinned_.reset();
    change.rerender = true;
  }
  if (change.reset_camera) {
    scene_.reset_camera();
    change.rerender = true;
  }
  if (change.rerender) {
    rerender();
    restart_stepping = stepping_ != nullptr;
  }
  if (restart_stepping) start_stepping(0);
  update_probes();
  frame_changed_ = {false, false};
  return change.ui_scale;
}

void CompareTab::handle_input(const PanelInput& in, const PanelRect& rect) {
  if (in.hover) hover_ = in.hover;
  if (in.clicked && in.hover) pinned_ = pinned_ == in.hover ? std::nullopt : in.hover;
  if (stepping_) return;  // the camera stays put while the loops are stepped
  const double panel_height = rect.image_height * rect.scale;
  bool moved = false;
  if (in.orbit.x != 0 || in.orbit.y != 0) {
    scene_.camera().orbit(in.orbit.x, in.orbit.y, panel_height);
    moved = true;
  }
  if (in.pan.x != 0 || in.pan.y != 0) {
    scene_.camera().pan(in.pan.x, in.pan.y, panel_height);
    moved = true;
  }
  if (in.wheel != 0) {
    scene_.camera().zoom(in.wheel);
    moved = true;
  }
  if (moved) {
    scene_.camera_changed();
    rerender();
  }
}

}  // namespace rastray::viewer
