// Geometry at the edges of the number line through the real CLI (issue 14, items 1, 2 and 7): a triangle
// billions of pixels off screen, a fovy of 1e-8 degrees, coordinates near the float limit. Every renderer and
// every variant of the fast rasterizer must exit 0 or 2, never crash or hang, and an image it draws must be
// sane: covered pixels at finite depths, and the rasterizer covering what the raycaster covers.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "badinput/bad_input_support.h"
#include "common/image/image_io.h"

namespace rastray::test {
namespace {

const std::vector<std::string> kRenderers = {"raster", "raster-naive", "raytrace", "raytrace-naive"};

// Every variant of the fast rasterizer's pixel loop, as command-line options ("" is the default loop).
std::vector<std::string> raster_variants() {
  std::vector<std::string> v;
  for (const char* edges : {"double", "float", "fixed4", "fixed8"})
    for (const char* depth : {"eye", "float", "reversed", "int24"})
      v.push_back(std::string("--edge-functions ") + edges + " --depth-format " + depth);
  v.push_back("--no-top-left");
  v.push_back("--affine");
  return v;
}

// One triangle (inline positions) seen from `eye` toward `target`.
std::string triangle_scene(const std::string& positions, const std::string& camera_extra = "",
                           const std::string& eye = "[0, 0, 0]", const std::string& target = "[0, 0, -1]") {
  return R"({"camera": {"eye": )" + eye + R"(, "target": )" + target + camera_extra +
         R"(}, "lights": [{"position": [0, 0, 0]}], "meshes": [{"positions": )" + positions +
         R"(, "triangles": [[0, 1, 2]]}]})";
}

// What `render --json` reports, and the depth it wrote: covered pixels, and whether each covered one has a
// finite depth and each empty one +inf.
struct Rendered {
  int exit_code = -1;
  std::string err;
  long covered = -1;
  bool depths_sane = false;
};

Rendered render(const std::filesystem::path& scene, const std::string& renderer, const std::string& size,
                const std::string& extra = "") {
  auto dir = scene.parent_path();
  CommandResult r =
      run_cli("render " + quote(scene) + " --renderer " + renderer + " --size " + size + " --threads 2 --out " +
              quote(dir / "out.png") + " --depth " + quote(dir / "depth.pfm") + " --json " + extra);
  Rendered out{r.exit_code, r.err};
  if (r.exit_code != 0) return out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  out.covered = j.at("covered").get<long>();
  DepthImage depth = read_pfm(dir / "depth.pfm");
  long finite = 0;
  bool sane = true;
  for (float d : depth.depth) {
    finite += std::isfinite(d);
    sane = sane && (std::isfinite(d) ? d > 0 : d == INFINITY);
  }
  out.depths_sane = sane && finite == out.covered;
  return out;
}

// Renders `scene` with every renderer and every raster variant: exit 0, sane depths, and `covered` pixels
// each (a tolerance of `slack` pixels between loops, where the test says why).
void expect_every_loop_covers(const std::filesystem::path& scene, const std::string& size, long covered, long slack = 0,
                              bool variants = true) {
  std::vector<std::pair<std::string, std::string>> runs;
  for (const std::string& r : kRenderers) runs.push_back({r, ""});
  if (variants)
    for (const std::string& v : raster_variants()) runs.push_back({"raster", v});
  for (const auto& [renderer, variant] : runs) {
    SCOPED_TRACE(renderer + " " + variant);
    Rendered r = render(scene, renderer, size, variant);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.depths_sane) << "a covered pixel without a finite depth, or an empty one with one";
    EXPECT_NEAR(r.covered, covered, slack);
  }
}

// Item 1: x = 1e8 at depth 1 is about 8e10 pixels to the right of a 640x480 screen; the fast rasterizer's
// pixel box converted that to INT_MIN and the binning wrote outside its tile lists (exit 139).
TEST(FarGeometry, TriangleBillionsOfPixelsOffScreenIsDrawnByEveryLoop) {
  auto dir = temp_dir();
  for (const char* x : {"1e7", "1e8", "1e12", "1e17"}) {
    SCOPED_TRACE(x);
    const std::string X = x;
    write_bytes(dir / "far.json", triangle_scene("[[" + X + ", -1, -1], [" + X + ", 1, -1], [" + X + ", 1, -2]]"));
    expect_every_loop_covers(dir / "far.json", "640x480", 0, 0, X == "1e8");  // the variants once
  }
}

// The same triangle reaching from the screen's middle to 1e8 off screen: the box is clamped, the visible part
// drawn, exactly the right half (16 x 24) in every loop: the far vertex's screen position is rounded by about
// 1e-8 px, and no pixel centre lies that close to an edge here.
TEST(FarGeometry, TriangleFromTheScreenToFarOffItIsClampedNotLost) {
  auto dir = temp_dir();
  write_bytes(dir / "reach.json", triangle_scene("[[0, -1, -1], [1e8, -1, -1], [0, 1, -1]]"));
  Rendered reference = render(dir / "reach.json", "raytrace", "32x24");
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  EXPECT_EQ(reference.covered, 16 * 24);
  expect_every_loop_covers(dir / "reach.json", "32x24", 16 * 24);
}

// Ordinary geometry through a fovy of 1e-8 degrees: the screen is 1.7e-10 units wide at depth 1, so every
// screen coordinate of the triangle is ~1e10 pixels; the target lies on its lower edge, half the frame covered.
TEST(FarGeometry, TinyFovyDrawsTheSameHalfFrameInEveryLoop) {
  auto dir = temp_dir();
  write_bytes(dir / "narrow.json",
              triangle_scene("[[-1, 0, -1], [1, 0, -1], [0, 1, -1]]", R"(, "fovy": 1e-8, "near": 0.5, "far": 2)"));
  Rendered reference = render(dir / "narrow.json", "raytrace", "32x24");
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  // Rows 0-11 are above the edge (y = 0 is at the boundary between rows 11 and 12): 12 x 32 pixels.
  EXPECT_EQ(reference.covered, 12 * 32);
  expect_every_loop_covers(dir / "narrow.json", "32x24", 12 * 32);
  // Beside the view instead: ~1e11 pixels to the right, the box that once became INT_MIN (exit 139).
  write_bytes(dir / "beside.json",
              triangle_scene("[[1, 0, -1], [2, 0, -1], [1, 1, -1]]", R"(, "fovy": 1e-8, "near": 0.5, "far": 2)"));
  expect_every_loop_covers(dir / "beside.json", "32x24", 0);
}

// The same through compare, accuracy and bench, which draw with the fast rasterizer too.
TEST(FarGeometry, CompareAccuracyAndBenchSurviveIt) {
  auto dir = temp_dir();
  write_bytes(dir / "far.json", triangle_scene("[[1e8, -1, -1], [1e8, 1, -1], [1e8, 1, -2]]"));
  CommandResult c = run_cli("compare " + quote(dir / "far.json") + " --size 64x48 --json --out " + quote(dir / "cmp"));
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(nlohmann::json::parse(c.out).at("diff").at("coverage_mismatch").get<long>(), 0);
  CommandResult a = run_cli("accuracy " + quote(dir / "far.json") + " --size 32x24 --json --out " + quote(dir / "acc"));
  EXPECT_EQ(a.exit_code, 0) << a.err;
  CommandResult b =
      run_cli("bench " + quote(dir / "far.json") + " --size 32x24 --runs 1 --warmup 0 --json --loops raster");
  EXPECT_EQ(b.exit_code, 0) << b.err;
}

// Item 2: `step --renderer raster` on that triangle walked its 2^31-wide box (inner_total 18446743970630339584).
// Now a box on the screen: nothing to test for a triangle entirely off it, and the step ends at once.
TEST(FarGeometry, StepOnAFarTriangleCountsPixelsOnTheScreen) {
  auto dir = temp_dir();
  write_bytes(dir / "far.json", triangle_scene("[[1e8, -1, -1], [1e8, 1, -1], [1e8, 1, -2]]"));
  write_bytes(dir / "reach.json", triangle_scene("[[0, -1, -1], [1e8, -1, -1], [0, 1, -1]]"));
  for (const char* scene : {"far.json", "reach.json"}) {
    SCOPED_TRACE(scene);
    CommandResult r =
        run_cli("step " + quote(dir / scene) + " --renderer raster --size 64x48 --outer 0 --inner 5 --json --out " +
                quote(dir / "frame.png"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const uint64_t inner_total = nlohmann::json::parse(r.out).at("inner_total").get<uint64_t>();
    EXPECT_LE(inner_total, uint64_t(64 * 48));
    // The whole triangle as one step: before, a walk over 2^31 x 2^31 pixels that never ended.
    CommandResult whole = run_cli("step " + quote(dir / scene) +
                                  " --renderer raster --size 64x48 --outer 1 --json --out " + quote(dir / "frame.png"));
    ASSERT_EQ(whole.exit_code, 0) << whole.err;
    EXPECT_EQ(nlohmann::json::parse(whole.out).at("outer").get<uint64_t>(), 1u);
  }
}

// Item 7: coordinates near the float limit rendered black, "337 covered", every depth +inf (squares of
// distances overflow the shading's floats). Refused at load, naming the field or line and the limit.
TEST(FarGeometry, CoordinatesBeyondTheSceneExtentAreRefusedAtLoad) {
  auto dir = temp_dir();
  write_bytes(dir / "huge.json", triangle_scene("[[3e38, -1, -1], [3e38, 1, -1], [-3e38, 1, -2]]"));
  write_bytes(dir / "eye.json",
              triangle_scene("[[0, 0, -1], [1, 0, -1], [0, 1, -1]]", "", "[0, 0, 2e18]", "[0, 0, 0]"));
  write_bytes(dir / "huge.obj", "v 0 0 0\nv 3e38 0 0\nv 0 -3e38 0\nf 1 2 3\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"huge.json", "huge.json: meshes[0].positions[0]: expected finite numbers within +-1e18"},
      {"eye.json", "eye.json: camera.eye: expected coordinates within +-1e18"},
      {"huge.obj", "huge.obj:2: v: \"3e38\" is too far out, expected x y z within +-1e18"}};
  for (const auto& [scene, message] : cases)
    for (const std::string& renderer : kRenderers) {
      SCOPED_TRACE(scene + " " + renderer);
      write_bytes(dir / "out.png", "previous");
      CommandResult r = run_cli("render " + quote(dir / scene) + " --renderer " + renderer + " --size 32x24 --out " +
                                quote(dir / "out.png"));
      expect_bad_input(r, {message, "shading squares distances in float"});
      EXPECT_EQ(read_bytes(dir / "out.png"), "previous");
    }
}

// Just inside the extent: a triangle 8e17 across, 1e18 away, is drawn with finite depths by every loop.
TEST(FarGeometry, SceneAtTheEdgeOfTheExtentRendersWithFiniteDepths) {
  auto dir = temp_dir();
  write_bytes(dir / "edge.json",
              triangle_scene("[[-4e17, -3e17, -1e18], [4e17, -3e17, -1e18], [0, 3e17, -1e18]]", R"(, "far": 1e19)"));
  Rendered reference = render(dir / "edge.json", "raytrace", "32x24");
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  EXPECT_GT(reference.covered, 50);
  expect_every_loop_covers(dir / "edge.json", "32x24", reference.covered, 0);
}

}  // namespace
}  // namespace rastray::test
