// The viewer's cost view and structure overlay in a real X server, at the two window sizes a classroom
// projector and a laptop give (1280x720, 1920x1080):
//   - `--show-right cost --accel grid`: the raycaster's panel is exactly its grid's cost map on viridis over
//     the log scale (cost_image.h's map; the picture is computed on the CPU and uploaded as it is, so byte
//     for byte), the torus (4 096 triangles) costs more than the floor (2), and the key's colour bar is drawn;
//   - `--structure 3`: the BVH's boxes are drawn over the raycaster's panel where the sidecar says (the
//     panel differs from the CLI's render only near the listed segments, and on hundreds of pixels), the
//     probed ray's walk is its ray up to its hit and reaches the leaf holding the primitive the pixel shows,
//     the overall colours come from a sample of the frame's rays, and the rasterizer's panel shows its tiles.
#include <gtest/gtest.h>

#include "common/image/cost_image.h"
#include "common/scene/load/scene_loader.h"
#include "common/shading/primitive_hit.h"
#include "raster/zbuffer.h"
#include "raytrace/bvh.h"
#include "renderers/renderers.h"
#include "support/test_support.h"
#include "viewer/structure_view.h"
#include "viewer/viewer_test_util.h"

namespace rastray {
namespace {

static_assert(viewer::kRasterTileSize == raster::kTileSize, "the overlay's tiles must be the rasterizer's");

// Small enough to be drawn 1:1 beside the controls at 1280x720, so the panel's pixels are the frame's.
constexpr int kWidth = 240, kHeight = 180;
constexpr uint32_t kFloorTriangles = 2;  // default.json: the floor quad, then the torus (4 096 triangles)

std::string q(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

int channel_difference(glm::u8vec3 a, glm::u8vec3 b) {
  return std::max({std::abs(int(a.r) - b.r), std::abs(int(a.g) - b.g), std::abs(int(a.b) - b.b)});
}

class ViewerCost : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    if (!test::have_xvfb_run()) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
    dir = test::temp_dir();
    scene_path = test::asset("scenes/default.json");
    scene = load_scene(scene_path);
    resize_camera(scene, kWidth, kHeight);
  }
  test::Screenshot shoot(const std::string& args) {
    std::string log, window = GetParam();
    auto png = dir / ("shot_" + window + ".png");
    int status = test::run_viewer(q(scene_path) + " --size " + std::to_string(kWidth) + "x" + std::to_string(kHeight) +
                                      " --window " + window + " " + args + " --screenshot " + q(png),
                                  log, "2000x1200");
    EXPECT_EQ(status, 0) << log;
    test::Screenshot shot = test::read_screenshot(png);
    for (int i = 0; i < 2; ++i)
      EXPECT_EQ(shot.sidecar["panels"][i]["scale"].get<double>(), 1.0) << "not drawn 1:1 at " << window;
    return shot;
  }
  std::filesystem::path dir, scene_path;
  Scene scene;
};

TEST_P(ViewerCost, CostViewIsTheCostMapOnViridis) {
  // The ladders' options reach the panels' renders: the grid's cost map, not the default BVH's.
  test::Screenshot shot =
      shoot("--left raster --right raytrace --show-right cost --accel grid --raster-traversal bbox");
  const auto& side = shot.sidecar["panels"][1];
  ASSERT_EQ(side["show"], "cost") << side.dump();
  EXPECT_TRUE(side["options"]["cost_map"].get<bool>());
  EXPECT_EQ(side["options"]["accel"], "grid");
  EXPECT_EQ(shot.sidecar["panels"][0]["options"]["raster_traversal"], "bbox");

  RenderOptions options;
  options.cost_map = true;
  options.accel = AccelStructure::Grid;
  FrameBuffer frame = render_with("raytrace", scene, options).frame;
  std::vector<uint32_t> total = total_cost(frame.cost);
  const uint32_t max = *std::max_element(total.begin(), total.end());
  EXPECT_EQ(side["cost_max"].get<uint32_t>(), max);
  Image8 panel = shot.panel("right");
  ASSERT_EQ(panel.width, kWidth);
  ASSERT_EQ(panel.height, kHeight);
  size_t wrong = 0;
  double torus_t = 0, floor_t = 0;
  size_t torus_n = 0, floor_n = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const size_t i = frame.index(x, y);
      const double t = cost_position(total[i], max);
      wrong += panel.get(x, y) != viridis(t);
      const uint32_t prim = frame.prim[i];
      if (prim < kFloorTriangles) floor_t += t, ++floor_n;
      if (prim >= kFloorTriangles && prim < scene.triangles.size()) torus_t += t, ++torus_n;
    }
  EXPECT_EQ(wrong, 0u) << "pixels of the cost panel that are not the cost map's viridis colour";
  ASSERT_GT(torus_n, 1000u);
  ASSERT_GT(floor_n, 1000u);
  EXPECT_GT(torus_t / torus_n, floor_t / floor_n + 0.1) << "the torus's pixels should cost more than the floor's";

