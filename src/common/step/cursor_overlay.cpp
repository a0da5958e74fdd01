#include "common/step/cursor_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/image/font.h"

namespace rastray {

namespace {

constexpr glm::u8vec3 kOutline{255, 214, 0};  // the current triangle or node box
constexpr glm::u8vec3 kBox{0, 170, 230};  // the pixels the current triangle tests
constexpr glm::u8vec3 kMarker{255, 0, 255};  // the current pixel

// Liang-Barsky: the part of segment a-b inside [lo, hi]^2, or false.
bool clip_segment(glm::dvec2& a, glm::dvec2& b, glm::dvec2 lo, glm::dvec2 hi) {
  double t0 = 0, t1 = 1;
  glm::dvec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - lo.x, hi.x - a.x, a.y - lo.y, hi.y - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    double r = q[i] / p[i];
    if (p[i] < 0)
      t0 = std::max(t0, r);
    else
      t1 = std::min(t1, r);
  }
  if (t0 > t1) return false;
  glm::dvec2 start = a + t0 * d;
  b = a + t1 * d;
  a = start;
  return true;
}

void draw_line(Image8& image, glm::dvec2 a, glm::dvec2 b, glm::u8vec3 c) {
  const bool finite = std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(b.x) && std::isfinite(b.y);
  if (!finite || !clip_segment(a, b, {0, 0}, {image.width - 1, image.height - 1})) return;
  // Clipping an end point billions of pixels away rounds by more than a pixel: held to one pixel around the
  // image (where set() ignores it, as before), so the step count and the conversions below stay in range.
  const glm::dvec2 lo(-1.0), hi(image.width, image.height);
  a = glm::clamp(a, lo, hi);
  b = glm::clamp(b, lo, hi);
  int steps = int(std::ceil(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)))) + 1;
  for (int i = 0; i <= steps; ++i) {
    glm::dvec2 p = a + (b - a) * (double(i) / steps);  // DDA: evenly spaced samples along the segment
    image.set(int(std::floor(p.x)), int(std::floor(p.y)), c);
  }
}

void draw_rect(Image8& image, int x0, int y0, int x1, int y1, glm::u8vec3 c) {  // inclusive corners, 1 px lines
  image.fill_rect(x0, y0, x1 - x0 + 1, 1, c);
  image.fill_rect(x0, y1, x1 - x0 + 1, 1, c);
  image.fill_rect(x0, y0, 1, y1 - y0 + 1, c);
  image.fill_rect(x1, y0, 1, y1 - y0 + 1, c);
}

std::string count_text(uint64_t n) {
  char buf[32];
  if (n < 10000)
    std::snprintf(buf, sizeof buf, "%llu", static_cast<unsigned long long>(n));
  else if (n < 10000000)
    std::snprintf(buf, sizeof buf, "%.1fk", n / 1e3);
  else
    std::snprintf(buf, sizeof buf, "%.1fM", n / 1e6);
  return buf;
}

}  // namespace

std::vector<glm::u8vec3> overlay_colors() { return {kOutline, kBox, kMarker}; }

Image8 cursor_image(const LoopCursor& cursor, int zoom) {
  zoom = std::max(1, zoom);
  const FrameBuffer& f = cursor.frame();
  Image8 frame = encode_srgb(f);
  Image8 out(f.width * zoom, f.height * zoom);
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) out.fill_rect(x * zoom, y * zoom, zoom, zoom, frame.get(x, y));
  if (cursor.done()) return out;
  CursorPosition p = cursor.position();
  bool whole_screen = p.box_x0 == 0 && p.box_y0 == 0 && p.box_x1 == f.width - 1 && p.box_y1 == f.height - 1;
  if (p.box_x1 >= p.box_x0 && !whole_screen)
    draw_rect(out, p.box_x0 * zoom, p.box_y0 * zoom, (p.box_x1 + 1) * zoom - 1, (p.box_y1 + 1) * zoom - 1, kBox);
  for (const ScreenSegment& s : p.outline) draw_line(out, s.a * double(zoom), s.b * double(zoom), kOutline);
  if (p.x >= 0 && p.y >= 0) {
    // A ring around the pixel, two pixels clear of it, so the pixel itself stays visible.
    int x0 = p.x * zoom - 2, y0 = p.y * zoom - 2, x1 = (p.x + 1) * zoom + 1, y1 = (p.y + 1) * zoom + 1;
    draw_rect(out, x0, y0, x1, y1, kMarker);
    draw_rect(out, x0 - 1, y0 - 1, x1 + 1, y1 + 1, kMarker);
  }
  return out;
}

std::string cursor_caption(const LoopCursor& cursor, int max_width) {
  CursorPosition p = cursor.position();
  std::string loop = cursor.loop() + ":", tests = count_text(cursor.work()) + " tests";
  if (p.phase == CursorPhase::Done) return loop + " done, " + tests;
  if (p.phase == CursorPhase::Finish) return loop + " loop done, shadows and shading next, " + tests;
  bool raster = loop.find("raster") != std::string::npos;  // "raster-naive", "your trace (raster)"
  // The parts, most telling first: where the loop is, the last test's outcome, what it tested, the cost.
  std::string progress =
      (raster ? (loop == "raster:" ? "tri " : "prim ") : "px ") + count_text(p.outer) + "/" + count_text(p.outer_total);
  std::string outcome;
  const LastTest& t = cursor.last_test();
  if (t.performed && p.inner > 0) {
    if (t.node_entered)
      outcome = *t.node_entered ? "box hit" : "box miss";
    else if (!t.covered)
      outcome = raster ? "outside" : "miss";
    else
      outcome = t.depth_passed.value_or(false) ? (raster ? "z pass" : "closer") : (raster ? "z fail" : "farther");
  }
  std::string what;
  if (raster && p.x >= 0)
    what = "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")";
  else if (p.node >= 0)
    what = "node " + std::to_string(p.node);
  else if (p.prim != kNoPrim)
    what = "prim " + std::to_string(p.prim);
  // Fewer parts at each level: without what was tested, without the cost, without the outcome.
  auto join = [&](int level) {
    std::string s = loop + " " + progress;
    if (level < 1 && !what.empty()) s += " " + what;
    if (level < 3 && !outcome.empty()) s += " " + outcome;
    if (level < 2) s += (outcome.empty() ? " " : ", ") + tests;
    return s;
  };
  std::string text = join(0);
  for (int level = 1; level <= 3 && max_width > 0 && text_width(text) > max_width; ++level) text = join(level);
  return text;
}

}  // namespace rastray
