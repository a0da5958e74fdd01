// No false ties: wherever compare's referee says "tie", the two sides must both show a primitive that the
// exact answer really ties at that pixel. Checked by brute force in exact rational arithmetic (GMP), with
// nothing of the referee's own code: the pixel's camera ray (the raycaster's double ray, the referee's input)
// and every triangle near it as rationals, the triangles the ray touches at its front-most exact hit, and the
// first hit of the ray turned by 2^-160 of its length in 32 directions around it (a tie rule can give a ray exactly on an
// edge to either side of it: what lies beyond a silhouette edge is a candidate, what lies behind a shared
// edge is not). On stress/pixel_centre_grid.json (every grid vertex on a pixel centre, so every edge through
// a column or row of centres) with three rounding variants. Before the referee knew the tied candidates it
// said "tie" 10 times with float edge functions (5 false: the rasterizer showed the background or a triangle
// the ray does not touch), 4 times with --precision float (4 false), 5 with float Moller-Trumbore (5 false);
// now 5 (0 false), 0 and 0, the other pixels on exact ties judged against the side showing a non-candidate.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#ifdef RASTRAY_HAVE_GMP
#include <boost/multiprecision/gmp.hpp>
#else
#include <boost/multiprecision/cpp_int.hpp>
#endif

#include "common/shading/primitive_hit.h"
#include "compare/mismatch.h"
#include "renderers/renderers.h"
#include "renderers/side_description.h"

#include "support/scenes.h"

