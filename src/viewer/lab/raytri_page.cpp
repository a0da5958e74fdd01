// Ray-triangle three ways, side by side, in double and float: the lecture's planar method (hit the plane,
// then barycentrics in it), Möller-Trumbore (Cramer's rule on [-d, e1, e2]) and watertight (Woop et al.:
// shear to ray space, exact edge signs on ties). The stiff preset aims the ray at a point of the long
// edge of a sliver triangle: the exact answer is "on the edge"; the methods round it in or out.
#include <string>

#include "common/geometry/ray_exact.h"
#include "common/geometry/ray_triangle.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;

class RayTriPage final : public LabPage {
 public:
  RayTriPage() { reset(); }
  const char* name() const override { return "raytri"; }
  const char* title() const override { return "Ray-triangle: planar, Moller-Trumbore, watertight"; }
  const char* function() const override {
    return "ray_triangle_planar / _moller / _watertight <float, double>, ray_crosses_triangle";
  }
  const char* stiff_text() const override { return "a sliver triangle, the ray aimed at its long edge"; }
  void reset() override {
    p_ = {glm::dvec3{-4, -3, 0}, {4, -2, 0.5}, {0, 4, -0.5}};
    o_ = {1, -1, 6};
    d_ = {-0.9, 1.5, -6};  // through (0.1, 0.5, 0), inside
  }
  void stiff() override {
    p_ = {glm::dvec3{-4.1, -0.7, 0.3}, {4.3, 0.9, -0.1}, {0.1, 0.1 + 1e-6, 0.1 + 3e-7}};
    o_ = {0.3, 0.7, 7.1};
    glm::dvec3 target = p_[0] + (p_[1] - p_[0]) * 0.3;  // on the long edge (rounded: a hair off it)
    d_ = target - o_;
  }

  void draw_3d(View3d& v) override {
    v.triangle(p_[0], p_[1], p_[2], kShapeA, kFillA);
    auto hit = g::ray_triangle_watertight<double>(ray(), p_[0], p_[1], p_[2], 0, 1e30);
    glm::dvec3 end = hit ? o_ + hit->t * d_ : o_ + 1.5 * d_;
    v.line(o_, end, kRay, 1.5f);
    if (hit) v.marker(end, kHit);
    for (int i = 0; i < 3; ++i) v.handle(indexed("p", i).c_str(), p_[size_t(i)], kShapeA);
    v.handle("o", o_, kRay);
    v.direction_handle("d", o_, d_, kRay);
  }

  void draw_numbers(Readout& r) override {
    for (int i = 0; i < 3; ++i) r.input(indexed("p", i).c_str(), p_[size_t(i)]);
    r.input("o", o_);
    r.input("d", d_);
    bool exact = g::ray_crosses_triangle(ray(), {p_[0], p_[1], p_[2]});
    r.answer("exact", exact, "exact: the line crosses it", "exact: the line misses it");
    ImGui::TextDisabled("%-18s %-4s %-11s %-9s %-9s", "method", "hit", "t", "b1", "b2");
    show(r, "planar double", g::ray_triangle_planar<double>(ray(), p_[0], p_[1], p_[2], 0, 1e30));
    show(r, "planar float", g::ray_triangle_planar<float>(ray(), p_[0], p_[1], p_[2], 0, 1e30));
    show(r, "moller double", g::ray_triangle_moller<double>(ray(), p_[0], p_[1], p_[2], 0, 1e30));
    show(r, "moller float", g::ray_triangle_moller<float>(ray(), p_[0], p_[1], p_[2], 0, 1e30));
    show(r, "watertight double", g::ray_triangle_watertight<double>(ray(), p_[0], p_[1], p_[2], 0, 1e30));
    show(r, "watertight float", g::ray_triangle_watertight<float>(ray(), p_[0], p_[1], p_[2], 0, 1e30));
    r.heading("the exact side of each edge the ray passes (0: the ray meets the edge's line)");
    for (int i = 0; i < 3; ++i) {
      std::string key = indexed("edge p", i) + "p" + std::to_string((i + 1) % 3);
      r.integer(key.c_str(), g::ray_edge_orientation(o_, d_, p_[size_t(i)], p_[size_t(i + 1) % 3]));
    }
    r.note(
        "b1, b2: the barycentrics of p1 and p2 (p0's is 1 - b1 - b2); a method hits when all three are >= 0. "
        "Near an edge the rounding of b decides: the methods disagree there, the watertight one takes the "
        "exact sign of the edge instead.");
  }

 private:
  g::Ray ray() const { return g::Ray{o_, d_}; }
  static void show(Readout& r, const std::string& key, const std::optional<g::TriangleHit>& h) {
    ImGui::Text("%-18s %-4s %-11.8g %-9.3g %-9.3g", key.c_str(), h ? "yes" : "no", h ? h->t : 0.0, h ? h->b1 : 0.0,
                h ? h->b2 : 0.0);
    r.raw((key + " hit").c_str(), h.has_value());
    if (h) r.raw((key + " t/b1/b2").c_str(), {h->t, h->b1, h->b2});
  }
  std::array<glm::dvec3, 3> p_;
  glm::dvec3 o_, d_;
};
}  // namespace

std::unique_ptr<LabPage> make_raytri_page() { return std::make_unique<RayTriPage>(); }

}  // namespace rastray::viewer
