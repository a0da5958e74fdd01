#include "cli/grade/hypotheses.h"

#include <cmath>
#include <numbers>

#include "cli/grade/scene_variants.h"
#include "common/image/srgb.h"
#include "renderers/renderers.h"

namespace rastray::cli::grade {

namespace {

const std::vector<Hypothesis> kHypotheses = {
    {"y_flip", "the image is upside down",
     "Row 0 of a PNG is the top row. Your image holds row y of the exact image in row height - 1 - y: the "
     "rows were written bottom-up (y up, as in normalized device coordinates, instead of y down).",
     "the exact image, rows reversed", LoopKind::Any},
    {"half_pixel", "pixel centres off by half a pixel",
     "A pixel is sampled at its centre, (x + 0.5, y + 0.5). Your loop sampled (x, y), the pixel's top-left "
     "corner, so every edge in the image moved by half a pixel.",
     "the camera widened by one pixel each way, sampled at the corners", LoopKind::Any},
    {"no_top_left", "no top-left rule",
     "This pixel's centre lies exactly on an edge. The convention gives it to the triangle that contains the "
     "point moved an infinitesimal step right (then down): the top-left rule. Your test counted the edge for "
     "both triangles (or neither), so the depth test or the loop order chose instead.",
     "raster --no-top-left", LoopKind::Any},
    {"float_edges", "edge functions in float",
     "Your edge functions were evaluated in float: near an edge their rounding put the pixel centre on the "
     "wrong side. Evaluate them in double, from the same vertex for both triangles of an edge.",
     "raster --edge-functions float", LoopKind::Raster},
    {"affine", "affine instead of perspective-correct interpolation",
     "You interpolated uv (or normals) linearly in screen space. Under perspective the attributes are linear "
     "in the triangle, not on the screen: interpolate a/w and 1/w and divide.",
     "raster --affine", LoopKind::Raster},
    {"float_depth", "float depth buffer (z-fighting)",
     "Two surfaces are so close that their window depths z = f/(f-n) (1 - n/d) round to the same float, and "
     "the surface drawn first kept the pixel. The exact depths are different; compare eye depth in double.",
     "raster --depth-format float", LoopKind::Raster},
    {"int24_depth", "24-bit integer depth buffer (z-fighting)",
     "Two surfaces are so close that their window depths fall into the same 24-bit step, and the surface "
     "drawn first kept the pixel. The exact depths are different; compare eye depth in double.",
     "raster --depth-format int24", LoopKind::Raster},
    {"no_near_clip", "no near-plane clipping",
     "A triangle that crosses the near plane must be cut there and the part in front drawn. Your loop dropped "
     "the whole triangle (or drew the part nearer than the near plane too). Clip it against the near plane "
     "in eye space, or test each pixel's ray from t = near / (d . forward).",
     "the exact image with the triangles crossing the near plane dropped, or with no near plane", LoopKind::Raster},
    {"back_face_culled", "back faces culled in a two-sided scene",
     "This triangle is seen from behind (wound clockwise as seen from the eye), and your loop skipped it. "
     "The scene is two-sided: every triangle is drawn from both sides, its normal turned to face the viewer.",
     "the exact image without the triangles seen from behind", LoopKind::Any},
    {"shadow_acne", "shadow acne: the surface shadows itself",
     "The point is lit, but your shadow ray hit the surface it starts on: it started at the point with no "
     "offset (or one too small for the point's rounding), so rounding put its start just below the surface.",
     "the exact image with the lights this surface faces blocked", LoopKind::Any},
    {"last_hit", "keeps the last hit, not the closest",
     "Your raycaster's inner loop replaced the pixel's hit with every primitive it hit, closer or not, so the "
     "last one in primitive order won. Compare t with the closest so far and keep the smaller.",
     "raytrace-naive --slip last-hit", LoopKind::Raytrace},
    {"no_depth_write", "never writes depth",
     "Your rasterizer's depth test compared against a depth nobody wrote, so every triangle passed and the "
     "last one drawn over the pixel won. Write the new depth when the test passes.",
     "raster-naive --slip no-depth-write", LoopKind::Raster},
};

Rendition render(const std::string& renderer, const Scene& scene, const RenderOptions& options) {
  return rendition_of(render_with(renderer, scene, options).frame);
}

// The truth, with the variant's pixels wherever the variant differs from its renderer's default. A variant of
// visibility (`recolour`) changes which primitive a pixel shows: that primitive is then shaded there as the
// truth shades, with the exact shadows, so the renderer's own shadow method (a shadow map) adds nothing.
Rendition variant_delta(const std::string& renderer, const Scene& scene, const RenderOptions& base,
                        const RenderOptions& variant, const Truth& truth, bool recolour) {
  Rendition baseline = render(renderer, scene, base), v = render(renderer, scene, variant);
  const PixelShader shader(scene, base);
  Rendition out = truth.answer;
  for (size_t i = 0; i < out.pixels(); ++i) {
    if (v.prim[i] == baseline.prim[i] && v.colour(i) == baseline.colour(i)) continue;
    out.prim[i] = v.prim[i];
    out.depth[i] = v.depth[i];
    out.shadowed[i] = v.shadowed[i];
    glm::u8vec3 c = v.colour(i);
    if (recolour && v.prim[i] == kNoPrim)
      c = {srgb_encode(scene.background.r), srgb_encode(scene.background.g), srgb_encode(scene.background.b)};
    if (recolour && v.prim[i] != kNoPrim) {
      const int x = int(i % size_t(out.width)), y = int(i / size_t(out.width));
      uint8_t blocked = 0;
      PixelShader::Shaded s = shader.shade_exactly(x, y, v.prim[i], blocked);
      if (s.hit) {
        c = {srgb_encode(s.linear.r), srgb_encode(s.linear.g), srgb_encode(s.linear.b)};
        out.shadowed[i] = blocked;
      }
    }
    out.srgb.set(int(i % size_t(out.width)), int(i / size_t(out.width)), c);
  }
  return out;
}

// Pixels sampled at their corners (x, y): the camera one pixel wider and higher with the same pixel pitch has
// its centres exactly there (ndc' = 2 (x + 0.5) / (W + 1) - 1 scaled by tan' aspect' = tan (W + 1) / H).
Rendition corner_samples(const Scene& scene, const RenderOptions& options) {
  Scene wide = scene;
  Camera& c = wide.camera;
  const int w = c.width, h = c.height;
  const double t = std::tan(c.fovy_deg * std::numbers::pi / 360.0) * double(h + 1) / double(h);
  c.fovy_deg = 2.0 * std::atan(t) * 180.0 / std::numbers::pi;
  c.width = w + 1;
  c.height = h + 1;
  Rendition big = render("raytrace", wide, options), out;
  out.width = w;
  out.height = h;
  out.srgb = Image8(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t from = size_t(y) * size_t(w + 1) + size_t(x);
      out.prim.push_back(big.prim[from]);
      out.depth.push_back(big.depth[from]);
      out.shadowed.push_back(big.shadowed[from]);
      out.srgb.set(x, y, big.colour(from));
    }
  return out;
}

// One frame per set of shadow-casting lights: the truth, with those of the set that reach the point and that
// its surface faces blocked (at epsilon 0 rounding decides each point; this is the limit where it always does).
std::vector<Rendition> self_shadowed(const Scene& scene, const RenderOptions& options, const Truth& truth) {
  const PixelShader shader(scene, options);
  const int lights = int(std::min<size_t>(scene.lights.size(), 4));
  std::vector<Rendition> frames;
  for (unsigned set = 1; set < (1u << lights); ++set) {
    Rendition f = truth.answer;
    for (size_t i = 0; i < f.pixels(); ++i) {
      const uint8_t extra = uint8_t(set) & truth.facing[i] & uint8_t(~truth.answer.shadowed[i]);
      if (f.prim[i] == kNoPrim || extra == 0) continue;
      const int x = int(i % size_t(f.width)), y = int(i / size_t(f.width));
      PixelShader::Shaded s = shader.shade(x, y, f.prim[i], uint8_t(truth.answer.shadowed[i] | extra));
      if (!s.hit) continue;
      const glm::u8vec3 c(srgb_encode(s.linear.r), srgb_encode(s.linear.g), srgb_encode(s.linear.b));
      f.srgb.set(x, y, c);
      f.shadowed[i] = uint8_t(truth.answer.shadowed[i] | extra);
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

// The exact answer for the scene without `removed` (and with no near plane when `no_near`), shaded as the scene.
Rendition exact_without(const Scene& scene, const std::vector<uint32_t>& removed, const RenderOptions& options,
                        const Truth& truth) {
  if (removed.empty()) return truth.answer;
  return exact_truth(without_triangles(scene, removed), scene, options).answer;
}

std::vector<Rendition> near_clip_frames(const Scene& scene, const RenderOptions& options, const Truth& truth) {
  const std::vector<uint32_t> crossing = near_crossing_triangles(scene);
  if (crossing.empty()) return {truth.answer};
  // Dropped whole; or drawn unclipped, the near plane at a millionth of its distance (the shading's ray too).
  const Scene near_less = with_near_plane_scaled(scene, 1e-6);
  return {exact_without(scene, crossing, options, truth), exact_truth(near_less, near_less, options).answer};
}

std::vector<Rendition> frames_of(const Hypothesis& h, const Scene& scene, const RenderOptions& base,
                                 const Truth& truth) {
  RenderOptions v = base;
  const std::string_view k = h.key;
  if (k == "y_flip") return {flipped_rows(truth.answer)};
  if (k == "half_pixel") return {corner_samples(scene, base)};
  if (k == "shadow_acne") return self_shadowed(scene, base, truth);
  if (k == "no_near_clip") return near_clip_frames(scene, base, truth);
  if (k == "back_face_culled") return {exact_without(scene, back_facing_triangles(scene), base, truth)};
  std::string renderer = "raster";
  if (k == "no_top_left") v.top_left_rule = false;
  if (k == "float_edges") v.edge_functions = EdgeFunctions::Float;
  if (k == "affine") v.perspective_correct = false;
  if (k == "float_depth") v.depth_format = DepthFormat::Float;
  if (k == "int24_depth") v.depth_format = DepthFormat::Int24;
  if (k == "last_hit") v.slip = LoopSlip::LastHit, renderer = "raytrace-naive";
  if (k == "no_depth_write") v.slip = LoopSlip::NoDepthWrite, renderer = "raster-naive";
  return {variant_delta(renderer, scene, base, v, truth, k != "affine")};
}

}  // namespace

const std::vector<Hypothesis>& hypotheses() { return kHypotheses; }

const Hypothesis* hypothesis_named(std::string_view key) {
  for (const Hypothesis& h : kHypotheses)
    if (h.key == key) return &h;
  return nullptr;
}

std::vector<HypothesisFrames> render_hypotheses(const Scene& scene, const RenderOptions& options, const Truth& truth,
                                                LoopKind loop) {
  std::vector<HypothesisFrames> out;
  for (const Hypothesis& h : kHypotheses) {
    if (loop != LoopKind::Any && h.loop != LoopKind::Any && h.loop != loop) continue;
    out.push_back({&h, frames_of(h, scene, options, truth)});
  }
  return out;
}

}  // namespace rastray::cli::grade
