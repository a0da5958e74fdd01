// A concave polyhedron, decomposed into tetrahedra as the slide says: an arrowhead prism (its base a concave
// quadrilateral, the notch n its reflex corner) cut along the diagonal from the notch to the tip into two
// triangular prisms, each into three tetrahedra. A point is inside when it is inside one of them (the exact
// half-space test per tetrahedron, orient3d); the ray's first hit is the nearest entry into any of them
// (ray_convex_polyhedron per tetrahedron). The convex test -- inside every face's half-space -- fails here:
// it calls a point inside the arrowhead outside, because the notch's faces' planes cut through the solid.
// The stiff preset puts q one ulp outside a face of the notch: plain double counts it in a piece (its
// determinants round to the inside or to 0), the exact signs say it is outside every piece.
#include <array>
#include <string>
#include <vector>

#include "common/geometry/polyhedron.h"
#include "common/geometry/predicates.h"
#include "common/geometry/tetrahedron.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;

constexpr double kHalfHeight = 1.5;  // the prism spans z in [-1.5, 1.5]
// The base cut along the diagonal from the notch (corner 3) to the tip (corner 1): two triangles.
constexpr std::array<std::array<int, 3>, 2> kTriangles = {{{0, 1, 3}, {1, 2, 3}}};

// Plain double: p on the same closed side of every face as the opposite vertex (orient3d_naive's signs).
bool in_tetrahedron_naive(const glm::dvec3& p, const g::Tetrahedron& t) {
  for (int i = 0; i < 4; ++i) {
    const glm::dvec3 &f0 = t[size_t(i + 1) % 4], &f1 = t[size_t(i + 2) % 4], &f2 = t[size_t(i + 3) % 4];
    if (g::orient3d_naive(f0, f1, f2, p) * g::orient3d_naive(f0, f1, f2, t[size_t(i)]) < 0) return false;
  }
  return true;
}

// The four planes of a tetrahedron, normals pointing out (away from the opposite vertex).
std::vector<g::Plane> tetrahedron_planes(const g::Tetrahedron& t) {
  std::vector<g::Plane> planes;
  for (int i = 0; i < 4; ++i) {
    const glm::dvec3 &f0 = t[size_t(i + 1) % 4], &f1 = t[size_t(i + 2) % 4], &f2 = t[size_t(i + 3) % 4];
    glm::dvec3 n = glm::cross(f1 - f0, f2 - f0);
    if (glm::dot(n, t[size_t(i)] - f0) > 0) n = -n;
    planes.push_back({n, glm::dot(n, f0)});
  }
  return planes;
}

class ConcavePage final : public LabPage {
 public:
  ConcavePage() { reset(); }
  const char* name() const override { return "concave"; }
  const char* title() const override { return "Concave polyhedron: decomposed into tetrahedra"; }
  const char* function() const override {
    return "point_in_tetrahedron per piece (orient3d), ray_convex_polyhedron per piece";
  }
  const char* stiff_text() const override {
    return "q one ulp outside a face of the notch: plain double puts it in a piece";
  }
  // From above and in front, so the arrowhead's outline and its notch read at once.
  void look(View3d& v) const override {
    v.yaw = -1.45;
    v.pitch = 1.05;
    v.look(glm::dvec3(0, 0, 0), 22);
  }
  void reset() override {
    notch_ = {-1, 0, -kHalfHeight};
    q_ = {-3, 2.3, 0.4};  // inside the upper arm, outside the half-space of the lower notch face
    o_ = {-8, 5, 3};
    d_ = {4, -2.4, -1.4};
  }
  void stiff() override {
    reset();
    // A point of the face l -> n (x + y = -1) as rounded, then y one ulp down, to the outside: one of many
    // such points a search over the face finds.
    q_ = {-1.2403598646999967, 0.24035986469999668, 0.28150875779999751};
  }

  void draw_3d(View3d& v) override {
    const std::array<glm::dvec3, 4> base = corners();
    const glm::dvec3 up(0, 0, 2 * kHalfHeight);
    for (int i = 0; i < 4; ++i) {
      const glm::dvec3 &a = base[size_t(i)], &b = base[size_t(i + 1) % 4];
      v.line(a, b, kShapeB, 2.5f);
      v.line(a + up, b + up, kShapeB, 2.5f);
      v.line(a, a + up, kShapeB, 2.5f);
    }
    for (const std::array<int, 3>& tri : kTriangles)  // the base and the top, faintly filled
      for (const glm::dvec3& lift : {glm::dvec3(0), up})
        v.triangle(base[size_t(tri[0])] + lift, base[size_t(tri[1])] + lift, base[size_t(tri[2])] + lift, 0, kFillB);
    const std::vector<g::Tetrahedron> pieces = tetrahedra();
    const int holder = holding(q_);
    for (size_t k = 0; k < pieces.size(); ++k)
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
          v.line(pieces[k][size_t(i)], pieces[k][size_t(j)], int(k) == holder ? kHit : kGuide, int(k) == holder ? 2 : 1);
    v.line(o_, o_ + 4.0 * d_, kRay, 1.5f);
    if (Entry e = first_entry(); e.piece >= 0) v.marker(o_ + e.t * d_, kHit);
    v.handle("n", notch_, kShapeB);
    v.handle("q", q_, kPoint);
    v.handle("o", o_, kRay);
    v.direction_handle("d", o_, d_, kRay);
  }

