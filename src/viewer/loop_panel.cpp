#include "viewer/loop_panel.h"

#include <algorithm>
#include <cmath>

#include "common/image/cost_image.h"
#include "viewer/drawn_pixels.h"

namespace rastray::viewer {

const char* show_mode_name(ShowMode mode) {
  switch (mode) {
    case ShowMode::Color:
      return "colour";
    case ShowMode::Depth:
      return "depth";
    case ShowMode::PrimitiveIds:
      return "primitive ids";
    case ShowMode::Cost:
      return "cost";
  }
  return "?";
}

ShowMode show_mode_from_word(const std::string& word) {
  if (word == "depth") return ShowMode::Depth;
  if (word == "ids") return ShowMode::PrimitiveIds;
  if (word == "cost") return ShowMode::Cost;
  return ShowMode::Color;
}

void LoopPanel::submit(RenderRequest request) {
  submitted_generation_ = request.generation;
  last_request_progressive_ = request.progressive;
  job_.submit(std::move(request));
}

bool LoopPanel::poll() {
  std::optional<RenderResult> r = job_.take();
  if (!r) return false;
  bool size_changed = !result_.frame || !r->frame || r->frame->width != result_.frame->width ||
                      r->frame->height != result_.frame->height;
  if (size_changed) reset_timing();
  if (r->complete && r->error.empty()) {
    ++renders_;
    total_time_s_ += r->time_s;
    partial_frames_ = partial_count_;
    partial_count_ = 0;
  } else if (r->error.empty()) {
    ++partial_count_;
  }
  if (!r->error.empty() && result_.frame) r->frame = result_.frame;  // keep showing the last picture
  result_ = std::move(*r);
  if (!external_ && result_.frame) upload(*result_.frame);
  return true;
}

void LoopPanel::show_external(const FrameBuffer& frame, std::vector<uint8_t> drawn) {
  external_ = &frame;
  drawn_ = std::move(drawn);
  upload(frame);
}

void LoopPanel::stop_external() {
  external_ = nullptr;
  drawn_.clear();
  if (result_.frame) upload(*result_.frame);
}

void LoopPanel::set_cost_scale(uint32_t scale) {
  if (scale == cost_scale_) return;
  cost_scale_ = scale;
  if (const FrameBuffer* f = frame()) {
    update_cost_picture(*f);
    redraw();
  }
}

const FrameBuffer* LoopPanel::frame() const {
  if (external_) return external_;
  return result_.frame.get();
}

void LoopPanel::set_show_mode(ShowMode mode) {
  if (mode == mode_) return;
  mode_ = mode;
  redraw();
}

void LoopPanel::upload(const FrameBuffer& frame) {
  textures_.upload(frame);
  target_.resize(frame.width, frame.height);
  // The depth view's range: the nearest and farthest hit of this frame.
  double lo = INFINITY, hi = -INFINITY;
  for (float d : frame.depth)
    if (std::isfinite(d)) {
      lo = std::min(lo, double(d));
      hi = std::max(hi, double(d));
    }
  near_ = std::isfinite(lo) ? lo : 0;
  far_ = std::isfinite(hi) ? hi : 1;
  update_cost_picture(frame);
  redraw();
}

void LoopPanel::update_cost_picture(const FrameBuffer& frame) {
  cost_max_ = 0;
  cost_mean_ = 0;
  cost_picture_ = {};
  cost_total_.clear();
  if (!frame.cost.recorded() || frame.cost.width != frame.width || frame.cost.height != frame.height) return;
  cost_total_ = total_cost(frame.cost);
  const CostFigures figures = cost_figures(cost_total_);
  cost_max_ = figures.max;
  cost_mean_ = figures.mean;
  const uint32_t scale = cost_scale();
  cost_picture_ = Image8(frame.width, frame.height);
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x)
      cost_picture_.set(x, y, viridis(cost_position(cost_total_[frame.index(x, y)], scale)));
}

void LoopPanel::redraw() {
  if (!textures_.width()) return;
  switch (mode_) {
    case ShowMode::Color:
      target_.draw(programs_.display, [&] { gl::bind_sampler(programs_.display, "u_image", 0, textures_.color()); });
      break;
    case ShowMode::Depth:
      target_.draw(programs_.depth, [&] {
        gl::bind_sampler(programs_.depth, "u_depth", 0, textures_.depth());
        programs_.depth.set("u_near", float(near_));
        programs_.depth.set("u_far", float(far_));
      });
      break;
    case ShowMode::PrimitiveIds:
      target_.draw(programs_.prim, [&] { gl::bind_sampler(programs_.prim, "u_prim", 0, textures_.prim()); });
      break;
    case ShowMode::Cost:
      // No cost map (the loop records none, or it is still rendering with them off): a dark panel.
      if (cost_picture_.width == textures_.width() && cost_picture_.height == textures_.height())
        target_.upload(cost_picture_);
      else
        target_.upload(Image8(textures_.width(), textures_.height(), glm::u8vec3(30, 30, 34)));
      break;
  }
  if (!drawn_.empty()) {  // stepping: the pixels the loop has not reached yet
    Image8 picture = target_.read();
    paint_not_drawn(picture, drawn_);
    target_.upload(picture);
  }
}

}  // namespace rastray::viewer
