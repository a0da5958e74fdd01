// The fast rasterizer's cursor: zbuffer.h's pixel body over each triangle's bounding box, triangle by
// triangle, one thread, in the tiles traversal's order and with its whole-tile rejection (whatever
// RenderOptions::raster_traversal says: the other traversals visit other pixels, not other results). Per
// pixel the triangles arrive in the same (scene) order as in the tiled loop, so the visibility buffer, and
// after the Finish phase the frame, are render_fast's bit for bit.
#include <algorithm>
#include <optional>

#include "common/shading/drawn_triangles.h"
#include "raster/deferred_shading.h"
#include "raster/pixel_walk.h"
#include "raster/raster_cursors.h"
#include "raster/zbuffer.h"

namespace rastray::raster {

namespace {

// The pixels of a screen triangle's box in the tiled loop's order: tiles in rows, rows within a tile; with
// `rejecting` (the tiles traversal's default body), the tiles the edge functions rule out are skipped whole,
// as the tiled loop skips them (their corner tests counted into *counters).
struct TiledBoxWalk {
  const ScreenTriangle* t = nullptr;
  bool rejecting = false;
  Counters* counters = nullptr;
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // the box, inclusive
  int tx = 0, ty = 0;  // the current tile
  int x = 0, y = 0;  // the current pixel

  // At the box's first pixel in a tile not ruled out; false when there is none.
  bool start(const ScreenTriangle& triangle) {
    t = &triangle;
    x0 = t->x0, y0 = t->y0, x1 = t->x1, y1 = t->y1;
    tx = x0 / kTileSize;
    ty = y0 / kTileSize;
    return enter_tile();
  }
  int tile_x0() const { return std::max(x0, tx * kTileSize); }
  int tile_y0() const { return std::max(y0, ty * kTileSize); }
  int tile_x1() const { return std::min(x1, tx * kTileSize + kTileSize - 1); }
  int tile_y1() const { return std::min(y1, ty * kTileSize + kTileSize - 1); }
  // Moves to the next pixel; false past the box's last one.
  bool next() {
    if (++x <= tile_x1()) return true;
    x = tile_x0();
    if (++y <= tile_y1()) return true;
    return next_tile() && enter_tile();
  }

 private:
  bool next_tile() {
    if (++tx > x1 / kTileSize) {  // the next row of tiles
      tx = x0 / kTileSize;
      if (++ty > y1 / kTileSize) return false;
    }
    return true;
  }
  // From the current tile on, the first one not ruled out, at its first pixel; false when none is left.
  bool enter_tile() {
    while (rejecting && rect_outside(*t, {tile_x0(), tile_y0(), tile_x1(), tile_y1()}, *counters))
      if (!next_tile()) return false;
    x = tile_x0();
    y = tile_y0();
    return true;
  }
};

// The pixels of a screen triangle's box the walk visits: all of them, or with `rejecting` those of the tiles
// not ruled out. The set-up keeps the box on the screen (x0 <= x1 within the width, y0 <= y1 within the
// height), so this is at most width * height; the differences are taken in 64 bits.
uint64_t walked_pixels(const ScreenTriangle& t, bool rejecting) {
  auto area = [](const PixelRect& r) {
    return uint64_t(int64_t(r.x1) - r.x0 + 1) * uint64_t(int64_t(r.y1) - r.y0 + 1);
  };
  if (!rejecting) return area({t.x0, t.y0, t.x1, t.y1});
  uint64_t n = 0;
  Counters uncounted;  // a look ahead, not the loop's work
  for (int ty = t.y0 / kTileSize; ty <= t.y1 / kTileSize; ++ty)
    for (int tx = t.x0 / kTileSize; tx <= t.x1 / kTileSize; ++tx) {
      const PixelRect r{std::max(t.x0, tx * kTileSize), std::max(t.y0, ty * kTileSize),
                        std::min(t.x1, tx * kTileSize + kTileSize - 1), std::min(t.y1, ty * kTileSize + kTileSize - 1)};
      if (!rect_outside(t, r, uncounted)) n += area(r);
    }
  return n;
}

class FastCursor final : public LoopCursor {
 public:
  FastCursor(const Scene& scene, const RenderOptions& options)
      : scene_(scene),
        options_(options),
        cam_(scene.camera),
        features_(scene.features()),
        frame_(scene.camera.width, scene.camera.height, scene.background),
        triangles_(raster_triangles(scene, cam_, options)),
        rules_(pixel_rules(options)),
        screen_(setup_triangles(triangles_, cam_, options.threads, rules_)),
        vb_(empty_visibility(frame_.width, frame_.height, false, 1, rules_.keyed())),
        no_shadows_(scene.lights.size()),
        preview_{scene_, cam_, features_, options_, triangles_, no_shadows_},
        lit_(scene.lights.size(), 1.0f) {
    if (triangles_.empty()) phase_ = CursorPhase::Finish;
    // As the tiles traversal: whole tiles rejected with the default body (the others walk every box).
    walk_.rejecting = rules_.default_body();
    walk_.counters = &frame_.counters;
    // The cost so far, per pixel, when asked (rastray step --cost): the edge and depth tests done there.
    if (options.cost_map)
      cost_ = PixelCostMaps{frame_.cost.start(CostKind::EdgeTests).data(), frame_.cost.start(CostKind::DepthTests).data()};
  }

