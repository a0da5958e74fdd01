// Sphere-sphere: the balls meet iff |c1 - c2| <= r1 + r2, decided exactly by the library (scaling by a
// power of two, a filter, then expansions). The textbook |c1 - c2|^2 <= (r1 + r2)^2 in float overflows
// near 1.8e19: the stiff preset is two spheres 5e20 apart with radii summing to 4.9e20, apart, which the
// float test (inf <= inf) calls overlapping.
#include <cmath>

#include "common/geometry/circles.h"
#include "common/geometry/textbook.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;
constexpr double kHuge = 1e20;

class SphereSpherePage final : public LabPage {
 public:
  SphereSpherePage() { reset(); }
  const char* name() const override { return "spheresphere"; }
  const char* title() const override { return "Sphere-sphere: |c1 - c2| <= r1 + r2"; }
  const char* function() const override { return "spheres_overlap (exact), spheres_overlap_textbook (float squares)"; }
  const char* stiff_text() const override { return "spheres 5e20 apart: the float squares overflow to inf"; }
  void look(View3d& v) const override {
    v.look(stiff_on ? glm::dvec3(1.5, 2, 0) * kHuge : glm::dvec3(0), stiff_on ? 18 * kHuge : 22);
  }
  void reset() override {
    c1_ = {-3, -1, 0};
    r1_ = 2.5;
    c2_ = {2, 1.5, 0.5};
    r2_ = 3;
  }
  void stiff() override {
    c1_ = {0, 0, 0};
    r1_ = 2.4 * kHuge;
    c2_ = {3 * kHuge, 4 * kHuge, 0};  // 5e20 apart
    r2_ = 2.5 * kHuge;
  }

  void draw_3d(View3d& v) override {
    v.sphere(c1_, r1_, kShapeA);
    v.sphere(c2_, r2_, kShapeB);
    v.dashed(c1_, c2_, kGuide);
    v.handle("c1", c1_, kShapeA);
    v.radius_handle("r1", c1_, r1_, {0, 0, 1}, kShapeA);
    v.handle("c2", c2_, kShapeB);
    v.radius_handle("r2", c2_, r2_, {0, 0, 1}, kShapeB);
  }

  void draw_numbers(Readout& r) override {
    r.input("c1", c1_);
    r.input("r1", r1_);
    r.input("c2", c2_);
    r.input("r2", r2_);
    bool exact = g::spheres_overlap(c1_, r1_, c2_, r2_);
    r.answer("overlap", exact, "the balls meet", "the balls are apart");
    r.number("|c1 - c2|", glm::length(c1_ - c2_));
    r.number("r1 + r2", r1_ + r2_);
    r.heading("textbook in float: |c1 - c2|^2 <= (r1 + r2)^2");
    glm::vec3 d = glm::vec3(c1_) - glm::vec3(c2_);
    float lhs = glm::dot(d, d), rhs = (float(r1_) + float(r2_)) * (float(r1_) + float(r2_));
    r.number("|c1 - c2|^2 (float)", lhs);
    r.number("(r1 + r2)^2 (float)", rhs);
    r.flag("float squared test", g::spheres_overlap_textbook(glm::vec3(c1_), float(r1_), glm::vec3(c2_), float(r2_)),
           "overlap", "apart");
    r.flag("exact test", exact, "overlap", "apart");
  }

 private:
  glm::dvec3 c1_, c2_;
  double r1_ = 1, r2_ = 1;
};
}  // namespace

std::unique_ptr<LabPage> make_spheresphere_page() { return std::make_unique<SphereSpherePage>(); }

}  // namespace rastray::viewer
