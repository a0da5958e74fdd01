// 1D: a point in an interval and two intervals, in endpoint (lo/hi) form and midpoint/radius form. The
// stiff preset is a touching pair of float intervals whose textbook midpoint/radius (rounded in float)
// turns disjoint; the library's derived radius (rounded up) and exact test keep them touching.
#include <algorithm>

#include "common/geometry/interval.h"
#include "common/geometry/textbook.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;

class IntervalPage final : public LabPage {
 public:
  IntervalPage() { reset(); }
  const char* name() const override { return "interval"; }
  const char* title() const override { return "Point in interval, interval-interval (1D)"; }
  const char* function() const override {
    return "point_in_interval, intervals_overlap, to_mid_radius(_textbook), intervals_overlap_mid_radius(_naive)";
  }
  const char* stiff_text() const override {
    return "touching float intervals: the float midpoint/radius rounds them apart";
  }
  bool three_d() const override { return false; }
  double extent() const override { return stiff_on ? 1.2 : 7.5; }
  void reset() override { set(-5, 1, -1, 4.5, 2); }
  void stiff() override { set(-0.999000013f, -0.888000011f, -0.888000011f, 0.0419999957f, -0.5); }

  void draw_2d(Canvas& c) override {
    g::Interval<double> a = interval(a_lo_, a_hi_), b = interval(b_lo_, b_hi_);
    const double y = row();
    c.line({a.lo, y}, {a.hi, y}, kShapeA, 6);
    c.line({b.lo, -y}, {b.hi, -y}, kShapeB, 6);
    g::MidRadius<double> ma = g::to_mid_radius(a), mb = g::to_mid_radius(b);
    c.marker({ma.mid, y}, kShapeA);  // the midpoints
    c.marker({mb.mid, -y}, kShapeB);
    c.handle("A lo", a_lo_, kShapeA);
    c.handle("A hi", a_hi_, kShapeA);
    c.handle("B lo", b_lo_, kShapeB);
    c.handle("B hi", b_hi_, kShapeB);
    c.handle("x", x_, kPoint);
    a_lo_.y = a_hi_.y = y;  // handles slide along their line only
    b_lo_.y = b_hi_.y = -y;
    x_.y = 0;
  }

  void draw_numbers(Readout& r) override {
    g::Interval<double> a = interval(a_lo_, a_hi_), b = interval(b_lo_, b_hi_);
    r.input("A", glm::dvec2(a.lo, a.hi));
    r.input("B", glm::dvec2(b.lo, b.hi));
    r.input("x", x_.x);
    r.answer("overlap", g::intervals_overlap(a, b), "A and B overlap", "A and B are apart");
    r.heading("endpoint form: lo <= x <= hi; A.lo <= B.hi and B.lo <= A.hi");
    r.flag("x in A", g::point_in_interval(x_.x, a));
    r.flag("x in B", g::point_in_interval(x_.x, b));
    r.flag("A.lo <= B.hi", a.lo <= b.hi);
    r.flag("B.lo <= A.hi", b.lo <= a.hi);
    r.heading("midpoint/radius form: |mA - mB| <= rA + rB");
    g::MidRadius<double> ma = g::to_mid_radius(a), mb = g::to_mid_radius(b);
    r.number("mA", ma.mid);
    r.number("rA", ma.rad);
    r.number("mB", mb.mid);
    r.number("rB", mb.rad);
    r.number("|mA - mB|", std::abs(ma.mid - mb.mid));
    r.number("rA + rB", ma.rad + mb.rad);
    r.flag("mid/radius exact", g::intervals_overlap_mid_radius(ma, mb), "overlap", "apart");
    r.heading("the same in float: textbook (lo+hi)/2, (hi-lo)/2 vs derived + exact");
    g::Interval<float> af{float(a.lo), float(a.hi)}, bf{float(b.lo), float(b.hi)};
    g::MidRadius<float> na = g::to_mid_radius_textbook(af), nb = g::to_mid_radius_textbook(bf);
    r.flag("float endpoint", g::intervals_overlap(af, bf), "overlap", "apart");
    r.flag("float naive mid/rad", g::intervals_overlap_mid_radius_naive(na, nb), "overlap", "apart");
    r.flag("float robust mid/rad", g::intervals_overlap_mid_radius(g::to_mid_radius(af), g::to_mid_radius(bf)),
           "overlap", "apart");
    r.number("float |mA-mB|-(rA+rB)", double(std::abs(na.mid - nb.mid) - (na.rad + nb.rad)));
  }

 private:
  void set(double alo, double ahi, double blo, double bhi, double x) {
    a_lo_ = {alo, row()};
    a_hi_ = {ahi, row()};
    b_lo_ = {blo, -row()};
    b_hi_ = {bhi, -row()};
    x_ = {x, 0};
  }
  double row() const { return 0.25 * extent(); }  // A's line at +row, B's at -row
  static g::Interval<double> interval(const glm::dvec2& p, const glm::dvec2& q) {
    return {std::min(p.x, q.x), std::max(p.x, q.x)};
  }
  glm::dvec2 a_lo_, a_hi_, b_lo_, b_hi_, x_;
};
}  // namespace

std::unique_ptr<LabPage> make_interval_page() { return std::make_unique<IntervalPage>(); }

}  // namespace rastray::viewer
