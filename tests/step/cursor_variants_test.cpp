// The fast rasterizer's cursor under its pixel-loop variants: run to the end, or stepped pixel by pixel and
// then finished by render()'s own loop, it still gives render()'s frame bit for bit, counters included.
#include "step_test_util.h"

namespace rastray {
namespace {

using step_test::make_cursor;
using step_test::same_frame;

struct NamedOptions {
  std::string name;
  RenderOptions options;
};

// Each edge arithmetic once, with the tie rule, interpolation and depth formats spread over them.
std::vector<NamedOptions> variants() {
  std::vector<NamedOptions> v;
  RenderOptions o;
  o.edge_functions = EdgeFunctions::Fixed8;
  o.depth_format = DepthFormat::Int24;
  v.push_back({"fixed8, z 24-bit", o});
  o = RenderOptions{};
  o.edge_functions = EdgeFunctions::Fixed4;
  o.top_left_rule = false;
  v.push_back({"fixed4, top-left off", o});
  o = RenderOptions{};
  o.edge_functions = EdgeFunctions::Float;
  o.perspective_correct = false;
  o.depth_format = DepthFormat::ReversedFloat;
  v.push_back({"float, affine, z reversed", o});
  o = RenderOptions{};
  o.top_left_rule = false;
  o.depth_format = DepthFormat::Float;
  v.push_back({"top-left off, z float", o});
  return v;
}

TEST(StepRasterVariants, RunToEndEqualsRender) {
  for (const auto& [scene_name, scene] : step_test::test_scenes()) {
    for (const auto& [name, options] : variants()) {
      SCOPED_TRACE(scene_name + ", " + name);
      FrameBuffer rendered = render_with("raster", scene, options).frame;
      auto cursor = make_cursor("raster", scene, options);
      cursor->advance(StepUnit::End);
      EXPECT_TRUE(same_frame(cursor->frame(), rendered));
    }
  }
}

// Pixel by pixel through the cursor's own body for a while (the variant chosen per step), then render()'s
// tiled loop for the rest: the two bodies must agree pixel for pixel.
TEST(StepRasterVariants, StepsThenEndEqualRender) {
  Scene scene = step_test::inline_scene();
  for (const auto& [name, options] : variants()) {
    SCOPED_TRACE(name);
    FrameBuffer rendered = render_with("raster", scene, options).frame;
    auto cursor = make_cursor("raster", scene, options);
    cursor->advance(StepUnit::Outer, 2);
    cursor->advance(StepUnit::Inner, 400);
    cursor->advance(StepUnit::End);
    EXPECT_TRUE(same_frame(cursor->frame(), rendered));
  }
}

// The variants do change the frame (else the tests above would prove little): fixed point at 4 bits moves
// edges by up to 1/32 pixel, and affine interpolation moves the shading of every triangle at an angle.
TEST(StepRasterVariants, VariantsChangeTheFrame) {
  Scene scene = step_test::sized(default_scene(), 64, 48);
  FrameBuffer robust = render_with("raster", scene, RenderOptions{}).frame;
  RenderOptions affine;
  affine.perspective_correct = false;
  EXPECT_FALSE(same_frame(render_with("raster", scene, affine).frame, robust));
  RenderOptions fixed4;
  fixed4.edge_functions = EdgeFunctions::Fixed4;
  EXPECT_FALSE(same_frame(render_with("raster", scene, fixed4).frame, robust));
}

}  // namespace
}  // namespace rastray
