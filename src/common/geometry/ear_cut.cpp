#include "common/geometry/ear_cut.h"

#include "common/geometry/predicates.h"
#include "common/geometry/triangle2d.h"

namespace rastray::geometry {

namespace {
bool lex_less(const glm::dvec2& a, const glm::dvec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

// Does the ring vertex q (ring index k), at the position of the ear's corner c, take the boundary into
// the ear? It does when one of its ring neighbours lies strictly inside the corner's angle, between the
// ear's edges a -> c and c -> b (the ear wound w). A polygon touching itself at c (a keyhole's bridge)
// with its other edges outside the angle does not block the ear.
bool enters_corner(std::span<const glm::dvec2> poly, std::span<const int> ring, int m, int k, const glm::dvec2& a,
                   const glm::dvec2& c, const glm::dvec2& b, int w) {
  for (int r : {ring[(k + m - 1) % m], ring[(k + 1) % m]}) {
    const glm::dvec2& q = poly[r];
    if (orient2d(a, c, q) * w > 0 && orient2d(c, b, q) * w > 0) return true;
  }
  return false;
}

// Is any remaining vertex, other than the ear's own corners, inside the closed ear (prev, v, next)? A
// vertex at the same position as one of the corners blocks only if its edges run into the ear.
bool ear_blocked(std::span<const glm::dvec2> poly, std::span<const int> ring, int m, int ip, int iv, int in, int w) {
  const glm::dvec2 &p = poly[ring[ip]], &v = poly[ring[iv]], &n = poly[ring[in]];
  for (int k = 0; k < m; ++k) {
    if (k == ip || k == iv || k == in) continue;
    const glm::dvec2& q = poly[ring[k]];
    if (q == p) {
      if (enters_corner(poly, ring, m, k, n, p, v, w)) return true;
    } else if (q == v) {
      if (enters_corner(poly, ring, m, k, p, v, n, w)) return true;
    } else if (q == n) {
      if (enters_corner(poly, ring, m, k, v, n, p, w)) return true;
    } else if (point_in_triangle_2d(q, p, v, n)) {
      return true;
    }
  }
  return false;
}
}  // namespace

int polygon_winding(std::span<const glm::dvec2> poly) {
  size_t n = poly.size();
  if (n < 3) return 0;
  // The lexicographically lowest vertex is convex: its turn, against the nearest distinct neighbours,
  // has the polygon's winding (exact). It is flat only for a spike, where the shoelace sum decides.
  size_t lo = 0;
  for (size_t i = 1; i < n; ++i)
    if (lex_less(poly[i], poly[lo])) lo = i;
  size_t prev = (lo + n - 1) % n, next = (lo + 1) % n;
  while (prev != lo && poly[prev] == poly[lo]) prev = (prev + n - 1) % n;
  while (next != lo && poly[next] == poly[lo]) next = (next + 1) % n;
  if (int o = orient2d(poly[prev], poly[lo], poly[next])) return o;
  double area2 = 0;  // twice the signed area, shoelace
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec2 &a = poly[i], &b = poly[(i + 1) % n];
    area2 += a.x * b.y - a.y * b.x;
  }
  return area2 > 0 ? 1 : area2 < 0 ? -1 : 0;
}

int ear_cut(std::span<const glm::dvec2> poly, std::span<int> work, std::span<std::array<int, 3>> out) {
  int n = int(poly.size());
  if (n < 3) return 0;
  if (int(work.size()) < n || int(out.size()) < n - 2) return -1;
  int w = polygon_winding(poly);
  if (w == 0) w = 1;  // no area at all: every ear is flat, any order will do
  std::span<int> ring = work.first(n);  // the vertices not yet cut off, in polygon order
  for (int i = 0; i < n; ++i) ring[i] = i;
  int m = n, count = 0;
  auto cut = [&](int iv) {
    int ip = (iv + m - 1) % m, in = (iv + 1) % m;
    out[count++] = {ring[ip], ring[iv], ring[in]};
    for (int k = iv; k + 1 < m; ++k) ring[k] = ring[k + 1];
    --m;
  };
  while (m > 3) {
    int ear = -1, flat = -1, any_convex = -1;
    for (int iv = 0; iv < m && ear < 0; ++iv) {
      int ip = (iv + m - 1) % m, in = (iv + 1) % m;
      int turn = orient2d(poly[ring[ip]], poly[ring[iv]], poly[ring[in]]) * w;
      if (turn > 0) {  // convex corner: an ear unless another vertex lies in it
        if (any_convex < 0) any_convex = iv;
        if (!ear_blocked(poly, ring, m, ip, iv, in, w)) ear = iv;
      } else if (turn == 0 && flat < 0) {
        flat = iv;  // collinear or repeated vertex: a zero-area ear, kept for last
      }
    }
    // A proper ear first; else a flat one; else (not simple) any convex corner; else the first vertex.
    cut(ear >= 0 ? ear : flat >= 0 ? flat : any_convex >= 0 ? any_convex : 0);
  }
  out[count++] = {ring[0], ring[1], ring[2]};
  return count;
}

}  // namespace rastray::geometry
