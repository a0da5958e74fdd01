// No false ties: wherever compare's referee says "tie", the two sides must both show a primitive that the
// exact answer really ties at that pixel. Checked by brute force in exact rational arithmetic (GMP), with
// nothing of the referee's own code: the pixel's camera ray (the raycaster's double ray, the referee's input)
// and every triangle near it as rationals, the triangles the ray touches at its front-most exact hit, and the
// first hit of the ray turned by 2^-300 of its length in 32 directions around it (a tie rule can give a ray exactly on an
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
#include "renderers/side_description.h"
#include "renderers/renderers.h"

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

// Does the ray o + t d meet the closed triangle, and where (t exactly)? Edge signs det[a - o, b - o, d].
std::optional<Q> touch(const QVec& o, const QVec& d, const std::array<QVec, 3>& p) {
  int pos = 0, neg = 0;
  for (int k = 0; k < 3; ++k) {
    Q e = dot(cross(sub(p[k], o), sub(p[(k + 1) % 3], o)), d);
    pos += e > 0, neg += e < 0;
  }
  if ((pos > 0 && neg > 0) || pos + neg == 0) return std::nullopt;
  QVec n = cross(sub(p[1], p[0]), sub(p[2], p[0]));
  Q den = dot(n, d);
  if (den == 0) return std::nullopt;
  return dot(n, sub(p[0], o)) / den;
}

// The primitives a tie rule can give pixel (x, y): kNoPrim for the background.
std::set<uint32_t> tied_by_brute_force(const Scene& s, const CameraFrame& cam, int x, int y) {
  const PrimaryRay pr = primary_ray(cam, x, y);
  const glm::dvec3 o = pr.ray.origin, d = pr.ray.dir;
  // Only triangles the ray passes within 1e-6 (relative) of: a 2^-40 turn cannot reach any other.
  std::vector<std::pair<uint32_t, std::array<QVec, 3>>> near;
  for (uint32_t t = 0; t < s.triangles.size(); ++t) {
    glm::dvec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = glm::dvec3(s.positions[s.triangles[t].v[k]]);
    bool out = false;
    for (int k = 0; k < 3 && !out; ++k) {
      glm::dvec3 a = p[k] - o, b = p[(k + 1) % 3] - o;
      double e = glm::dot(glm::cross(a, b), d), scale = glm::length(a) * glm::length(b) * glm::length(d);
      for (int m = 0; m < 3 && !out; ++m) {
        glm::dvec3 a2 = p[m] - o, b2 = p[(m + 1) % 3] - o;
        double e2 = glm::dot(glm::cross(a2, b2), d);
        out = (e > 1e-6 * scale && e2 < -1e-6 * scale);
      }
    }
    if (!out) near.push_back({t, {q(p[0]), q(p[1]), q(p[2])}});
  }
  const QVec qo = q(o), qd = q(d);
  const Q t_min(pr.t_min), t_max(pr.t_max);
  std::set<uint32_t> tied;
  // The front-most exact touch of the ray itself, and every triangle touched there.
  auto first = [&](const QVec& dir, std::set<uint32_t>& into) {
    std::optional<Q> best;
    std::vector<std::pair<uint32_t, Q>> hits;
    for (const auto& [t, p] : near)
      if (std::optional<Q> h = touch(qo, dir, p); h && *h > t_min && *h < t_max) hits.push_back({t, *h});
    for (const auto& h : hits) best = !best || h.second < *best ? h.second : *best;
    if (!best) into.insert(kNoPrim);
    for (const auto& h : hits)
      if (h.second == *best) into.insert(h.first);
  };
  first(qd, tied);
  // The ray turned by 2^-40 (relative) toward 32 directions of the image plane.
  const double pi = std::acos(-1.0);
  // The turn: 2^-300 of the direction. Checked below to be small enough: it flips no edge determinant that is
  // not exactly zero (|det| > turn * |d| * |(a - o) x (b - o)|_1 for every edge near the ray).
  static const Q kTurn = [] {
    Q e(1);
    for (int k = 0; k < 300; ++k) e /= 2;
    return e;
  }();
  const Q turn_length = Q(glm::length(d)) * kTurn;
  for (const auto& [t, p] : near)
    for (int k = 0; k < 3; ++k) {
      QVec c = cross(sub(p[k], qo), sub(p[(k + 1) % 3], qo));
      Q e = dot(c, qd), c1 = abs(c.x) + abs(c.y) + abs(c.z);
      EXPECT_TRUE(e == 0 || abs(e) > turn_length * c1) << "pixel (" << x << ", " << y << "): the turn is too large";
    }
  for (int k = 0; k < 32; ++k) {
    double angle = 2 * pi * (k + 0.37) / 32;
    glm::dvec3 turn = std::cos(angle) * cam.right + std::sin(angle) * cam.up;
    QVec qt = q(turn);
    first({qd.x + turn_length * qt.x, qd.y + turn_length * qt.y, qd.z + turn_length * qt.z}, tied);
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
  std::printf("%s: %d disputed pixels on exact ties; %d tie verdicts, %d false, %d missed\n", v.name, n.on_ties,
              n.ties, n.false_ties, n.missed);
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
