// The probe's facts, in short, for the projector layout: what the frame holds at the pixel, what the loop
// tested there, each light's shadow test. (The normal layout shows the full readout, probe_view.cpp.)
#include <cstdio>

#include "viewer/panel_facts.h"

namespace rastray::viewer {

namespace {
std::string g(double v, int digits = 4) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string primitive_words(uint32_t prim, const Scene* scene) {
  if (prim == kNoPrim) return "nothing";
  if (scene && prim >= scene->triangles.size()) return "sphere or shape " + std::to_string(prim);
  return "triangle " + std::to_string(prim);
}

// One light's shadow test, in the loop's own terms: the ray's interval, or the map's comparison.
Fact shadow_fact(const std::string& p, const ShadowProbe& s, const Scene* scene) {
  const std::string light = "light " + std::to_string(s.light) + ": ";
  const std::string key = p + "probe.light" + std::to_string(s.light) + ".lit";
  if (!s.tested) return {key, light + "no shadow test (faces away)", "", "no shadow test was needed here", s.lit};
  const std::string verdict = s.lit ? "lit" : "in shadow";
  if (s.by_ray) {
    std::string occluder =
        s.occluder == kNoPrim ? "nothing in between" : primitive_words(s.occluder, scene) + " at t = " + g(s.hit_t);
    return {key,
            light + "shadow ray from " + g(s.offset, 2) + " off the surface, t from " + g(s.t_min, 2) + " to " +
                g(s.t_max) + ": " + occluder + ", " + verdict,
            "",
            "the shadow ray: how far its origin is from the surface point, the interval of t it tests (0 at the "
            "origin, 1 at the light), the nearest occluder",
            s.lit};
  }
  if (s.face < 0) return {key, light + "shadow map: nothing in that face's view, lit", "", "", s.lit};
  return {key,
          light + "shadow map, " + g(s.normal_offset_texels, 2) + " texels off the surface: " + g(s.compared, 6) +
              (s.lit ? " ≤ " : " > ") + g(s.stored, 6) + " × (1 + " + g(s.bias, 2) + "): " + verdict,
          "", "the point's depth from the light against the depth stored in the map's texel (with the relative bias)",
          s.lit};
}
}  // namespace

FactList probe_facts(int side, const PixelProbe& probe, const Scene* scene, bool pinned) {
  FactList out;
  const int first = pinned ? 2 : 5;  // a pinned probe is what the lesson points at: before the counters
  const std::string p = side_prefix(side);
  const std::string at = "probe (" + std::to_string(probe.x) + ", " + std::to_string(probe.y) + "): ";
  if (probe.prim == kNoPrim)
    out.push_back(fact_line(
        {p + "probe.prim", at + "nothing hit", "id", "what the frame holds at the probed pixel", nullptr}, first));
  else
    out.push_back(fact_line({p + "probe.prim", at + primitive_words(probe.prim, scene) + ", depth " + g(probe.depth, 6),
                             "id", "the primitive the frame holds at the probed pixel, and its eye depth", probe.prim},
                            first));
  if (probe.ray) {
    const RayProbe& r = *probe.ray;
    std::string tested = "its ray tested " + thousands(r.primitives_tested) + " primitives";
    tested += r.through_bvh ? " in " + thousands(r.nodes_visited) + " nodes of the 8-wide BVH (the render's path)"
                            : " (every one)";
    out.push_back(fact_line({p + "probe.primitives_tested", tested, "tests",
                             "the pixel's primary ray, traced again as the loop traces it", r.primitives_tested},
                            first));
  }
  if (probe.edges && probe.edges->prim != kNoPrim) {
    const EdgeProbe& e = *probe.edges;
    out.push_back(fact_line(
        {p + "probe.covering",
         "edge values " + g(e.edge[0]) + ", " + g(e.edge[1]) + ", " + g(e.edge[2]) + " (inside ≥ 0); " +
             std::to_string(e.covering) + " triangles cover the centre",
         "triangles", "the three edge functions at the pixel centre, and how many triangles cover it", e.covering},
        first));
  }
  for (const ShadowProbe& s : probe.shadows) out.push_back(fact_line(shadow_fact(p, s, scene), first));
  if (!probe.note.empty()) {
    Fact note{"", probe.note};
    note.dim = true;
    out.push_back(fact_line(note, 6));
  }
  return out;
}

}  // namespace rastray::viewer
