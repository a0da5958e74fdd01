// Capsules (all points within r of a segment) meet iff their segments come within r1 + r2: the closest
// points of two segments (Ericson 5.1.9, with its parallel branch), and a ray against a capped cylinder.
// The stiff preset makes the segments parallel: the textbook line-line solve divides by a e - b^2 = 0 and
// its distance is NaN, so the capsules "never meet"; the library's parallel branch handles it.
#include <cmath>

#include "common/geometry/cylinder_capsule.h"
#include "common/geometry/textbook.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;

class CapsulePage final : public LabPage {
 public:
  CapsulePage() { reset(); }
  const char* name() const override { return "capsule"; }
  const char* title() const override { return "Cylinders and capsules: closest segment-segment distance"; }
  const char* function() const override {
    return "closest_points_segments, capsules_intersect, segment_distance_textbook, ray_cylinder";
  }
  const char* stiff_text() const override { return "parallel segments: the textbook solve is 0 / 0"; }
  void reset() override {
    a0_ = {-1, -4, 0};
    a1_ = {1, 4, 1};
    ra_ = 1;
    b0_ = {-4, 1, -1};
    b1_ = {4, -1, 4};
    rb_ = 0.8;
    o_ = {-6, 5, 4};
    d_ = {3, -2.5, -1.75};  // at the middle of A's axis
  }
  void stiff() override {
    reset();
    a0_ = {-4, 0, 0};
    a1_ = {2, 0, 0};
    b0_ = {-1, 1.5, 0};
    b1_ = {4, 1.5, 0};
  }

  void draw_3d(View3d& v) override {
    draw_capsule(v, a0_, a1_, ra_, kShapeA);
    draw_capsule(v, b0_, b1_, rb_, kShapeB);
    g::SegmentClosest c = g::closest_points_segments(a0_, a1_, b0_, b1_);
    v.line(c.c0, c.c1, kHit, 3);
    auto hit = g::ray_cylinder(g::Ray{o_, d_}, g::Cylinder{a0_, a1_, ra_}, 0, 1e30);
    v.line(o_, hit ? o_ + hit->t * d_ : o_ + 3.0 * d_, kRay, 1.5f);
    if (hit) v.marker(o_ + hit->t * d_, kHit);
    v.handle("a0", a0_, kShapeA);
    v.handle("a1", a1_, kShapeA);
    v.radius_handle("ra", a0_, ra_, {0, 0, 1}, kShapeA);
    v.handle("b0", b0_, kShapeB);
    v.handle("b1", b1_, kShapeB);
    v.radius_handle("rb", b0_, rb_, {0, 0, 1}, kShapeB);
    v.handle("o", o_, kRay);
    v.direction_handle("d", o_, d_, kRay);
  }

  void draw_numbers(Readout& r) override {
    r.input("a0", a0_);
    r.input("a1", a1_);
    r.input("ra", ra_);
    r.input("b0", b0_);
    r.input("b1", b1_);
    r.input("rb", rb_);
    r.input("o", o_);
    r.input("d", d_);
    g::Capsule a{a0_, a1_, ra_}, b{b0_, b1_, rb_};
    bool meet = g::capsules_intersect(a, b);
    r.answer("capsules meet", meet, "the capsules meet", "the capsules are apart");
    g::SegmentClosest c = g::closest_points_segments(a0_, a1_, b0_, b1_);
    r.heading("closest points a0 + s (a1 - a0), b0 + t (b1 - b0)");
    r.number("s", c.s);
    r.number("t", c.t);
    r.number("distance", std::sqrt(c.dist2));
    r.number("ra + rb", ra_ + rb_);
    r.heading("naive vs robust");
    double naive = g::segment_distance_textbook(a0_, a1_, b0_, b1_);
    r.number("textbook distance", naive);
    r.flag("textbook: meet", naive <= ra_ + rb_);
    r.flag("capsules meet", meet);
    r.heading("the ray against A's capped cylinder");
    auto hit = g::ray_cylinder(g::Ray{o_, d_}, g::Cylinder{a0_, a1_, ra_}, 0, 1e30);
    if (hit) {
      r.number("cylinder t", hit->t);
      r.integer("part (0 side, 1-2 caps)", int(hit->part));
    } else {
      r.missing("cylinder t", "miss");
    }
  }

 private:
  static void draw_capsule(View3d& v, const glm::dvec3& p, const glm::dvec3& q, double radius, ImU32 colour) {
    v.line(p, q, colour, 3);
    glm::dvec3 axis = q - p;
    if (glm::length(axis) == 0) axis = {0, 0, 1};
    for (int k = 0; k <= 4; ++k) v.circle(p + axis * (k / 4.0), axis, radius, colour);
    v.sphere(p, radius, (colour & 0x00FFFFFF) | (90u << 24));
    v.sphere(q, radius, (colour & 0x00FFFFFF) | (90u << 24));
  }
  glm::dvec3 a0_, a1_, b0_, b1_, o_, d_;
  double ra_ = 1, rb_ = 1;
};
}  // namespace

std::unique_ptr<LabPage> make_capsule_page() { return std::make_unique<CapsulePage>(); }

}  // namespace rastray::viewer
