// The raycasters' cursor: trace_pixels's loop over pixel_loop.h's body, a pixel or a test at a time.
#include <optional>

#include "common/step/cursor_outline.h"
#include "raytrace/accel/accelerator.h"
#include "raytrace/accel_memory.h"
#include "raytrace/all_primitives.h"
#include "raytrace/bvh.h"
#include "raytrace/cursor_bvh_walk.h"
#include "raytrace/pixel_loop.h"
#include "raytrace/raytrace_cursors.h"

namespace rastray::raytrace {

namespace {

class PixelCursor final : public LoopCursor {
 public:
  PixelCursor(const Scene& scene, const RenderOptions& options, bool use_bvh)
      : f_(scene, options),
        all_{scene},
        frame_(scene.camera.width, scene.camera.height, scene.background),
        visible_(scene.lights.size()) {
    if (use_bvh) check_accel_memory(scene, options);
    if (use_bvh && options.accel == AccelStructure::Bvh) {
      bvh_.emplace(scene, options.threads);
      walk_.emplace(scene, *bvh_);
    } else if (use_bvh) {
      // Another rung of the ladder: its traversal is not stepped, so one step is one whole pixel.
      accel_ = make_accelerator(scene, options.accel, options.threads);
    }
    pixels_ = uint64_t(frame_.width) * uint64_t(frame_.height);
    if (pixels_ == 0) phase_ = CursorPhase::Done;
    start_ray_cost(options, frame_);  // the cost so far, per pixel (rastray step --cost)
  }

  std::string loop() const override { return bvh_ || accel_ ? "raytrace" : "raytrace-naive"; }
  const FrameBuffer& frame() const override { return frame_; }
  const LastTest& last_test() const override { return last_; }

  CursorPosition position() const override {
    CursorPosition p;
    p.phase = phase_;
    p.outer = pixel_;
    p.outer_total = pixels_;
    p.inner = inner_;
    p.inner_total = bvh_ || accel_ ? 0 : f_.scene.primitive_count();
    p.prim = prim_;
    p.node = node_;
    p.x = x_;
    p.y = y_;
    if (node_ >= 0) {
      const Bounds& b = bvh_->nodes()[size_t(node_)].bounds;
      outline_box(f_.cam, glm::dvec3(b.lo), glm::dvec3(b.hi), p.outline);
    } else if (prim_ != kNoPrim) {
      outline_primitive(f_.scene, f_.cam, prim_, p.outline);
    }
    return p;
  }

 protected:
  CursorPhase phase() const override { return phase_; }

  void step_inner() override {
    if (accel_) return whole_pixel();
    uint64_t tests = tests_;
    while (phase_ == CursorPhase::Loop && tests_ == tests) advance_one();
  }

  void step_outer() override {
    if (accel_ || (!in_pixel_ && !tracing())) return whole_pixel();  // the loop body as render() runs it
    if (!in_pixel_) begin_pixel();
    if (bvh_ && !tracing()) return end_pixel();  // the body finishes the pixel; the walk is only for show
    while (in_pixel_) advance_one();
  }

  void step_block() override {
    do step_outer();
    while (phase_ == CursorPhase::Loop && pixel_ % uint64_t(frame_.width) != 0);
  }

  void finish() override { phase_ = CursorPhase::Done; }  // nothing after the loop: shadows are per pixel

  void run_to_end() override {
    if (tracing() || in_pixel_) step_outer();  // the pixel under way by the steps it began with
    if (tracing()) {
      while (phase_ == CursorPhase::Loop) step_outer();
      return;
    }
    if (phase_ != CursorPhase::Loop) return;
    // The remaining pixels by render()'s own loop: rows in parallel.
    if (bvh_)
      trace_pixels(f_, *bvh_, pixel_, pixels_, frame_);
    else if (accel_)
      trace_pixels(f_, *accel_, pixel_, pixels_, frame_);
    else
      trace_pixels(f_, all_, pixel_, pixels_, frame_);
    committed_ = frame_.counters;
    pixel_ = pixels_;
    phase_ = CursorPhase::Done;
  }

 private:
  bool tests_left() const { return bvh_ ? !walk_->done() : next_prim_ < f_.scene.primitive_count(); }

  // One test (a primitive, or a BVH node) of the pixel under way, beginning and ending pixels as needed.
  void advance_one() {
    if (accel_) return whole_pixel();
    if (!in_pixel_) begin_pixel();
    if (tests_left()) {
      if (bvh_)
        walk_one_node();
      else
        test_next_primitive();
      ++tests_;
      ++inner_;
    }
    if (!tests_left()) end_pixel();
    sync_counters();
  }

  void begin_pixel() {
    x_ = int(pixel_ % uint64_t(frame_.width));
    y_ = int(pixel_ / uint64_t(frame_.width));
    ray_ = primary_ray(f_.cam, x_, y_);
    best_.reset();
    next_prim_ = 0;
    inner_ = 0;
    if (walk_) walk_->start(ray_.ray, ray_.t_min, ray_.t_max, f_.test);
    in_pixel_ = true;
    record({.kind = EventKind::Visit, .x = x_, .y = y_});
  }

  void test_next_primitive() {
    uint32_t p = next_prim_++;
    auto h = all_.test_one(p, ray_.ray, ray_.t_min, ray_.t_max, f_.test, best_, committed_);
    note_test(p, h, h && best_->prim == p);  // each primitive is tested once a ray: best is p only if p won
  }

