// Ray-sphere: the quadratic A t^2 + B t + C = 0 (A = d.d, B = 2 f.d, C = f.f - r^2, f = o - c), its
// discriminant and both roots by the textbook formula, next to the library's stable roots, with the error
// in ulps. The stiff preset is a far-off sphere (1e4 away) hit near its silhouette: the textbook's near
// root is thousands of ulps off (B^2 and 4AC cancel, then -B + sqrt cancels).
#include <cmath>

#include "common/geometry/ray_sphere.h"
#include "common/geometry/ray_sphere_textbook.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;

class RaySpherePage final : public LabPage {
 public:
  RaySpherePage() { reset(); }
  const char* name() const override { return "raysphere"; }
  const char* title() const override { return "Ray-sphere: the quadratic, textbook and stable"; }
  const char* function() const override { return "ray_sphere_textbook, ray_sphere_roots, ulps_apart"; }
  const char* stiff_text() const override { return "a far-off sphere (1e4) near its silhouette"; }
  void look(View3d& v) const override { v.look(stiff_on ? glm::dvec3(0, 0.999, 0) : glm::dvec3(0), stiff_on ? 8 : 22); }
  void reset() override {
    c_ = {0.5, 1, 0};
    radius_ = 3;
    o_ = {-8, -4, 3};
    d_ = {5, 2.5, -1.2};
  }
  void stiff() override {
    c_ = {0, 0, 0};
    radius_ = 1;
    o_ = {0, 0.999, 1e4};
    d_ = {0, 0, -1};
  }

  void draw_3d(View3d& v) override {
    v.sphere(c_, radius_, kShapeB);
    auto roots = g::ray_sphere_roots(g::Ray{o_, d_}, c_, radius_);
    glm::dvec3 far = roots ? o_ + roots->y * d_ + 2.0 * d_ / glm::length(d_) : o_ + 3.0 * d_;
    v.line(o_, far, kRay, 1.5f);
    if (roots) {
      v.marker(o_ + roots->x * d_, kHit);
      v.marker(o_ + roots->y * d_, kHit);
    }
    v.handle("c", c_, kShapeB);
    v.radius_handle("r", c_, radius_, glm::dvec3(0, 0, 1), kShapeB);
    v.handle("o", o_, kRay);
    if (!stiff_on) v.direction_handle("d", o_, d_, kRay);
  }

  void draw_numbers(Readout& r) override {
    r.input("c", c_);
    r.input("r", radius_);
    r.input("o", o_);
    r.input("d", d_);
    g::SphereQuadratic q = g::ray_sphere_textbook(g::Ray{o_, d_}, c_, radius_);
    auto stable = g::ray_sphere_roots(g::Ray{o_, d_}, c_, radius_);
    r.answer("hit", stable.has_value(), "the line meets the sphere", "the line misses the sphere");
    r.heading("A t^2 + B t + C = 0, f = o - c");
    r.number("A = d.d", q.a);
    r.number("B = 2 f.d", q.b);
    r.number("C = f.f - r^2", q.c);
    r.number("disc = B^2 - 4AC", q.disc);
    r.heading("textbook: (-B -+ sqrt(disc)) / 2A");
    r.number("t0 textbook", q.t0);
    r.number("t1 textbook", q.t1);
    r.heading("stable: Hearn-Baker discriminant, q = -(b + sign(b) sqrt), compensated");
    if (stable) {
      r.number("t0 stable", stable->x);
      r.number("t1 stable", stable->y);
      if (std::isfinite(q.t0)) {
        r.integer("t0 error (ulps)", (long long)g::ulps_apart(q.t0, stable->x));
        r.integer("t1 error (ulps)", (long long)g::ulps_apart(q.t1, stable->y));
      }
    } else {
      r.missing("t0 stable", "no real root");
    }
    r.note(
        "The stable roots are within 1.6 ulps of the true ones (proved for the library), so their distance from the "
        "textbook's is the textbook's error to about 2 ulps.");
  }

 private:
  glm::dvec3 c_, o_, d_;
  double radius_ = 1;
};
}  // namespace

std::unique_ptr<LabPage> make_raysphere_page() { return std::make_unique<RaySpherePage>(); }

}  // namespace rastray::viewer
