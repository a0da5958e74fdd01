// Ray-box by slabs: per axis the ray's entry and exit t between the two planes, the largest entry against
// the smallest exit; hit iff max entry <= min exit. The stiff preset runs the ray in a face's plane with a
// zero direction component: the textbook's (lo - o) / d is 0 * inf = NaN there, and the sign of zero decides.
#include <cmath>
#include <string>

#include "common/geometry/boxes.h"
#include "common/geometry/slabs.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;

class RayBoxPage final : public LabPage {
 public:
  RayBoxPage() { reset(); }
  const char* name() const override { return "raybox"; }
  const char* title() const override { return "Ray-box by slabs"; }
  const char* function() const override { return "ray_slabs, ray_box, ray_box_naive"; }
  const char* stiff_text() const override { return "the ray in the face x = lo with d.x = -0: 0 * -inf = NaN"; }
  void reset() override {
    lo_ = {-2, -1.5, -1};
    hi_ = {3, 2, 2};
    o_ = {-8, -5, 4};
    d_ = {4, 2.5, -1.5};
  }
  void stiff() override {
    lo_ = {-2, -1.5, -1};
    hi_ = {3, 2, 2};
    o_ = {-2, 0.5, 7};
    d_ = {-0.0, 0, -3};  // a negative zero: 1 / d.x = -inf
  }

  void draw_3d(View3d& v) override {
    g::Box3 b = box();
    v.box(b.lo, b.hi, kShapeB);
    g::Slabs s = g::ray_slabs(g::Ray{o_, d_}, b);
    v.line(o_, o_ + 4.0 * d_, kRay, 1.5f);
    if (s.entry <= s.exit && std::isfinite(s.entry)) {
      v.line(o_ + s.entry * d_, o_ + s.exit * d_, kHit, 4);
      v.marker(o_ + s.entry * d_, kHit);
    }
    v.handle("lo", lo_, kShapeB);
    v.handle("hi", hi_, kShapeB);
    v.handle("o", o_, kRay);
    v.direction_handle("d", o_, d_, kRay);
  }

  void draw_numbers(Readout& r) override {
    r.input("lo", lo_);
    r.input("hi", hi_);
    r.input("o", o_);
    r.input("d", d_);
    g::Ray ray{o_, d_};
    g::Box3 b = box();
    g::Slabs s = g::ray_slabs(ray, b);
    r.answer("hit", s.entry <= s.exit, "the line crosses the box", "the line misses the box");
    r.heading("per axis: t = (lo - o) / d and (hi - o) / d, ordered");
    const char* axis[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      r.number((std::string(axis[i]) + " entry").c_str(), s.axis[size_t(i)].lo);
      r.number((std::string(axis[i]) + " exit").c_str(), s.axis[size_t(i)].hi);
    }
    r.number("max of entries", s.entry);
    r.number("min of exits", s.exit);
    r.heading("the ray (t in [0, inf)): robust vs textbook");
    show(r, "robust", g::ray_box(ray, b, 0, 1e30));
    show(r, "textbook", g::ray_box_naive(ray, b, 0, 1e30));
  }

 private:
  g::Box3 box() const { return {glm::min(lo_, hi_), glm::max(lo_, hi_)}; }
  static void show(Readout& r, const std::string& key, const std::optional<g::SlabHit>& h) {
    if (!h) {
      r.missing((key + " t near").c_str(), "miss");
      return;
    }
    r.number((key + " t near").c_str(), h->t_near);
    r.number((key + " t far").c_str(), h->t_far);
  }
  glm::dvec3 lo_, hi_, o_, d_;
};
}  // namespace

std::unique_ptr<LabPage> make_raybox_page() { return std::make_unique<RayBoxPage>(); }

}  // namespace rastray::viewer