  void walk_one_node() {
    const BvhWalk::Visit& v = walk_->step(walk_counters_);
    node_ = v.node;
    record({.kind = EventKind::Visit, .node = v.node, .x = x_, .y = y_, .outcome = v.entered});
    last_ = LastTest{};
    last_.performed = true;
    last_.node_entered = v.entered;
    for (const BvhWalk::LeafTest& t : v.tests) note_test(t.prim, t.hit, t.became_closest);
  }

  // The outcome of one ray-primitive test: covered (hit in range) and, when covered, the depth test.
  void note_test(uint32_t prim, const std::optional<PrimitiveHit>& h, bool wins) {
    prim_ = prim;
    last_ = LastTest{};
    last_.performed = true;
    last_.covered = h.has_value();
    if (h) {
      last_.depth_passed = wins;
      last_.t = h->t;
      last_.depth = h->t * glm::dot(ray_.ray.dir, f_.cam.forward);
    }
    if (!tracing()) return;
    record({.kind = EventKind::Coverage, .prim = prim, .x = x_, .y = y_, .outcome = h.has_value(), .t = last_.t});
    if (h)
      record(
          {.kind = EventKind::Depth, .prim = prim, .x = x_, .y = y_, .outcome = wins, .t = h->t, .depth = last_.depth});
  }

  // The pixel's shadow rays, shading and write, by the body render() runs.
  void end_pixel() {
    std::optional<PrimitiveHit> hit;
    if (bvh_) {
      walk_counters_ = Counters{};  // the walk was for show: the counts are Bvh::closest's own
      hit = trace_pixel(f_, *bvh_, x_, y_, work_);
    } else {
      hit = best_;
      const uint64_t primary_tests = committed_.intersection_tests;
      if (hit) shade_hit(f_, all_, ray_.ray, *hit, x_, y_, work_);
      if (f_.options.cost_map) {  // the naive inner loop tested every primitive, then the shadow rays
        const size_t i = frame_.index(x_, y_);
        frame_.cost.of(CostKind::PrimaryTests)[i] = uint32_t(f_.scene.primitive_count());
        frame_.cost.of(CostKind::ShadowTests)[i] = uint32_t(committed_.intersection_tests - primary_tests);
      }
    }
    close_pixel(hit);
  }

  // A whole pixel by the body alone, as render() runs it.
  void whole_pixel() {
    x_ = int(pixel_ % uint64_t(frame_.width));
    y_ = int(pixel_ / uint64_t(frame_.width));
    std::optional<PrimitiveHit> hit = bvh_     ? trace_pixel(f_, *bvh_, x_, y_, work_)
                                      : accel_ ? trace_pixel(f_, *accel_, x_, y_, work_)
                                               : trace_pixel(f_, all_, x_, y_, work_);
    last_ = LastTest{};
    last_.performed = true;
    last_.covered = hit.has_value();
    if (hit) {
      last_.depth_passed = true;
      last_.t = hit->t;
      last_.depth = frame_.depth[frame_.index(x_, y_)];
    }
    inner_ = 0;
    close_pixel(hit);
  }

  void close_pixel(const std::optional<PrimitiveHit>& hit) {
    prim_ = hit ? hit->prim : kNoPrim;  // between pixels: the primitive the last pixel sees
    node_ = -1;
    if (tracing() && hit) {
      size_t i = frame_.index(x_, y_);
      record({.kind = EventKind::Write, .prim = hit->prim, .x = x_, .y = y_, .t = hit->t, .depth = frame_.depth[i]});
      for (size_t l = 0; l < visible_.size(); ++l)
        record({.kind = EventKind::Shadow, .x = x_, .y = y_, .light = int(l), .outcome = visible_[l] == 0.0f});
    }
    in_pixel_ = false;
    inner_ = 0;
    if (++pixel_ == pixels_) phase_ = CursorPhase::Done;
    sync_counters();
  }

  void sync_counters() {
    frame_.counters = committed_;
    frame_.counters += walk_counters_;
  }

  FrameContext f_;
  AllPrimitives all_;
  std::optional<Bvh> bvh_;
  std::optional<BvhWalk> walk_;
  std::unique_ptr<Accelerator> accel_;  // --accel other than bvh
  FrameBuffer frame_;
  std::vector<float> visible_;
  Counters committed_, walk_counters_;  // the body's counts; the walk's, shown until the pixel ends
  PixelWork work_{frame_, committed_, visible_};  // what the body writes: this cursor's frame and counts
  CursorPhase phase_ = CursorPhase::Loop;
  uint64_t pixels_ = 0, pixel_ = 0, tests_ = 0, inner_ = 0;
  bool in_pixel_ = false;
  int x_ = -1, y_ = -1;
  PrimaryRay ray_;
  std::optional<PrimitiveHit> best_;
  uint32_t next_prim_ = 0;
  uint32_t prim_ = kNoPrim;
  int64_t node_ = -1;
  LastTest last_;
};

}  // namespace

std::unique_ptr<LoopCursor> make_naive_cursor(const Scene& scene, const RenderOptions& options) {
  return std::make_unique<PixelCursor>(scene, options, false);
}

std::unique_ptr<LoopCursor> make_fast_cursor(const Scene& scene, const RenderOptions& options) {
  return std::make_unique<PixelCursor>(scene, options, true);
}

}  // namespace rastray::raytrace
