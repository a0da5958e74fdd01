// Ray-plane in the plane's own coordinates: axes u, w in the plane and n normal to it (plane_frame), the
// ray's origin s' and direction l' in them, and t = -s'_n / l'_n where the n-coordinate reaches zero. The
// stiff preset is a grazing ray (cos 1e-13 to the plane): t's relative error ~ eps / cos, and the library's
// line_plane reports it parallel instead.
#include <cmath>

#include "common/geometry/plane.h"
#include "common/geometry/plane_frame.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;

class RayPlanePage final : public LabPage {
 public:
  RayPlanePage() { reset(); }
  const char* name() const override { return "rayplane"; }
  const char* title() const override { return "Ray-plane in the planar coordinate system"; }
  const char* function() const override { return "plane_frame, ray_in_plane_frame, line_plane"; }
  const char* stiff_text() const override { return "a grazing ray, cos 1e-13: t is ill-conditioned"; }
  void reset() override {
    origin_ = {0, 0, 0};
    normal_ = {0.5, -0.3, 3};
    s_ = {-5, 2, 6};
    l_ = {3, -1, -4};
  }
  void stiff() override {
    origin_ = {0, 0, 0};
    normal_ = {0.9, -0.6, 3};
    s_ = {-6, 1, 1};
    glm::dvec3 n = glm::normalize(normal_);
    glm::dvec3 along = glm::normalize(glm::cross(n, glm::dvec3(0.2, 1, 0)));  // in the plane
    l_ = 7.0 * along - 1e-13 * 7.0 * n;  // cos(l, n) = -1e-13
  }

  void draw_3d(View3d& v) override {
    g::PlaneFrame f = g::plane_frame(origin_, normal_);
    v.plane(origin_, f.u, f.w, 6, kShapeB);
    v.arrow(origin_, origin_ + 2.5 * f.u, kAxisU);
    v.text(origin_ + 2.5 * f.u, "u", kAxisU);
    v.arrow(origin_, origin_ + 2.5 * f.w, kAxisW);
    v.text(origin_ + 2.5 * f.w, "w", kAxisW);
    g::FrameRay fr = g::ray_in_plane_frame(f, s_, l_);
    if (std::isfinite(fr.t) && std::abs(fr.t) < 100) {
      glm::dvec3 hit = s_ + fr.t * l_;
      v.line(s_, hit, kRay, 1.5f);
      v.marker(hit, kHit);
      v.dashed(s_, origin_ + fr.s.x * f.u + fr.s.y * f.w, kGuide);  // s's foot: s'_n above the plane
    } else {
      v.line(s_, s_ + 3.0 * l_, kRay, 1.5f);
    }
    v.handle("plane origin", origin_, kShapeB);
    v.direction_handle("n", origin_, normal_, kAxisN);
    v.handle("s", s_, kRay);
    v.direction_handle("l", s_, l_, kRay);
  }

  void draw_numbers(Readout& r) override {
    r.input("origin", origin_);
    r.input("normal", normal_);
    r.input("s", s_);
    r.input("l", l_);
    g::PlaneFrame f = g::plane_frame(origin_, normal_);
    g::FrameRay fr = g::ray_in_plane_frame(f, s_, l_);
    auto robust = g::line_plane(s_, l_, g::Plane{normal_, glm::dot(normal_, origin_)});
    r.answer("hit", robust.has_value(), "the line meets the plane", "parallel (below the threshold)");
    r.heading("the plane's frame (unit vectors)");
    r.vec("u", f.u);
    r.vec("w", f.w);
    r.vec("n", f.n);
    r.heading("the ray in it: s' = ((s-o).u, (s-o).w, (s-o).n), l' likewise");
    r.vec("s'", fr.s);
    r.vec("l'", fr.l);
    r.number("s'_n", fr.s.z);
    r.number("l'_n", fr.l.z);
    r.number("t = -s'_n / l'_n", fr.t);
    r.vec("hit s + t l", s_ + fr.t * l_);
    r.heading("naive vs robust");
    r.number("cos(l, n)", glm::dot(l_, normal_) / (glm::length(l_) * glm::length(normal_)));
    auto world = g::line_plane(s_, l_, g::Plane{normal_, glm::dot(normal_, origin_)}, 0.0);
    if (world)
      r.number("t world, no threshold", world->t);
    else
      r.missing("t world, no threshold", "exactly parallel");
    if (world) r.number("relative difference", std::abs(fr.t - world->t) / std::abs(world->t));
    if (robust)
      r.number("hit t (robust)", robust->t);
    else
      r.missing("hit t (robust)", "parallel: |cos| <= 4e-12");
    r.note(
        "Two roundings of the same formula agree to eps / |cos|: near parallel t is noise, so the library "
        "calls the line parallel below |cos| = 4e-12.");
  }

 private:
  glm::dvec3 origin_, normal_, s_, l_;
};
}  // namespace

std::unique_ptr<LabPage> make_rayplane_page() { return std::make_unique<RayPlanePage>(); }

}  // namespace rastray::viewer
