#include "viewer/probe_view.h"

#include <imgui.h>
#include <cmath>

#include "common/image/image_io.h"

namespace rastray::viewer {

namespace {
std::string primitive_name(uint32_t prim, const Scene* scene) {
  if (prim == kNoPrim) return "none";
  if (scene && prim >= scene->triangles.size())
    return std::to_string(prim) + " (sphere " + std::to_string(prim - scene->triangles.size()) + ")";
  return std::to_string(prim) + " (triangle)";
}

void edges(const EdgeProbe& e, const Scene* scene) {
  if (e.prim == kNoPrim) {
    ImGui::TextUnformatted("no triangle's edge functions cover this centre");
    return;
  }
  ImGui::Text("triangle    %s, raster #%lld", primitive_name(e.prim, scene).c_str(), (long long)e.triangle);
  ImGui::Text("edge values (inside >= 0; 0 counts on top-left edges)");
  if (e.subpixel_bits > 0)
    ImGui::Text("  fixed point: 1/%d px grid, values in 1/%d px^2", 1 << e.subpixel_bits, 1 << (2 * e.subpixel_bits));
  for (int i = 0; i < 3; ++i) {
    ImGui::Text("  e%d = %+.6g  (edge v%d-v%d%s)", i, e.edge[i], (i + 1) % 3, (i + 2) % 3,
                e.tie_inside[i] ? ", top-left" : "");
    // Too close to 0 to trust: the loop asked the raycaster's exact question (docs/conventions.md).
    if (e.decided_exactly[i])
      ImGui::Text("       within rounding of 0: decided exactly, %s", e.exact_inside[i] ? "inside" : "outside");
  }
  double b0 = 1 - e.bary.x - e.bary.y;
  ImGui::Text("barycentrics  %.5f %.5f %.5f", b0, e.bary.x, e.bary.y);
  ImGui::Text("depth (1/z interpolated) %.7g", e.depth);
  ImGui::Text("covering triangles  %d (each a depth test)", e.covering);
}

// The render's own counts at the pixel: "cost: primary 12 tests, 9 nodes; shadow 4 tests, 3 nodes".
std::string cost_words(const PixelProbe& p) {
  auto count = [&](CostKind k) { return p.cost[size_t(k)].value_or(0); };
  auto has = [&](CostKind k) { return p.cost[size_t(k)].has_value(); };
  std::string out;
  auto add = [&](const char* what, CostKind tests, CostKind nodes, const char* tests_word) {
    if (!has(tests) && !has(nodes)) return;
    out += (out.empty() ? "" : "; ") + std::string(what) + " " + std::to_string(count(tests)) + " " + tests_word;
    if (has(nodes)) out += ", " + std::to_string(count(nodes)) + " nodes";
  };
  add("primary", CostKind::PrimaryTests, CostKind::PrimaryNodes, "tests");
  add("shadow", CostKind::ShadowTests, CostKind::ShadowNodes, "tests");
  if (has(CostKind::EdgeTests))
    out += (out.empty() ? "" : "; ") + std::to_string(count(CostKind::EdgeTests)) + " edge tests";
  if (has(CostKind::DepthTests))
    out += (out.empty() ? "" : "; ") + std::to_string(count(CostKind::DepthTests)) + " depth tests";
  return out;
}

void ray(const RayProbe& r, const Scene* scene, bool bvh) {
  if (r.hit) {
    ImGui::Text("closest hit %s", primitive_name(r.prim, scene).c_str());
    ImGui::Text("t = %.9g   depth %.7g", r.t, r.depth);
    if (scene && r.prim < scene->triangles.size())
      ImGui::Text("barycentrics  %.5f %.5f %.5f", 1 - r.bary.x - r.bary.y, r.bary.x, r.bary.y);
  } else {
    ImGui::TextUnformatted("the ray hits nothing between near and far");
  }
  if (bvh)
    // The render's own walk: its 8-wide nodes, fewer than the binary boxes the structure overlay draws.
    ImGui::Text("tested %llu primitives in %llu nodes of the 8-wide BVH (the render's path)",
                (unsigned long long)r.primitives_tested, (unsigned long long)r.nodes_visited);
  else
    ImGui::Text("tested %llu primitives (every one)", (unsigned long long)r.primitives_tested);
}
// Each light's shadow test, in the loop's own terms.
void shadows(const std::vector<ShadowProbe>& list, const Scene* scene) {
  for (const ShadowProbe& s : list) {
    if (!s.tested) {
      ImGui::Text("light %d: no shadow test (faces away, or casts no shadow)", s.light);
      continue;
    }
    const char* verdict = s.lit ? "lit" : "in shadow";
    if (s.by_ray) {
      ImGui::Text("light %d: shadow ray, %s", s.light, verdict);
      // Its origin: off by the error bound, or the hit point rounded to float (epsilon's rule); t runs from
      // 0 at the origin to 1 at the light.
      ImGui::Text("  starts %.3g from the surface point; t in [%.3g, %.6g] of the way", s.offset, s.t_min, s.t_max);
      if (s.occluder != kNoPrim)
        ImGui::Text("  nearest occluder %s at t = %.6g", primitive_name(s.occluder, scene).c_str(), s.hit_t);
      else
        ImGui::TextUnformatted("  nothing between the surface and the light");
    } else if (s.face >= 0) {
      ImGui::Text("light %d: shadow map, %s", s.light, verdict);
      ImGui::Text("  face %d, texel (%d, %d): stored %.7g", s.face, s.texel_x, s.texel_y, s.stored);
      ImGui::Text("  compared %.7g <= stored x (1 + %.2g)?", s.compared, s.bias);
      ImGui::Text("  looked up %.2f texels (%.3g) off the surface", s.normal_offset_texels, s.normal_offset);
    } else {
      ImGui::Text("light %d: shadow map, lit (nothing in that face's view)", s.light);
    }
  }
}
}  // namespace

void draw_probe(const PixelProbe& p, const Scene* scene, ImFont* mono) {
  ImGui::SameLine();
  ImGui::TextWrapped(" %s  pixel (%d, %d)", p.renderer.c_str(), p.x, p.y);
  ImGui::PushFont(mono);
  ImGui::PushTextWrapPos(0.0f);  // every line wraps in its column: nothing cut at 1280x720
  glm::u8vec3 c(srgb_encode(p.color.r), srgb_encode(p.color.g), srgb_encode(p.color.b));
  if (p.prim == kNoPrim)
    ImGui::Text("frame: miss   colour %d %d %d", c.r, c.g, c.b);
  else
    ImGui::Text("frame: depth %.7g  prim %u  colour %d %d %d", p.depth, p.prim, c.r, c.g, c.b);
  if (p.edges) edges(*p.edges, scene);
  if (p.ray) ray(*p.ray, scene, p.ray->through_bvh);
  shadows(p.shadows, scene);
  std::string cost = cost_words(p);
  if (!cost.empty()) ImGui::TextWrapped("cost: %s", cost.c_str());
  if (!p.note.empty()) ImGui::TextDisabled("%s", p.note.c_str());
  ImGui::PopTextWrapPos();
  ImGui::PopFont();
}

}  // namespace rastray::viewer
