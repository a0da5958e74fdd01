// The shaders the viewer shares, run headless: display.frag against encode_srgb, heatmap.frag against
// depth_heatmap, on real frames (the default scene by raster and gl).
#include <gtest/gtest.h>

#include <cstdlib>

#include "common/image/heatmap.h"
#include "common/image/image_io.h"
#include "common/scene/load/scene_loader.h"
#include "glref/gl_images.h"
#include "renderers/renderers.h"

namespace rastray {
namespace {

struct Frames {
  FrameBuffer raster, gl;
};

Frames default_frames() {
  Scene scene = default_scene();
  resize_camera(scene, 160, 120);
  RenderOptions o;
  o.threads = 2;
  return {render_with("raster", scene, o).frame, render_with("gl", scene, o).frame};
}

// Largest per-channel difference, and how many channels differ at all.
std::pair<int, size_t> compare(const Image8& a, const Image8& b) {
  int worst = 0;
  size_t differing = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) {
    int d = std::abs(int(a.rgb[i]) - int(b.rgb[i]));
    worst = std::max(worst, d);
    differing += d != 0;
  }
  return {worst, differing};
}

// GLSL's float pow against the CPU's double pow: a value within ~1e-6 of a rounding boundary between two
// levels may round the other way, so one level, on a small fraction of channels, is the bound.
TEST(GlrefDisplayShaders, DisplayEqualsEncodeSrgb) {
  Frames f = default_frames();
  Image8 cpu = encode_srgb(f.raster), gpu = glref::display_image(f.raster);
  ASSERT_EQ(gpu.width, cpu.width);
  ASSERT_EQ(gpu.height, cpu.height);
  auto [worst, differing] = compare(cpu, gpu);
  EXPECT_LE(worst, 1);
  EXPECT_LE(double(differing), 1e-3 * double(cpu.rgb.size()));
  // Row 0 is the top: the first row is background (the scene's sky), the last the floor.
  EXPECT_EQ(gpu.get(0, 0), cpu.get(0, 0));
  EXPECT_EQ(gpu.get(80, 119), cpu.get(80, 119));
}

// The heatmap colours: the special ones exactly (they are constants), the diverging ones within a level
// (CIELAB in float on the GPU, double on the CPU).
TEST(GlrefDisplayShaders, HeatmapEqualsDepthHeatmap) {
  Frames f = default_frames();
  double scale = auto_heatmap_scale(f.raster, f.gl);
  ASSERT_GT(scale, 0);
  Image8 cpu = depth_heatmap(f.raster, f.gl, scale), gpu = glref::heatmap_image(f.raster, f.gl, scale);
  auto [worst, differing] = compare(cpu, gpu);
  EXPECT_LE(worst, 1);
  for (int y = 0; y < cpu.height; ++y)
    for (int x = 0; x < cpu.width; ++x) {
      glm::u8vec3 c = cpu.get(x, y);
      if (c == kHeatMissBoth || c == kHeatOnlyA || c == kHeatOnlyB || c == kHeatPrimMismatch || c == kHeatEqual) {
        ASSERT_EQ(gpu.get(x, y), c) << "pixel " << x << "," << y;
      }
    }
  // Coverage marks, made on purpose: drop a pixel from a, add one to b.
  FrameBuffer a = f.raster, b = f.gl;
  size_t hit = a.index(80, 100), miss = a.index(2, 2);
  a.prim[hit] = kNoPrim;
  a.depth[hit] = kNoDepth;
  b.prim[miss] = 0;
  b.depth[miss] = 1.0f;
  Image8 marks = glref::heatmap_image(a, b, scale);
  EXPECT_EQ(marks.get(80, 100), kHeatOnlyB);
  EXPECT_EQ(marks.get(2, 2), kHeatOnlyB);
  a.prim[miss] = 0;
  a.depth[miss] = 1.0f;
  b.prim[miss] = kNoPrim;
  b.depth[miss] = kNoDepth;
  EXPECT_EQ(glref::heatmap_image(a, b, scale).get(2, 2), kHeatOnlyA);
}

}  // namespace
}  // namespace rastray
