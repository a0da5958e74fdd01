// Running a cursor to the end gives render()'s frame bit for bit: colour, depth, primitive ids, counters,
// whichever steps got it there.
#include "step_test_util.h"

namespace rastray {
namespace {

using step_test::kLoops;
using step_test::make_cursor;
using step_test::same_frame;

class StepEnd : public testing::TestWithParam<std::string> {};

TEST_P(StepEnd, RunToEndEqualsRender) {
  for (const auto& [name, scene] : step_test::test_scenes()) {
    SCOPED_TRACE(name);
    RenderOptions options;
    FrameBuffer rendered = render_with(GetParam(), scene, options).frame;
    auto cursor = make_cursor(GetParam(), scene, options);
    EXPECT_EQ(cursor->loop(), GetParam());
    EXPECT_FALSE(cursor->advance(StepUnit::End));
    EXPECT_TRUE(cursor->done());
    EXPECT_TRUE(same_frame(cursor->frame(), rendered));
  }
}

// Every kind of step, mixed, and a trace recording all along: still render()'s frame at the end.
TEST_P(StepEnd, MixedStepsEqualRender) {
  Scene scene = step_test::inline_scene();
  RenderOptions options;
  options.threads = 1;
  FrameBuffer rendered = render_with(GetParam(), scene, options).frame;
  auto cursor = make_cursor(GetParam(), scene, options);
  EventTrace trace(1000);
  cursor->set_trace(&trace);
  const StepUnit pattern[] = {StepUnit::Inner, StepUnit::Inner, StepUnit::Outer, StepUnit::Inner, StepUnit::Block};
  for (size_t n = 0; !cursor->done(); ++n) cursor->advance(pattern[n % 5], 1 + n % 3);
  EXPECT_TRUE(same_frame(cursor->frame(), rendered));
  EXPECT_GT(trace.seen(), 0u);
}

// Inner steps only, to the very end: the slowest path (for the BVH, the node-by-node walk) changes nothing.
TEST_P(StepEnd, InnerStepsEqualRender) {
  Scene scene = step_test::sized(step_test::inline_scene(), 16, 12);
  RenderOptions options;
  FrameBuffer rendered = render_with(GetParam(), scene, options).frame;
  auto cursor = make_cursor(GetParam(), scene, options);
  uint64_t steps = 0;
  while (cursor->advance(StepUnit::Inner)) ++steps;
  EXPECT_TRUE(same_frame(cursor->frame(), rendered));
  EXPECT_GT(steps, uint64_t(16 * 12));
}

// A few steps into the loop, then the rest in one go (render()'s own loop from there), traced or not.
TEST_P(StepEnd, StepsThenEndEqualRender) {
  for (const auto& [name, scene] : step_test::test_scenes()) {
    FrameBuffer rendered = render_with(GetParam(), scene, RenderOptions{}).frame;
    for (bool traced : {false, true}) {
      for (uint64_t inner : {uint64_t(0), uint64_t(5), uint64_t(5000)}) {
        SCOPED_TRACE(name + (traced ? ", traced" : "") + ", inner steps " + std::to_string(inner));
        auto cursor = make_cursor(GetParam(), scene, RenderOptions{});
        EventTrace trace(10);
        if (traced) cursor->set_trace(&trace);
        cursor->advance(StepUnit::Outer, 3);
        cursor->advance(StepUnit::Inner, inner);
        cursor->advance(StepUnit::End);
        EXPECT_TRUE(same_frame(cursor->frame(), rendered));
      }
    }
  }
}

// The results of render() and of the cursor do not depend on the thread count.
TEST_P(StepEnd, ThreadCountChangesNothing) {
  Scene scene = step_test::sized(default_scene(), 48, 36);
  RenderOptions one, two;
  one.threads = 1;
  two.threads = 2;
  auto a = make_cursor(GetParam(), scene, one), b = make_cursor(GetParam(), scene, two);
  a->advance(StepUnit::End);
  b->advance(StepUnit::End);
  EXPECT_TRUE(same_frame(a->frame(), b->frame()));
  EXPECT_TRUE(same_frame(a->frame(), render_with(GetParam(), scene, two).frame));
}

// A cursor that is done stays done, and its frame stays as it is.
TEST_P(StepEnd, DoneIsFinal) {
  Scene scene = step_test::inline_scene();
  auto cursor = make_cursor(GetParam(), scene, RenderOptions{});
  cursor->advance(StepUnit::End);
  FrameBuffer before = cursor->frame();
  for (StepUnit u : {StepUnit::Inner, StepUnit::Outer, StepUnit::Block, StepUnit::End})
    EXPECT_FALSE(cursor->advance(u));
  EXPECT_FALSE(cursor->advance_to_work(cursor->work() + 100));
  EXPECT_TRUE(same_frame(cursor->frame(), before));
  EXPECT_EQ(cursor->position().phase, CursorPhase::Done);
}

INSTANTIATE_TEST_SUITE_P(Loops, StepEnd, testing::ValuesIn(kLoops), [](const auto& info) {
  std::string n = info.param;
  for (char& c : n)
    if (c == '-') c = '_';
  return n;
});

}  // namespace
}  // namespace rastray
