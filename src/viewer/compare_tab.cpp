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
#include "viewer/options_panel.h"
#include "viewer/panel_labels.h"
#include "viewer/probe_view.h"
#include "viewer/referee_view.h"
#include "viewer/step_controls.h"

namespace rastray::viewer {

namespace {
constexpr double kUploadInterval_s = 1.0 / 30;  // stepping: frames uploaded at most this often while playing

ImTextureID texture_id(GLuint texture) { return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture)); }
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
    if (upload_pending_ && (!moving || since_upload_s_ >= kUploadInterval_s)) {
      for (int side = 0; side < 2; ++side)
        if (const LoopCursor* c = stepping_->cursor(side)) {
          panels_[side]->show_external(c->frame());
          frame_changed_[side] = true;
        }
      upload_pending_ = false;
      since_upload_s_ = 0;
    }
  } else {
    for (int side = 0; side < 2; ++side) {
      submit_if_due(side);
      frame_changed_[side] = panels_[side]->poll() || frame_changed_[side];
    }
  }
  diff_.update(*panels_[0], *panels_[1], settings_.diff, frame_changed_[0] || frame_changed_[1]);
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
  stepping_ = std::make_unique<StepSession>(scene, settings_.left, settings_.right, settings_.options);
  if (outer > 0) stepping_->step(StepUnit::Outer, outer, play_);
  preset_outer_steps_ = int64_t(outer);
  upload_pending_ = true;
  since_upload_s_ = kUploadInterval_s;
}

