// One side of the comparison: a renderer's frame on the GPU, shown as its colour, depth, primitive ids or
// cost (the work per pixel, FrameBuffer::cost, on viridis over a log scale: cost_image.h's map).
// The frame comes from the panel's RenderJob (render mode) or from a stepping cursor (step mode).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "common/image/image8.h"
#include "viewer/gl/frame_textures.h"
#include "viewer/gl/image_pass.h"
#include "viewer/gl/programs.h"
#include "viewer/render_job.h"

namespace rastray::viewer {

enum class ShowMode { Color, Depth, PrimitiveIds, Cost };
const char* show_mode_name(ShowMode mode);
// The command line's words (--show-left): colour, depth, ids, cost; anything else is colour.
ShowMode show_mode_from_word(const std::string& word);

class LoopPanel {
 public:
  // `cpu_gate`: shared by the panels, so their renders take turns (render_job.h).
  LoopPanel(const gl::Programs& programs, std::shared_ptr<std::mutex> cpu_gate)
      : programs_(programs), job_(std::move(cpu_gate)) {}

  // Render mode.
  void submit(RenderRequest request);
  bool busy() const { return job_.busy(); }
  bool progressive_running() const { return busy() && last_request_progressive_; }
  // Takes a new result from the job, if any, and uploads it. True when the picture changed.
  bool poll();
  const RenderResult& result() const { return result_; }
  uint64_t submitted_generation() const { return submitted_generation_; }

  // Step mode: shows `frame` (the cursor's, which must stay alive while shown) instead of the job's, the
  // pixels not marked in `drawn` as "not yet drawn" (drawn_pixels.h; empty: all drawn).
  void show_external(const FrameBuffer& frame, std::vector<uint8_t> drawn = {});
  void stop_external();

  // What is shown now: the job's frame or the cursor's; nullptr before the first frame.
  const FrameBuffer* frame() const;
  bool complete() const { return !external_ && result_.complete && result_.frame; }

  void set_show_mode(ShowMode mode);
  ShowMode show_mode() const { return mode_; }
  void set_smooth(bool smooth) { target_.set_filter(smooth); }

  GLuint texture() const { return target_.texture(); }
  const gl::FrameTextures& textures() const { return textures_; }
  int width() const { return textures_.width(); }
  int height() const { return textures_.height(); }
  double depth_near() const { return near_; }
  double depth_far() const { return far_; }
  // The frame's largest and mean total cost of a pixel (0: none recorded).
  uint32_t cost_max() const { return cost_max_; }
  double cost_mean() const { return cost_mean_; }
  // The cost view's colour scale: the largest cost of both panels, so a colour means the same count on both
  // (as compare's left_cost.png and right_cost.png); 0: this frame's own largest.
  void set_cost_scale(uint32_t scale);
  uint32_t cost_scale() const { return cost_scale_ > 0 ? cost_scale_ : cost_max_; }

  // Mean renderer time of the complete renders so far at this size (for the label and the rate check).
  double mean_time_s() const { return renders_ ? total_time_s_ / renders_ : 0; }
  int renders() const { return renders_; }
  // Frames shown on the way to the current one (a progressive render's chunks; 0 for one-go renders).
  int partial_frames() const { return partial_frames_; }
  void reset_timing() {
    renders_ = 0;
    total_time_s_ = 0;
  }

 private:
  void upload(const FrameBuffer& frame);
  void redraw();
  void update_cost_picture(const FrameBuffer& frame);

  const gl::Programs& programs_;
  RenderJob job_;
  RenderResult result_;
  uint64_t submitted_generation_ = 0;
  bool last_request_progressive_ = false;
  const FrameBuffer* external_ = nullptr;
  gl::FrameTextures textures_;
  gl::ImageTarget target_;
  ShowMode mode_ = ShowMode::Color;
  double near_ = 0, far_ = 1;
  Image8 cost_picture_;  // the cost view, computed on the CPU at upload (empty: the frame has no cost map)
  std::vector<uint32_t> cost_total_;  // the frame's total cost per pixel
  uint32_t cost_max_ = 0, cost_scale_ = 0;
  double cost_mean_ = 0;
  std::vector<uint8_t> drawn_;  // step mode: the pixels the loop has drawn (empty: all)
  int renders_ = 0;
  int partial_frames_ = 0, partial_count_ = 0;
  double total_time_s_ = 0;
};

}  // namespace rastray::viewer
