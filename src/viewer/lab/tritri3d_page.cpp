// 3D triangle-triangle by Möller's method: each triangle's vertices against the other's plane (reject when
// all on one side), the planes' common line, the interval of it inside each triangle, and the 1D overlap
// test. The interval ends are doubles; the library's exact test decides the same by orient3d signs. The
// stiff preset touches B's vertex to A's edge: rounding the interval ends can pull them apart.
#include <string>

#include "common/geometry/plane.h"
#include "common/geometry/tri_tri_line.h"
#include "common/geometry/triangle3d.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;

class TriTri3dPage final : public LabPage {
 public:
  TriTri3dPage() { reset(); }
  const char* name() const override { return "tritri3d"; }
  const char* title() const override { return "Triangle-triangle in 3D: two planes, their line, two intervals"; }
  const char* function() const override { return "tri_tri_line, triangles_intersect_3d(_moller), orient3d"; }
  const char* stiff_text() const override {
    return "B's vertex on A's edge up to rounding: Moller's double interval ends say apart, the exact signs say they "
           "meet";
  }
  void look(View3d& v) const override {
    v.look(stiff_on ? glm::dvec3(2.5, 1.8, 1) : glm::dvec3(0), stiff_on ? 14 : 22);
  }
  void reset() override {
    a_ = {glm::dvec3{-4, -3, 0}, {4, -2, 0}, {0, 4, 0}};
    b_ = {glm::dvec3{-1, 0, -2}, {3, 1, 2.5}, {0, 2.5, 1.5}};
  }
  void stiff() override {
    a_ = {glm::dvec3{0.1, 0.2, 0.3}, {4.3, 0.7, 1.9}, {1.1, 3.7, 0.4}};
    glm::dvec3 touch = a_[1] + (a_[2] - a_[1]) * 0.004;  // on A's edge a1a2, rounded
    b_ = {touch, touch + glm::dvec3(1.3, 0.7, 2.9), touch + glm::dvec3(1.1, 2.3, -1.7)};
  }

  void draw_3d(View3d& v) override {
    v.triangle(a_[0], a_[1], a_[2], kShapeA, kFillA);
    v.triangle(b_[0], b_[1], b_[2], kShapeB, kFillB);
    g::TriTriLine t = g::tri_tri_line(a_, b_);
    if (t.line) {
      glm::dvec3 o = t.line->point, dir = t.line->dir;
      double len = glm::length(dir);
      if (glm::length(o) < 1e3) {
        v.line(o - (12 / len) * dir, o + (12 / len) * dir, kGuide, 1);
        if (t.on_a) v.line(o + t.on_a->lo * dir, o + t.on_a->hi * dir, kShapeA, 5);
        if (t.on_b) v.line(o + t.on_b->lo * dir, o + t.on_b->hi * dir, kShapeB, 3);
      }
    }
    for (int i = 0; i < 3; ++i) v.handle(indexed("a", i).c_str(), a_[size_t(i)], kShapeA);
    for (int i = 0; i < 3; ++i) v.handle(indexed("b", i).c_str(), b_[size_t(i)], kShapeB);
  }

  void draw_numbers(Readout& r) override {
    for (int i = 0; i < 3; ++i) r.input(indexed("a", i).c_str(), a_[size_t(i)]);
    for (int i = 0; i < 3; ++i) r.input(indexed("b", i).c_str(), b_[size_t(i)]);
    bool exact = g::triangles_intersect_3d(a_[0], a_[1], a_[2], b_[0], b_[1], b_[2]);
    r.answer("intersect", exact, "A and B meet (exact)", "A and B are apart (exact)");
    r.flag("Moller, double ends", g::triangles_intersect_3d_moller(a_[0], a_[1], a_[2], b_[0], b_[1], b_[2]), "meet",
           "apart");
    r.flag("exact (signs only)", exact, "meet", "apart");
    g::TriTriLine t = g::tri_tri_line(a_, b_);
    r.heading("1. vertices against the other plane: distance (double), side (exact)");
    for (int i = 0; i < 3; ++i) {
      std::string k = indexed("a", i) + " to plane B";
      r.number_sign(k.c_str(), t.dist_a[size_t(i)], g::half_space_side(b_[0], b_[1], b_[2], a_[size_t(i)]));
    }
    for (int i = 0; i < 3; ++i) {
      std::string k = indexed("b", i) + " to plane A";
      r.number_sign(k.c_str(), t.dist_b[size_t(i)], g::half_space_side(a_[0], a_[1], a_[2], b_[size_t(i)]));
    }
    r.heading("2. the planes' line o + v t");
    if (!t.line) {
      r.missing("line", "parallel planes");
    } else {
      r.vec("o", t.line->point);
      r.vec("v", t.line->dir);
    }
    r.heading("3. the intervals on it, and the 1D test");
    if (t.on_a && t.on_b) {
      r.vec("A's interval", glm::dvec2(t.on_a->lo, t.on_a->hi));
      r.vec("B's interval", glm::dvec2(t.on_b->lo, t.on_b->hi));
      r.number("gap A.lo - B.hi", t.on_a->lo - t.on_b->hi);
      r.number("gap B.lo - A.hi", t.on_b->lo - t.on_a->hi);
      r.flag("intervals overlap", g::intervals_overlap(*t.on_a, *t.on_b));
    } else {
      r.missing("A's interval", "a triangle is on one side of the other's plane");
    }
  }

 private:
  std::array<glm::dvec3, 3> a_, b_;
};
}  // namespace

std::unique_ptr<LabPage> make_tritri3d_page() { return std::make_unique<TriTri3dPage>(); }

}  // namespace rastray::viewer
