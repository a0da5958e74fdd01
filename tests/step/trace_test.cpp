// The event trace: one event per test (and per visit, write and shadow decision), agreeing with the counters,
// bounded by a count, written as JSON lines.
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "raytrace/bvh.h"
#include "raytrace/cursor_bvh_walk.h"
#include "raytrace/pixel_loop.h"
#include "step_test_util.h"

namespace rastray {
namespace {

using step_test::make_cursor;

std::map<std::string, uint64_t> tally(const EventTrace& trace) {
  std::map<std::string, uint64_t> n;
  for (const LoopEvent& e : trace.events()) {
    ++n[event_name(e.kind)];
    if (e.kind == EventKind::Depth) ++n[e.outcome ? "depth passed" : "depth failed"];
    if (e.kind == EventKind::Visit && e.node >= 0) ++n["node"];
  }
  return n;
}

TEST(StepTrace, RasterEventsMatchCounters) {
  Scene scene = step_test::inline_scene();
  for (std::string loop : {"raster", "raster-naive"}) {
    auto c = make_cursor(loop, scene, RenderOptions{});
    EventTrace trace(100000000);
    c->set_trace(&trace);
    while (c->position().phase == CursorPhase::Loop) c->advance(StepUnit::Outer);
    auto n = tally(trace);
    const Counters& k = c->frame().counters;
    EXPECT_EQ(trace.dropped(), 0u);
    EXPECT_EQ(n["coverage"], k.intersection_tests) << loop;
    EXPECT_EQ(n["depth passed"], k.depth_tests_passed) << loop;
    // The naive loop folds its depth test into the ray's t range and counts no failures; a failure it
    // still sees is a hit at exactly the stored t by a higher primitive id (the tie rule).
    if (loop == "raster") {
      EXPECT_EQ(n["depth failed"], k.depth_tests_failed);
    } else {
      EXPECT_EQ(k.depth_tests_failed, 0u);
      EXPECT_GT(n["depth failed"], 0u) << "the inline scene has two coincident quads";
    }
    EXPECT_EQ(n["write"], k.depth_tests_passed) << loop;
    EXPECT_EQ(n["visit"], c->position().outer_total) << loop;
    // The Finish phase: a shadow decision per covered pixel and light, and the final write of each.
    c->advance(StepUnit::Inner);
    EXPECT_TRUE(c->done());
    auto m = tally(trace);
    size_t covered = c->frame().covered_count();
    EXPECT_EQ(m["shadow"], covered * scene.lights.size()) << loop;
    EXPECT_EQ(m["write"] - n["write"], covered) << loop;
  }
}

// The walk's own counts for every pixel's primary ray: what the fast raycaster's trace shows.
Counters walked(const Scene& scene) {
  raytrace::Bvh bvh(scene);
  raytrace::BvhWalk walk(scene, bvh);
  CameraFrame cam(scene.camera);
  Counters k;
  for (int y = 0; y < scene.camera.height; ++y)
    for (int x = 0; x < scene.camera.width; ++x) {
      PrimaryRay r = primary_ray(cam, x, y);
      walk.start(r.ray, r.t_min, r.t_max, geometry::RayTriangleTest{RayTriangleMethod::Watertight, Precision::Double});
      while (!walk.done()) walk.step(k);
    }
  return k;
}

TEST(StepTrace, RaytraceEventsMatchCounters) {
  Scene scene = step_test::without_shadows(step_test::inline_scene());
  for (std::string loop : {"raytrace", "raytrace-naive"}) {
    auto c = make_cursor(loop, scene, RenderOptions{});
    EventTrace trace(100000000);
    c->set_trace(&trace);
    c->advance(StepUnit::End);
    auto n = tally(trace);
    // No shadow rays: every test is a primary ray's. The BVH's events are its node-by-node walk (the teaching
    // traversal; StepBvhWalk ties it to bvh.cpp), whose counts may differ from a faster path render() takes.
    const Counters k = loop == "raytrace" ? walked(scene) : c->frame().counters;
    EXPECT_EQ(n["coverage"], k.intersection_tests) << loop;
    EXPECT_EQ(n["node"], k.bvh_nodes_visited) << loop;
    EXPECT_EQ(n["visit"] - n["node"], uint64_t(scene.camera.width) * scene.camera.height) << loop;
    EXPECT_EQ(n["write"], c->frame().covered_count()) << loop;
    EXPECT_EQ(n["shadow"], c->frame().covered_count() * scene.lights.size()) << loop;
  }
}

TEST(StepTrace, BoundedByCount) {
  Scene scene = step_test::inline_scene();
  EventTrace first(10, EventTrace::Keep::First), last(10, EventTrace::Keep::Last), all(1000000);
  auto a = make_cursor("raster", scene, RenderOptions{});
  auto b = make_cursor("raster", scene, RenderOptions{});
  auto c = make_cursor("raster", scene, RenderOptions{});
  a->set_trace(&first);
  b->set_trace(&last);
  c->set_trace(&all);
  for (auto* cursor : {a.get(), b.get(), c.get()}) cursor->advance(StepUnit::Outer, 3);
  ASSERT_GT(all.events().size(), 20u);
  EXPECT_EQ(first.events().size(), 10u);
  EXPECT_EQ(last.events().size(), 10u);
  EXPECT_EQ(first.seen(), all.seen());
  EXPECT_EQ(first.dropped(), all.seen() - 10);
  EXPECT_EQ(event_json(first.events().front()), event_json(all.events().front()));
  EXPECT_EQ(event_json(last.events().back()), event_json(all.events().back()));
  EXPECT_EQ(event_json(last.events().front()), event_json(all.events()[all.events().size() - 10]));
}

TEST(StepTrace, JsonLines) {
  Scene scene = step_test::inline_scene();
  auto c = make_cursor("raytrace", scene, RenderOptions{});
  EventTrace trace(2000);
  c->set_trace(&trace);
  c->advance(StepUnit::Block, 20);  // down to the floor and the sphere
  auto path = test::temp_dir() / "events.jsonl";
  write_events_jsonl(path, trace);
  std::ifstream in(path);
  std::string line;
  size_t lines = 0;
  std::set<std::string> kinds;
  while (std::getline(in, line)) {
    nlohmann::json j = nlohmann::json::parse(line);
    ASSERT_TRUE(j.contains("event") && j.contains("work")) << line;
    std::string kind = j["event"];
    kinds.insert(kind);
    if (kind == "coverage") {
      EXPECT_TRUE(j.contains("covered") && j.contains("prim")) << line;
    }
    if (kind == "depth") {
      EXPECT_TRUE(j.contains("passed") && j.contains("t")) << line;
    }
    if (kind == "shadow") {
      EXPECT_TRUE(j.contains("occluded") && j.contains("light")) << line;
    }
    if (kind == "visit" && j.contains("node")) {
      EXPECT_TRUE(j.contains("entered")) << line;
    }
    ++lines;
  }
  EXPECT_EQ(lines, trace.events().size());
  EXPECT_EQ(kinds, (std::set<std::string>{"visit", "coverage", "depth", "write", "shadow"}));
}

}  // namespace
}  // namespace rastray