void CompareTab::stop_stepping() {
  if (!stepping_) return;
  for (auto& p : panels_) p->stop_external();
  stepping_.reset();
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

std::optional<float> CompareTab::draw(float ui_scale, ImFont* mono, double dt_s) {
  update_renders(dt_s);
  OptionsChange change;
  if (present_) {
    // The projector layout: no controls column at all (P brings it back).
  } else if (controls_visible_) {
    ImGui::BeginChild("controls", ImVec2(std::round(330 * ui_scale), 0), true);
    if (ImGui::SmallButton("◀ hide controls")) controls_visible_ = false;
    SceneSummary summary{scene_.current(), scene_.base(), scene_.error(), scene_.camera().moved()};
    change = draw_options_panel(settings_, scene_.catalog(), summary, diff_.scale(), ui_scale);
    ImGui::EndChild();
  } else {
    // Hidden (more room for the panels on a projector): a narrow strip with the button that brings them back.
    ImGui::BeginChild("controls", ImVec2(ImGui::GetFrameHeight() * 1.4f, 0), true, ImGuiWindowFlags_NoScrollbar);
    if (ImGui::SmallButton("▶")) controls_visible_ = true;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("show the controls");
    ImGui::EndChild();
  }
  if (!present_) ImGui::SameLine();
  ImGui::BeginChild("panels", ImVec2(0, 0), false, present_ ? ImGuiWindowFlags_NoScrollbar : ImGuiWindowFlags_HorizontalScrollbar);
  draw_panels(mono);
  draw_below_panels(mono);
  ImGui::EndChild();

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

void CompareTab::draw_panels(ImFont* mono) {
  const float line = ImGui::GetTextLineHeightWithSpacing();
  ImVec2 avail = ImGui::GetContentRegionAvail();
  const float gap = ImGui::GetStyle().ItemSpacing.x;
  // The labels over the panels: as high as the longest one needs at the column's width.
  std::array<PanelLabel, 3> labels;
  for (int panel = 0; panel < 3; ++panel) {
    labels[size_t(panel)] =
        panel < 2 ? loop_label(panel, stepping_ ? stepping_->renderer(panel) : panels_[panel]->result().renderer,
                               *panels_[panel], stepping_ != nullptr,
                               side_words(panel))
                  : diff_label(settings_.diff.mode, settings_.left, settings_.right, diff_.referee_status());
    if (present_) {  // the projector layout: the title and the status on one line (wrapped if need be)
      PanelLabel& l = labels[size_t(panel)];
      l.subtitle.clear();
      if (l.progress < 0 && !l.error) l.title += "   " + l.status, l.status.clear();
    }
  }
  const float column = std::floor((avail.x - 2 * gap) / 3 - 2);
  label_needed_ = 0;
  for (const PanelLabel& l : labels) label_needed_ = std::max(label_needed_, panel_label_height(l, column));
  // Room below the panels for their numbers, the key, the stepping controls and the probe; at least half
  // the height stays for the panels themselves, whatever the UI scale. The projector layout keeps a box of
  // its own for the controls and the probe (a quarter of the height) and four lines for the numbers.
  const float stats = 0;  // the numbers under the panels are in `below`'s reckoning (or the projector's box)
  const float window_h = ImGui::GetMainViewport()->Size.y;
  const float below = present_ ? std::max(window_h * 0.18f, 5 * line) : std::min(line * 17, avail.y * 0.5f);
  label_height_ = present_ ? label_needed_ : std::max(3 * line, std::min(label_needed_, 5 * line));
  if (present_) fit_present_size(column, avail.y - label_height_ - stats - below);
  std::shared_ptr<const Scene> scene = scene_.render_scene(frame_size().x, frame_size().y);
  int w = panels_[0]->width() ? panels_[0]->width() : (scene ? scene->camera.width : 320);
  int h = panels_[0]->height() ? panels_[0]->height() : (scene ? scene->camera.height : 240);
  float scale = panel_scale(avail.x, avail.y - label_height_ - stats - below, w, h);
  bool smooth = scale < 1;
  for (auto& p : panels_) p->set_smooth(smooth);
  diff_.set_smooth(smooth);
  // Each panel's column: its image, or a third of the width if that is wider (room for the words).
  const float width = std::max(std::round(w * scale), column);

  hover_.reset();
  // A table of three fixed columns: whatever does not fit a column is clipped, never pushing the next one.
  if (!ImGui::BeginTable("panel columns", 3, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_NoPadOuterX)) return;
  for (int panel = 0; panel < 3; ++panel) ImGui::TableSetupColumn(nullptr, ImGuiTableColumnFlags_WidthFixed, width);
  for (int panel = 0; panel < 3; ++panel) {
    ImGui::TableNextColumn();
    ImGui::PushID(panel);
    const char* names[] = {"##left", "##right", "##diff"};
    draw_panel_label(labels[size_t(panel)], width, label_height_);
    GLuint texture = panel < 2 ? panels_[panel]->texture() : diff_.texture();
    int tw = panel < 2 ? panels_[panel]->width() : diff_.width();
    int th = panel < 2 ? panels_[panel]->height() : diff_.height();
    bool shown = texture && tw == w && th == h;
    PanelInput in = image_panel(names[panel], shown ? texture_id(texture) : ImTextureID{}, w, h, scale, rects_[panel]);
    handle_input(in, rects_[panel]);
    draw_overlays(panel);
    if (!present_) draw_panel_numbers(panel, mono, width);  // the projector layout: in the box below
    ImGui::PopID();
  }
  ImGui::EndTable();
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

void CompareTab::draw_below_panels(ImFont* mono) {
  ImGui::Separator();
  if (present_) {
    // The projector layout: the controls and the probe in a box filling the rest (scrolled inside if long).
    below_rect_.min = ImGui::GetCursorScreenPos();
    ImVec2 room = ImGui::GetContentRegionAvail();
    below_rect_.image_width = int(room.x);
    below_rect_.image_height = int(room.y);
    ImGui::BeginChild("below panels", ImVec2(0, 0), false);
    // Two columns: the stepping controls, the probe and the loops' numbers under the two loops; the diff's
    // key and figures under the diff panel.
    if (ImGui::BeginTable("below columns", 2, ImGuiTableFlags_SizingStretchProp)) {
      ImGui::TableSetupColumn(nullptr, ImGuiTableColumnFlags_WidthStretch, 2.0f);
      ImGui::TableSetupColumn(nullptr, ImGuiTableColumnFlags_WidthStretch, 1.0f);
      ImGui::TableNextColumn();
      draw_below_contents(mono);
      if (ImGui::BeginTable("loop numbers", 2, ImGuiTableFlags_SizingStretchSame)) {
        for (int panel = 0; panel < 2; ++panel) {
          ImGui::TableNextColumn();
          ImGui::PushID(panel);
          draw_panel_numbers(panel, mono, ImGui::GetContentRegionAvail().x);
          ImGui::PopID();
        }
        ImGui::EndTable();
      }
      ImGui::TableNextColumn();
      draw_panel_numbers(2, mono, ImGui::GetContentRegionAvail().x);
      ImGui::EndTable();
    }
    ImGui::EndChild();
    return;
  }
  below_rect_ = PanelRect{};
  draw_below_contents(mono);
}

void CompareTab::draw_below_contents(ImFont* mono) {
  if (stepping_) {
    StepControlsOutcome out = draw_step_controls(*stepping_, play_);
    if (ImGui::BeginTable("cursors", 2, ImGuiTableFlags_SizingStretchSame)) {
      ImGui::TableNextColumn();
      draw_cursor_state("LEFT", stepping_->cursor(0), mono, stepping_->scene().get());
      ImGui::TableNextColumn();
      draw_cursor_state("RIGHT", stepping_->cursor(1), mono, stepping_->scene().get());
      ImGui::EndTable();
    }
    if (out.leave)
      stop_stepping();
    else if (out.restart)
      start_stepping(0);
  } else {
    bool can_step = has_cursor(settings_.left) || has_cursor(settings_.right);
    ImGui::BeginDisabled(!can_step);
    if (ImGui::Button("Step through the loops")) start_stepping(0);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped(can_step ? "watch each loop test one triangle or pixel at a time"
                                : "(the GL reference cannot be stepped: its loop runs inside Mesa)");
    ImGui::PopStyleColor();
  }
  ImGui::Separator();
  if (!probes_[0] && !probes_[1]) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("Probe: hover a pixel of any panel to see what both loops computed there; click to pin it.");
    ImGui::PopStyleColor();
    return;
  }
  ImGui::Text("Probe (%s): %s", pinned_ ? "pinned" : "hover",
              pinned_ ? "click the pixel again to unpin" : "click to pin");
  draw_referee_probe();
  if (ImGui::BeginTable("probe", 2, ImGuiTableFlags_SizingStretchSame | ImGuiTableFlags_BordersInnerV)) {
    for (int side = 0; side < 2; ++side) {
      ImGui::TableNextColumn();
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(side_colour(side)));
      ImGui::TextUnformatted(side == 0 ? "LEFT" : "RIGHT");
      ImGui::PopStyleColor();
      if (probes_[side]) draw_probe(*probes_[side], probe_scenes_[side].get(), mono);
      draw_structure_probe(side);
    }
    ImGui::EndTable();
  }
}

// Who is right at the probed pixel, when the "who is right" mode has judged the frames shown.
void CompareTab::draw_referee_probe() const {
  const RefereeResult* judged = diff_.referee();
  if (!judged || !probed_pixel_) return;
  const FrameBuffer& f = *judged->left;
  const glm::ivec2 p = *probed_pixel_;
  if (p.x < 0 || p.y < 0 || p.x >= f.width || p.y >= f.height) return;
  const size_t i = f.index(p.x, p.y);
  MismatchClass c = judged->report.pixel[i];
  ImGui::SameLine();
  if (c == MismatchClass::None) {
    ImGui::TextDisabled("   referee: the two agree here");
    return;
  }
  glm::u8vec3 col = mismatch_color(c);
  ImGui::TextColored(ImVec4(col.r / 255.0f, col.g / 255.0f, col.b / 255.0f, 1), "   referee: %s, %s",
                     class_words(c).c_str(),
                     verdict_words(judged->report.verdict[i], settings_.left, settings_.right).c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("(%s)", mismatch_explanation(c));  // what the class means, in a line
}

}  // namespace rastray::viewer
