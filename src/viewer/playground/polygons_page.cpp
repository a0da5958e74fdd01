// Convex polygons: disjoint exactly when some edge's line has the whole other polygon strictly outside
// (separating axes, exact orient2d signs). The witness edge is drawn when they are apart.
#include "viewer/playground/pages.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "common/geometry/polygon2d.h"
#include "common/geometry/predicates.h"

namespace rastray::viewer {

namespace {
using namespace playground;
namespace g = geometry;

// Is the polygon convex (every turn the same way, collinear turns allowed)?
bool convex(const std::vector<glm::dvec2>& p) {
  int seen = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    int s = g::orient2d(p[i], p[(i + 1) % p.size()], p[(i + 2) % p.size()]);
    if (s == 0) continue;
    if (seen == 0)
      seen = s;
    else if (s != seen)
      return false;
  }
  return true;
}

class PolygonsTest final : public PlaygroundTest {
 public:
  PolygonsTest() { reset(); }
  const char* name() const override { return "Convex polygons"; }
  const char* function() const override { return "convex_polygons_intersect, point_in_convex_polygon"; }
  void reset() override {
    a_ = {{-6, -2}, {-2, -4}, {1, -1}, {0, 3}, {-4, 3}};
    b_ = {{2, -3}, {6, -2}, {6, 3}, {2, 2}};
    p_ = {-2, 0};
  }

  void draw_shapes(Canvas& c) override {
    g::ConvexOverlap r = g::convex_polygons_intersect(a_, b_);
    if (convex(a_)) c.fill_convex(ordered(a_), kFillA);
    if (convex(b_)) c.fill_convex(ordered(b_), kFillB);
    c.polygon(a_, kShapeA, 3);
    c.polygon(b_, kShapeB, 3);
    if (!r.overlap && r.edge >= 0) {
      const auto& poly = r.polygon == 0 ? a_ : b_;
      glm::dvec2 e0 = poly[r.edge], e1 = poly[(r.edge + 1) % poly.size()];
      c.infinite_line(e0, e1, kHit);
      c.line(e0, e1, kHit, 4);
    }
    for (size_t i = 0; i < a_.size(); ++i) c.handle(("a" + std::to_string(i)).c_str(), a_[i], kShapeA);
    for (size_t i = 0; i < b_.size(); ++i) c.handle(("b" + std::to_string(i)).c_str(), b_[i], kShapeB);
    c.handle("p", p_, kPoint);
  }

  void draw_numbers() override {
    g::ConvexOverlap r = g::convex_polygons_intersect(a_, b_);
    answer(r.overlap, "A and B overlap", "A and B are apart");
    if (!convex(a_) || !convex(b_))
      ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "not convex: %s%s (the test assumes convex polygons)",
                         convex(a_) ? "" : "A ", convex(b_) ? "" : "B");
    int wa = g::convex_polygon_winding(a_), wb = g::convex_polygon_winding(b_);
    auto winding = [](int w) { return w > 0 ? "counterclockwise" : w < 0 ? "clockwise" : "flat"; };
    ImGui::Text("winding  A %s, B %s", winding(wa), winding(wb));
    ImGui::Separator();
    if (!r.overlap && r.edge >= 0) {
      const auto& poly = r.polygon == 0 ? a_ : b_;
      const auto& other = r.polygon == 0 ? b_ : a_;
      char side = r.polygon == 0 ? 'a' : 'b', other_side = r.polygon == 0 ? 'b' : 'a';
      size_t e1 = (size_t(r.edge) + 1) % poly.size();
      ImGui::TextWrapped("separating edge %c%d-%c%zu (red): every vertex of %c is strictly outside its line:", side,
                         r.edge, side, e1, other_side);
      int inner = r.polygon == 0 ? wa : wb;
      for (size_t i = 0; i < other.size(); ++i) {
        char name[80];  // room for any index: the compiler checks
        std::snprintf(name, sizeof name, "orient(%c%d,%c%zu,%c%zu)", side, r.edge, side, e1, other_side, i);
        sign(name, g::orient2d_naive(poly[r.edge], poly[e1], other[i]), g::orient2d(poly[r.edge], poly[e1], other[i]));
      }
      ImGui::Text("(inside of %c is the %s side)", side, inner > 0 ? "+" : "-");
    } else if (r.overlap) {
      ImGui::TextWrapped(
          "No edge of A or B has the other polygon entirely outside its line: no separating "
          "axis, so they share a point.");
    }
    ImGui::Separator();
    bool in_a = g::point_in_convex_polygon(p_, a_), in_b = g::point_in_convex_polygon(p_, b_);
    ImGui::Text("p = %s   in A: %s   in B: %s", format_point(p_).c_str(), in_a ? "yes" : "no", in_b ? "yes" : "no");
  }

 private:
  // Counterclockwise order for filling (ImGui fills convex polygons in either order, but keep it tidy).
  static std::vector<glm::dvec2> ordered(std::vector<glm::dvec2> p) {
    if (g::convex_polygon_winding(p) < 0) std::reverse(p.begin(), p.end());
    return p;
  }
  std::vector<glm::dvec2> a_, b_;
  glm::dvec2 p_;
};
}  // namespace

std::unique_ptr<PlaygroundTest> make_polygons_test() { return std::make_unique<PolygonsTest>(); }

}  // namespace rastray::viewer
