// Against gl far from the origin, the depth differences are gl's float vertex transform (its vertex shader
// runs in float: at 1e5 a vertex moves by up to ulp(1e5)/2 = 0.004), and compare says so: float_transform,
// not depth_quantization, and the referee finds gl the wrong side on every disputed triangle pixel. (Same-
// primitive depths within gl's float rounding bound are no disagreement: 755 float_transform pixels are
// left of the 7 269 that a fixed 1e-6 threshold counted; compare/depth_bound.h.)
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace rastray {
namespace {

TEST(GlrefClasses, FarFromTheOriginGlIsFloatTransform) {
  auto r = test::run_cli("compare \"" + test::asset("scenes/stress/offset_1e5.json").string() +
                         "\" --left raster --right gl --json --out \"" + test::temp_dir().string() + "\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["mismatch_classes"]["float_transform"].get<int>(), 500);  // 755 measured
  EXPECT_EQ(j["mismatch_classes"]["depth_quantization"], 0);
  // Shadow pixels whose colours the exact shadow rays cannot rank (gl's float normals): 6 measured, no verdict.
  EXPECT_LE(j["mismatch_classes"]["other"].get<int>(), 10);
  EXPECT_EQ(j["mismatch_classes"]["favours"]["other"]["left_right"].get<int>() +
                j["mismatch_classes"]["favours"]["other"]["right_right"].get<int>(),
            0);
  EXPECT_GT(j["diff"]["referee"]["left_right"].get<int>(), 100);
}

}  // namespace
}  // namespace rastray