namespace rastray {
namespace {

#ifdef RASTRAY_HAVE_GMP
using Q = boost::multiprecision::mpq_rational;
#else
using Q = boost::multiprecision::cpp_rational;
#endif
struct QVec {
  Q x, y, z;
};
QVec q(const glm::dvec3& v) { return {Q(v.x), Q(v.y), Q(v.z)}; }
QVec sub(const QVec& a, const QVec& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
QVec cross(const QVec& a, const QVec& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Q dot(const QVec& a, const QVec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// A triangle seen from the ray's origin o, exactly: the edge normals c_k = (p_k - o) x (p_k+1 - o), whose dot
// with a direction d is the sign of the side of edge k the ray o + t d passes (det[p_k - o, p_k+1 - o, d]),
// and the plane, met at t = num / (n . d).
struct Seen {
  uint32_t id;
  std::array<QVec, 3> c;
  QVec n;
  Q num;
};
Seen seen_from(uint32_t id, const QVec& o, const std::array<QVec, 3>& p) {
  Seen s{id, {}, cross(sub(p[1], p[0]), sub(p[2], p[0])), 0};
  for (int k = 0; k < 3; ++k) s.c[k] = cross(sub(p[k], o), sub(p[(k + 1) % 3], o));
  s.num = dot(s.n, sub(p[0], o));
  return s;
}

// Does the ray along d meet the closed triangle, and where (t exactly)?
std::optional<Q> touch(const Seen& s, const QVec& d) {
  int pos = 0, neg = 0;
  for (int k = 0; k < 3; ++k) {
    Q e = dot(s.c[k], d);
    pos += e > 0, neg += e < 0;
  }
  if ((pos > 0 && neg > 0) || pos + neg == 0) return std::nullopt;
  Q den = dot(s.n, d);
  if (den == 0) return std::nullopt;
  return s.num / den;
}

// The primitives a tie rule can give pixel (x, y): kNoPrim for the background.
std::set<uint32_t> tied_by_brute_force(const Scene& s, const CameraFrame& cam, int x, int y) {
  const PrimaryRay pr = primary_ray(cam, x, y);
  const glm::dvec3 o = pr.ray.origin, d = pr.ray.dir;
  const QVec qo = q(o), qd = q(d);
  // Only triangles the ray does not pass clearly outside of (two edges of opposite signs beyond 1e-6,
  // relative: far above double rounding here): the turn below cannot reach any other. And only where the ray
  // passes within that of an edge are the turned rays needed at all.
  std::vector<Seen> near;
  bool near_an_edge = false;
  for (uint32_t t = 0; t < s.triangles.size(); ++t) {
    glm::dvec3 p[3];
    double e[3], scale[3];
    for (int k = 0; k < 3; ++k) p[k] = glm::dvec3(s.positions[s.triangles[t].v[k]]);
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 a = p[k] - o, b = p[(k + 1) % 3] - o;
      e[k] = glm::dot(glm::cross(a, b), d), scale[k] = 1e-6 * glm::length(a) * glm::length(b) * glm::length(d);
    }
    bool pos = false, neg = false, edge = false;
    for (int k = 0; k < 3; ++k)
      pos = pos || e[k] > scale[k], neg = neg || e[k] < -scale[k], edge = edge || std::abs(e[k]) <= scale[k];
    if (pos && neg) continue;
    near.push_back(seen_from(t, qo, {q(p[0]), q(p[1]), q(p[2])}));
    near_an_edge = near_an_edge || edge;
  }
  const Q t_min(pr.t_min), t_max(pr.t_max);
  std::set<uint32_t> tied;
  // The front-most exact touch of a ray along `dir`, and every triangle touched there.
  auto first = [&](const QVec& dir) {
    std::optional<Q> best;
    std::vector<std::pair<uint32_t, Q>> hits;
    for (const Seen& t : near)
      if (std::optional<Q> h = touch(t, dir); h && *h > t_min && *h < t_max) hits.push_back({t.id, *h});
    for (const auto& h : hits) best = !best || h.second < *best ? h.second : *best;
    if (!best) tied.insert(kNoPrim);
    for (const auto& h : hits)
      if (h.second == *best) tied.insert(h.first);
  };
  first(qd);
  if (!near_an_edge) return tied;
  // The turn: 2^-160 of the direction. Checked here to be small enough: it flips no edge determinant that is
  // not exactly zero (|det| > turn * |d| * |c_k|_1 for every edge near the ray).
  static const Q kTurn = [] {
    Q e(1);
    for (int k = 0; k < 160; ++k) e /= 2;
    return e;
  }();
  const Q turn_length = Q(glm::length(d)) * kTurn;
  for (const Seen& t : near)
    for (const QVec& c : t.c) {
      Q e = dot(c, qd);
      EXPECT_TRUE(e == 0 || abs(e) > turn_length * (abs(c.x) + abs(c.y) + abs(c.z)))
          << "pixel (" << x << ", " << y << "): the turn is too large";
    }
  // The ray turned toward 32 directions of the image plane.
  const double pi = std::acos(-1.0);
  for (int k = 0; k < 32; ++k) {
    double angle = 2 * pi * (k + 0.37) / 32;
    QVec qt = q(std::cos(angle) * cam.right + std::sin(angle) * cam.up);
    first({qd.x + turn_length * qt.x, qd.y + turn_length * qt.y, qd.z + turn_length * qt.z});
  }
  return tied;
}

struct Variant {
  const char* name;
  void (*left)(RenderOptions&);
  void (*right)(RenderOptions&);
};

struct TieCount {
  int on_ties = 0;  // disputed pixels whose exact answer is a tie (whatever the sides show)
  int ties = 0, false_ties = 0, missed = 0;  // "tie" verdicts, those that are not, exact ties without one
};

TieCount check_ties(const Variant& v) {
  Scene s = test::stress_scene("pixel_centre_grid");
  RenderOptions lo, ro;
  lo.threads = ro.threads = 2;
  v.left(lo);
  v.right(ro);
  const FrameBuffer a = render_with("raster", s, lo).frame, b = render_with("raytrace", s, ro).frame;
  const SideFacts sides{side_description("raster", lo), side_description("raytrace", ro)};
  const MismatchReport r = classify_mismatches(s, a, b, sides, 2);
  const CameraFrame cam(s.camera);
  TieCount n;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const size_t i = a.index(x, y);
      if (a.prim[i] == b.prim[i]) continue;
      const std::set<uint32_t> tied = tied_by_brute_force(s, cam, x, y);
      const bool exact_tie = tied.size() > 1 && tied.count(a.prim[i]) && tied.count(b.prim[i]);
      n.on_ties += tied.size() > 1;
      if (r.verdict[i] == Verdict::Tie) {
        ++n.ties;
        n.false_ties += !exact_tie;
        EXPECT_TRUE(exact_tie) << v.name << ": pixel (" << x << ", " << y << ") is no tie: left shows " << a.prim[i]
                               << ", right " << b.prim[i];
      } else {
        n.missed += exact_tie;
        EXPECT_FALSE(exact_tie) << v.name << ": pixel (" << x << ", " << y << ") is an exact tie";
      }
    }
  std::printf("%s: %d disputed pixels on exact ties; %d tie verdicts, %d false, %d missed\n", v.name, n.on_ties, n.ties,
              n.false_ties, n.missed);
  return n;
}

// Each variant disputes pixels whose exact answer is a tie (so the test checks something), no tie verdict is
// false and no pixel where both sides show a tied candidate goes without one.
TEST(RefereeTies, NoFalseTieOnThePixelCentreGrid) {
  const Variant variants[] = {
      {"edge-functions=float", [](RenderOptions& o) { o.edge_functions = EdgeFunctions::Float; },
       [](RenderOptions&) {}},
      {"precision=float", [](RenderOptions& o) { o.precision = Precision::Float; },
       [](RenderOptions& o) { o.precision = Precision::Float; }},
      {"precision=float ray-triangle=moller",
       [](RenderOptions& o) {
         o.precision = Precision::Float;
         o.ray_triangle = RayTriangleMethod::MollerTrumbore;
       },
       [](RenderOptions& o) {
         o.precision = Precision::Float;
         o.ray_triangle = RayTriangleMethod::MollerTrumbore;
       }},
  };
  for (const Variant& v : variants) {
    TieCount n = check_ties(v);
    EXPECT_GT(n.on_ties, 0) << v.name;
    EXPECT_EQ(n.false_ties, 0) << v.name;
    EXPECT_EQ(n.missed, 0) << v.name;
  }
}

}  // namespace
}  // namespace rastray
