// Convex polyhedra as half-spaces n.x <= d: a point is inside when it is inside every plane; a ray is
// clipped plane by plane (t = (d - n.o) / n.w; entering where n.w < 0, leaving where n.w > 0), hit iff the
// largest entry <= the smallest exit. A point outside is separated from it by a plane it is strictly outside of.
// The stiff preset runs the ray along an edge, in two faces' planes: n.w = 0 and d - n.o = 0, so t = 0 / 0.
#include <cmath>
#include <string>
#include <vector>

#include "common/geometry/polyhedron.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;

class PolyhedronPage final : public LabPage {
 public:
  PolyhedronPage() { reset(); }
  const char* name() const override { return "polyhedron"; }
  const char* title() const override { return "Convex polyhedron (octahedron) by half-spaces"; }
  const char* function() const override { return "point_in_convex_polyhedron, ray_convex_polyhedron"; }
  const char* stiff_text() const override { return "the ray along an edge, in two faces' planes: t = 0 / 0 for both"; }
  void reset() override {
    size_ = 3;
    o_ = {-7, -3, 2};
    q_ = {2.5, 2.5, 1.5};
    d_ = {3, 1.2, -0.8};
  }
  void stiff() override {
    size_ = 3;
    o_ = {4, -1, 0};  // on the plane x + y + z = 3
    q_ = {1, 1, 1};  // on it too: inside (closed)
    d_ = {-1, 1, 0};  // along it
  }

  void draw_3d(View3d& v) override {
    const glm::dvec3 tips[6] = {{size_, 0, 0},  {-size_, 0, 0}, {0, size_, 0},
                                {0, -size_, 0}, {0, 0, size_},  {0, 0, -size_}};
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j)
        if (i / 2 != j / 2) v.line(tips[i], tips[j], kShapeB, 2);
    v.line(o_, o_ + 4.0 * d_, kRay, 1.5f);
    auto hit = g::ray_convex_polyhedron(g::Ray{o_, d_}, planes(), 0, 1e30);
    if (hit) v.line(o_ + hit->t_enter * d_, o_ + hit->t_exit * d_, kHit, 4);
    v.radius_handle("size", {0, 0, 0}, size_, {0, 0, 1}, kShapeB);
    v.handle("o", o_, kRay);
    v.handle("q", q_, kPoint);
    v.direction_handle("d", o_, d_, kRay);
  }

  void draw_numbers(Readout& r) override {
    r.input("size", size_);
    r.input("q", q_);
    r.input("o", o_);
    r.input("d", d_);
    std::vector<g::Plane> p = planes();
    auto hit = g::ray_convex_polyhedron(g::Ray{o_, d_}, p, 0, 1e30);
    r.answer("hit", hit.has_value(), "the ray enters the octahedron", "the ray misses the octahedron");
    r.flag("o inside", g::point_in_convex_polyhedron(o_, p));
    r.flag("q inside", g::point_in_convex_polyhedron(q_, p));
    int separating = -1;  // the first plane with q strictly outside it separates q from the polyhedron
    for (size_t i = 0; i < p.size() && separating < 0; ++i)
      if (glm::dot(p[i].n, q_) > p[i].d) separating = int(i);
    r.integer("separating plane for q", separating);
    if (separating >= 0) r.number("n.q - d there", glm::dot(p[size_t(separating)].n, q_) - p[size_t(separating)].d);
    r.heading("each plane n.x <= d: n.w, t = (d - n.o) / n.w");
    ImGui::TextDisabled("%-12s %-9s %-13s %s", "n", "n.w", "t", "");
    nlohmann::json ts = nlohmann::json::array();
    for (const g::Plane& pl : p) {
      double nw = glm::dot(pl.n, d_), t = (pl.d - glm::dot(pl.n, o_)) / nw;
      ImGui::Text("(%+g,%+g,%+g)  %+-9.3g %-13s %s", pl.n.x, pl.n.y, pl.n.z, nw, format_number(t).c_str(),
                  nw < 0          ? "enters"
                  : nw > 0        ? "leaves"
                  : std::isnan(t) ? "0/0: in the plane"
                                  : "parallel");
      ts.push_back(json_number(t));
    }
    r.raw("plane t", ts);
    if (hit) {
      r.number("t entering", hit->t_enter);
      r.number("t leaving", hit->t_exit);
      r.integer("face entered", hit->face_enter);
      r.integer("face left", hit->face_exit);
    } else {
      r.missing("t entering", "miss");
    }
  }

 private:
  std::vector<g::Plane> planes() const {  // |x| + |y| + |z| <= size: eight planes
    std::vector<g::Plane> p;
    for (int i = 0; i < 8; ++i) p.push_back({{i & 1 ? -1.0 : 1.0, i & 2 ? -1.0 : 1.0, i & 4 ? -1.0 : 1.0}, size_});
    return p;
  }
  double size_ = 3;
  glm::dvec3 o_, d_, q_;
};
}  // namespace

std::unique_ptr<LabPage> make_polyhedron_page() { return std::make_unique<PolyhedronPage>(); }

}  // namespace rastray::viewer