  std::string loop() const override { return "raster"; }
  const FrameBuffer& frame() const override { return frame_; }
  const LastTest& last_test() const override { return last_; }

  CursorPosition position() const override {
    CursorPosition p;
    p.phase = phase_;
    p.outer = next_;
    p.outer_total = triangles_.size();
    p.inner = in_triangle_ ? inner_ : 0;
    if (current_ >= 0 && size_t(current_) < screen_.made.size()) {
      const std::array<ScreenTriangle, 2>& s = screen_.triangles[size_t(current_)];
      int made = screen_.made[size_t(current_)];
      for (int k = 0; k < made; ++k) p.inner_total += walked_pixels(s[k], walk_.rejecting);
      p.prim = triangles_[size_t(current_)].prim;
      p.triangle = current_;
      if (made > 0) {
        const ScreenTriangle& t = s[std::min(sub_, made - 1)];
        p.box_x0 = t.x0, p.box_y0 = t.y0, p.box_x1 = t.x1, p.box_y1 = t.y1;
        for (int i = 0; i < 3; ++i) p.outline.push_back({t.s[i], t.s[(i + 1) % 3]});
      }
    }
    p.x = x_;
    p.y = y_;
    return p;
  }

 protected:
  CursorPhase phase() const override { return phase_; }

  void step_inner() override {
    while (phase_ == CursorPhase::Loop && !advance_one()) {}
  }
  void step_outer() override {
    size_t triangle = next_;
    while (phase_ == CursorPhase::Loop && next_ == triangle) advance_one();
  }
  // The current triangle's pixels in its current tile (one bin entry of the tiled loop).
  void step_block() override {
    if (!in_triangle_) {
      enter_triangle();
      if (!in_triangle_) return;  // a triangle with nothing on screen is a block of its own
    }
    size_t triangle = next_;
    int sub = sub_, tx = walk_.tx, ty = walk_.ty;
    do advance_one();
    while (phase_ == CursorPhase::Loop && in_triangle_ && next_ == triangle && sub_ == sub && walk_.tx == tx &&
           walk_.ty == ty);
  }

  // Shadow maps and shading of every covered pixel, by the functions render_fast ends with.
  void finish() override {
    screen_ = ScreenTriangles{};  // the loop is over: set-up goes before the shadow maps come, as in render_fast
    ShadowMaps maps = build_shadow_maps(scene_, features_, triangles_, options_, frame_.counters);
    std::vector<float> visible;
    shade_visible_pixels({scene_, cam_, features_, options_, triangles_, maps}, vb_, frame_,
                         tracing() ? &visible : nullptr);
    if (tracing()) record_final_pixels(visible);
    phase_ = CursorPhase::Done;
  }

  void run_to_end() override {
    preview_on_ = false;  // nobody looks before the end, and finish() shades every pixel again
    while (phase_ == CursorPhase::Loop && (tracing() || in_triangle_)) advance_one();
    // The remaining triangles by render_fast's own loop: binned, tiled, in parallel.
    if (phase_ == CursorPhase::Loop) {
      draw_binned(screen_, next_,
                  {triangles_, cam_, options_.threads, false, rules_, RasterTraversal::Tiles, cost_ ? &*cost_ : nullptr},
                  vb_, frame_.counters);
      next_ = triangles_.size();
    }
    phase_ = CursorPhase::Finish;
    finish();
  }

 private:
  static LoopEvent pixel_event(EventKind kind, uint32_t prim, int64_t triangle, int x, int y) {
    LoopEvent e;
    e.kind = kind;
    e.prim = prim;
    e.triangle = triangle;
    e.x = x;
    e.y = y;
    return e;
  }

