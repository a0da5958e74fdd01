// Plane-plane: the shared line o + v t, v = n1 x n2 and o the line's point closest to the origin,
// ((d1 n2 - d2 n1) x v) / |v|^2. The stiff preset makes the planes 1e-9 rad from parallel: o is ~1e9 away
// and its error grows like eps / sin^2 (residuals n.o - d far from zero); plane_plane then reports parallel.
#include <cmath>

#include "common/geometry/axis_frame.h"
#include "common/geometry/plane.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;

class PlanePlanePage final : public LabPage {
 public:
  PlanePlanePage() { reset(); }
  const char* name() const override { return "planeplane"; }
  const char* title() const override { return "Plane-plane: the shared line o + v t"; }
  const char* function() const override { return "plane_plane (threshold 1e-6 on |sin|, and none)"; }
  const char* stiff_text() const override {
    return "planes 1e-9 rad from parallel: one ulp of n2 moves the line's point far";
  }
  void reset() override {
    p1_ = {0, 0, 0};
    n1_ = {0.2, -0.1, 3};
    p2_ = {2, 3, 1};
    n2_ = {2.5, 1, 0.4};
  }
  void stiff() override {
    p1_ = {0, 0, 0};
    n1_ = {0.3, 0.2, 3};
    p2_ = {0.1, 0.3, 1};
    n2_ = n1_ + 3e-9 * glm::dvec3(1, -1, 0.1);  // |sin| ~ 1e-9
  }

  void draw_3d(View3d& v) override {
    draw_plane(v, p1_, n1_, kShapeA);
    draw_plane(v, p2_, n2_, kShapeB);
    auto line = g::plane_plane(plane(p1_, n1_), plane(p2_, n2_));
    if (line && glm::length(line->point) < 1e3) {
      glm::dvec3 v_unit = glm::normalize(line->dir);
      v.line(line->point - 10.0 * v_unit, line->point + 10.0 * v_unit, kHit, 3);
      v.marker(line->point, kHit);
      v.text(line->point, "o", kHit);
      v.arrow(line->point, line->point + 2.5 * v_unit, kHit);
    }
    v.handle("p1", p1_, kShapeA);
    v.direction_handle("n1", p1_, n1_, kShapeA);
    v.handle("p2", p2_, kShapeB);
    v.direction_handle("n2", p2_, n2_, kShapeB);
  }

  void draw_numbers(Readout& r) override {
    r.input("p1", p1_);
    r.input("n1", n1_);
    r.input("p2", p2_);
    r.input("n2", n2_);
    g::Plane a = plane(p1_, n1_), b = plane(p2_, n2_);
    auto robust = g::plane_plane(a, b);
    auto naive = g::plane_plane(a, b, 0.0);
    r.answer("line", robust.has_value(), "the planes meet in a line", "parallel (below the threshold)");
    r.number("d1 = n1.p1", a.d);
    r.number("d2 = n2.p2", b.d);
    glm::dvec3 v = glm::cross(n1_, n2_);
    r.vec("v = n1 x n2", v);
    r.number("|sin(n1, n2)|", glm::length(v) / (glm::length(n1_) * glm::length(n2_)));
    r.heading("no threshold: o = ((d1 n2 - d2 n1) x v) / |v|^2");
    if (naive) {
      r.vec("o (naive)", naive->point);
      r.number("|o| (naive)", glm::length(naive->point));
      r.number("n1.o - d1 (naive)", glm::dot(n1_, naive->point) - a.d);
      r.number("n2.o - d2 (naive)", glm::dot(n2_, naive->point) - b.d);
      g::Plane nudged = b;  // n2.x one ulp up: the line's point moves ~ |o| eps / sin
      nudged.n.x = std::nextafter(nudged.n.x, 1e300);
      if (auto moved = g::plane_plane(a, nudged, 0.0))
        r.number("o moves (n2.x + 1 ulp)", glm::length(moved->point - naive->point));
    } else {
      r.missing("o (naive)", "exactly parallel");
    }
    r.heading("the robust solve: parallel below |sin| = 1e-6");
    if (robust) {
      r.vec("o", robust->point);
      r.vec("v", robust->dir);
    } else {
      r.missing("o", "parallel");
    }
  }

 private:
  static g::Plane plane(const glm::dvec3& p, const glm::dvec3& n) { return {n, glm::dot(n, p)}; }
  static void draw_plane(View3d& v, const glm::dvec3& p, const glm::dvec3& n, ImU32 colour) {
    glm::dvec3 nu = glm::normalize(n);
    const auto [u, w] = geometry::axis_frame(nu);
    v.plane(p, u, w, 6, colour);
  }
  glm::dvec3 p1_, n1_, p2_, n2_;
};
}  // namespace

std::unique_ptr<LabPage> make_planeplane_page() { return std::make_unique<PlanePlanePage>(); }

}  // namespace rastray::viewer
