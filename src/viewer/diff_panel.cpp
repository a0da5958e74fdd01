#include "viewer/diff_panel.h"

#include <cstdio>

#include "common/image/heatmap.h"
#include "renderers/side_description.h"
#include "viewer/drawn_pixels.h"
#include "viewer/referee_view.h"

namespace rastray::viewer {

const char* diff_mode_name(DiffMode mode) {
  switch (mode) {
    case DiffMode::SignedDepth:
      return "signed depth";
    case DiffMode::Color:
      return "colour difference";
    case DiffMode::Mismatches:
      return "coverage / primitive mismatches";
    case DiffMode::Referee:
      return "who is right (the exact referee)";
    case DiffMode::Shadows:
      return "shadows: lit or shadowed on each side";
  }
  return "?";
}

DiffMode diff_mode_from_word(const std::string& word) {
  if (word == "colour") return DiffMode::Color;
  if (word == "mismatch") return DiffMode::Mismatches;
  if (word == "referee") return DiffMode::Referee;
  if (word == "shadows") return DiffMode::Shadows;
  return DiffMode::SignedDepth;
}

std::string DiffPanel::referee_status() const {
  if (const RefereeResult* r = referee()) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "judged in %.0f ms", r->seconds * 1000);
    return buf;
  }
  return referee_.running() ? "judging..." : "waiting for both frames";
}

bool DiffPanel::update_referee(const LoopPanel& a, const LoopPanel& b) {
  const RenderResult &ra = a.result(), &rb = b.result();
  // Final frames of one request (the same scene and camera): a progressive frame under way is not judged.
  if (a.complete() && b.complete() && ra.scene && ra.scene == rb.scene && ra.generation == rb.generation) {
    RefereeInputs in;
    in.scene = ra.scene;
    in.left = ra.frame;
    in.right = rb.frame;
    // What each side is, for the classes (a name this build lacks cannot have rendered a complete frame).
    auto describe = [](const RenderResult& r) {
      const RendererEntry* e = find_renderer(r.renderer);
      return e ? side_description(*e, r.options) : SideDescription{};
    };
    in.sides = {describe(ra), describe(rb)};
    in.threads = ra.options.threads;
    referee_.request(std::move(in));
  }
  return referee_.poll();
}

void DiffPanel::update(const LoopPanel& a, const LoopPanel& b, const DiffSettings& settings, bool inputs_changed,
                       const std::vector<uint8_t>* drawn) {
  const FrameBuffer* fa = a.frame();
  const FrameBuffer* fb = b.frame();
  referee_mode_ = settings.mode == DiffMode::Referee;
  shown_[0] = fa;
  shown_[1] = fb;
  if (!fa || !fb || fa->width != fb->width || fa->height != fb->height) {
    report_.reset();
    return;
  }
  stale_ = stale_ || inputs_changed;
  bool settings_changed = settings.mode != drawn_.mode || settings.auto_scale != drawn_.auto_scale ||
                          settings.scale != drawn_.scale || settings.color_gain != drawn_.color_gain;
  // The referee only in its own mode (it is the one costly view); its judgement redraws the panel.
  bool judged = referee_mode_ && update_referee(a, b);
  if (!stale_ && !settings_changed && !judged) return;
  // The numbers: at once when both frames are final, otherwise a few times a second (they cost a pass
  // over both frames, and a frame under way changes every moment). While stepping, of the pixels both loops
  // have drawn only.
  bool final_inputs = (a.complete() && b.complete()) || drawn;
  auto now = std::chrono::steady_clock::now();
  if (stale_ && (final_inputs || now - last_report_ > std::chrono::milliseconds(250))) {
    if (drawn) {
      const FrameBuffer ka = kept_pixels(*fa, *drawn), kb = kept_pixels(*fb, *drawn);
      report_ = diff(ka, kb);
      auto_scale_ = ka.width > 0 ? auto_heatmap_scale(ka, kb) : 1;
      drawn_count_ = ka.width;
    } else {
      report_ = diff(*fa, *fb);
      auto_scale_ = auto_heatmap_scale(*fa, *fb);
      drawn_count_ = -1;
    }
    report_final_ = final_inputs;
    if (!(auto_scale_ > 0)) auto_scale_ = 1;
    last_report_ = now;
    stale_ = false;
  }
  scale_ = settings.auto_scale || !(settings.scale > 0) ? auto_scale_ : settings.scale;
  target_.resize(fa->width, fa->height);
  draw(a, b, settings);
  if (drawn) {
    if (settings.mode == DiffMode::Shadows) {  // the counts of the drawn pixels only
      ShadowCounts counts;
      shadow_diff_image(kept_pixels(*fa, *drawn), kept_pixels(*fb, *drawn), counts);
      shadow_counts_ = counts;
    }
    Image8 picture = target_.read();
    paint_not_drawn(picture, *drawn);
    target_.upload(picture);
  }
  drawn_ = settings;
}

void DiffPanel::draw(const LoopPanel& a, const LoopPanel& b, const DiffSettings& settings) {
  const gl::FrameTextures& ta = a.textures();
  const gl::FrameTextures& tb = b.textures();
  switch (settings.mode) {
    case DiffMode::SignedDepth: {
      const gl::ShaderProgram& p = programs_.heatmap;
      target_.draw(p, [&] {
        gl::bind_sampler(p, "u_depth_a", 0, ta.depth());
        gl::bind_sampler(p, "u_depth_b", 1, tb.depth());
        gl::bind_sampler(p, "u_prim_a", 2, ta.prim());
        gl::bind_sampler(p, "u_prim_b", 3, tb.prim());
        p.set("u_has_prims", 1);
        p.set("u_scale", float(scale_));
      });
      break;
    }
    case DiffMode::Color: {
      const gl::ShaderProgram& p = programs_.color_diff;
      target_.draw(p, [&] {
        gl::bind_sampler(p, "u_color_a", 0, ta.color());
        gl::bind_sampler(p, "u_color_b", 1, tb.color());
        p.set("u_gain", settings.color_gain);
      });
      break;
    }
    case DiffMode::Mismatches: {
      const gl::ShaderProgram& p = programs_.mismatch;
      target_.draw(p, [&] {
        gl::bind_sampler(p, "u_prim_a", 0, ta.prim());
        gl::bind_sampler(p, "u_prim_b", 1, tb.prim());
        gl::bind_sampler(p, "u_color_a", 2, ta.color());
      });
      break;
    }
    case DiffMode::Referee: {
      const RefereeResult* r = referee();
      target_.upload(referee_image(r ? &r->report : nullptr, *a.frame()));
      break;
    }
    case DiffMode::Shadows:
      target_.upload(shadow_diff_image(*a.frame(), *b.frame(), shadow_counts_));
      break;
  }
}

}  // namespace rastray::viewer
