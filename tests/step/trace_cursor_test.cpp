// A student's trace replayed (common/step/trace_cursor.h) and set beside rastray's loop
// (renderers/trace_lockstep.h). rastray's own naive loops, written out as a student's trace.jsonl (raster: the
// covered pixels only, as docs/grading.md has it), must replay to the very frame our loop has at every
// position they are stepped to together, and step in lockstep test for test; the slide's last-hit slip, written
// out the same way, must part at the first test whose decision differs, which is found here by comparing the
// two traces line by line. Bad trace lines are refused with the file and the line.
#include <gtest/gtest.h>

#include <fstream>

#include "common/step/trace_cursor.h"
#include "common/util/errors.h"
#include "renderers/trace_lockstep.h"
#include "step_test_util.h"

namespace rastray {
namespace {

// Our naive loop's tests, as a student's program writes them: (outer, inner) = (primitive, pixel) for the
// rasterizer, (pixel, primitive) for the raycaster; accepted when the test replaced the pixel's closest hit.
std::vector<TraceEvent> trace_of(const std::string& loop, const Scene& scene, const RenderOptions& o) {
  const bool raster = loop == "raster-naive";
  std::unique_ptr<LoopCursor> c = step_test::make_cursor(loop, scene, o);
  EventTrace events(size_t(1) << 22, EventTrace::Keep::First);
  c->set_trace(&events);
  c->advance(StepUnit::End);
  std::vector<TraceEvent> trace;
  const int64_t w = scene.camera.width;
  for (const LoopEvent& e : events.events()) {
    if (e.kind == EventKind::Coverage && (e.outcome || !raster)) {
      const int64_t pixel = e.y * w + e.x;
      trace.push_back({raster ? int64_t(e.prim) : pixel, raster ? pixel : int64_t(e.prim), e.x, e.y, e.prim, e.t, false,
                       trace.size() + 1});
    }
    if (e.kind == EventKind::Depth && e.outcome) trace.back().accepted = true;
  }
  return trace;
}

// The pixels whose loop is over in both: all of them for the rasterizer (a pixel's id is its closest so
// far), the finished pixels for the raycaster.
void expect_same_ids(const LoopCursor& theirs, const LoopCursor& ours, bool raster, const std::string& where) {
  const FrameBuffer &a = theirs.frame(), &b = ours.frame();
  const size_t n = raster || ours.done() ? a.prim.size() : std::min<size_t>(ours.position().outer, a.prim.size());
  size_t differ = 0;
  for (size_t i = 0; i < n; ++i) differ += a.prim[i] != b.prim[i];
  EXPECT_EQ(differ, 0u) << where;
}

class TraceCursorLoops : public ::testing::TestWithParam<std::string> {};

TEST_P(TraceCursorLoops, OwnLoopReplaysToOurFrameAtEveryPosition) {
  const std::string loop = GetParam();
  const bool raster = loop == "raster-naive";
  const Scene scene = step_test::inline_scene();  // 40x30, a tie at equal depth, a quad through the near plane
  const RenderOptions o;
  std::vector<TraceEvent> trace = trace_of(loop, scene, o);
  ASSERT_GT(trace.size(), 100u);
  const Lockstep l = step_in_lockstep(scene, o, loop, trace);
  EXPECT_TRUE(l.in_lockstep()) << l.line();
  EXPECT_EQ(l.ours, trace.size());

  TraceCursor theirs(scene, trace, raster);
  std::unique_ptr<LoopCursor> ours = step_test::make_cursor(loop, scene, o);
  // Outer steps, inner steps, blocks, in turn: the positions a class steps to.
  const StepUnit units[] = {StepUnit::Outer, StepUnit::Inner, StepUnit::Inner, StepUnit::Block};
  int checked = 0;
  for (int step = 0; !theirs.done(); ++step) {
    theirs.advance(units[step % 4], step % 4 == 1 ? 37 : 1);
    follow_trace(*ours, theirs);
    const std::string where = loop + " after step " + std::to_string(step);
    const CursorPosition a = theirs.position(), b = ours->position();
    if (b.phase == CursorPhase::Loop) {
      EXPECT_EQ(a.outer, b.outer) << where;
      EXPECT_EQ(a.inner, b.inner) << where;
      if (a.inner > 0) {  // mid-iteration: the same last test (after one, ours also tested the pixels outside)
        EXPECT_EQ(a.x, b.x) << where;
        EXPECT_EQ(a.y, b.y) << where;
      }
    }
    expect_same_ids(theirs, *ours, raster, where);
    ++checked;
  }
  EXPECT_GT(checked, 10);
  ours->advance(StepUnit::End);
  expect_same_ids(theirs, *ours, raster, loop + " at the end");
}

INSTANTIATE_TEST_SUITE_P(Naive, TraceCursorLoops, ::testing::Values("raster-naive", "raytrace-naive"),
                         [](const auto& info) { return info.param == "raster-naive" ? "raster" : "raytrace"; });

TEST(TraceCursor, LastHitPartsAtTheFirstOtherDecision) {
  const Scene scene = step_test::inline_scene();
  RenderOptions slip;
  slip.slip = LoopSlip::LastHit;
  const std::vector<TraceEvent> theirs = trace_of("raytrace-naive", scene, slip);
  const std::vector<TraceEvent> ours = trace_of("raytrace-naive", scene, RenderOptions{});
  ASSERT_EQ(theirs.size(), ours.size());  // the same tests, in the same order: only decisions differ
  size_t first = 0;
  while (first < ours.size() && theirs[first].accepted == ours[first].accepted) ++first;
  ASSERT_LT(first, ours.size()) << "the last-hit slip changes no decision in this scene";
  const Lockstep l = step_in_lockstep(scene, RenderOptions{}, "raytrace-naive", theirs);
  EXPECT_FALSE(l.in_lockstep());
  EXPECT_EQ(l.matched, first);
  ASSERT_TRUE(l.their_test && l.our_test);
  EXPECT_EQ(l.their_test->prim, l.our_test->prim);
  EXPECT_EQ(l.their_test->x, l.our_test->x);
  EXPECT_NE(l.their_test->accepted, l.our_test->accepted);
  EXPECT_NE(l.line().find("parts at test " + std::to_string(first + 1) + ":"), std::string::npos) << l.line();
}

std::string error_of(const std::string& text, size_t max_events = kMaxStudentTraceEvents) {
  const std::filesystem::path file = test::temp_dir() / "trace.jsonl";
  std::ofstream(file) << text;
  try {
    std::vector<TraceEvent> t = read_trace(file, max_events);
    check_trace_fits(t, file, 40, 30, 7);
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(m.rfind(file.string() + ": ", 0), 0u) << m;
    return m.substr(file.string().size() + 2);
  }
  return "";
}

TEST(TraceCursor, BadLinesAreRefusedWithTheirLine) {
  const std::string good = R"({"outer":0,"inner":5,"x":5,"y":0,"prim":0,"t":2.5,"accepted":true})";
  EXPECT_EQ(error_of(good + "\n" + good + "\n"), "");
  EXPECT_EQ(error_of(good + "\nnot json\n"), "line 2: expected one JSON object a line");
  EXPECT_EQ(error_of(R"({"outer":0,"inner":5,"x":5,"y":0,"prim":0,"t":2.5})"),
            "line 1: \"accepted\": expected true or false");
  EXPECT_EQ(error_of(R"({"outer":0,"inner":5,"x":5.5,"y":0,"prim":0,"accepted":true})"),
            "line 1: \"x\": expected an integer");
  EXPECT_EQ(error_of(R"({"outer":0,"inner":5,"x":40,"y":0,"prim":0,"accepted":true})"),
            "line 1: pixel (40, 0) is outside the 40x30 frame");
  EXPECT_EQ(error_of(good + "\n" + R"({"outer":0,"inner":5,"x":5,"y":0,"prim":7,"accepted":true})"),
            "line 2: \"prim\": expected an id 0..6 (the scene has 7 primitives)");
  EXPECT_EQ(error_of(good + "\n" + good + "\n" + good + "\n", 2), "more than 2 events");
  EXPECT_EQ(error_of(std::string(5000, ' ') + good), "line 1: longer than 4096 characters");
}

}  // namespace
}  // namespace rastray
