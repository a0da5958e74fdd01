// Helpers the glref tests share: why two frames differ where they do, in the raster's own screen geometry.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/image/image_io.h"
#include "common/scene/scene.h"
#include "common/shading/drawn_triangles.h"
#include "raster/triangle_setup.h"

namespace rastray::test {

// llvmpipe snaps vertices to 1/256 pixel (8 subpixel bits), moving an edge by up to sqrt(2)/512 ~ 0.0028 px
// at a pixel centre: a centre closer than that to an edge may land on either side. 1/256 px with margin.
inline constexpr double kSnapBand = 1.0 / 256.0;

// The raster's screen triangles of a scene, to measure how far a pixel centre is from their edges.
class ScreenEdges {
 public:
  ScreenEdges(const Scene& scene, const RenderOptions& options) : cam_(scene.camera) {
    triangles_ = raster_triangles(scene, cam_, options);
    screen_.resize(triangles_.size());
    made_.resize(triangles_.size());
    for (size_t i = 0; i < triangles_.size(); ++i)
      made_[i] = raster::setup_triangle(triangles_[i], uint32_t(i), cam_, screen_[i].data());
  }

  // Distance in pixels from the centre of (x, y) to the nearest edge segment of a triangle drawing one of
  // the given prim ids (kNoPrim: any); +inf when none is near.
  double distance_to_edge(int x, int y, uint32_t prim_a, uint32_t prim_b) const {
    glm::dvec2 p(x + 0.5, y + 0.5);
    double best = INFINITY;
    for (size_t t = 0; t < triangles_.size(); ++t) {
      uint32_t prim = triangles_[t].prim;
      bool wanted = (prim_a == kNoPrim && prim_b == kNoPrim) || prim == prim_a || prim == prim_b;
      if (!wanted) continue;
      for (int k = 0; k < made_[t]; ++k) {
        const raster::ScreenTriangle& s = screen_[t][k];
        if (x < s.x0 - 1 || x > s.x1 + 1 || y < s.y0 - 1 || y > s.y1 + 1) continue;
        for (int e = 0; e < 3; ++e) best = std::min(best, segment_distance(p, s.s[(e + 1) % 3], s.s[(e + 2) % 3]));
      }
    }
    return best;
  }

 private:
  static double segment_distance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    glm::dvec2 d = b - a;
    double u = glm::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0, 1.0);  // nearest point a + u d
    return glm::length(p - (a + u * d));
  }
  CameraFrame cam_;
  std::vector<RasterTriangle> triangles_;
  std::vector<std::array<raster::ScreenTriangle, 2>> screen_;
  std::vector<int> made_;
};

// Relative depth differences over the pixels both frames see on the same primitive.
struct SamePrimDepth {
  size_t pixels = 0;
  double mean = 0, max = 0;
};
inline SamePrimDepth same_prim_depth(const FrameBuffer& a, const FrameBuffer& b) {
  SamePrimDepth s;
  double sum = 0;
  for (size_t i = 0; i < a.prim.size(); ++i) {
    if (a.prim[i] == kNoPrim || a.prim[i] != b.prim[i]) continue;
    double da = a.depth[i], db = b.depth[i];
    double rel = std::fabs(da - db) / std::max(std::fabs(da), std::fabs(db));
    sum += rel;
    s.max = std::max(s.max, rel);
    ++s.pixels;
  }
  s.mean = s.pixels ? sum / double(s.pixels) : 0;
  return s;
}

// Fraction of pixels whose 8-bit sRGB colours differ by more than `levels` in some channel.
inline double color_differing_fraction(const FrameBuffer& a, const FrameBuffer& b, int levels) {
  Image8 ia = encode_srgb(a), ib = encode_srgb(b);
  size_t n = 0;
  for (size_t i = 0; i < size_t(ia.width) * ia.height; ++i) {
    bool differs = false;
    for (int c = 0; c < 3; ++c) differs = differs || std::abs(int(ia.rgb[i * 3 + c]) - int(ib.rgb[i * 3 + c])) > levels;
    n += differs;
  }
  return double(n) / double(size_t(ia.width) * ia.height);
}

// The GL renderer string from a run's notes ("GL_RENDERER llvmpipe (...); GL_VERSION ...").
inline bool is_llvmpipe(const std::vector<std::string>& notes) {
  for (const std::string& n : notes)
    if (n.rfind("GL_RENDERER ", 0) == 0) return n.find("llvmpipe") != std::string::npos;
  return false;
}

}  // namespace rastray::test
