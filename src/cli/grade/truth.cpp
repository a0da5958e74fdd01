#include "cli/grade/truth.h"

#include "common/image/srgb.h"
#include "common/shading/primitive_hit.h"
#include "common/shading/shading.h"
#include "common/util/parallel.h"

namespace rastray::cli::grade {

namespace {

// Where the ray meets triangle prim's plane, with its barycentrics: a pixel whose centre lies exactly on the
// triangle's edge, which the tie rule gives to its neighbour, still has a point on this triangle (a variant
// without the tie rule shows it there).
std::optional<PrimitiveHit> plane_hit(const Scene& scene, uint32_t prim, const PrimaryRay& r) {
  const Triangle& tri = scene.triangles[prim];
  const glm::dvec3 p0 = scene.positions[tri.v[0]], p1 = scene.positions[tri.v[1]], p2 = scene.positions[tri.v[2]];
  const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
  const double facing = glm::dot(n, r.ray.dir);
  if (facing == 0) return std::nullopt;
  const double t = glm::dot(p0 - r.ray.origin, n) / facing;
  if (!(t > r.t_min && t < r.t_max)) return std::nullopt;
  const glm::dvec3 p = r.ray.origin + t * r.ray.dir;
  const double area = glm::dot(n, n);  // barycentrics as signed sub-areas over the whole
  return PrimitiveHit{prim, t, glm::dot(glm::cross(p - p0, p2 - p0), n) / area,
                      glm::dot(glm::cross(p1 - p0, p - p0), n) / area};
}

}  // namespace

PixelShader::PixelShader(const Scene& scene, const RenderOptions& options)
    : scene_(scene),
      options_(options),
      cam_(scene.camera),
      test_{RayTriangleMethod::Watertight, Precision::Double, options.roots},
      shadows_(scene) {}

std::optional<SurfaceHit> PixelShader::surface(int x, int y, uint32_t prim) const {
  const PrimaryRay r = primary_ray(cam_, x, y);
  auto hit = intersect_primitive(scene_, test_, prim, r.ray, r.t_min, r.t_max);
  if (!hit && scene_.is_triangle(prim)) hit = plane_hit(scene_, prim, r);
  if (!hit) return std::nullopt;
  return surface_at(scene_, *hit, r.ray, cam_);
}

uint8_t PixelShader::blocked_at(const SurfaceHit& surface) const {
  uint8_t blocked = 0;
  for (size_t l = 0; l < scene_.lights.size() && l < 8; ++l)
    if (scene_.lights[l].casts_shadows && shadows_.blocked(surface, l)) blocked |= uint8_t(1u << l);
  return blocked;
}

uint8_t PixelShader::exact_blocked(int x, int y, uint32_t prim) const {
  // The plane's point: the referee has decided the primitive, even where the ray meets its edge exactly.
  const std::optional<SurfaceHit> surface = this->surface(x, y, prim);
  return surface ? blocked_at(*surface) : 0;
}

PixelShader::Shaded PixelShader::shade_exactly(int x, int y, uint32_t prim, uint8_t& blocked) const {
  const std::optional<SurfaceHit> surface = this->surface(x, y, prim);
  blocked = surface ? blocked_at(*surface) : 0;
  Shaded s = surface ? shade_surface(*surface, blocked) : Shaded{};
  blocked &= s.facing;  // as the loops record it: only lights the surface faces
  return s;
}

PixelShader::Shaded PixelShader::shade(int x, int y, uint32_t prim, uint8_t blocked) const {
  const std::optional<SurfaceHit> surface = this->surface(x, y, prim);
  return surface ? shade_surface(*surface, blocked) : Shaded{};
}

PixelShader::Shaded PixelShader::shade_surface(const SurfaceHit& surface, uint8_t blocked) const {
  Shaded s;
  std::vector<float> visible(scene_.lights.size(), 1.0f);
  for (size_t l = 0; l < visible.size(); ++l) {
    const glm::vec3 to_light = scene_.lights[l].position - surface.position;
    if (l < 8 && scene_.lights[l].casts_shadows && glm::dot(surface.normal, to_light) > 0) s.facing |= uint8_t(1u << l);
    if (l < 8 && (blocked >> l & 1)) visible[l] = 0.0f;
  }
  s.hit = true;
  s.linear = rastray::shade(scene_, surface, cam_.eye, visible, options_.texture_filter);
  s.depth = float(surface.depth);
  return s;
}

Truth exact_truth(const Scene& scene, const RenderOptions& options) { return exact_truth(scene, scene, options); }

Truth exact_truth(const Scene& visible, const Scene& shading, const RenderOptions& options) {
  const Camera& c = visible.camera;
  const CameraFrame cam(c);
  const VisibilityReferee referee(visible, cam);
  const PixelShader shader(shading, options);
  const size_t pixels = size_t(c.width) * c.height;
  Truth t;
  t.exact.resize(pixels);
  t.facing.assign(pixels, 0);
  FrameBuffer frame(c.width, c.height, shading.background);
  parallel_for(pixels, size_t(c.width), resolve_threads(options.threads), [&](size_t i0, size_t i1, int) {
    for (size_t i = i0; i < i1; ++i) {
      const int x = int(i % size_t(c.width)), y = int(i / size_t(c.width));
      t.exact[i] = referee.first_hit(x, y);
      const uint32_t prim = t.exact[i].prim;
      if (prim == kNoPrim) continue;
      uint8_t blocked = 0;
      PixelShader::Shaded s = shader.shade_exactly(x, y, prim, blocked);
      frame.prim[i] = prim;
      frame.shadowed[i] = blocked;
      t.facing[i] = s.facing;
      if (!s.hit) continue;  // the referee's closed triangle, the loops' open one: an edge exactly (colour stays)
      frame.color[i] = s.linear;
      frame.depth[i] = s.depth;
    }
  });
  t.answer = rendition_of(frame);
  return t;
}

}  // namespace rastray::cli::grade