  // The key under the panel: its bar runs from viridis(0) to viridis(1), so both ends' colours are there.
  // The key is as wide as the panel's column, which may be wider than the panel: up to the diff panel.
  const int x0 = side["x"], y0 = int(side["y"]) + int(side["height"]), x1 = shot.sidecar["panels"][2]["x"];
  size_t dark = 0, bright = 0;
  for (int y = y0; y < std::min(shot.image.height, y0 + 300); ++y)
    for (int x = x0; x < x1; ++x) {
      // Within 4 levels: the bar is drawn in steps, its end steps' colours a step's middle away from the ends.
      dark += channel_difference(shot.image.get(x, y), viridis(0)) <= 4;
      bright += channel_difference(shot.image.get(x, y), viridis(1)) <= 4;
    }
  // Each end step is a column or two of pixels (128 steps across the panel's column), a text line high.
  EXPECT_GE(dark, 8u) << "no colour bar under the cost panel";
  EXPECT_GE(bright, 8u) << "no colour bar under the cost panel";
}

TEST_P(ViewerCost, StructureOverlayDrawsTheBvhAndTheTiles) {
  RenderOptions options;
  FrameBuffer ray_frame = render_with("raytrace", scene, options).frame;
  // The probe on a torus pixel: the first of the torus's in the frame's scan order, half way down.
  int px = -1, py = kHeight / 3;
  for (int x = 0; x < kWidth && px < 0; ++x)
    if (uint32_t p = ray_frame.prim[ray_frame.index(x, py)]; p >= kFloorTriangles && p < scene.triangles.size()) px = x;
  ASSERT_GE(px, 0) << "no torus pixel on row " << py;
  test::Screenshot shot = shoot("--left raster --right raytrace --accel bvh --structure 3 --probe " +
                                std::to_string(px) + "," + std::to_string(py));
  const auto& right = shot.sidecar["panels"][1];
  ASSERT_TRUE(right.contains("structure")) << right.dump();
  const auto& st = right["structure"];
  EXPECT_EQ(st["depth"].get<int>(), 3);
  EXPECT_GE(st["shapes"].get<int>(), 4);  // a depth-3 cut of a 2 137-node tree: up to 8 boxes
  ASSERT_FALSE(st["entered"].empty());
  EXPECT_EQ(st["entered"][0].get<uint32_t>(), 0u) << "the walk starts at the root";
  // The overall colours: a sample of the frame's rays, and in a tree no node is entered by more than the root.
  EXPECT_GT(st["visit_rays"].get<int>(), 1000);
  EXPECT_GT(st["root_visits"].get<int>(), 0);
  EXPECT_EQ(st["root_visits"].get<int>(), st["visits_max"].get<int>());

  // The walk is the probed pixel's ray up to its hit (not to the far plane: the probe comes a frame after
  // the pixel, and the walk must be redone then).
  {
    auto shared = std::make_shared<const Scene>(scene);
    viewer::StructureView view;
    view.update(shared, AccelStructure::Bvh, 1);
    PrimaryRay r = primary_ray(CameraFrame(scene.camera), px, py);
    Counters k;
    std::optional<PrimitiveHit> hit =
        raytrace::Bvh(scene, 1).closest(r.ray, r.t_min, r.t_max, geometry::RayTriangleTest{}, k);
    ASSERT_TRUE(hit);
    EXPECT_EQ(st["entered"].get<std::vector<uint32_t>>(), view.walk(r.ray, r.t_min, hit->t).entered);
  }
  // The walk reaches the leaf that holds the primitive the pixel shows.
  const uint32_t prim = ray_frame.prim[ray_frame.index(px, py)];
  ASSERT_GE(prim, kFloorTriangles);
  raytrace::Bvh bvh(scene, 1, raytrace::Bvh::Traversal::Scalar);
  bool reached = false;
  for (const auto& id : st["entered"]) {
    const raytrace::BvhNode& n = bvh.nodes().at(id.get<uint32_t>());
    for (uint32_t k = 0; k < n.count; ++k) reached |= bvh.prims()[n.first + k] == prim;
  }
  EXPECT_TRUE(reached) << "no entered leaf lists primitive " << prim;

  // The boxes are on the raycaster's panel, where the sidecar lists them: the panel is the CLI's frame but
  // near the segments, and differs from it on many pixels there.
  Image8 want = encode_srgb(ray_frame), panel = shot.panel("right");
  std::vector<bool> mask = test::overlay_mask(right);
  size_t changed = 0, changed_outside = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      if (channel_difference(panel.get(x, y), want.get(x, y)) > 1) {
        ++changed;
        changed_outside += !mask[size_t(y) * kWidth + x];
      }
  EXPECT_GT(changed, 300u) << "the structure's edges are not drawn";
  EXPECT_EQ(changed_outside, 0u) << "drawn where the sidecar lists nothing";

  // The rasterizer's panel: its tile grid, a line down the boundary between tile columns 0 and 1.
  Image8 raster_want = encode_srgb(render_with("raster", scene, options).frame), left = shot.panel("left");
  int rows_with_line = 0;
  for (int y = 0; y < kHeight; ++y) {
    bool line = false;
    for (int x : {viewer::kRasterTileSize - 1, viewer::kRasterTileSize})
      line |= channel_difference(left.get(x, y), raster_want.get(x, y)) > 2;
    rows_with_line += line;
  }
  EXPECT_GT(rows_with_line, kHeight * 8 / 10) << "no tile boundary at x = " << viewer::kRasterTileSize;
}

INSTANTIATE_TEST_SUITE_P(Windows, ViewerCost, ::testing::Values("1280x720", "1920x1080"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace rastray
