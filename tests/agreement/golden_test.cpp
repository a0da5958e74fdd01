// Golden images: each asset scene by the fast raster and the fast raycaster, compared with
// assets/golden/<scene>_<renderer>.png. RASTRAY_UPDATE_GOLDEN=1 rewrites them instead; on a failure the
// actual, expected and difference images are written to build/test_output/<test>/ (the log says where).
#include <gtest/gtest.h>

#include <cstdlib>

#include "common/image/image_io.h"
#include "renderers/renderers.h"
#include "support/scenes.h"
#include "support/test_support.h"

namespace rastray {
namespace {

struct GoldenCase {
  std::string scene, renderer;
};

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesTheCommittedImage) {
  const GoldenCase& c = GetParam();
  RenderOptions o;
  o.threads = 2;
  Image8 actual = encode_srgb(render_with(c.renderer, test::asset_scene(c.scene, 160, 120), o).frame);
  auto golden = test::asset("golden/" + c.scene + "_" + c.renderer + ".png");
  const char* update = std::getenv("RASTRAY_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    write_png(golden, actual);
    GTEST_SKIP() << "rewrote " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden)) << golden << " missing: run with RASTRAY_UPDATE_GOLDEN=1";
  Image8 expected = drop_alpha(read_png(golden));
  ASSERT_EQ(expected.width, actual.width);
  ASSERT_EQ(expected.height, actual.height);
  // Tolerance: the renders are deterministic, but another libm (pow, sin) or CPU may move a value by an
  // 8-bit step, and a pixel centre within rounding of a silhouette may flip. So: every channel within 2
  // steps, except at most 0.5 % of the pixels.
  size_t off = 0;
  Image8 difference(actual.width, actual.height);
  for (size_t i = 0; i < actual.rgb.size(); i += 3) {
    int m = 0;
    for (int k = 0; k < 3; ++k) m = std::max(m, std::abs(int(actual.rgb[i + k]) - int(expected.rgb[i + k])));
    off += m > 2;
    difference.rgb[i] = difference.rgb[i + 1] = difference.rgb[i + 2] = uint8_t(std::min(255, m * 8));
  }
  size_t pixels = size_t(actual.width) * actual.height;
  if (off * 200 > pixels) {
    auto dir = test::temp_dir();
    write_png(dir / "actual.png", actual);
    write_png(dir / "expected.png", expected);
    write_png(dir / "difference.png", difference);
    ADD_FAILURE() << off << " of " << pixels << " pixels differ by more than 2; see " << dir;
  }
}

std::vector<GoldenCase> cases() {
  std::vector<GoldenCase> out;
  for (const std::string& s : test::asset_scene_names())
    for (const char* r : {"raster", "raytrace"}) out.push_back({s, r});
  return out;
}

INSTANTIATE_TEST_SUITE_P(Assets, Golden, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return info.param.scene + "_" + info.param.renderer; });

}  // namespace
}  // namespace rastray
