#include "cli/lesson_images.h"

#include <algorithm>
#include <cmath>

#include "common/image/cost_image.h"
#include "common/image/heatmap.h"
#include "common/image/srgb.h"
#include "viewer/lesson_headless.h"

namespace rastray::cli {

namespace {
// shaders/viewer_prim.frag's colour of a primitive id (the "lowbias32" hash), never near black.
glm::u8vec3 id_colour(uint32_t id) {
  uint32_t x = id;
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  auto channel = [](uint32_t v) { return uint8_t(std::lround(255 * (0.25 + 0.7 * (v & 255u) / 255.0))); };
  return {channel(x), channel(x >> 8), channel(x >> 16)};
}

// shaders/viewer_depth.frag: grey from 0.95 (the nearest hit) down to 0.12 (the farthest), black for none.
Image8 depth_picture(const FrameBuffer& f) {
  float near = INFINITY, far = -INFINITY;
  for (float d : f.depth)
    if (std::isfinite(d)) near = std::min(near, d), far = std::max(far, d);
  Image8 out(f.width, f.height);
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      float d = f.depth[size_t(y) * f.width + x];
      if (!std::isfinite(d)) continue;
      double t = std::clamp((d - near) / std::max(double(far - near), 1e-30), 0.0, 1.0);
      uint8_t g = srgb_encode(float(0.95 + (0.12 - 0.95) * t));
      out.set(x, y, {g, g, g});
    }
  return out;
}

// A dimmed grey of the left frame, the backdrop of the mismatch and referee views.
glm::u8vec3 dimmed(const FrameBuffer& f, size_t i) {
  double l = std::sqrt(std::clamp(double(f.color[i].r + f.color[i].g + f.color[i].b) / 3, 0.0, 1.0));
  uint8_t g = uint8_t(std::lround(255 * (0.06 + 0.3 * l)));
  return {g, g, g};
}

// shaders/viewer_mismatch.frag: magenta left only, yellow right only, cyan other primitives.
Image8 mismatch_picture(const FrameBuffer& a, const FrameBuffer& b) {
  Image8 out(a.width, a.height);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      size_t i = size_t(y) * a.width + x;
      bool ha = a.covered(i), hb = b.covered(i);
      out.set(x, y,
              ha && !hb                      ? glm::u8vec3(255, 0, 255)
              : !ha && hb                    ? glm::u8vec3(255, 255, 0)
              : ha && a.prim[i] != b.prim[i] ? glm::u8vec3(0, 255, 255)
                                             : dimmed(a, i));
    }
  return out;
}

// shaders/viewer_color_diff.frag: the largest 8-bit channel difference, times 8, as grey.
Image8 colour_picture(const FrameBuffer& a, const FrameBuffer& b) {
  Image8 ea = encode_srgb(a), eb = encode_srgb(b), out(a.width, a.height);
  for (size_t i = 0; i < out.rgb.size(); i += 3) {
    int m = 0;
    for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(ea.rgb[i + c]) - int(eb.rgb[i + c])));
    std::fill_n(out.rgb.begin() + long(i), 3, uint8_t(std::min(255, 8 * m)));
  }
  return out;
}

// The referee's classes over the dimmed left, each in mismatch_color; with `only` set, that class alone, yellow.
Image8 referee_picture(const FrameBuffer& a, const MismatchReport& r, const std::string& only) {
  Image8 out(a.width, a.height);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      size_t i = size_t(y) * a.width + x;
      MismatchClass c = r.pixel[i];
      bool shown = c != MismatchClass::None && (only.empty() || only == kMismatchNames[size_t(c)]);
      // A highlighted class in the viewer's highlight yellow (lesson_player.cpp), as the caption calls it.
      out.set(x, y, !shown ? dimmed(a, i) : only.empty() ? mismatch_color(c) : glm::u8vec3(255, 240, 60));
    }
  return out;
}

void outline(Image8& im, int x0, int y0, int x1, int y1, int width, glm::u8vec3 c) {
  im.fill_rect(x0, y0, x1 - x0 + 1, width, c);
  im.fill_rect(x0, y1 - width + 1, x1 - x0 + 1, width, c);
  im.fill_rect(x0, y0, width, y1 - y0 + 1, c);
  im.fill_rect(x1 - width + 1, y0, width, y1 - y0 + 1, c);
}
}  // namespace

uint32_t frame_cost_max(const FrameBuffer& frame) {
  if (!frame.cost.recorded()) return 0;
  std::vector<uint32_t> total = total_cost(frame.cost);
  return total.empty() ? 0 : *std::max_element(total.begin(), total.end());
}

Image8 loop_picture(const FrameBuffer& f, const std::string& show, uint32_t cost_max) {
  if (show == "depth") return depth_picture(f);
  if (show == "ids") {
    Image8 out(f.width, f.height);
    for (int y = 0; y < f.height; ++y)
      for (int x = 0; x < f.width; ++x)
        if (uint32_t id = f.prim[size_t(y) * f.width + x]; id != kNoPrim) out.set(x, y, id_colour(id));
    return out;
  }
  if (show == "cost" && f.cost.recorded()) {
    std::vector<uint32_t> total = total_cost(f.cost);
    Image8 out(f.width, f.height);
    for (int y = 0; y < f.height; ++y)
      for (int x = 0; x < f.width; ++x) out.set(x, y, viridis(cost_position(total[size_t(y) * f.width + x], cost_max)));
    return out;
  }
  return encode_srgb(f);
}

Image8 diff_picture(const FrameBuffer& l, const FrameBuffer& r, const std::string& mode, const MismatchReport* classes,
                    const std::string& highlight_class) {
  if (mode == "colour") return colour_picture(l, r);
  if (mode == "mismatch") return mismatch_picture(l, r);
  if (mode == "shadows") {
    return viewer::shadow_diff_picture(l, r);
  }
  if ((mode == "referee" || !highlight_class.empty()) && classes) return referee_picture(l, *classes, highlight_class);
  return depth_heatmap(l, r);
}

Image8 enlarged(const Image8& f, int zoom) {
  Image8 out(f.width * zoom, f.height * zoom);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) out.set(x, y, f.get(x / zoom, y / zoom));
  return out;
}

void add_marks(Image8& out, int zoom, const viewer::LessonStep& s) {
  const int line = std::max(1, zoom / 2);
  const viewer::Highlight& h = s.highlight;
  if (h.x0 >= 0)
    outline(out, h.x0 * zoom, h.y0 * zoom, (h.x1 + 1) * zoom - 1, (h.y1 + 1) * zoom - 1, line, {255, 255, 255});
  if (s.pin_x >= 0 && s.pin_x * zoom < out.width && s.pin_y * zoom < out.height) {
    const int m = 2 * zoom;  // the box stands clear of the pixel, so the pixel itself stays visible
    outline(out, s.pin_x * zoom - m, s.pin_y * zoom - m, (s.pin_x + 1) * zoom - 1 + m, (s.pin_y + 1) * zoom - 1 + m,
            line, {255, 60, 200});
  }
}

int slide_zoom(int width) { return std::max(1, int(std::lround(480.0 / std::max(width, 1)))); }

}  // namespace rastray::cli
