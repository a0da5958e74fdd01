// The naive rasterizer's cursor: render_naive's loop over naive_loop.h's body, one pixel test at a time.
#include "common/step/cursor_outline.h"
#include "raster/naive_loop.h"
#include "raster/raster_cursors.h"

namespace rastray::raster {

namespace {

class NaiveCursor final : public LoopCursor {
 public:
  NaiveCursor(const Scene& scene, const RenderOptions& options)
      : f_(scene, options),
        frame_(scene.camera.width, scene.camera.height, scene.background),
        best_(size_t(scene.camera.width) * scene.camera.height),
        lit_(scene.lights.size(), 1.0f),
        prims_(uint32_t(scene.primitive_count())),
        pixels_(best_.size()) {
    if (prims_ == 0 || pixels_ == 0) phase_ = CursorPhase::Finish;
  }

  std::string loop() const override { return "raster-naive"; }
  const FrameBuffer& frame() const override { return frame_; }
  const LastTest& last_test() const override { return last_; }

  CursorPosition position() const override {
    CursorPosition p;
    p.phase = phase_;
    p.outer = prim_;
    p.outer_total = prims_;
    p.inner = pixel_;
    p.inner_total = pixels_;
    p.prim = last_prim_;
    p.x = x_;
    p.y = y_;
    if (last_prim_ != kNoPrim) {
      p.box_x0 = p.box_y0 = 0;  // every pixel: the naive loop has no bounding box
      p.box_x1 = frame_.width - 1;
      p.box_y1 = frame_.height - 1;
      outline_primitive(f_.scene, f_.cam, last_prim_, p.outline);
    }
    return p;
  }

 protected:
  CursorPhase phase() const override { return phase_; }
  void step_inner() override { test_next_pixel(); }
  void step_outer() override {
    do test_next_pixel();
    while (phase_ == CursorPhase::Loop && pixel_ != 0);
  }
  void step_block() override {
    do test_next_pixel();
    while (phase_ == CursorPhase::Loop && pixel_ % size_t(frame_.width) != 0);
  }

  // Shadows and shading of the whole frame, by the function render_naive ends with.
  void finish() override {
    std::vector<float> visible = finish_naive(f_, best_, frame_);
    if (tracing()) {
      const size_t lights = f_.scene.lights.size();
      for (size_t i = 0; i < pixels_; ++i) {
        if (!best_[i]) continue;
        int x = int(i % size_t(frame_.width)), y = int(i / size_t(frame_.width));
        for (size_t l = 0; l < lights; ++l) {
          LoopEvent e = pixel_event(EventKind::Shadow, kNoPrim, x, y);
          e.light = int(l);
          e.outcome = visible[i * lights + l] == 0.0f;
          record(e);
        }
        LoopEvent w = pixel_event(EventKind::Write, best_[i]->prim, x, y);
        w.t = best_[i]->t;
        w.depth = frame_.depth[i];
        record(w);
      }
    }
    phase_ = CursorPhase::Done;
  }

  void run_to_end() override {
    preview_ = false;  // nobody looks before the end, and finish() shades every pixel again
    while (phase_ == CursorPhase::Loop && (tracing() || pixel_ != 0)) test_next_pixel();
    // The remaining primitives by render_naive's own loop: bands of rows in parallel.
    if (phase_ == CursorPhase::Loop) {
      naive_visibility(f_, prim_, best_, frame_.counters);
      last_prim_ = prims_ - 1;
      prim_ = prims_;
    }
    phase_ = CursorPhase::Finish;
    finish();
  }

 private:
  static LoopEvent pixel_event(EventKind kind, uint32_t prim, int x, int y) {
    LoopEvent e;
    e.kind = kind;
    e.prim = prim;
    e.x = x;
    e.y = y;
    return e;
  }

  // The inner iteration: pixel pixel_ against primitive prim_, by render_naive's body.
  void test_next_pixel() {
    x_ = int(pixel_ % size_t(frame_.width));
    y_ = int(pixel_ / size_t(frame_.width));
    last_prim_ = prim_;
    if (pixel_ == 0) record(pixel_event(EventKind::Visit, prim_, -1, -1));
    std::optional<PrimitiveHit>& best = best_[pixel_];
    NaiveTest r = test_pixel(f_, prim_, x_, y_, best, frame_.counters);
    note(r);
    if (r.passed && preview_) {
      // Shaded as it is written, every light reaching it: shadows are the Finish phase's.
      SurfaceHit surface = surface_at(f_.scene, *best, camera_ray(f_.cam, x_, y_), f_.cam);
      write_pixel(f_, *best, surface, lit_, pixel_, frame_);
    }
    if (++pixel_ == pixels_) {
      pixel_ = 0;
      if (++prim_ == prims_) phase_ = CursorPhase::Finish;
    }
  }

  void note(const NaiveTest& r) {
    last_ = LastTest{};
    last_.performed = true;
    last_.covered = r.hit;
    if (r.hit) {
      last_.depth_passed = r.passed;
      last_.t = r.t;
    }
    if (!tracing()) return;
    LoopEvent c = pixel_event(EventKind::Coverage, prim_, x_, y_);
    c.outcome = r.hit;
    c.t = r.t;
    record(c);
    if (!r.hit) return;
    LoopEvent d = pixel_event(EventKind::Depth, prim_, x_, y_);
    d.outcome = r.passed;
    d.t = r.t;
    record(d);
    if (r.passed) record(pixel_event(EventKind::Write, prim_, x_, y_));
  }

  FrameContext f_;
  FrameBuffer frame_;
  HitBuffer best_;
  std::vector<float> lit_;  // every light reaching the point: the preview's shading
  uint32_t prims_;
  size_t pixels_;
  CursorPhase phase_ = CursorPhase::Loop;
  uint32_t prim_ = 0, last_prim_ = kNoPrim;
  size_t pixel_ = 0;
  int x_ = -1, y_ = -1;
  bool preview_ = true;
  LastTest last_;
};

}  // namespace

std::unique_ptr<LoopCursor> make_naive_cursor(const Scene& scene, const RenderOptions& options) {
  return std::make_unique<NaiveCursor>(scene, options);
}

}  // namespace rastray::raster
