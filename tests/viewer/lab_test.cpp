// The intersection lab under a real X server: one viewer run shoots every page in its default and its
// stiff configuration (`--tab lab:all`), and each sidecar's numbers are held to the geometry library's own
// results for the configuration the sidecar records (its "inputs": the handles, as exact doubles). Most
// comparisons are exact: the page and this test call the same functions on the same doubles. Each stiff
// preset must also show what it is for: the naive answer differing from the robust one.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>

#include "common/geometry/bounding.h"
#include "common/geometry/boxes.h"
#include "common/geometry/circles.h"
#include "common/geometry/cylinder_capsule.h"
#include "common/geometry/ear_cut.h"
#include "common/geometry/interval.h"
#include "common/geometry/lines2d.h"
#include "common/geometry/plane.h"
#include "common/geometry/plane_frame.h"
#include "common/geometry/polyhedron.h"
#include "common/geometry/polynomial.h"
#include "common/geometry/predicates.h"
#include "common/geometry/ray_exact.h"
#include "common/geometry/ray_sphere.h"
#include "common/geometry/ray_sphere_textbook.h"
#include "common/geometry/ray_triangle.h"
#include "common/geometry/slabs.h"
#include "common/geometry/tetrahedron.h"
#include "common/geometry/textbook.h"
#include "common/geometry/torus.h"
#include "common/geometry/torus_quartic.h"
#include "common/geometry/tri_tri_line.h"
#include "common/geometry/triangle2d.h"
#include "common/geometry/triangle3d.h"
#include "support/test_support.h"
#include "viewer/viewer.h"
#include "viewer/viewer_test_util.h"

