// The exact answer a student's image is graded against. At every pixel the referee (compare/referee.h) says
// which primitive the pixel's camera ray meets first, exactly, with the loops' tie rule; the exact shadow
// rays (compare/shadow_truth.h) say which lights reach that point; rastray's one shading function colours it.
// No renderer of rastray's is trusted for the answer: the grade stands on the referee alone.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "cli/grade/rendition.h"
#include "common/scene/scene.h"
#include "common/shading/render_options.h"
#include "common/shading/surface.h"
#include "compare/referee.h"
#include "compare/shadow_truth.h"

namespace rastray::cli::grade {

// Shades primitive `prim` where pixel (x, y)'s camera ray meets it, as every rastray loop shades a visible point.
class PixelShader {
 public:
  PixelShader(const Scene& scene, const RenderOptions& options);
  struct Shaded {
    bool hit = false;  // the ray meets prim within the near and far planes
    glm::vec3 linear{0};
    float depth = kNoDepth;
    uint8_t facing = 0;  // bit l: light l is in front of the surface there (n . l > 0) and casts shadows
  };
  // Lights whose bit is set in `blocked` are treated as blocked.
  Shaded shade(int x, int y, uint32_t prim, uint8_t blocked) const;
  // The lights the exact shadow rays (compare/shadow_truth.h) find blocked from prim's point at pixel (x, y).
  uint8_t exact_blocked(int x, int y, uint32_t prim) const;
  // shade() with the exact shadows; `blocked` gets the lights found blocked that the surface faces.
  Shaded shade_exactly(int x, int y, uint32_t prim, uint8_t& blocked) const;

 private:
  // Where pixel (x, y)'s camera ray meets prim (a triangle's plane beyond its edges too), as the loops build it.
  std::optional<SurfaceHit> surface(int x, int y, uint32_t prim) const;
  uint8_t blocked_at(const SurfaceHit& surface) const;
  Shaded shade_surface(const SurfaceHit& surface, uint8_t blocked) const;

  const Scene& scene_;
  RenderOptions options_;
  CameraFrame cam_;
  geometry::RayTriangleTest test_;
  ShadowTruth shadows_;
};

struct Truth {
  Rendition answer;  // the exact first hit's primitive, its colour with the exact shadows, its depth
  std::vector<ExactHit> exact;  // per pixel: the referee's answer, with its tie candidates
  std::vector<uint8_t> facing;  // per pixel: PixelShader::Shaded::facing of the visible point
};

// Every pixel of `scene`'s camera; `options` give the shading's texture filter and the worker threads.
Truth exact_truth(const Scene& scene, const RenderOptions& options);
// The exact first hit in `visible` (a scene variant with the same primitive ids, scene_variants.h), shaded in
// `shading` with its exact shadows: what a loop shows that draws `visible` but shades and shadows the scene.
Truth exact_truth(const Scene& visible, const Scene& shading, const RenderOptions& options);

}  // namespace rastray::cli::grade
