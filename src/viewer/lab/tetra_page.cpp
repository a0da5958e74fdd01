// Tetrahedra by half-spaces: p is inside when, for every face, it lies on the same closed side as the
// opposite vertex; each side is the sign of a 4x4 determinant (orient3d), exact. Two tetrahedra meet iff
// a vertex of one is inside the other or an edge of one meets a face of the other. The stiff preset puts
// p a rounding error outside face a0a1a2: the plain-double determinant is 0 ("on the face", inside).
#include <string>

#include "common/geometry/predicates.h"
#include "common/geometry/tetrahedron.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;

class TetraPage final : public LabPage {
 public:
  TetraPage() { reset(); }
  const char* name() const override { return "tetra"; }
  const char* title() const override { return "Point-tetrahedron and tetrahedron-tetrahedron by half-spaces"; }
  const char* function() const override { return "orient3d(_naive), point_in_tetrahedron, tetrahedra_intersect"; }
  const char* stiff_text() const override { return "p a rounding error outside a face: the plain determinant is 0"; }
  void look(View3d& v) const override {
    v.look(stiff_on ? glm::dvec3(1.5, 1.5, 0.8) : glm::dvec3(0), stiff_on ? 12 : 22);
  }
  void reset() override {
    a_ = {glm::dvec3{-4, -3, -1}, {3, -3, -1}, {0, 4, -1}, {0, 0, 4}};
    b_ = {glm::dvec3{1, 0, 1}, {6, 1, 0}, {3, 5, 2}, {3, 1, 5}};
    p_ = {-0.5, 0, 0.5};
  }
  void stiff() override {
    glm::dvec3 a(0.1, 0.2, 0.3), b(4.3, 0.7, 1.9), c(1.1, 3.7, 0.4);
    glm::dvec3 centroid = (a + b + c) / 3.0, n = glm::normalize(glm::cross(b - a, c - a)) * 3.0;
    glm::dvec3 d = g::orient3d(a, b, c, centroid + n) > 0 ? centroid + n : centroid - n;  // orient3d(a,b,c,d) = +1
    a_ = {a, b, c, d};
    b_ = {d + glm::dvec3(0.5, 0.5, 0.5), d + glm::dvec3(2, 0.5, 1), d + glm::dvec3(0.5, 2, 1), d + glm::dvec3(1, 1, 3)};
    p_ = a + 0.13005 * (b - a) + 0.29 * (c - a);  // on face abc up to rounding: exactly on its other side
  }

  void draw_3d(View3d& v) override {
    draw_tet(v, a_, kShapeA);
    draw_tet(v, b_, kShapeB);
    for (int i = 0; i < 4; ++i) v.handle(indexed("a", i).c_str(), a_[size_t(i)], kShapeA);
    for (int i = 0; i < 4; ++i) v.handle(indexed("b", i).c_str(), b_[size_t(i)], kShapeB);
    v.handle("p", p_, kPoint);
  }

  void draw_numbers(Readout& r) override {
    for (int i = 0; i < 4; ++i) r.input(indexed("a", i).c_str(), a_[size_t(i)]);
    for (int i = 0; i < 4; ++i) r.input(indexed("b", i).c_str(), b_[size_t(i)]);
    r.input("p", p_);
    r.answer("tetrahedra meet", g::tetrahedra_intersect(a_, b_), "A and B meet", "A and B are apart");
    r.heading("p against A's faces: det[f0-p; f1-p; f2-p], exact sign, vs the opposite vertex's");
    ImGui::TextDisabled("%-10s %-14s %-6s %-8s", "face", "plain double", "exact", "opposite");
    bool naive_inside = true;
    for (int i = 0; i < 4; ++i) {
      const glm::dvec3 &f0 = a_[size_t(i + 1) % 4], &f1 = a_[size_t(i + 2) % 4], &f2 = a_[size_t(i + 3) % 4];
      double naive = g::orient3d_naive(f0, f1, f2, p_);
      int exact = g::orient3d(f0, f1, f2, p_), opposite = g::orient3d(f0, f1, f2, a_[size_t(i)]);
      std::string face = indexed("face ", (i + 1) % 4) + std::to_string((i + 2) % 4) + std::to_string((i + 3) % 4);
      ImGui::Text("%-10s %+-14.4g %+-6d %+-8d", face.c_str(), naive, exact, opposite);
      r.raw((face + " naive").c_str(), json_number(naive));
      r.raw((face + " exact").c_str(), exact);
      r.raw((face + " opposite").c_str(), opposite);
      naive_inside = naive_inside && naive * opposite >= 0;
    }
    r.flag("p in A, plain double", naive_inside, "inside", "outside");
    r.flag("p in A (exact)", g::point_in_tetrahedron(p_, a_), "inside", "outside");
    r.flag("p in B (exact)", g::point_in_tetrahedron(p_, b_), "inside", "outside");
  }

 private:
  static void draw_tet(View3d& v, const g::Tetrahedron& t, ImU32 colour) {
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) v.line(t[size_t(i)], t[size_t(j)], colour, 2);
  }
  g::Tetrahedron a_, b_;
  glm::dvec3 p_;
};
}  // namespace

std::unique_ptr<LabPage> make_tetra_page() { return std::make_unique<TetraPage>(); }

}  // namespace rastray::viewer
