// A loop panel's facts: its counters in the words of its loop order, where its time went, its cost per pixel.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/image/cost_image.h"
#include "common/shading/option_settings.h"
#include "viewer/colour_bar.h"
#include "viewer/panel_facts.h"

namespace rastray::viewer {

namespace {
std::string time_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s < 10 ? "%.0f ms" : "%.1f s", s < 10 ? s * 1000 : s);
  return buf;
}

// The rasterizer (and gl) counts coverage tests and shadow-map lookups; the ray-testing loops (raster-naive
// among them: every pixel's ray against the triangle) ray-primitive tests and shadow rays.
bool counts_coverage(const std::string& renderer) { return renderer == "raster" || renderer == "gl"; }

// What Counters::bvh_nodes_visited counts on each rung of the raycaster's ladder.
struct StructureWords {
  const char* what;
  const char* tooltip;
};
StructureWords structure_words(AccelStructure a) {
  switch (a) {
    case AccelStructure::Sphere:
      return {"bounding spheres tested",
              "each ray's tests against an object's bounding sphere (primary and shadow rays)"};
    case AccelStructure::Box:
      return {"bounding boxes tested", "each ray's tests against an object's bounding box (primary and shadow rays)"};
    case AccelStructure::Grid:
      return {"grid cells visited", "the grid cells each ray stepped through (primary and shadow rays)"};
    case AccelStructure::KdTree:
      return {"kd-tree nodes visited", "the kd-tree nodes each ray visited (primary and shadow rays)"};
    default:
      return {"BVH nodes visited",
              "the BVH nodes each ray visited, primary and shadow rays (the render's fast path counts nodes of its "
              "8-wide BVH, each holding up to eight boxes)"};
  }
}

// A stage's name in the lecture's words ("bvh build" -> "building the BVH"); empty: nothing to say (the rung
// without a structure builds nothing).
std::string stage_words(const std::string& name) {
  if (name == "none build") return "";
  if (name == "BVH build") return "building the BVH";
  if (name == "bvh-median build") return "building the BVH (median splits)";
  if (name == "kdtree build") return "building the kd-tree";
  if (name == "grid build") return "building the grid";
  if (name == "sphere build") return "bounding spheres";
  if (name == "box build") return "bounding boxes";
  if (name == "other") return "the rest";
  return name;
}

// "covered 11 919 px", "shadow rays 11 594": the unit is written out when the words do not say it already.
Fact number(const std::string& key, const std::string& words, uint64_t v, const char* unit, const std::string& tip) {
  return {key, words + " " + thousands(v) + (std::string(unit) == "px" ? " px" : ""), unit, tip, v};
}

std::string rounded(double v) { return thousands(uint64_t(std::llround(std::max(v, 0.0)))); }

// The cost view's lines: what is counted, the colour bar on the scale both panels share, then the figures
// (the headline has them).
void add_cost_facts(const LoopFactsInput& in, const std::string& p, FactList& out) {
  if (in.frame->cost.recorded()) {
    const std::string what = total_cost_words(in.frame->cost);
    out.push_back(fact_line({"", "per pixel: " + what + ", log scale", "", "what the colours count"}, 1));
    FactLine bar;
    bar.priority = 1;
    bar.custom_height = colour_bar_height();
    const uint32_t scale = in.cost_scale;
    bar.custom = [scale](float width) { draw_cost_bar(scale, width); };
    out.push_back(bar);
    out.push_back(
        fact_line({p + "cost.scale", "one colour scale for both: 0 to " + thousands(in.cost_scale), "per pixel",
                   "the colour scale's top, the larger of the two panels' maxima", in.cost_scale},
                  2));
    FactLine cost;
    cost.priority = 4;
    cost.items.push_back({p + "cost.mean", "mean " + rounded(in.cost_mean) + " per pixel", "per pixel",
                          "per pixel, " + what + ", averaged over the frame", in.cost_mean});
    cost.items.push_back(number(p + "cost.max", "max", in.cost_max, "per pixel", "the costliest pixel's " + what));
    out.push_back(cost);
  } else {
    out.push_back(fact_line({"", "no cost map: this loop records none (or its frame is still coming)"}, 1));
  }
}
}  // namespace