namespace rastray {
namespace {
namespace g = geometry;
using nlohmann::json;

double num(const json& j) { return j.is_null() ? std::nan("") : j.get<double>(); }
glm::dvec3 v3(const json& j) { return {num(j[0]), num(j[1]), num(j[2])}; }
glm::dvec2 v2(const json& j) { return {num(j[0]), num(j[1])}; }
std::string idx(const char* p, int i) { return std::string(p) + std::to_string(i); }

struct Page {
  const json& n;  // numbers
  const json& in;  // inputs
  bool stiff;
};

void check_interval(const Page& p) {
  glm::dvec2 a = v2(p.in["A"]), b = v2(p.in["B"]);
  g::Interval<double> ia{a.x, a.y}, ib{b.x, b.y};
  EXPECT_EQ(p.n["overlap"], g::intervals_overlap(ia, ib));
  EXPECT_EQ(p.n["x in A"], g::point_in_interval(num(p.in["x"]), ia));
  g::MidRadius<double> ma = g::to_mid_radius(ia), mb = g::to_mid_radius(ib);
  EXPECT_EQ(num(p.n["mA"]), ma.mid);
  EXPECT_EQ(num(p.n["rB"]), mb.rad);
  EXPECT_EQ(p.n["mid/radius exact"], g::intervals_overlap_mid_radius(ma, mb));
  g::Interval<float> fa{float(a.x), float(a.y)}, fb{float(b.x), float(b.y)};
  bool naive = g::intervals_overlap_mid_radius_naive(g::to_mid_radius_textbook(fa), g::to_mid_radius_textbook(fb));
  EXPECT_EQ(p.n["float naive mid/rad"], naive);
  EXPECT_EQ(p.n["float robust mid/rad"], g::intervals_overlap_mid_radius(g::to_mid_radius(fa), g::to_mid_radius(fb)));
  if (p.stiff) {
    EXPECT_TRUE(!naive && p.n["float robust mid/rad"] == true);
  }
}

// The similar triangles: d and D are the signed distances of p0 and p1 to the line q0q1, and t = d / (d - D)
// is where the lines cross (the library's line_line_2d within 1e-12 relative: two roundings of the same ratio,
// the lines 0.8 rad apart). Stiff: the lines 7e-14 rad apart; the double t is off by more than 1e-6 of the exact
// t (measured 1.5e-4), line_line_2d calls them parallel.
void check_lineline(const Page& p) {
  glm::dvec2 p0 = v2(p.in["p0"]), p1 = v2(p.in["p1"]), q0 = v2(p.in["q0"]), q1 = v2(p.in["q1"]);
  glm::dvec2 w = q1 - q0, n = glm::dvec2(-w.y, w.x) / glm::length(w);
  double d = glm::dot(n, p0 - q0), D = glm::dot(n, p1 - q0);
  EXPECT_EQ(num(p.n["d"]), d);
  EXPECT_EQ(num(p.n["D"]), D);
  EXPECT_EQ(num(p.n["t = d / (d - D)"]), d / (d - D));
  EXPECT_EQ(p.n["segments meet"], g::segments_intersect_2d(p0, p1, q0, q1));
  auto hit = g::line_line_2d(p0, p1 - p0, q0, q1 - q0);
  if (p.stiff) {
    EXPECT_FALSE(hit);
    EXPECT_TRUE(p.n["line_line_2d t"].is_null());
    EXPECT_GT(num(p.n["relative error of t"]), 1e-6);
  } else {
    ASSERT_TRUE(hit);
    EXPECT_EQ(num(p.n["line_line_2d t"]), hit->t);
    EXPECT_NEAR(num(p.n["t = d / (d - D)"]), hit->t, 1e-12 * std::abs(hit->t));
    EXPECT_LT(num(p.n["relative error of t"]), 1e-14);
  }
}

void check_earcut(const Page& p) {
  std::vector<glm::dvec2> poly;
  for (int i = 0; p.in.contains(idx("v", i)); ++i) poly.push_back(v2(p.in[idx("v", i)]));
  std::vector<int> work(poly.size());
  std::vector<std::array<int, 3>> tris(poly.size() - 2);
  int count = g::ear_cut(poly, work, tris);
  ASSERT_EQ(p.n["triangles (n - 2)"], count);
  EXPECT_EQ(count, int(poly.size()) - 2);
  for (int i = 0; i < count; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(p.n["triangles"][size_t(i)][size_t(k)], tris[size_t(i)][size_t(k)]);
  double area = 0;  // the shoelace formula: the ears' areas add up to the polygon's (small integers: exact)
  for (size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec2 &a = poly[i], &b = poly[(i + 1) % poly.size()];
    area += (a.x * b.y - b.x * a.y) / 2;
  }
  EXPECT_EQ(num(p.n["sum of ear areas"]), area);
}

void check_tritri2d(const Page& p) {
  std::array<glm::dvec2, 3> a, b;
  for (int i = 0; i < 3; ++i) a[size_t(i)] = v2(p.in[idx("a", i)]), b[size_t(i)] = v2(p.in[idx("b", i)]);
  EXPECT_EQ(p.n["overlap"], g::triangles_intersect_2d(a[0], a[1], a[2], b[0], b[1], b[2]));
  EXPECT_EQ(p.n["edge a0a1 exact"], g::orient2d(a[0], a[1], b[0]));
  EXPECT_EQ(num(p.n["edge a1a2 naive"]), g::orient2d_naive(a[1], a[2], b[0]));
  EXPECT_EQ(p.n["b0 strictly in A"], g::point_strictly_in_triangle_2d(b[0], a[0], a[1], a[2]));
  EXPECT_EQ(p.n["interiors overlap"], g::triangle_interiors_overlap_2d(a[0], a[1], a[2], b[0], b[1], b[2]));
  if (!p.stiff) {
    EXPECT_TRUE(p.n["overlap"] == true && p.n["edge pairs crossing"] == 0);  // B inside A
  }
  if (p.stiff) {
    EXPECT_TRUE(p.n["b0 strictly, naive"] == false && p.n["b0 strictly in A"] == true);
  }
}

void check_rayplane(const Page& p) {
  glm::dvec3 o = v3(p.in["origin"]), n = v3(p.in["normal"]), s = v3(p.in["s"]), l = v3(p.in["l"]);
  g::FrameRay fr = g::ray_in_plane_frame(g::plane_frame(o, n), s, l);
  EXPECT_EQ(v3(p.n["s'"]), fr.s);
  EXPECT_EQ(v3(p.n["l'"]), fr.l);
  EXPECT_EQ(num(p.n["t = -s'_n / l'_n"]), fr.t);
  auto robust = g::line_plane(s, l, g::Plane{n, glm::dot(n, o)});
  EXPECT_EQ(p.n["hit"], robust.has_value());
  if (robust) {
    EXPECT_EQ(num(p.n["hit t (robust)"]), robust->t);
  }
  EXPECT_EQ(p.stiff, !robust.has_value());  // the grazing ray is called parallel
}

void check_raytri(const Page& p) {
  glm::dvec3 q[3] = {v3(p.in["p0"]), v3(p.in["p1"]), v3(p.in["p2"])};
  g::Ray ray{v3(p.in["o"]), v3(p.in["d"])};
  EXPECT_EQ(p.n["exact"], g::ray_crosses_triangle(ray, {q[0], q[1], q[2]}));
  EXPECT_EQ(p.n["edge p1p2"], g::ray_edge_orientation(ray.origin, ray.dir, q[1], q[2]));
  using Test = std::optional<g::TriangleHit> (*)(const g::Ray&, const glm::dvec3&, const glm::dvec3&, const glm::dvec3&,
                                                 double, double);
  const std::pair<const char*, Test> methods[] = {
      {"planar double", g::ray_triangle_planar<double>},
      {"planar float", g::ray_triangle_planar<float>},
      {"moller double", g::ray_triangle_moller<double>},
      {"moller float", g::ray_triangle_moller<float>},
      {"watertight double", [](auto& r, auto& a, auto& b, auto& c, double lo,
                               double hi) { return g::ray_triangle_watertight<double>(r, a, b, c, lo, hi); }},
      {"watertight float", [](auto& r, auto& a, auto& b, auto& c, double lo, double hi) {
         return g::ray_triangle_watertight<float>(r, a, b, c, lo, hi);
       }}};
  int hits = 0;
  for (const auto& [name, test] : methods) {
    auto h = test(ray, q[0], q[1], q[2], 0, 1e30);
    EXPECT_EQ(p.n[std::string(name) + " hit"], h.has_value()) << name;
    if (h) {
      EXPECT_EQ(v3(p.n[std::string(name) + " t/b1/b2"]), glm::dvec3(h->t, h->b1, h->b2)) << name;
    }
    hits += h.has_value();
  }
  if (p.stiff) {
    EXPECT_TRUE(hits > 0 && hits < 6);  // the methods disagree at the sliver's edge
  }
}

void check_raysphere(const Page& p) {
  g::Ray ray{v3(p.in["o"]), v3(p.in["d"])};
  glm::dvec3 c = v3(p.in["c"]);
  double r = num(p.in["r"]);
  g::SphereQuadratic q = g::ray_sphere_textbook(ray, c, r);
  EXPECT_EQ(num(p.n["A = d.d"]), q.a);
  EXPECT_EQ(num(p.n["B = 2 f.d"]), q.b);
  EXPECT_EQ(num(p.n["C = f.f - r^2"]), q.c);
  EXPECT_EQ(num(p.n["disc = B^2 - 4AC"]), q.disc);
  EXPECT_EQ(num(p.n["t0 textbook"]), q.t0);
  auto stable = g::ray_sphere_roots(ray, c, r);
  ASSERT_TRUE(stable);
  EXPECT_EQ(num(p.n["t0 stable"]), stable->x);
  EXPECT_EQ(num(p.n["t1 stable"]), stable->y);
  EXPECT_EQ(p.n["t0 error (ulps)"], g::ulps_apart(q.t0, stable->x));
  if (p.stiff) {
    EXPECT_GT(p.n["t0 error (ulps)"].get<int64_t>(), 1000);  // the far sphere: thousands of ulps
  }
}

void check_raybox(const Page& p) {
  g::Ray ray{v3(p.in["o"]), v3(p.in["d"])};
  g::Box3 box{glm::min(v3(p.in["lo"]), v3(p.in["hi"])), glm::max(v3(p.in["lo"]), v3(p.in["hi"]))};
  g::Slabs s = g::ray_slabs(ray, box);
  auto same = [](const json& j, double v) { return std::isfinite(v) ? j == v : j.is_null(); };
  EXPECT_TRUE(same(p.n["z entry"], s.axis[2].lo));
  EXPECT_TRUE(same(p.n["x exit"], s.axis[0].hi));
  EXPECT_TRUE(same(p.n["max of entries"], s.entry));
  EXPECT_TRUE(same(p.n["min of exits"], s.exit));
  auto robust = g::ray_box(ray, box, 0, 1e30), naive = g::ray_box_naive(ray, box, 0, 1e30);
  ASSERT_TRUE(robust);
  EXPECT_EQ(num(p.n["robust t near"]), robust->t_near);
  EXPECT_EQ(p.n["textbook t near"].is_null(), !naive.has_value());
  if (p.stiff) {
    EXPECT_FALSE(naive);  // 0 * -inf: the textbook test loses the hit
  }
}

void check_raytorus(const Page& p) {
  g::Ray ray{v3(p.in["o"]), v3(p.in["d"])};
  g::Torus torus{{0, 0, 0}, {0, 0, 1}, num(p.in["R"]), num(p.in["r"])};
  auto sphere = g::ray_sphere_roots(ray, {0, 0, 0}, torus.major + torus.minor);
  ASSERT_TRUE(sphere);
  EXPECT_EQ(num(p.n["sphere entry t"]), sphere->x);
  double entry = std::max(sphere->x, 0.0), c[5], roots[4];
  g::torus_quartic(g::Ray{ray.origin + entry * ray.dir, ray.dir}, torus, c);
  EXPECT_EQ(num(p.n["c0"]), c[0]);
  EXPECT_EQ(num(p.n["c4"]), c[4]);
  int count = g::polynomial_roots(c, 4, 0, sphere->y - entry, roots);
  ASSERT_EQ(p.n["roots"].size(), size_t(count));
  for (int i = 0; i < count; ++i) EXPECT_EQ(num(p.n["roots"][size_t(i)]), roots[i] + entry);
  auto hit = g::ray_torus(ray, torus, 0, 1e30);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(num(p.n["torus hit t"]), *hit, 0);
  EXPECT_NEAR(*hit, roots[0] + entry, 1e-9 * *hit);  // two root finders on the same quartic (torus_test's bound)
  double world[5];
  g::torus_quartic(ray, torus, world);
  EXPECT_EQ(p.n["march: first change after step"], g::march_sign_change(world, 4, 0, 20, 32));
  if (p.stiff) {
    EXPECT_EQ(p.n["march finds a root"], false);
  }
}

void check_planeplane(const Page& p) {
  glm::dvec3 n1 = v3(p.in["n1"]), n2 = v3(p.in["n2"]);
  g::Plane a{n1, glm::dot(n1, v3(p.in["p1"]))}, b{n2, glm::dot(n2, v3(p.in["p2"]))};
  auto robust = g::plane_plane(a, b), naive = g::plane_plane(a, b, 0.0);
  EXPECT_EQ(p.n["line"], robust.has_value());
  ASSERT_TRUE(naive);
  EXPECT_EQ(v3(p.n["o (naive)"]), naive->point);
  if (robust) {
    EXPECT_EQ(v3(p.n["o"]), robust->point);
  }
  if (p.stiff) {
    EXPECT_GT(num(p.n["o moves (n2.x + 1 ulp)"]), 1.0);  // one ulp of input, units of output
  }
}

void check_tritri3d(const Page& p) {
  std::array<glm::dvec3, 3> a, b;
  for (int i = 0; i < 3; ++i) a[size_t(i)] = v3(p.in[idx("a", i)]), b[size_t(i)] = v3(p.in[idx("b", i)]);
  bool exact = g::triangles_intersect_3d(a[0], a[1], a[2], b[0], b[1], b[2]);
  bool moller = g::triangles_intersect_3d_moller(a[0], a[1], a[2], b[0], b[1], b[2]);
  EXPECT_EQ(p.n["intersect"], exact);
  EXPECT_EQ(p.n["Moller, double ends"], moller);
  g::TriTriLine t = g::tri_tri_line(a, b);
  ASSERT_TRUE(t.on_a && t.on_b);
  EXPECT_EQ(v2(p.n["A's interval"]), glm::dvec2(t.on_a->lo, t.on_a->hi));
  EXPECT_EQ(p.n["intervals overlap"], g::intervals_overlap(*t.on_a, *t.on_b));
  EXPECT_EQ(p.n["b2 to plane A sign"], g::half_space_side(a[0], a[1], a[2], b[2]));
  if (p.stiff) {
    EXPECT_NE(moller, exact);
  }
}

void check_boxbox(const Page& p) {
  glm::dvec3 al = v3(p.in["A lo"]), ah = v3(p.in["A hi"]), bl = v3(p.in["B lo"]), bh = v3(p.in["B hi"]);
  bool overlap =
      g::boxes_overlap(g::Box3{glm::min(al, ah), glm::max(al, ah)}, g::Box3{glm::min(bl, bh), glm::max(bl, bh)});
  EXPECT_EQ(p.n["overlap"], overlap);
  if (p.stiff) {
    EXPECT_TRUE(overlap && p.n["float mid/radius, all axes"] == false);
  }
}

void check_spheresphere(const Page& p) {
  bool exact = g::spheres_overlap(v3(p.in["c1"]), num(p.in["r1"]), v3(p.in["c2"]), num(p.in["r2"]));
  EXPECT_EQ(p.n["overlap"], exact);
  EXPECT_EQ(p.n["float squared test"], g::spheres_overlap_textbook(glm::vec3(v3(p.in["c1"])), float(num(p.in["r1"])),
                                                                   glm::vec3(v3(p.in["c2"])), float(num(p.in["r2"]))));
  if (p.stiff) {
    EXPECT_TRUE(!exact && p.n["float squared test"] == true);  // inf <= inf
  }
}

void check_tetra(const Page& p) {
  g::Tetrahedron a, b;
  for (int i = 0; i < 4; ++i) a[size_t(i)] = v3(p.in[idx("a", i)]), b[size_t(i)] = v3(p.in[idx("b", i)]);
  glm::dvec3 q = v3(p.in["p"]);
  EXPECT_EQ(p.n["tetrahedra meet"], g::tetrahedra_intersect(a, b));
  EXPECT_EQ(p.n["p in A (exact)"], g::point_in_tetrahedron(q, a));
  EXPECT_EQ(p.n["face 123 exact"], g::orient3d(a[1], a[2], a[3], q));
  EXPECT_EQ(num(p.n["face 230 naive"]), g::orient3d_naive(a[2], a[3], a[0], q));
  if (p.stiff) {
    EXPECT_NE(p.n["p in A, plain double"], p.n["p in A (exact)"]);
  }
}

void check_polyhedron(const Page& p) {
  double size = num(p.in["size"]);
  std::vector<g::Plane> planes;
  for (int i = 0; i < 8; ++i) planes.push_back({{i & 1 ? -1.0 : 1.0, i & 2 ? -1.0 : 1.0, i & 4 ? -1.0 : 1.0}, size});
  g::Ray ray{v3(p.in["o"]), v3(p.in["d"])};
  auto hit = g::ray_convex_polyhedron(ray, planes, 0, 1e30);
  ASSERT_TRUE(hit);
  EXPECT_EQ(num(p.n["t entering"]), hit->t_enter);
  EXPECT_EQ(num(p.n["t leaving"]), hit->t_exit);
  EXPECT_EQ(p.n["face entered"], hit->face_enter);
  EXPECT_EQ(p.n["o inside"], g::point_in_convex_polyhedron(ray.origin, planes));
  glm::dvec3 q = v3(p.in["q"]);
  EXPECT_EQ(p.n["q inside"], g::point_in_convex_polyhedron(q, planes));
  int separating = p.n["separating plane for q"];  // -1 exactly when q is inside; else q is outside that plane
  EXPECT_EQ(separating < 0, g::point_in_convex_polyhedron(q, planes));
  if (separating >= 0) {
    EXPECT_GT(glm::dot(planes[size_t(separating)].n, q), size);
  }
  if (p.stiff) {
    EXPECT_TRUE(p.n["plane t"][0].is_null());  // 0 / 0 for the plane the ray slides in
  }
}

// The arrowhead prism (its notch n, the other corners fixed as on the page) cut into six tetrahedra: q is
// inside iff one of them holds it (exact). The default q is inside though the convex test (every face's
// half-space) says outside; the stiff q is outside though plain double counts it in a piece.
void check_concave(const Page& p) {
  const double z = -1.5;
  glm::dvec3 n = v3(p.in["n"]), q = v3(p.in["q"]), up(0, 0, 3);
  std::array<glm::dvec3, 4> c = {glm::dvec3(-4, -3, z), glm::dvec3(4, 0.5, z), glm::dvec3(-4, 3, z), glm::dvec3(n.x, n.y, z)};
  int holder = -1, k = 0;
  for (const std::array<int, 3>& tri : {std::array<int, 3>{0, 1, 3}, std::array<int, 3>{1, 2, 3}}) {
    const glm::dvec3 a = c[size_t(tri[0])], b = c[size_t(tri[1])], cc = c[size_t(tri[2])];
    for (const g::Tetrahedron& t : {g::Tetrahedron{a, b, cc, a + up}, g::Tetrahedron{b, cc, a + up, b + up},
                                    g::Tetrahedron{cc, a + up, b + up, cc + up}}) {
      EXPECT_EQ(p.n["q in each tetrahedron (exact)"][size_t(k)], g::point_in_tetrahedron(q, t)) << k;
      if (holder < 0 && g::point_in_tetrahedron(q, t)) holder = k;
      ++k;
    }
  }
  EXPECT_EQ(p.n["tetrahedron holding q"], holder);
  EXPECT_EQ(p.n["q inside"], holder >= 0);
  if (p.stiff) {
    EXPECT_EQ(holder, -1);
    EXPECT_GT(p.n["pieces holding q, plain double"].get<int>(), 0);
  } else {
    EXPECT_GE(holder, 0);
    EXPECT_EQ(p.n["q inside, convex test"], false);
  }
}

void check_capsule(const Page& p) {
  g::SegmentClosest c = g::closest_points_segments(v3(p.in["a0"]), v3(p.in["a1"]), v3(p.in["b0"]), v3(p.in["b1"]));
  EXPECT_EQ(num(p.n["s"]), c.s);
  EXPECT_EQ(num(p.n["t"]), c.t);
  EXPECT_EQ(num(p.n["distance"]), std::sqrt(c.dist2));
  bool meet = g::capsules_intersect(g::Capsule{v3(p.in["a0"]), v3(p.in["a1"]), num(p.in["ra"])},
                                    g::Capsule{v3(p.in["b0"]), v3(p.in["b1"]), num(p.in["rb"])});
  EXPECT_EQ(p.n["capsules meet"], meet);
  double textbook = g::segment_distance_textbook(v3(p.in["a0"]), v3(p.in["a1"]), v3(p.in["b0"]), v3(p.in["b1"]));
  if (std::isnan(textbook)) {
    EXPECT_TRUE(p.n["textbook distance"].is_null());
  } else {
    EXPECT_EQ(num(p.n["textbook distance"]), textbook);
  }
  if (p.stiff) {
    EXPECT_TRUE(meet && p.n["textbook: meet"] == false && p.n["textbook distance"].is_null());
  }
}

void check_bounds(const Page& p) {
  std::vector<glm::dvec3> points;
  for (int i = 0; p.in.contains(idx("v", i)); ++i) points.push_back(v3(p.in[idx("v", i)]));
  ASSERT_EQ(points.size(), 12u);
  g::BoundingSphere s = g::bounding_sphere(points);
  g::Box3 b = g::bounding_box(points);
  EXPECT_EQ(v3(p.n["sphere centre"]), s.center);
  EXPECT_EQ(num(p.n["sphere radius"]), s.radius);
  EXPECT_EQ(v3(p.n["box lo"]), b.lo);
  EXPECT_EQ(p.n["vertices outside sphere"], 0);
  EXPECT_EQ(p.n["hits a bound rejected"], 0);  // the cheap tests never lose a hit
  int rays = p.n["rays"], hits = p.n["hit a triangle"];
  EXPECT_GT(hits, 0);
  EXPECT_LE(hits + p.n["rejected by the sphere"].get<int>(), rays);
  if (p.stiff) {
    EXPECT_GT(p.n["hits lost, textbook"].get<int>(), 0);
  } else {
    EXPECT_EQ(p.n["hits lost, textbook"], 0);
  }
}

const std::map<std::string, std::function<void(const Page&)>>& checks() {
  static const std::map<std::string, std::function<void(const Page&)>> m = {
      {"interval", check_interval}, {"lineline", check_lineline},     {"earcut", check_earcut},         {"tritri2d", check_tritri2d},
      {"rayplane", check_rayplane}, {"raytri", check_raytri},         {"raysphere", check_raysphere},
      {"raybox", check_raybox},     {"raytorus", check_raytorus},     {"planeplane", check_planeplane},
      {"tritri3d", check_tritri3d}, {"boxbox", check_boxbox},         {"spheresphere", check_spheresphere},
      {"tetra", check_tetra},       {"polyhedron", check_polyhedron}, {"concave", check_concave}, {"capsule", check_capsule},
      {"bounds", check_bounds}};
  return m;
}

// The view's pixels: a drawn page has its grid or axes, shapes, handles and text (hundreds of colours).
size_t view_colours(const test::Screenshot& shot) {
  const json& v = shot.sidecar["lab"]["view"];
  int x0 = int(v["x"].get<double>()), y0 = int(v["y"].get<double>());
  int w = int(v["width"].get<double>()), h = int(v["height"].get<double>());
  Image8 crop(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) crop.set(x, y, shot.image.get(x0 + x, y0 + y));
  return test::distinct_colours(crop);
}

TEST(ViewerLab, EveryPageShowsTheLibrarysNumbers) {
  if (!test::have_xvfb_run()) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
  auto dir = test::temp_dir();
  std::string log;
  ASSERT_EQ(
      test::run_viewer("--tab lab:all --window 1280x720 --frames 2 --screenshot \"" + (dir / "lab.png").string() + "\"",
                       log, "1280x720"),
      0)
      << log;
  ASSERT_EQ(checks().size(), viewer::kLabPages.size());
  for (std::string_view name : viewer::kLabPages)
    for (bool stiff : {false, true}) {
      std::string file = "lab-" + std::string(name) + (stiff ? "-stiff" : "") + ".png";
      SCOPED_TRACE(file);
      test::Screenshot shot = test::read_screenshot(dir / file);
      EXPECT_EQ(shot.sidecar["tab"], "lab");
      const json& lab = shot.sidecar["lab"];
      ASSERT_EQ(lab["page"], name);
      EXPECT_EQ(lab["preset"], stiff ? "stiff" : "default");
      EXPECT_GT(view_colours(shot), 50u) << "the view looks blank";
      checks().at(std::string(name))(Page{lab["numbers"], lab["inputs"], stiff});
    }
}

TEST(ViewerLab, UnknownPageIsABadInput) {
  auto r = test::run_cli("view --tab lab:nosuchpage");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no lab page nosuchpage"), std::string::npos) << r.err;
  EXPECT_EQ(test::run_cli("view --tab lab:raysphere:wobbly").exit_code, 2);
}

}  // namespace
}  // namespace rastray
