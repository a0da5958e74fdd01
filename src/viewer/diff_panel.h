// The third panel: where the two loops disagree, pixel by pixel, drawn on the GPU from both panels'
// textures, with the numbers of compare/diff.h (coverage and primitive mismatches, depth and colour error)
// computed on the CPU from both frames.
//   signed depth  heatmap.frag: a - b on a diverging map (heatmap.h's colours), mismatches in loud colours;
//   colour        the largest per-channel difference of the 8-bit sRGB pixels, amplified;
//   mismatches    coverage (hit by one side only) and primitive-id mismatches over a dimmed image.
#pragma once
#include <chrono>
#include <optional>

#include "compare/diff.h"
#include "viewer/gl/image_pass.h"
#include "viewer/gl/programs.h"
#include "viewer/loop_panel.h"

namespace rastray::viewer {

enum class DiffMode { SignedDepth, Color, Mismatches };
const char* diff_mode_name(DiffMode mode);

struct DiffSettings {
  DiffMode mode = DiffMode::SignedDepth;
  bool auto_scale = true;
  double scale = 0;  // |a - b| that saturates the depth map when not automatic
  float color_gain = 8;  // colour mode: a difference of 255 / gain levels shows white
};

class DiffPanel {
 public:
  explicit DiffPanel(const gl::Programs& programs) : programs_(programs) {}

  // Redraws from both panels when they or the settings changed. `inputs_changed`: either frame changed.
  void update(const LoopPanel& a, const LoopPanel& b, const DiffSettings& settings, bool inputs_changed);

  GLuint texture() const { return target_.texture(); }
  int width() const { return target_.width(); }
  int height() const { return target_.height(); }
  void set_smooth(bool smooth) { target_.set_filter(smooth); }
  // The numbers, once both frames are there (and final when both are complete).
  const std::optional<DiffReport>& report() const { return report_; }
  bool report_final() const { return report_final_; }
  double scale() const { return scale_; }  // the depth scale in use
  double auto_scale() const { return auto_scale_; }

 private:
  void draw(const LoopPanel& a, const LoopPanel& b, const DiffSettings& settings);

  const gl::Programs& programs_;
  gl::ImageTarget target_;
  std::optional<DiffReport> report_;
  bool report_final_ = false;
  bool stale_ = true;
  double scale_ = 1, auto_scale_ = 1;
  DiffSettings drawn_;
  std::chrono::steady_clock::time_point last_report_{};
};

}  // namespace rastray::viewer
