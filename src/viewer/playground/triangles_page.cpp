// Triangles: a point is in a triangle when it is on the inner side of all three edges (three orient2d
// signs, the rasterizer's edge functions); two triangles meet when an edge of one crosses an edge of the
// other or one holds the other (the case edge tests alone miss).
#include "viewer/playground/pages.h"

#include "common/geometry/predicates.h"
#include "common/geometry/triangle2d.h"

namespace rastray::viewer {

namespace {
using namespace playground;
namespace g = geometry;

class TrianglesTest final : public PlaygroundTest {
 public:
  TrianglesTest() { reset(); }
  const char* name() const override { return "Triangles"; }
  const char* function() const override { return "point_in_triangle_2d, triangles_intersect_2d"; }
  void reset() override {
    a_[0] = {-6, -3};
    a_[1] = {1, -4};
    a_[2] = {-2, 4};
    b_[0] = {0, 1};
    b_[1] = {6, -1};
    b_[2] = {4, 5};
    p_ = {-2, 0};
  }

  void draw_shapes(Canvas& c) override {
    std::vector<glm::dvec2> a(a_, a_ + 3), b(b_, b_ + 3);
    bool ccw_a = g::orient2d(a_[0], a_[1], a_[2]) >= 0, ccw_b = g::orient2d(b_[0], b_[1], b_[2]) >= 0;
    c.fill_convex(ccw_a ? a : std::vector<glm::dvec2>{a_[0], a_[2], a_[1]}, kFillA);
    c.fill_convex(ccw_b ? b : std::vector<glm::dvec2>{b_[0], b_[2], b_[1]}, kFillB);
    c.polygon(a, kShapeA, 3);
    c.polygon(b, kShapeB, 3);
    const char* an[] = {"a0", "a1", "a2"};
    const char* bn[] = {"b0", "b1", "b2"};
    for (int i = 0; i < 3; ++i) c.handle(an[i], a_[i], kShapeA);
    for (int i = 0; i < 3; ++i) c.handle(bn[i], b_[i], kShapeB);
    // p and the three triangles it makes with A's edges: their areas are the edge functions.
    for (int i = 0; i < 3; ++i) c.line(p_, a_[i], kGuide, 1);
    c.handle("p", p_, kPoint);
  }

  void draw_numbers() override {
    bool meet = g::triangles_intersect_2d(a_[0], a_[1], a_[2], b_[0], b_[1], b_[2]);
    answer(meet, "A and B meet", "A and B are apart");
    ImGui::Separator();
    bool inside = g::point_in_triangle_2d(p_, a_[0], a_[1], a_[2]);
    ImGui::Text("p = %s is %s A", format_point(p_).c_str(), inside ? "inside" : "outside");
    ImGui::TextWrapped("The edge functions of A at p: twice the signed areas of the triangles p makes with each edge.");
    double e[3];
    int s[3];
    const char* names[] = {"e0 = orient(a1,a2,p)", "e1 = orient(a2,a0,p)", "e2 = orient(a0,a1,p)"};
    for (int i = 0; i < 3; ++i) {
      const glm::dvec2 &u = a_[(i + 1) % 3], &v = a_[(i + 2) % 3];
      e[i] = g::orient2d_naive(u, v, p_);
      s[i] = g::orient2d(u, v, p_);
      sign(names[i], e[i], s[i]);
    }
    double area = g::orient2d_naive(a_[0], a_[1], a_[2]);
    number("2 area(a0,a1,a2)", area);
    if (area != 0) {
      ImGui::Text("barycentrics e/area    %.4f  %.4f  %.4f", e[0] / area, e[1] / area, e[2] / area);
      ImGui::TextWrapped(
          "Inside when all three have the sign of the area (on an edge: a zero). The rasterizer "
          "evaluates exactly these at every pixel centre.");
    } else {
      ImGui::TextUnformatted("A is degenerate (zero area): it is its edges");
    }
  }

 private:
  glm::dvec2 a_[3], b_[3], p_;
};
}  // namespace

std::unique_ptr<PlaygroundTest> make_triangles_test() { return std::make_unique<TrianglesTest>(); }

}  // namespace rastray::viewer
