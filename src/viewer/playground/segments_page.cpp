// Segments: do the closed segments a0a1 and b0b1 meet? Decided by the signs of four orient2d determinants
// (exact); where, by the parametric line-line form p + t u = q + s w.
#include "viewer/playground/pages.h"

#include "common/geometry/lines2d.h"
#include "common/geometry/predicates.h"

namespace rastray::viewer {

namespace {
using namespace playground;
namespace g = geometry;

double cross(const glm::dvec2& u, const glm::dvec2& w) { return u.x * w.y - u.y * w.x; }

const char* relation_name(g::SegmentRelation r) {
  switch (r) {
    case g::SegmentRelation::Disjoint:
      return "disjoint";
    case g::SegmentRelation::Crossing:
      return "crossing";
    case g::SegmentRelation::Touching:
      return "touching (an end on the other)";
    case g::SegmentRelation::CollinearOverlap:
      return "collinear, overlapping";
  }
  return "?";
}

class SegmentsTest final : public PlaygroundTest {
 public:
  SegmentsTest() { reset(); }
  const char* name() const override { return "Segments"; }
  const char* function() const override { return "segment_segment_2d, orient2d"; }
  void reset() override {
    a0_ = {-5, -2};
    a1_ = {4, 3};
    b0_ = {-3, 4};
    b1_ = {3, -3.5};
  }

  void draw_shapes(Canvas& c) override {
    c.infinite_line(a0_, a1_, kGuide);
    c.infinite_line(b0_, b1_, kGuide);
    c.line(a0_, a1_, kShapeA, 3);
    c.line(b0_, b1_, kShapeB, 3);
    c.handle("a0", a0_, kShapeA);
    c.handle("a1", a1_, kShapeA);
    c.handle("b0", b0_, kShapeB);
    c.handle("b1", b1_, kShapeB);
    g::SegmentHit2 hit = g::segment_segment_2d(a0_, a1_, b0_, b1_);
    if (hit.relation != g::SegmentRelation::Disjoint) c.marker(hit.point, kHit);
  }

  void draw_numbers() override {
    g::SegmentHit2 hit = g::segment_segment_2d(a0_, a1_, b0_, b1_);
    answer(hit.relation != g::SegmentRelation::Disjoint, "they meet", "they do not meet");
    ImGui::Text("relation           %s", relation_name(hit.relation));
    if (hit.relation != g::SegmentRelation::Disjoint) {
      ImGui::Text("point              %s", format_point(hit.point).c_str());
      number("t (along a)", hit.t);
      number("s (along b)", hit.s);
    }
    ImGui::Separator();
    ImGui::TextWrapped("Which side of each line the other's ends are:");
    sign("orient(a0,a1,b0)", g::orient2d_naive(a0_, a1_, b0_), g::orient2d(a0_, a1_, b0_));
    sign("orient(a0,a1,b1)", g::orient2d_naive(a0_, a1_, b1_), g::orient2d(a0_, a1_, b1_));
    sign("orient(b0,b1,a0)", g::orient2d_naive(b0_, b1_, a0_), g::orient2d(b0_, b1_, a0_));
    sign("orient(b0,b1,a1)", g::orient2d_naive(b0_, b1_, a1_), g::orient2d(b0_, b1_, a1_));
    ImGui::TextWrapped("They cross when both pairs have opposite signs; a zero means an end lies on the other line.");
    ImGui::Separator();
    ImGui::TextUnformatted("The lines: a0 + t u = b0 + s w");
    glm::dvec2 u = a1_ - a0_, w = b1_ - b0_, d = b0_ - a0_;
    double denom = cross(u, w);
    number("u x w (det)", denom);
    if (g::directions_parallel_2d(u, w)) {
      ImGui::TextUnformatted("u x w = 0: the lines are parallel");
    } else {
      number("t = (d x w)/(u x w)", cross(d, w) / denom);
      number("s = (d x u)/(u x w)", cross(d, u) / denom);
      ImGui::TextWrapped("(d = b0 - a0; on both segments when t and s are in [0, 1])");
    }
  }

 private:
  glm::dvec2 a0_, a1_, b0_, b1_;
};
}  // namespace

std::unique_ptr<PlaygroundTest> make_segments_test() { return std::make_unique<SegmentsTest>(); }

}  // namespace rastray::viewer
