// A stepping cursor's facts: where the loop is (its outer and inner iteration, the primitive and pixel), its
// last test, and its counters so far.
#include <cstdio>

#include "renderers/registry.h"
#include "viewer/panel_facts.h"
#include "viewer/step_session.h"

namespace rastray::viewer {

namespace {
// What one outer and one inner iteration are, in this loop's terms.
struct LoopWords {
  std::string outer, inner;
};
LoopWords words_of(const std::string& loop) {
  // A student's trace replayed: the words of rastray's loop of the same order.
  const RendererEntry* e = find_renderer(loop == "your trace (raster)"     ? "raster-naive"
                                         : loop == "your trace (raytrace)" ? "raytrace-naive"
                                                                           : loop);
  if (!e || e->outer_unit.empty()) return {"outer steps", "inner steps"};
  return {std::string(e->outer_unit), std::string(e->inner_unit)};
}

Fact count(const std::string& key, const std::string& text, uint64_t v, const char* unit, const char* tip) {
  return {key, text, unit, tip, v};
}
}  // namespace

Fact cursor_callout(int side, const LoopCursor* cursor) {
  if (!cursor) return {"", "cannot be stepped"};
  const CursorPosition at = cursor->position();
  const LoopWords w = words_of(cursor->loop());
  return {side_prefix(side) + "callout.step", thousands(at.outer) + " / " + thousands(at.outer_total) + " " + w.outer,
          w.outer, "the loop's outer iterations finished, of all of them",
          nlohmann::json::array({at.outer, at.outer_total})};
}

FactList cursor_facts(int side, const LoopCursor* cursor, const Scene* scene) {
  FactList out;
  if (!cursor) {
    out.push_back(fact_line({"", "this loop cannot be stepped"}, 1));
    return out;
  }
  const std::string p = side_prefix(side) + "step.";
  const CursorPosition at = cursor->position();
  const LoopWords w = words_of(cursor->loop());
  const bool raster = cursor->loop() == "raster";
  // The inner loop of the outer iteration under way: "0 of 4 099 primitives tested for this pixel".
  const std::string inner = at.inner_total ? thousands(at.inner) + " of " + thousands(at.inner_total) + " " + w.inner
                                           : thousands(at.inner) + " " + w.inner;
  out.push_back(
      fact_line(count(p + "inner",
                      "this " + std::string(raster || cursor->loop() == "raster-naive" ? "triangle" : "pixel") + ": " +
                          inner + " so far (" + phase_name(at.phase) + ")",
                      at.inner, w.inner.c_str(), "the inner loop's iterations done in the outer one under way"),
                1));
  FactLine now;
  now.priority = 3;
  if (at.x >= 0)
    now.items.push_back({p + "pixel", "pixel (" + std::to_string(at.x) + ", " + std::to_string(at.y) + ")", "px",
                         "the pixel the loop is at", nlohmann::json::array({at.x, at.y})});
  if (at.prim != kNoPrim)
    now.items.push_back({p + "prim", "primitive " + std::to_string(at.prim), "id",
                         "the primitive of the current or last test", at.prim});
  if (at.node >= 0)
    now.items.push_back(
        {p + "node", "BVH node " + std::to_string(at.node), "id", "the BVH node of the last test", at.node});
  const LastTest& t = cursor->last_test();
  if (t.performed) {
    std::string s = t.covered ? "hit" : "missed";
    if (t.node_entered) s = *t.node_entered ? "box entered" : "box missed";
    if (t.depth_passed) s += *t.depth_passed ? ", nearer" : ", behind";
    now.items.push_back({"", "last test: " + s, "", "the outcome of the loop's last test"});
  }
  if (!now.items.empty()) out.push_back(now);
  const Counters& k = cursor->frame().counters;
  FactLine so_far;
  so_far.priority = 4;
  so_far.items.push_back(count(p + "intersection_tests",
                               (raster ? "coverage tests " : "ray–primitive tests ") + thousands(k.intersection_tests),
                               k.intersection_tests, "tests", "the tests so far"));
  if (k.bvh_nodes_visited)
    so_far.items.push_back(count(p + "bvh_nodes_visited", "BVH boxes tested " + thousands(k.bvh_nodes_visited),
                                 k.bvh_nodes_visited, "tests",
                                 "the BVH boxes tested so far (the binary tree, one at a time)"));
  if (k.shadow_rays)
    so_far.items.push_back(count(p + "shadow_rays",
                                 (raster ? "shadow-map lookups " : "shadow rays ") + thousands(k.shadow_rays),
                                 k.shadow_rays, raster ? "lookups" : "rays", "the shadow tests so far"));
  if (k.depth_tests_passed || k.depth_tests_failed)
    so_far.items.push_back(count(
        p + "depth_tests",
        "depth tests " + thousands(k.depth_tests_passed) + " nearer, " + thousands(k.depth_tests_failed) + " behind",
        k.depth_tests_passed + k.depth_tests_failed, "tests", "the z-buffer's tests so far"));
  out.push_back(so_far);
  out.push_back(fact_line(count(p + "work", "work so far " + thousands(cursor->work()) + " tests", cursor->work(),
                                "tests", "every test so far: what lockstep by work keeps equal on both sides"),
                          2));
  // The rasterizer's triangles are the scene's and its tessellations': say which are which.
  if (scene && w.outer == "triangles" && at.outer_total > scene->triangles.size()) {
    Fact tess{"", thousands(scene->triangles.size()) + " triangles in the scene + " +
                      thousands(at.outer_total - scene->triangles.size()) + " from its spheres and shapes"};
    tess.dim = true;
    out.push_back(fact_line(tess, 6));
  }
  return out;
}

}  // namespace rastray::viewer
