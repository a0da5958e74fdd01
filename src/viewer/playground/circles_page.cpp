// Circles: two closed discs overlap when |c1 - c2| <= r1 + r2. The library decides it exactly (scaled,
// filtered, then expansion arithmetic); the textbook squared test in float is shown beside it.
#include "viewer/playground/pages.h"

#include <cmath>

#include "common/geometry/circles.h"

namespace rastray::viewer {

namespace {
using namespace playground;
namespace g = geometry;

class CirclesTest final : public PlaygroundTest {
 public:
  CirclesTest() { reset(); }
  const char* name() const override { return "Circles"; }
  const char* function() const override { return "circles_overlap (exact), circles_overlap_naive"; }
  void reset() override {
    c1_ = {-3, 0};
    rim1_ = {0, 0};
    c2_ = {3.5, 1};
    rim2_ = {3.5, 3.5};
  }

  void draw_shapes(Canvas& c) override {
    // The rim handle moves with its centre, so dragging a centre moves the whole circle.
    glm::dvec2 old1 = c1_, old2 = c2_;
    double r1 = glm::length(rim1_ - c1_), r2 = glm::length(rim2_ - c2_);
    c.fill_circle(c1_, r1, kFillA);
    c.fill_circle(c2_, r2, kFillB);
    c.circle(c1_, r1, kShapeA, 3);
    c.circle(c2_, r2, kShapeB, 3);
    c.line(c1_, c2_, kGuide, 1);
    if (c.handle("c1", c1_, kShapeA)) rim1_ += c1_ - old1;
    c.handle("r1", rim1_, kShapeA);
    if (c.handle("c2", c2_, kShapeB)) rim2_ += c2_ - old2;
    c.handle("r2", rim2_, kShapeB);
  }

  void draw_numbers() override {
    double r1 = glm::length(rim1_ - c1_), r2 = glm::length(rim2_ - c2_);
    bool overlap = g::circles_overlap(c1_, r1, c2_, r2);
    answer(overlap, "the discs overlap", "the discs are apart");
    ImGui::Separator();
    double d = glm::length(c1_ - c2_);
    number("|c1 - c2|", d);
    number("r1 + r2", r1 + r2);
    number("gap |c1-c2|-(r1+r2)", d - (r1 + r2));
    if (d - (r1 + r2) == 0) ImGui::TextUnformatted("tangent: touching counts as overlap");
    ImGui::Separator();
    ImGui::TextUnformatted("Without the square root:");
    glm::dvec2 e = c1_ - c2_;
    number("|c1 - c2|^2", glm::dot(e, e));
    number("(r1 + r2)^2", (r1 + r2) * (r1 + r2));
    bool naive = g::circles_overlap_naive(glm::vec2(c1_), float(r1), glm::vec2(c2_), float(r2));
    ImGui::Text("float, squared: %s%s", naive ? "overlap" : "apart", naive == overlap ? "" : "   (wrong: rounding)");
    ImGui::TextWrapped(
        "The squares overflow a float near 1.8e19 and round tangent circles either way; the "
        "library scales by a power of two and decides exactly.");
  }

 private:
  glm::dvec2 c1_, rim1_, c2_, rim2_;
};
}  // namespace

std::unique_ptr<PlaygroundTest> make_circles_test() { return std::make_unique<CirclesTest>(); }

}  // namespace rastray::viewer
