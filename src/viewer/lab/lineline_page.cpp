// Line against line in 2D, the slide's construction: drop perpendiculars from the ends of p0p1 onto the
// line q0q1; their lengths d and D (signed: which side) and the crossing x make two similar right triangles,
// so x divides p0p1 in the ratio d : D, and t = d / (d - D) -- the lecture's t = n.(q - p) / n.u with n
// perpendicular to the second line. The library's line_line_2d computes the same t. The stiff preset tilts
// the lines 7·10^-14 rad apart: d - D cancels, and the double t keeps only a few digits of the exact one
// (numerator and denominator as exact expansions, divided once); line_line_2d calls the lines parallel.
#include <cmath>

#include "common/geometry/expansion.h"
#include "common/geometry/lines2d.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;
namespace x = geometry::exact;

// The exact (a - c) x (b - c) as an expansion (Shewchuk's orient2d, unfiltered); returns its length.
int orient2d_expansion(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, double* out) {
  double acx[2], acy[2], bcx[2], bcy[2];  // each difference exactly, as [tail, head]
  x::two_diff(a.x, c.x, acx[1], acx[0]);
  x::two_diff(a.y, c.y, acy[1], acy[0]);
  x::two_diff(b.x, c.x, bcx[1], bcx[0]);
  x::two_diff(b.y, c.y, bcy[1], bcy[0]);
  // (acx)(bcy) - (acy)(bcx), each product of two-term expansions as two scalings.
  double t1[4], t2[4], p[8], q[8], nq[8];
  int n1 = x::scale_expansion(2, acx, bcy[0], t1), n2 = x::scale_expansion(2, acx, bcy[1], t2);
  int np = x::expansion_sum(n1, t1, n2, t2, p);
  n1 = x::scale_expansion(2, acy, bcx[0], t1);
  n2 = x::scale_expansion(2, acy, bcx[1], t2);
  int nqn = x::expansion_sum(n1, t1, n2, t2, q);
  for (int i = 0; i < nqn; ++i) nq[i] = -q[i];
  return x::expansion_sum(np, p, nqn, nq, out);
}

// t = o(p0) / (o(p0) - o(p1)), o(v) = (q0 - v) x (q1 - v): numerator and denominator exact, one division.
double exact_t(const glm::dvec2& p0, const glm::dvec2& p1, const glm::dvec2& q0, const glm::dvec2& q1) {
  double o0[16], o1[16], diff[32];
  int n0 = orient2d_expansion(q0, q1, p0, o0), n1 = orient2d_expansion(q0, q1, p1, o1);
  for (int i = 0; i < n1; ++i) o1[i] = -o1[i];
  int nd = x::expansion_sum(n0, o0, n1, o1, diff);
  return x::expansion_estimate(n0, o0) / x::expansion_estimate(nd, diff);
}

class LineLinePage final : public LabPage {
 public:
  LineLinePage() { reset(); }
  const char* name() const override { return "lineline"; }
  const char* title() const override { return "Line against line: similar triangles, t = d / (d - D)"; }
  const char* function() const override { return "line_line_2d, segment_segment_2d, orient2d"; }
  const char* stiff_text() const override { return "lines 7e-14 rad apart: d - D cancels, t keeps a few digits"; }
  bool three_d() const override { return false; }
  void reset() override {
    p0_ = {-5, -3};
    p1_ = {4, 3.5};
    q0_ = {-6, 2.5};
    q1_ = {6, -2};
  }
  void stiff() override {
    q0_ = {-6, -2};
    q1_ = {6, 3};  // w = (12, 5), |w| = 13
    p0_ = {-6, -0.7};
    p1_ = {6, 4.3 + 1e-12};  // 1.3 above the line, tilted 7e-14 rad towards it: they meet 10^13 away
  }

  void draw_2d(Canvas& c) override {
    const Triangles t = triangles();
    c.infinite_line(q0_, q1_, kGuide);
    c.infinite_line(p0_, p1_, kGuide);
    if (std::isfinite(t.t) && std::abs(t.t) < 1e6) {
      c.fill_convex({p0_, t.f0, t.x}, kFillA);
      c.fill_convex({p1_, t.f1, t.x}, kFillB);
      c.polygon({p0_, t.f0, t.x}, kShapeA, 1.5f);
      c.polygon({p1_, t.f1, t.x}, kShapeB, 1.5f);
      c.marker(t.x, kHit);
      c.text(t.x, "x", kHit);
    }
    c.line(p0_, t.f0, kShapeA, 3);
    c.line(p1_, t.f1, kShapeB, 3);
    c.text((p0_ + t.f0) * 0.5, "d", kShapeA);
    c.text((p1_ + t.f1) * 0.5, "D", kShapeB);
    c.line(p0_, p1_, kRay, 3);
    c.line(q0_, q1_, kPoint, 3);
    c.handle("p0", p0_, kRay);
    c.handle("p1", p1_, kRay);
    c.handle("q0", q0_, kPoint);
    c.handle("q1", q1_, kPoint);
  }

  void draw_numbers(Readout& r) override {
    r.input("p0", p0_);
    r.input("p1", p1_);
    r.input("q0", q0_);
    r.input("q1", q1_);
    const Triangles t = triangles();
    g::SegmentHit2 seg = g::segment_segment_2d(p0_, p1_, q0_, q1_);
    r.answer("segments meet", seg.relation != g::SegmentRelation::Disjoint, "the segments meet",
             "the segments are apart");
    r.heading("the similar triangles: distances of p0 and p1 to the line q0q1 (signed)");
    r.number("d", t.d);
    r.number("D", t.D);
    r.number("d - D", t.d - t.D);
    r.number("t = d / (d - D)", t.t);
    r.vec("x = p0 + t (p1 - p0)", t.x);
    r.heading("exact and the library");
    const double exact = exact_t(p0_, p1_, q0_, q1_);
    r.number("t exact", exact);
    r.number("relative error of t", std::abs(t.t - exact) / std::abs(exact));
    auto hit = g::line_line_2d(p0_, p1_ - p0_, q0_, q1_ - q0_);
    if (hit)
      r.number("line_line_2d t", hit->t);
    else
      r.missing("line_line_2d t", "parallel (below its threshold)");
    r.note("d : D is the ratio in which x divides p0p1; t = n.(q - p) / n.u says the same with n perpendicular to "
           "q1 - q0 (its length cancels).");
  }

 private:
  struct Triangles {
    double d = 0, D = 0, t = 0;
    glm::dvec2 f0{0}, f1{0}, x{0};  // the feet of the perpendiculars, the crossing
  };
  // The construction in plain double, as on the slide.
  Triangles triangles() const {
    Triangles t;
    const glm::dvec2 w = q1_ - q0_;
    const double len = glm::length(w);
    const glm::dvec2 n = len > 0 ? glm::dvec2(-w.y, w.x) / len : glm::dvec2(0, 1);  // unit, left of q0 -> q1
    t.d = glm::dot(n, p0_ - q0_);
    t.D = glm::dot(n, p1_ - q0_);
    t.f0 = p0_ - t.d * n;
    t.f1 = p1_ - t.D * n;
    t.t = t.d / (t.d - t.D);
    t.x = p0_ + t.t * (p1_ - p0_);
    return t;
  }
  glm::dvec2 p0_, p1_, q0_, q1_;
};
}  // namespace

std::unique_ptr<LabPage> make_lineline_page() { return std::make_unique<LineLinePage>(); }

}  // namespace rastray::viewer
