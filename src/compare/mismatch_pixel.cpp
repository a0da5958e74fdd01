#include "compare/mismatch_pixel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "common/image/srgb.h"
#include "compare/depth_bound.h"

namespace rastray {

int color_difference(const glm::vec3& a, const glm::vec3& b) {
  int m = 0;
  for (int k = 0; k < 3; ++k) m = std::max(m, std::abs(int(srgb_encode(a[k])) - int(srgb_encode(b[k]))));
  return m;
}

namespace {

constexpr double kTieRelative = 1e-6;  // "the same depth" for two surfaces: float rounding x 8

using ScreenTriangle = std::array<glm::dvec2, 3>;

// Triangle `t` on the screen, projected as the rasterizer projects it (raster/triangle_setup.cpp), so its
// edges are the rasterizer's to the last bit; nothing for a curved surface or a triangle the near plane clips
// (the rasterizer draws the clipped polygon's edges then).
std::optional<ScreenTriangle> screen_triangle(const Scene& scene, const CameraFrame& cam, uint32_t t) {
  if (t >= scene.triangles.size()) return std::nullopt;
  ScreenTriangle s;
  const double sx = cam.width * 0.5, sy = cam.height * 0.5;
  for (int k = 0; k < 3; ++k) {
    glm::dvec3 e = cam.to_eye(glm::dvec3(scene.positions[scene.triangles[t].v[k]]));
    double z = -e.z;
    if (!(z > cam.near_plane)) return std::nullopt;
    s[k] = {(e.x / (z * cam.tan_half_fovy * cam.aspect) + 1.0) * sx, (1.0 - e.y / (z * cam.tan_half_fovy)) * sy};
  }
  return s;
}

// A sphere, torus, cylinder or capsule.
bool is_curved(const Scene& scene, uint32_t prim) { return prim != kNoPrim && prim >= scene.triangles.size(); }

// "Near the deciding edge": within 1/16 px, the snapping of the coarsest edge variant (fixed4: a vertex moves
// by up to 1/32 px) and far above any rounding of the double or float edge functions at these frame sizes.
constexpr double kEdgeNear = 1.0 / 16;

// Distance on the screen from c to the nearest edge of s.
double edge_distance(const ScreenTriangle& s, const glm::dvec2& c) {
  double best = INFINITY;
  for (int k = 0; k < 3; ++k) {
    glm::dvec2 a = s[k], ab = s[(k + 1) % 3] - a;
    double len2 = glm::dot(ab, ab);
    double u = len2 > 0 ? std::clamp(glm::dot(c - a, ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, glm::length(c - (a + u * ab)));
  }
  return best;
}

bool near_an_edge_of(const PixelContext& k, uint32_t prim, int x, int y) {
  if (prim == kNoPrim) return false;
  std::optional<ScreenTriangle> s = screen_triangle(k.scene, k.cam, prim);
  return s && edge_distance(*s, glm::dvec2(x + 0.5, y + 0.5)) <= kEdgeNear;
}

const SideDescription& side_of(const PixelContext& k, int side) { return side == 0 ? k.sides.left : k.sides.right; }

// Does side w's tessellation tell it apart from the other side? Not when both draw the same triangles
// (shading/drawn_triangles.h: raster and gl at the same levels): then something else differs between them.
bool tessellation_differs(const PixelContext& k, int w) {
  const SideDescription &s = side_of(k, w), &other = side_of(k, 1 - w);
  const bool same_triangles = other.tessellates() && other.options.tessellation == s.options.tessellation &&
                              other.options.sphere_segments == s.options.sphere_segments;
  return s.tessellates() && !same_triangles;
}

// Why side `w` (0 left, 1 right), showing no candidate of the exact answer `truth`, got it wrong. First which
// decision: a false hit (the ray does not meet what it shows), a miss (it shows nothing), or an order (the ray
// meets what it shows, behind the truth); then the cause that decision has on that kind of side.
MismatchClass why_wrong(const PixelContext& k, const ExactHit& truth, int w, int x, int y, bool same_depth) {
  const SideDescription& s = side_of(k, w);
  const uint32_t shown = w == 0 ? k.a.prim[k.a.index(x, y)] : k.b.prim[k.b.index(x, y)];
  const bool order = shown != kNoPrim && truth.prim != kNoPrim && k.referee->covers(shown, x, y);
  const bool curved = is_curved(k.scene, shown) || is_curved(k.scene, truth.prim);
  // The primitive whose decision was wrong: what it shows (a false hit), what it missed, or the curved one.
  const uint32_t decided =
      !order ? (shown != kNoPrim ? shown : truth.prim) : (is_curved(k.scene, shown) ? shown : truth.prim);
  // Its tessellation, unless the other side draws the same triangles and this side moves them by float
  // vertices: then the float transform is what it does differently (checked below).
  if (curved && s.tessellates() && (tessellation_differs(k, w) || !s.float_vertices()))
    return MismatchClass::Tessellation;
  if (!order && (near_an_edge_of(k, shown, x, y) || near_an_edge_of(k, truth.prim, x, y)))
    return MismatchClass::EdgeRounding;
  if (order && same_depth) return MismatchClass::DepthRounding;
  if (s.float_vertices()) return MismatchClass::FloatTransform;
  if (order && s.depth_format()) return MismatchClass::DepthQuantization;
  // A curved surface decided wrong by a ray caster: its root finder's, unless only its float arithmetic differs.
  const bool curved_roots = is_curved(k.scene, decided) && s.kind == SideKind::RayCaster;
  if (curved_roots && k.sides.left.options.roots != k.sides.right.options.roots) return MismatchClass::RootFinding;
  if (s.float_arithmetic()) return MismatchClass::FloatArithmetic;
  if (curved_roots) return MismatchClass::RootFinding;
  // A raycaster's decisions away from edges and near-ties are exact: a primitive lost or gained is its traversal's.
  if (s.kind == SideKind::RayCaster) return MismatchClass::Traversal;
  return MismatchClass::Other;
}

// Two different primitives, or one side none: the referee's answer, then why a wrong side missed it.
Judged judge_primitives(const PixelContext& k, int x, int y) {
  const size_t i = k.a.index(x, y);
  const uint32_t pa = k.a.prim[i], pb = k.b.prim[i];
  const bool ha = pa != kNoPrim, hb = pb != kNoPrim;
  const ExactHit truth = k.referee->first_hit(x, y);
  Judged j{MismatchClass::Other, verdict_of(truth, pa, pb),
           ha != hb ? Disagreement::Coverage : Disagreement::Primitive};
  if (ha != hb) {
    // Covered on one side only: the covering surface at a clip plane is the clipping's.
    const float z = ha ? k.a.depth[i] : k.b.depth[i];
    if (z <= k.cam.near_plane * (1 + 1e-3) || z >= k.cam.far_plane * (1 - 1e-3)) {
      j.c = MismatchClass::Clipping;
      return j;
    }
  }
  if (j.verdict == Verdict::Tie) {
    j.c = truth.edge_tie ? MismatchClass::FillRuleEdge : MismatchClass::DepthTie;
    return j;
  }
  const double da = k.a.depth[i], db = k.b.depth[i];
  const bool same_depth = ha && hb && std::abs(da - db) <= kTieRelative * std::max(std::abs(da), std::abs(db));
  for (int side = 0; side < 2; ++side)
    if (!truth.is_candidate(side == 0 ? pa : pb) && j.c == MismatchClass::Other)
      j.c = why_wrong(k, truth, side, x, y, same_depth);
  return j;
}

// Why side `w`'s depth of a primitive is off by more than its rounding: its tessellation or root finder on a
// curved surface, its float arithmetic (or float vertices) on a triangle or on the tessellation both draw.
MismatchClass why_depth_wrong(const PixelContext& k, int w, bool curved) {
  const SideDescription& s = side_of(k, w);
  if (curved && s.tessellates()) return MismatchClass::Tessellation;
  if (curved) return MismatchClass::RootFinding;
  if (s.float_vertices()) return MismatchClass::FloatTransform;
  if (s.float_arithmetic()) return MismatchClass::FloatArithmetic;
  return MismatchClass::Other;
}

// The same primitive on both sides: a disagreement only where the depths are further apart than both sides'
// rounding bounds and the reference's error; then a side off the exact depth by more than its bound is wrong.
std::optional<Judged> judge_depth(const PixelContext& k, int x, int y) {
  const size_t i = k.a.index(x, y);
  const uint32_t prim = k.a.prim[i];
  const std::optional<ExactDepth> e = k.referee->exact_depth(prim, x, y);
  if (!e) return std::nullopt;  // the ray misses this curved surface exactly, on both sides alike
  const bool curved = is_curved(k.scene, prim);
  const double ref = reference_depth_error(*e);
  const double ba = depth_rounding_bound(k.sides.left, *e, curved, k.cam) + ref;
  const double bb = depth_rounding_bound(k.sides.right, *e, curved, k.cam) + ref;
  const double da = k.a.depth[i], db = k.b.depth[i];
  if (!(std::abs(da - db) > ba + bb)) return std::nullopt;
  const bool wrong_a = !(std::abs(da - e->depth) <= ba), wrong_b = !(std::abs(db - e->depth) <= bb);
  Judged j{MismatchClass::Other, Verdict::BothWrong, Disagreement::Depth};
  if (!wrong_a) j.verdict = Verdict::LeftRight;
  if (!wrong_b) j.verdict = Verdict::RightRight;
  // Both off a curved surface that both draw as the same triangles: the tessellation is common to them,
  // what tells them apart is the other difference (gl's float vertices).
  const bool shared = curved && wrong_a && wrong_b && !tessellation_differs(k, 0);
  j.c = why_depth_wrong(k, wrong_a ? 0 : 1, curved && !shared);
  if (j.c == MismatchClass::Other && wrong_a && wrong_b) j.c = why_depth_wrong(k, 1, curved && !shared);
  if (j.c == MismatchClass::Other && shared) j.c = MismatchClass::Tessellation;
  return j;
}

}  // namespace

Judged judge_visibility(const PixelContext& k, int x, int y, bool& shadow) {
  const size_t i = k.a.index(x, y);
  const uint32_t pa = k.a.prim[i], pb = k.b.prim[i];
  shadow = false;
  if (pa == kNoPrim && pb == kNoPrim) return {};
  if (pa != pb) return judge_primitives(k, x, y);
  if (k.a.depth[i] != k.b.depth[i])
    if (std::optional<Judged> j = judge_depth(k, x, y)) return *j;
  shadow = color_difference(k.a.color[i], k.b.color[i]) > kColorSteps;
  return {};
}

}  // namespace rastray
