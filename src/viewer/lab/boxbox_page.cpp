// Box-box: two axis-aligned boxes overlap iff their intervals overlap on every axis (interval.h, two exact
// comparisons an axis). The stiff preset puts touching boxes at float coordinates where the float
// midpoint/radius form (|m1 - m2| <= r1 + r2 per axis) rounds the touching axis apart.
#include <string>

#include "common/geometry/boxes.h"
#include "common/geometry/interval.h"
#include "common/geometry/textbook.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;

class BoxBoxPage final : public LabPage {
 public:
  BoxBoxPage() { reset(); }
  const char* name() const override { return "boxbox"; }
  const char* title() const override { return "Box-box: intervals on every axis"; }
  const char* function() const override {
    return "boxes_overlap, intervals_overlap, intervals_overlap_mid_radius(_naive)";
  }
  const char* stiff_text() const override {
    return "boxes touching on x at float coordinates: float mid/radius says apart";
  }
  void look(View3d& v) const override { v.look(glm::dvec3(stiff_on ? -0.5 : 0, 0, 0), stiff_on ? 6 : 22); }
  void reset() override {
    a_lo_ = {-4, -3, -1};
    a_hi_ = {1, 2, 2};
    b_lo_ = {-1, -1, 0};
    b_hi_ = {4, 4, 3};
  }
  void stiff() override {  // x: [-0.999000013, -0.888000011] and [-0.888000011, 0.0419999957] (floats)
    a_lo_ = {-0.999000013f, -1, -1};
    a_hi_ = {-0.888000011f, 1, 1};
    b_lo_ = {-0.888000011f, -0.5, -0.5};
    b_hi_ = {0.0419999957f, 0.5, 0.5};
  }

  void draw_3d(View3d& v) override {
    g::Box3 a = box(a_lo_, a_hi_), b = box(b_lo_, b_hi_);
    v.box(a.lo, a.hi, kShapeA);
    v.box(b.lo, b.hi, kShapeB);
    if (g::boxes_overlap(a, b)) v.box(glm::max(a.lo, b.lo), glm::min(a.hi, b.hi), kHit);
    v.handle("A lo", a_lo_, kShapeA);
    v.handle("A hi", a_hi_, kShapeA);
    v.handle("B lo", b_lo_, kShapeB);
    v.handle("B hi", b_hi_, kShapeB);
  }

  void draw_numbers(Readout& r) override {
    r.input("A lo", a_lo_);
    r.input("A hi", a_hi_);
    r.input("B lo", b_lo_);
    r.input("B hi", b_hi_);
    g::Box3 a = box(a_lo_, a_hi_), b = box(b_lo_, b_hi_);
    r.answer("overlap", g::boxes_overlap(a, b), "A and B overlap", "A and B are apart");
    const char* axis[] = {"x", "y", "z"};
    bool naive_all = true;
    for (int i = 0; i < 3; ++i) {
      std::string k = axis[i];
      g::Interval<double> ia{a.lo[i], a.hi[i]}, ib{b.lo[i], b.hi[i]};
      r.heading((k + ": A [" + format_number(ia.lo) + ", " + format_number(ia.hi) + "]  B [" + format_number(ib.lo) +
                 ", " + format_number(ib.hi) + "]")
                    .c_str());
      r.flag((k + " endpoint form").c_str(), g::intervals_overlap(ia, ib), "overlap", "apart: separating axis");
      g::Interval<float> fa{float(ia.lo), float(ia.hi)}, fb{float(ib.lo), float(ib.hi)};
      bool naive = g::intervals_overlap_mid_radius_naive(g::to_mid_radius_textbook(fa), g::to_mid_radius_textbook(fb));
      naive_all = naive_all && naive;
      r.flag((k + " float mid/radius").c_str(), naive, "overlap", "apart");
    }
    r.heading("naive vs robust");
    r.flag("float mid/radius, all axes", naive_all, "overlap", "apart");
    r.flag("exact, all axes", g::boxes_overlap(a, b), "overlap", "apart");
  }

 private:
  static g::Box3 box(const glm::dvec3& p, const glm::dvec3& q) { return {glm::min(p, q), glm::max(p, q)}; }
  glm::dvec3 a_lo_, a_hi_, b_lo_, b_hi_;
};
}  // namespace

std::unique_ptr<LabPage> make_boxbox_page() { return std::make_unique<BoxBoxPage>(); }

}  // namespace rastray::viewer
