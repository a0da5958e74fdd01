// The screenshot sidecar of the side-by-side tab: where each panel is on screen and what it shows, the
// layout, and the stepping cursors. Tests read it to find the panels in the PNG and to check their state.
#include <imgui.h>
#include <cmath>

#include "compare/mismatch.h"
#include "renderers/loop_cursors.h"
#include "viewer/cli_equivalent.h"
#include "viewer/compare_tab.h"
#include "viewer/panel_facts.h"

namespace rastray::viewer {

namespace {
// The probe's shadow tests at the probed pixel, per light (what the probe readout shows).
nlohmann::json shadows_json(const std::vector<ShadowProbe>& shadows) {
  nlohmann::json out = nlohmann::json::array();
  for (const ShadowProbe& sp : shadows)
    out.push_back({{"light", sp.light},
                   {"tested", sp.tested},
                   {"lit", sp.lit},
                   {"by_ray", sp.by_ray},
                   {"offset", sp.offset},
                   {"t_min", sp.t_min},
                   {"occluder", sp.occluder == kNoPrim ? -1 : int64_t(sp.occluder)},
                   {"face", sp.face},
                   {"bias", sp.bias},
                   {"normal_offset", sp.normal_offset},
                   {"normal_offset_texels", sp.normal_offset_texels}});
  return out;
}

// A rectangle on screen in framebuffer (screenshot) pixels.
nlohmann::json screen_box(ImVec2 min, float width, float height, ImVec2 fb_scale) {
  return {{"x", int(std::lround(min.x * fb_scale.x))},
          {"y", int(std::lround(min.y * fb_scale.y))},
          {"width", int(std::lround(width * fb_scale.x))},
          {"height", int(std::lround(height * fb_scale.y))}};
}
}  // namespace

// Panel i's rectangle, frame size and overlays.
nlohmann::json CompareTab::panel_geometry_json(int i) const {
  const ImVec2 fb_scale = ImGui::GetIO().DisplayFramebufferScale;
  const char* names[] = {"left", "right", "diff"};
  const PanelRect& r = rects_[i];
  // Framebuffer (screenshot) pixels: the top-left, the size on screen, screen pixels per frame pixel.
  nlohmann::json p = screen_box(r.min, r.image_width * r.scale, r.image_height * r.scale, fb_scale);
  p["name"] = names[i];
  // The room the picture was given (the projector layout letterboxes it there; the normal layout: the picture).
  const PanelRect& b = boxes_[i];
  p["box"] = screen_box(b.min, b.image_width * b.scale, b.image_height * b.scale, fb_scale);
  p["scale"] = r.scale * fb_scale.x;
  p["frame_width"] = r.image_width;
  p["frame_height"] = r.image_height;
  nlohmann::json segments = nlohmann::json::array(), boxes = nlohmann::json::array();
  for (const ScreenSegment& g : overlays_[i].segments) segments.push_back({g.a.x, g.a.y, g.b.x, g.b.y});
  for (const glm::ivec4& b : overlays_[i].boxes) boxes.push_back({b.x, b.y, b.z, b.w});
  // Drawn over the frame (frame pixels): segments 2 screen pixels wide, boxes' outlines at least 5 px wide.
  p["overlays"] = {{"segments", segments}, {"pixel_boxes", boxes}};
  return p;
}

// A loop panel's renderer, state, options, probe and structure walk.
void CompareTab::describe_loop(int i, nlohmann::json& p) const {
  const LoopPanel& lp = *panels_[i];
  p["renderer"] = stepping_ ? stepping_->renderer(i) : lp.result().renderer;
  p["show"] = show_mode_name(lp.show_mode());
  p["complete"] = lp.complete();
  p["time_s"] = lp.result().time_s;
  p["mean_time_s"] = lp.mean_time_s();
  p["renders"] = lp.renders();
  p["partial_frames"] = lp.partial_frames();
  p["progressive"] = lp.result().progressive;
  p["options"] = {
      {"accel", std::string(name_of(lp.result().options.accel, kAccelNames))},
      {"raster_traversal", std::string(name_of(lp.result().options.raster_traversal, kRasterTraversalNames))},
      {"cost_map", lp.result().options.cost_map}};
  if (lp.show_mode() == ShowMode::Cost) p["cost_max"] = lp.cost_max();
  if (probes_[i])
    p["probe"] = {{"x", probes_[i]->x}, {"y", probes_[i]->y}, {"shadows", shadows_json(probes_[i]->shadows)}};
  if (!settings_.structure.show || !walks_[i]) return;
  const ProbedWalk& w = *walks_[i];
  const VisitCounts& v = visits_[i].counts;
  p["structure"] = {{"describe", structure_.describe()},
                    {"depth", settings_.structure.depth},
                    {"shapes", w.shapes},
                    {"pixel", {w.pixel.x, w.pixel.y}},
                    {"entered", w.walk.entered},
                    {"entered_drawn", w.entered_drawn},
                    {"missed", w.walk.missed},
                    {"primitives", w.walk.primitives},
                    {"visit_rays", v.rays},
                    {"visits_max", v.max},
                    {"root_visits", v.entered.count(0) ? v.entered.at(0) : 0}};
}

// The diff panel's mode, its figures and the referee's judgement.
void CompareTab::describe_diff(nlohmann::json& p) const {
  p["mode"] = diff_mode_name(settings_.diff.mode);
  if (settings_.diff.mode == DiffMode::Shadows) {
    const ShadowCounts& k = diff_.shadow_counts();
    p["shadows"] = {{"known", k.known},      {"left_only", k.left_only}, {"right_only", k.right_only},
                    {"both", k.shadow_both}, {"lit_both", k.lit_both},   {"other_lights", k.other_lights}};
  }
  p["depth_scale"] = diff_.scale();
  if (diff_.report()) p["report"] = to_json(*diff_.report());
  if (const RefereeResult* r = diff_.referee())
    p["referee"] = {{"classes", to_json(r->report)}, {"verdicts", referee_json(r->report)}, {"seconds", r->seconds}};
}

nlohmann::json CompareTab::describe() const {
  nlohmann::json panels = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) {
    nlohmann::json p = panel_geometry_json(i);
    if (i < 2)
      describe_loop(i, p);
    else
      describe_diff(p);
    panels.push_back(p);
  }
  nlohmann::json out = {{"panels", panels}, {"scene", scene_.catalog().entries()[scene_.current()].label}};
  // The layout: the labels' boxes against what their words need, and the frame the loops render.
  const ImVec2 fb_scale = ImGui::GetIO().DisplayFramebufferScale;
  const FrameBuffer* f = panels_[0]->frame();
  out["layout"] = {{"present", present_},
                   {"label_height", label_height_ * fb_scale.y},
                   {"label_needed", label_needed_ * fb_scale.y},
                   {"frame", {f ? f->width : 0, f ? f->height : 0}}};
  // What each column showed: its headline and its figures, each with its exact value and whether it was drawn.
  const char* names[] = {"left", "right", "diff"};
  for (int i = 0; i < 3; ++i)
    out["columns"][names[i]] = {{"callout",
                                 {{"key", callouts_[size_t(i)].key},
                                  {"text", callouts_[size_t(i)].text},
                                  {"unit", callouts_[size_t(i)].unit},
                                  {"value", callouts_[size_t(i)].value}}},
                                {"facts", facts_json(shown_facts_[size_t(i)], shown_lines_[size_t(i)])}};
  out["numbers"] = numbers_json();
  // The camera the frames were rendered with (a lesson turns it): a scene with it gives compare the same frames.
  std::shared_ptr<const Scene> scene = stepping_ ? stepping_->scene() : panels_[0]->result().scene;
  if (scene) {
    const Camera& c = scene->camera;
    out["camera"] = {{"eye", {c.eye.x, c.eye.y, c.eye.z}},
                     {"target", {c.target.x, c.target.y, c.target.z}},
                     {"up", {c.up.x, c.up.y, c.up.z}},
                     {"fovy", c.fovy_deg},
                     {"near", c.near_plane},
                     {"far", c.far_plane},
                     {"width", c.width},
                     {"height", c.height}};
  }
  if (stepping_) out["stepping"] = stepping_json();
  out["cli"] = cli_json();
  return out;
}

