#include "common/scene/load/tinyobj_triangulation.h"

#include <cmath>
#include <limits>

namespace rastray {

namespace {

// W. R. Franklin's even-odd point in polygon, as tinyobjloader has it (float, in this operation order).
bool pnpoly(const float* vx, const float* vy, float tx, float ty) {
  bool c = false;
  for (int i = 0, j = 2; i < 3; j = i++) {
    if (((vy[i] > ty) != (vy[j] > ty)) && (tx < (vx[j] - vx[i]) * (ty - vy[i]) / (vy[j] - vy[i]) + vx[i])) c = !c;
  }
  return c;
}

// The two coordinate axes tinyobjloader clips in: those of the first corner whose cross product exceeds
// float epsilon, dropping its largest component (x unless y or z is strictly the largest).
std::array<int, 2> clipping_axes(std::span<const glm::vec3> v) {
  size_t n = v.size();
  std::array<int, 2> axes{1, 2};
  for (size_t k = 0; k < n; ++k) {
    const glm::vec3 &a = v[k], &b = v[(k + 1) % n], &c = v[(k + 2) % n];
    float e0x = b.x - a.x, e0y = b.y - a.y, e0z = b.z - a.z;
    float e1x = c.x - b.x, e1y = c.y - b.y, e1z = c.z - b.z;
    float cx = std::fabs(e0y * e1z - e0z * e1y);
    float cy = std::fabs(e0z * e1x - e0x * e1z);
    float cz = std::fabs(e0x * e1y - e0y * e1x);
    const float eps = std::numeric_limits<float>::epsilon();
    if (cx > eps || cy > eps || cz > eps) {
      if (!(cx > cy && cx > cz)) {
        axes[0] = 0;
        if (cz > cx && cz > cy) axes[1] = 1;
      }
      break;
    }
  }
  return axes;
}

std::vector<std::array<int, 3>> quad(std::span<const glm::vec3> v) {
  float e02x = v[2].x - v[0].x, e02y = v[2].y - v[0].y, e02z = v[2].z - v[0].z;
  float e13x = v[3].x - v[1].x, e13y = v[3].y - v[1].y, e13z = v[3].z - v[1].z;
  float sqr02 = e02x * e02x + e02y * e02y + e02z * e02z;
  float sqr13 = e13x * e13x + e13y * e13y + e13z * e13z;
  if (sqr02 < sqr13) return {{0, 1, 2}, {0, 2, 3}};
  return {{0, 1, 3}, {1, 2, 3}};
}

// tinyobjloader's ear clipping: try the corner after `guess`; skip it when its turn and the "area" (of
// the origin and the first two corners, not the face's) have opposite signs, or when another corner lies
// in it; give up after a full round without a cut.
std::vector<std::array<int, 3>> clip_ears(std::span<const glm::vec3> v) {
  std::array<int, 2> axes = clipping_axes(v);
  std::vector<int> remaining;
  for (int k = 0; k < int(v.size()); ++k) remaining.push_back(k);
  std::vector<std::array<int, 3>> out;
  size_t guess = 0, iterations_left = v.size(), previous = v.size();
  while (remaining.size() > 3 && iterations_left > 0) {
    size_t n = remaining.size();
    if (guess >= n) guess -= n;
    if (previous != n) {
      previous = n;
      iterations_left = n;
    } else {
      --iterations_left;
    }
    std::array<int, 3> ind;
    float vx[3], vy[3];
    for (int k = 0; k < 3; ++k) {
      ind[k] = remaining[(guess + k) % n];
      vx[k] = v[ind[k]][axes[0]];
      vy[k] = v[ind[k]][axes[1]];
    }
    float e0x = vx[1] - vx[0], e0y = vy[1] - vy[0], e1x = vx[2] - vx[1], e1y = vy[2] - vy[1];
    float cross = e0x * e1y - e0y * e1x;
    float area = (vx[0] * vy[1] - vy[0] * vx[1]) * 0.5f;
    if (cross * area < 0.0f) {
      guess += 1;
      continue;
    }
    bool overlap = false;
    for (size_t other = 3; other < n && !overlap; ++other) {
      const glm::vec3& t = v[remaining[(guess + other) % n]];
      overlap = pnpoly(vx, vy, t[axes[0]], t[axes[1]]);
    }
    if (overlap) {
      guess += 1;
      continue;
    }
    out.push_back(ind);
    remaining.erase(remaining.begin() + long((guess + 1) % n));
  }
  if (remaining.size() == 3) out.push_back({remaining[0], remaining[1], remaining[2]});
  return out;
}

}  // namespace

std::vector<std::array<int, 3>> tinyobj_triangles(std::span<const glm::vec3> corners) {
  if (corners.size() < 3) return {};
  if (corners.size() == 3) return {{0, 1, 2}};
  if (corners.size() == 4) return quad(corners);
  return clip_ears(corners);
}

}  // namespace rastray