  // One pixel test, or the entry into a triangle that has none; true when a pixel was tested.
  bool advance_one() {
    if (!in_triangle_) {
      enter_triangle();
      if (!in_triangle_) return false;
    }
    const ScreenTriangle& t = screen_.triangles[next_][size_t(sub_)];
    const uint32_t prim = triangles_[next_].prim;
    x_ = walk_.x;
    y_ = walk_.y;
    const PixelPass pass{triangles_, cam_.near_plane, cam_.far_plane, false, rules_, &cam_};
    ZTest z = draw_pixel(t, prim, x_, y_, pass, {vb_, frame_.counters});
    if (cost_) {
      const size_t i = size_t(y_) * frame_.width + x_;
      ++cost_->edge_tests[i];
      cost_->depth_tests[i] += z.covered;  // a covered centre goes to the depth test
    }
    ++inner_;
    note(z, prim);
    if (z.passed && preview_on_) shade_pixel(preview_, vb_, size_t(y_) * frame_.width + x_, lit_, frame_, scratch_);
    if (!walk_.next()) {
      ++sub_;
      start_walk();
    }
    return true;
  }

  // Set-up counts as the binning loop counts them; a triangle with no screen triangle ends at once.
  void enter_triangle() {
    current_ = int64_t(next_);
    int made = screen_.made[next_];
    if (made == 0) ++frame_.counters.triangles_culled;
    frame_.counters.triangles_setup += uint64_t(made);
    LoopEvent e = pixel_event(EventKind::Visit, triangles_[next_].prim, current_, -1, -1);
    record(e);
    sub_ = 0;
    inner_ = 0;
    in_triangle_ = true;
    start_walk();
  }

  // The walk of screen triangle sub_ of the current triangle, or of the next one with a pixel to visit; the
  // triangle ends when none is left.
  void start_walk() {
    for (; sub_ < screen_.made[next_]; ++sub_)
      if (walk_.start(screen_.triangles[next_][size_t(sub_)])) return;
    end_triangle();
  }

  void end_triangle() {
    in_triangle_ = false;
    if (++next_ == triangles_.size()) phase_ = CursorPhase::Finish;
  }

  void note(const ZTest& z, uint32_t prim) {
    last_ = LastTest{};
    last_.performed = true;
    last_.covered = z.covered;
    if (z.covered) {
      last_.depth_passed = z.passed;
      last_.depth = z.depth;
    }
    if (!tracing()) return;
    LoopEvent c = pixel_event(EventKind::Coverage, prim, current_, x_, y_);
    c.outcome = z.covered;
    record(c);
    if (!z.covered) return;
    LoopEvent d = pixel_event(EventKind::Depth, prim, current_, x_, y_);
    d.outcome = z.passed;
    d.depth = z.depth;
    record(d);
    if (!z.passed) return;
    LoopEvent w = pixel_event(EventKind::Write, prim, current_, x_, y_);
    w.depth = z.depth;
    record(w);
  }

  // The Finish phase's events: each covered pixel's shadow-map lookups and its final write.
  void record_final_pixels(const std::vector<float>& visible) {
    const size_t lights = scene_.lights.size();
    for (size_t i = 0; i < vb_.source.size(); ++i) {
      if (vb_.source[i] == kNoPrim) continue;
      int x = int(i % size_t(frame_.width)), y = int(i / size_t(frame_.width));
      for (size_t l = 0; l < lights; ++l) {
        LoopEvent e = pixel_event(EventKind::Shadow, kNoPrim, -1, x, y);
        e.light = int(l);
        e.outcome = visible[i * lights + l] == 0.0f;
        record(e);
      }
      LoopEvent w = pixel_event(EventKind::Write, frame_.prim[i], vb_.source[i], x, y);
      w.depth = vb_.depth[i];
      record(w);
    }
  }

  const Scene& scene_;
  RenderOptions options_;
  CameraFrame cam_;
  Features features_;
  FrameBuffer frame_;
  std::vector<RasterTriangle> triangles_;
  PixelRules rules_;  // the variants: set-up, pixel body and depth format as render_fast's
  ScreenTriangles screen_;
  VisibilityBuffer vb_;
  ShadowMaps no_shadows_;  // the preview's: no maps, every light reaches every point
  DeferredShading preview_;
  std::vector<float> lit_;
  Counters scratch_;  // the preview's shading counts nothing real
  CursorPhase phase_ = CursorPhase::Loop;
  size_t next_ = 0;  // the triangle under way (or next)
  int64_t current_ = -1;  // the triangle of the last step
  int sub_ = 0;  // which of its screen triangles (clipping can make two)
  bool in_triangle_ = false;
  uint64_t inner_ = 0;
  TiledBoxWalk walk_;
  int x_ = -1, y_ = -1;
  bool preview_on_ = true;
  LastTest last_;
  std::optional<PixelCostMaps> cost_;  // with options.cost_map: into frame_.cost
};

}  // namespace

std::unique_ptr<LoopCursor> make_fast_cursor(const Scene& scene, const RenderOptions& options) {
  return std::make_unique<FastCursor>(scene, options);
}

}  // namespace rastray::raster