  void draw_numbers(Readout& r) override {
    r.input("n", notch_);
    r.input("q", q_);
    r.input("o", o_);
    r.input("d", d_);
    const std::vector<g::Tetrahedron> pieces = tetrahedra();
    const int holder = holding(q_);
    r.answer("q inside", holder >= 0, "q is inside the polyhedron", "q is outside the polyhedron");
    r.integer("tetrahedra", (long long)pieces.size());
    r.integer("tetrahedron holding q", holder);
    nlohmann::json exact = nlohmann::json::array(), naive = nlohmann::json::array();
    int naive_count = 0;
    for (const g::Tetrahedron& t : pieces) {
      exact.push_back(g::point_in_tetrahedron(q_, t));
      naive.push_back(in_tetrahedron_naive(q_, t));
      naive_count += naive.back().get<bool>();
    }
    r.raw("q in each tetrahedron (exact)", exact);
    r.raw("q in each tetrahedron (plain double)", naive);
    r.integer("pieces holding q, plain double", naive_count);
    r.heading("as if it were convex: inside every face's half-space");
    r.flag("q inside, convex test", convex_test(q_), "inside", "outside");
    r.note("The notch's two faces lie on planes that cut through the arrowhead: a point behind one of them is "
           "outside that half-space but inside the solid. Cut into convex pieces, each test is right again.");
    r.heading("the ray: the nearest entry into any piece");
    if (Entry e = first_entry(); e.piece >= 0) {
      r.number("t_enter", e.t);
      r.integer("entered tetrahedron", e.piece);
    } else {
      r.missing("t_enter", "miss");
    }
  }

 private:
  struct Entry {
    double t = 0;
    int piece = -1;
  };
  // The base, counterclockwise: the back corners, the tip, the notch (the reflex corner).
  std::array<glm::dvec3, 4> corners() const {
    const double z = -kHalfHeight;
    return {glm::dvec3(-4, -3, z), glm::dvec3(4, 0.5, z), glm::dvec3(-4, 3, z), glm::dvec3(notch_.x, notch_.y, z)};
  }
  // Two triangles through the diagonal notch-tip, each prism into three tetrahedra (a b c a', b c a' b', c a' b' c').
  std::vector<g::Tetrahedron> tetrahedra() const {
    const std::array<glm::dvec3, 4> c = corners();
    const glm::dvec3 up(0, 0, 2 * kHalfHeight);
    std::vector<g::Tetrahedron> out;
    for (const std::array<int, 3>& tri : kTriangles) {
      const glm::dvec3 a = c[size_t(tri[0])], b = c[size_t(tri[1])], cc = c[size_t(tri[2])];
      out.push_back({a, b, cc, a + up});
      out.push_back({b, cc, a + up, b + up});
      out.push_back({cc, a + up, b + up, cc + up});
    }
    return out;
  }
  int holding(const glm::dvec3& p) const {
    const std::vector<g::Tetrahedron> pieces = tetrahedra();
    for (size_t k = 0; k < pieces.size(); ++k)
      if (g::point_in_tetrahedron(p, pieces[k])) return int(k);
    return -1;
  }
  // Every face's half-space: the four sides (outward: the base is counterclockwise) and the top and bottom.
  bool convex_test(const glm::dvec3& p) const {
    const std::array<glm::dvec3, 4> c = corners();
    for (int i = 0; i < 4; ++i) {
      const glm::dvec3 &a = c[size_t(i)], &b = c[size_t(i + 1) % 4];
      if (g::orient3d(a, b, a + glm::dvec3(0, 0, 1), p) > 0) return false;  // left of a -> b is inside
    }
    return std::abs(p.z) <= kHalfHeight;
  }
  Entry first_entry() const {
    Entry best;
    const std::vector<g::Tetrahedron> pieces = tetrahedra();
    for (size_t k = 0; k < pieces.size(); ++k) {
      auto hit = g::ray_convex_polyhedron(g::Ray{o_, d_}, tetrahedron_planes(pieces[k]), 0, 1e30);
      if (hit && (best.piece < 0 || hit->t_enter < best.t)) best = {hit->t_enter, int(k)};
    }
    return best;
  }
  glm::dvec3 notch_, q_, o_, d_;
};

}  // namespace

std::unique_ptr<LabPage> make_concave_page() { return std::make_unique<ConcavePage>(); }

}  // namespace rastray::viewer