std::string side_prefix(int side) { return side == 0 ? "left." : "right."; }

FactList loop_facts(const LoopFactsInput& in) {
  FactList out;
  const FrameBuffer* f = in.frame;
  if (!f) return out;
  const std::string p = side_prefix(in.side);
  const Counters& k = f->counters;
  const bool coverage = counts_coverage(in.renderer);
  FactLine size_line;
  size_line.priority = 3;
  size_line.items.push_back({p + "frame", std::to_string(f->width) + " × " + std::to_string(f->height) + " px", "px",
                             "the frame's size: the lesson's (or the scene's), the same in every layout and window",
                             nlohmann::json::array({f->width, f->height})});
  size_line.items.push_back(
      number(p + "covered", "covered", f->covered_count(), "px", "pixels where the loop found a surface"));
  out.push_back(size_line);
  out.push_back(fact_line(coverage
                              ? number(p + "intersection_tests", "coverage tests", k.intersection_tests, "tests",
                                       "pixel centres tested against a triangle's three edges")
                              : number(p + "intersection_tests", "ray–primitive tests", k.intersection_tests, "tests",
                                       "a ray tested against one triangle, sphere or shape: primary and shadow rays"),
                          3));
  if (k.bvh_nodes_visited) {
    StructureWords w = structure_words(in.options.accel);
    out.push_back(fact_line(number(p + "bvh_nodes_visited", w.what, k.bvh_nodes_visited, "visits", w.tooltip), 3));
  }
  if (k.block_tests)
    out.push_back(fact_line(number(p + "block_tests", "tiles tested", k.block_tests, "tests",
                                   "whole 32×32 tiles (or blocks) tested against a triangle's edges at once"),
                            4));
  if (k.shadow_rays)
    out.push_back(fact_line(coverage ? number(p + "shadow_rays", "shadow-map lookups", k.shadow_rays, "lookups",
                                              "a visible point compared with the light's depth map")
                                     : number(p + "shadow_rays", "shadow rays", k.shadow_rays, "rays",
                                              "rays from a visible point towards a light, one per point and light"),
                            4));
  if (k.depth_tests_passed || k.depth_tests_failed) {
    FactLine depth;
    depth.priority = 4;
    depth.items.push_back(number(p + "depth_tests_passed", "depth tests: nearer", k.depth_tests_passed, "tests",
                                 "a covered pixel nearer than what the z-buffer held: written"));
    depth.items.push_back(number(p + "depth_tests_failed", "behind", k.depth_tests_failed, "tests",
                                 "a covered pixel behind what the z-buffer held: dropped"));
    out.push_back(depth);
  }
  if (in.cost_view) add_cost_facts(in, p, out);
  if (in.complete && f->stages.size() > 1) {
    FactLine stages;
    stages.priority = 6;
    for (const StageTime& t : f->stages) {
      std::string words = stage_words(t.name);
      if (words.empty() || (t.seconds < 0.0005 && t.name == "other")) continue;
      Fact s{p + "time." + t.name, words + " " + time_text(t.seconds), "ms", "the time this stage of the loop took",
             t.seconds * 1e3};
      s.dim = s.timing = true;
      stages.items.push_back(s);
    }
    out.push_back(stages);
  }
  return out;
}

Fact loop_callout(const LoopFactsInput& in) {
  const FrameBuffer* f = in.frame;
  if (!f) return {"", "…"};
  const std::string p = side_prefix(in.side);
  if (in.cost_view && f->cost.recorded()) {
    const std::string text = "mean " + rounded(in.cost_mean) + " · max " + thousands(in.cost_max);
    return {p + "callout.cost", text, "per pixel", "the work per pixel: its mean over the frame and its largest",
            nlohmann::json::array({in.cost_mean, in.cost_max})};
  }
  const uint64_t tests = f->counters.intersection_tests;
  return {p + "callout.tests", thousands(tests) + " tests", "tests",
          counts_coverage(in.renderer) ? "coverage tests: pixel centres tested against a triangle's edges"
                                       : "ray–primitive tests: a ray against one triangle, sphere or shape",
          tests};
}

}  // namespace rastray::viewer
