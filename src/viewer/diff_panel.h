// The third panel: where the two loops disagree, pixel by pixel, drawn on the GPU from both panels'
// textures, with the numbers of compare/diff.h (coverage and primitive mismatches, depth and colour error)
// computed on the CPU from both frames.
//   signed depth  heatmap.frag: a - b on a diverging map (heatmap.h's colours), mismatches in loud colours;
//   colour        the largest per-channel difference of the 8-bit sRGB pixels, amplified;
//   mismatches    coverage (hit by one side only) and primitive-id mismatches over a dimmed image;
//   shadows       lit or in shadow on each side, and where they differ (shadow_view.h), on the CPU;
//   who is right  the exact referee's mismatch classes (compare/mismatch.h), drawn on the CPU once both
//                 frames are final (referee_job.h, referee_view.h), with its verdicts in the key.
#pragma once
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "compare/diff.h"
#include "viewer/gl/image_pass.h"
#include "viewer/gl/programs.h"
#include "viewer/loop_panel.h"
#include "viewer/referee_job.h"
#include "viewer/shadow_view.h"

namespace rastray::viewer {

enum class DiffMode { SignedDepth, Color, Mismatches, Referee, Shadows };
const char* diff_mode_name(DiffMode mode);
// The --diff-mode words: depth, colour, mismatch, referee, shadows. Anything else: SignedDepth.
DiffMode diff_mode_from_word(const std::string& word);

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
  // `drawn` (while stepping): 1 where both loops have drawn the pixel; the others are shown as "not yet
  // drawn" and left out of the numbers.
  void update(const LoopPanel& a, const LoopPanel& b, const DiffSettings& settings, bool inputs_changed,
              const std::vector<uint8_t>* drawn = nullptr);

  GLuint texture() const { return target_.texture(); }
  int width() const { return target_.width(); }
  int height() const { return target_.height(); }
  void set_smooth(bool smooth) { target_.set_filter(smooth); }
  // The numbers, once both frames are there (and final when both are complete).
  const std::optional<DiffReport>& report() const { return report_; }
  bool report_final() const { return report_final_; }
  double scale() const { return scale_; }  // the depth scale in use
  double auto_scale() const { return auto_scale_; }
  // Who is right: the referee's judgement of the two frames shown, once it is there (nullptr in the
  // other modes, and while the frames are under way or being judged).
  const RefereeResult* referee() const { return referee_mode_ ? referee_.result_for(shown_[0], shown_[1]) : nullptr; }
  // The shadow mode's counts (of the frames drawn last in that mode).
  const ShadowCounts& shadow_counts() const { return shadow_counts_; }
  // "judged in 12 ms", "judging...", "waiting for both frames".
  std::string referee_status() const;
  // While stepping, the pixels both loops have drawn (the numbers are of those); -1 otherwise.
  int64_t drawn_count() const { return drawn_count_; }

 private:
  void draw(const LoopPanel& a, const LoopPanel& b, const DiffSettings& settings);
  // Asks for the referee when both frames are final and not yet judged; true when a judgement arrived.
  bool update_referee(const LoopPanel& a, const LoopPanel& b);

  const gl::Programs& programs_;
  gl::ImageTarget target_;
  std::optional<DiffReport> report_;
  bool report_final_ = false;
  bool stale_ = true;
  double scale_ = 1, auto_scale_ = 1;
  DiffSettings drawn_;
  std::chrono::steady_clock::time_point last_report_{};
  RefereeJob referee_;
  bool referee_mode_ = false;
  ShadowCounts shadow_counts_;
  const FrameBuffer* shown_[2] = {nullptr, nullptr};  // the frames the panel shows now
  int64_t drawn_count_ = -1;
};

}  // namespace rastray::viewer
