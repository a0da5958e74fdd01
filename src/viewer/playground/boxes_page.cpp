// Boxes: axis-aligned boxes overlap when their intervals overlap on every axis (two comparisons an axis,
// exact); a point is inside when it is inside both intervals.
#include "viewer/playground/pages.h"

#include <algorithm>

#include "common/geometry/boxes.h"

namespace rastray::viewer {

namespace {
using namespace playground;
namespace g = geometry;

g::Box2 box_of(const glm::dvec2& a, const glm::dvec2& b) { return {glm::min(a, b), glm::max(a, b)}; }

class BoxesTest final : public PlaygroundTest {
 public:
  BoxesTest() { reset(); }
  const char* name() const override { return "Boxes"; }
  const char* function() const override { return "boxes_overlap, point_in_box"; }
  void reset() override {
    a_lo_ = {-6, -3};
    a_hi_ = {1, 2};
    b_lo_ = {-1, -1};
    b_hi_ = {5, 4.5};
    p_ = {3, -2};
  }

  void draw_shapes(Canvas& c) override {
    g::Box2 a = box_of(a_lo_, a_hi_), b = box_of(b_lo_, b_hi_);
    c.rect(a.lo, a.hi, kFillA, true);
    c.rect(b.lo, b.hi, kFillB, true);
    c.rect(a.lo, a.hi, kShapeA, false, 3);
    c.rect(b.lo, b.hi, kShapeB, false, 3);
    if (g::boxes_overlap(a, b)) {
      glm::dvec2 lo = glm::max(a.lo, b.lo), hi = glm::min(a.hi, b.hi);
      c.rect(lo, hi, kHit, false, 2);
    }
    c.handle("A corner", a_lo_, kShapeA);
    c.handle("A corner ", a_hi_, kShapeA);
    c.handle("B corner", b_lo_, kShapeB);
    c.handle("B corner ", b_hi_, kShapeB);
    c.handle("p", p_, kPoint);
  }

  void draw_numbers() override {
    g::Box2 a = box_of(a_lo_, a_hi_), b = box_of(b_lo_, b_hi_);
    bool overlap = g::boxes_overlap(a, b);
    answer(overlap, "A and B overlap", "A and B are apart");
    ImGui::Separator();
    const char* axes[] = {"x", "y"};
    for (int i = 0; i < 2; ++i) {
      bool c1 = a.lo[i] <= b.hi[i], c2 = b.lo[i] <= a.hi[i];
      ImGui::Text("%s: A [%g, %g]  B [%g, %g]", axes[i], a.lo[i], a.hi[i], b.lo[i], b.hi[i]);
      ImGui::Text("   A.lo <= B.hi  %g <= %g  %s", a.lo[i], b.hi[i], c1 ? "yes" : "no");
      ImGui::Text("   B.lo <= A.hi  %g <= %g  %s", b.lo[i], a.hi[i], c2 ? "yes" : "no");
      double gap = std::max(b.lo[i] - a.hi[i], a.lo[i] - b.hi[i]);
      ImGui::Text("   %s", c1 && c2 ? (gap == 0 ? "touching on this axis" : "overlap on this axis")
                                    : "apart on this axis: a separating axis");
    }
    ImGui::TextWrapped(
        "Overlap needs every axis to overlap; one axis apart separates them. Closed boxes: "
        "touching counts.");
    ImGui::Separator();
    bool in_a = g::point_in_box(p_, a), in_b = g::point_in_box(p_, b);
    ImGui::Text("p = %s", format_point(p_).c_str());
    ImGui::Text("p in A: %s    p in B: %s", in_a ? "yes" : "no", in_b ? "yes" : "no");
  }

 private:
  glm::dvec2 a_lo_, a_hi_, b_lo_, b_hi_, p_;
};
}  // namespace

std::unique_ptr<PlaygroundTest> make_boxes_test() { return std::make_unique<BoxesTest>(); }

}  // namespace rastray::viewer