// The command line that gives these frames' numbers (cli_equivalent.h).
nlohmann::json CompareTab::cli_json() const {
  CliState s;
  s.scene = scene_.catalog().entries()[scene_.current()].path;
  const FrameBuffer* f = stepping_ && stepping_->cursor(0) ? &stepping_->cursor(0)->frame() : panels_[0]->frame();
  s.frame = f ? glm::ivec2(f->width, f->height) : frame_size();
  for (int side = 0; side < 2; ++side) {
    // The options the frames were rendered with (while stepping: the cursors', the settings').
    s.options[size_t(side)] = stepping_ ? settings_.options[size_t(side)] : panels_[side]->result().options;
    s.renderers[size_t(side)] = stepping_ ? stepping_->renderer(side) : panels_[side]->result().renderer;
    const LoopCursor* c = stepping_ ? stepping_->cursor(side) : nullptr;
    if (c) s.cursor[size_t(side)] = std::make_pair(c->position().outer, c->position().inner);
  }
  return cli_equivalent(s);
}

// Every number the three columns hold (drawn or not, in either layout: the same facts), keyed as the facts
// are; the timings apart, as they differ run to run.
nlohmann::json CompareTab::numbers_json() const {
  nlohmann::json numbers = nlohmann::json::object(), times = nlohmann::json::object();
  for (int i = 0; i < 3; ++i) {
    collect_numbers(column_facts(i, true), numbers, times);
    const Fact c = column_callout(i);
    if (!c.key.empty() && !c.value.is_null()) numbers[c.key] = c.value;
  }
  return {{"values", numbers}, {"times", times}};
}

// Each side's cursor: its loop, how far it is, its work.
nlohmann::json CompareTab::stepping_json() const {
  nlohmann::json sides = nlohmann::json::array();
  for (int side = 0; side < 2; ++side) {
    const LoopCursor* c = stepping_->cursor(side);
    if (!c) {
      sides.push_back(nullptr);
      continue;
    }
    CursorPosition at = c->position();
    sides.push_back({{"loop", c->loop()},
                     {"outer", at.outer},
                     {"outer_total", at.outer_total},
                     {"work", c->work()},
                     {"done", c->done()}});
  }
  nlohmann::json j = {{"preset_outer_steps", preset_outer_steps_}, {"cursors", sides}};
  if (!stepping_->parting().empty()) j["parting"] = stepping_->parting();  // a student's trace beside ours
  return j;
}

}  // namespace rastray::viewer
