// The viewer stepping a student's trace (--left-trace) beside rastray's naive loop, in a real X server: the
// left panel is "your trace", both loops stand at the same pixel after --step-outer N, and the sidecar carries
// the first parting in one line. The traces are rastray's own naive raycaster written out as a student's
// program writes trace.jsonl (docs/grading.md): as it is (it must be in lockstep and show, pixel for pixel, the
// ids ours shows), and with the slide's last-hit slip (it must part at the test the lockstep comparison names).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "common/scene/load/scene_loader.h"
#include "common/step/loop_events.h"
#include "renderers/loop_cursors.h"
#include "renderers/trace_lockstep.h"
#include "support/test_support.h"
#include "viewer/viewer_test_util.h"

namespace rastray {
namespace {

constexpr int kWidth = 64, kHeight = 48;
constexpr int kStepOuter = 1700;  // pixels: the row of the decal and the wall, where the last-hit slip parts

std::string q(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

// Our raycaster's tests, one JSON line each, as the kits write them: outer = pixel, inner = primitive.
std::vector<TraceEvent> write_trace(const Scene& scene, const RenderOptions& o, const std::filesystem::path& file) {
  std::unique_ptr<LoopCursor> c = make_loop_cursor("raytrace-naive", scene, o);
  EventTrace events(size_t(1) << 22, EventTrace::Keep::First);
  c->set_trace(&events);
  c->advance(StepUnit::End);
  std::vector<TraceEvent> trace;
  std::ofstream out(file);
  for (const LoopEvent& e : events.events()) {
    if (e.kind == EventKind::Coverage)
      trace.push_back({int64_t(e.y) * kWidth + e.x, int64_t(e.prim), e.x, e.y, e.prim, e.t, false});
    if (e.kind == EventKind::Depth && e.outcome) trace.back().accepted = true;
  }
  out.precision(17);  // t reads back to the very double
  for (const TraceEvent& t : trace) {
    out << "{\"outer\":" << t.outer << ",\"inner\":" << t.inner << ",\"x\":" << t.x << ",\"y\":" << t.y
        << ",\"prim\":" << t.prim;
    if (std::isfinite(t.t)) out << ",\"t\":" << t.t;  // a miss has none
    out << ",\"accepted\":" << (t.accepted ? "true" : "false") << "}\n";
  }
  return trace;
}

class ViewerStudentTrace : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::have_xvfb_run()) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
    dir = test::temp_dir();
    scene_path = test::source_dir() / "tests/grade/scenes/grade_room.json";
    scene = load_scene(scene_path);
    resize_camera(scene, kWidth, kHeight);
  }
  test::Screenshot shoot(const std::filesystem::path& trace, const std::string& name) {
    std::string log;
    const auto png = dir / (name + ".png");
    const int status = test::run_viewer(q(scene_path) + " --size " + std::to_string(kWidth) + "x" +
                                            std::to_string(kHeight) + " --left-trace " + q(trace) +
                                            " --right raytrace-naive --show-left ids --show-right ids --step-outer " +
                                            std::to_string(kStepOuter) + " --window 1600x900 --screenshot " + q(png),
                                        log);
    EXPECT_EQ(status, 0) << log;
    return test::read_screenshot(png);
  }
  std::filesystem::path dir, scene_path;
  Scene scene;
};

TEST_F(ViewerStudentTrace, OwnLoopStepsBesideOursShowingTheSameIds) {
  const auto trace = dir / "own.jsonl";
  write_trace(scene, RenderOptions{}, trace);
  test::Screenshot shot = shoot(trace, "own");
  const auto& panels = shot.sidecar["panels"];
  EXPECT_EQ(panels[0]["renderer"], "your trace");
  EXPECT_EQ(panels[1]["renderer"], "raytrace-naive");
  const auto& cursors = shot.sidecar["stepping"]["cursors"];
  EXPECT_EQ(cursors[0]["loop"], "your trace (raytrace)");
  EXPECT_EQ(cursors[0]["outer"], kStepOuter);
  EXPECT_EQ(cursors[1]["outer"], kStepOuter);
  EXPECT_EQ(shot.sidecar["stepping"]["parting"].get<std::string>().rfind("in lockstep", 0), 0u)
      << shot.sidecar["stepping"].dump();
  // The ids view of each side: the same colour for the same id; the overlays (each side's outline and pixel
  // marker) masked out.
  std::vector<bool> mask = test::overlay_mask(panels[0]), right = test::overlay_mask(panels[1]);
  for (size_t i = 0; i < mask.size(); ++i) mask[i] = mask[i] || right[i];
  const test::ImageAgreement a = test::compare_images(shot.frame("left"), shot.frame("right"), &mask);
  EXPECT_EQ(a.max_difference, 0);
  EXPECT_GT(a.compared, size_t(kWidth * kHeight / 2));
}

TEST_F(ViewerStudentTrace, LastHitTracePartsWhereTheComparisonSays) {
  const auto trace = dir / "last_hit.jsonl";
  RenderOptions slip;
  slip.slip = LoopSlip::LastHit;
  const std::vector<TraceEvent> events = write_trace(scene, slip, trace);
  const Lockstep l = step_in_lockstep(scene, RenderOptions{}, "raytrace-naive", events);
  ASSERT_FALSE(l.in_lockstep());
  test::Screenshot shot = shoot(trace, "last_hit");
  EXPECT_EQ(shot.sidecar["stepping"]["parting"], l.line());
  EXPECT_EQ(l.line().rfind("parts at test " + std::to_string(l.matched + 1) + ":", 0), 0u) << l.line();
}

}  // namespace
}  // namespace rastray
