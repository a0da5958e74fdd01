// 2D triangle-triangle: the lecture's first idea, "do any two edges cross?", misses a triangle lying inside
// the other (no edge crosses); the fix adds half-plane tests: is a vertex of one inside the other (three
// orient2d signs)? The stiff preset puts B's vertex p 2^-53 inside A's edge: the plain-double edge function
// says 0 (on the edge, interiors only touch), the exact sign says strictly inside.
#include <string>
#include <vector>

#include "common/geometry/lines2d.h"
#include "common/geometry/predicates.h"
#include "common/geometry/triangle2d.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;

class TriTri2dPage final : public LabPage {
 public:
  TriTri2dPage() { reset(); }
  const char* name() const override { return "tritri2d"; }
  const char* title() const override { return "Triangle-triangle in 2D: edge tests, then half-planes"; }
  const char* function() const override {
    return "segments_intersect_2d, orient2d(_naive), point_in_triangle_2d, triangles_intersect_2d";
  }
  const char* stiff_text() const override { return "B's vertex 2^-53 inside A's edge: plain double says 0"; }
  bool three_d() const override { return false; }
  double extent() const override { return stiff_on ? 26 : 7.5; }
  void reset() override {
    a_ = {{{-6, -4}, {6, -3}, {0, 6}}};
    b_ = {{{-1.5, -1}, {2, -1}, {0, 2.5}}};  // inside A: no edge crosses
  }
  void stiff() override {
    a_ = {{{-12, -12}, {24, 24}, {-12, 24}}};
    b_ = {{{0.5, 0.5 + 0x1p-53}, {6, -4}, {9, 2}}};
  }

  void draw_2d(Canvas& c) override {
    c.fill_convex(ccw(a_), kFillA);
    c.fill_convex(ccw(b_), kFillB);
    c.polygon({a_[0], a_[1], a_[2]}, kShapeA, 3);
    c.polygon({b_[0], b_[1], b_[2]}, kShapeB, 3);
    for (int i = 0; i < 3; ++i) c.handle(indexed("a", i).c_str(), a_[size_t(i)], kShapeA);
    for (int i = 0; i < 3; ++i) c.handle(indexed("b", i).c_str(), b_[size_t(i)], kShapeB);
  }

  void draw_numbers(Readout& r) override {
    for (int i = 0; i < 3; ++i) r.input(indexed("a", i).c_str(), a_[size_t(i)]);
    for (int i = 0; i < 3; ++i) r.input(indexed("b", i).c_str(), b_[size_t(i)]);
    bool overlap = g::triangles_intersect_2d(a_[0], a_[1], a_[2], b_[0], b_[1], b_[2]);
    r.answer("overlap", overlap, "A and B overlap", "A and B are apart");
    r.heading("1. edge tests: do any of the 3 x 3 edge pairs cross?");
    int crossings = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        crossings +=
            g::segments_intersect_2d(a_[size_t(i)], a_[size_t(i + 1) % 3], b_[size_t(j)], b_[size_t(j + 1) % 3]);
    r.integer("edge pairs crossing", crossings);
    r.flag("edge test alone", crossings > 0, "overlap", "apart (wrong if one is inside)");
    r.heading("2. half-planes: b0 against A's edges (exact side; inside: the winding's sign)");
    int wa = g::orient2d(a_[0], a_[1], a_[2]);
    r.integer("winding of A", wa);
    bool naive_strict = true;
    for (int i = 0; i < 3; ++i) {
      std::string key = indexed("edge a", i) + "a" + std::to_string((i + 1) % 3);
      double naive = g::orient2d_naive(a_[size_t(i)], a_[size_t(i + 1) % 3], b_[0]);
      int exact = g::orient2d(a_[size_t(i)], a_[size_t(i + 1) % 3], b_[0]);
      r.number((key + " naive").c_str(), naive);
      r.integer((key + " exact").c_str(), exact);
      naive_strict = naive_strict && naive * wa > 0;
    }
    r.flag("b0 in A (closed)", g::point_in_triangle_2d(b_[0], a_[0], a_[1], a_[2]));
    r.flag("b0 strictly in A", g::point_strictly_in_triangle_2d(b_[0], a_[0], a_[1], a_[2]));
    r.flag("b0 strictly, naive", naive_strict);
    r.flag("a0 in B (closed)", g::point_in_triangle_2d(a_[0], b_[0], b_[1], b_[2]));
    r.heading("interiors (touching does not count)");
    r.flag("interiors overlap", g::triangle_interiors_overlap_2d(a_[0], a_[1], a_[2], b_[0], b_[1], b_[2]));
  }

 private:
  static std::vector<glm::dvec2> ccw(const std::array<glm::dvec2, 3>& t) {
    if (g::orient2d(t[0], t[1], t[2]) < 0) return {t[0], t[2], t[1]};
    return {t[0], t[1], t[2]};
  }
  std::array<glm::dvec2, 3> a_, b_;
};
}  // namespace

std::unique_ptr<LabPage> make_tritri2d_page() { return std::make_unique<TriTri2dPage>(); }

}  // namespace rastray::viewer
