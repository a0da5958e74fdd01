// The one option table (common/shading/option_settings.h): every key reads its value and writes it back, a
// change on one side is said as KEY=VALUE, and bad text is refused naming where it came from.
#include <gtest/gtest.h>

#include "common/shading/option_settings.h"
#include "common/util/errors.h"

namespace rastray {
namespace {

// A value for every key that is not its default, so setting it must show as a difference.
const std::vector<std::string> kChanged = {
    "threads=3",         "shadow-offset=epsilon",   "shadow-epsilon=0.001",  "shadow-epsilon-fixed=true",
    "shadow-bias=0",     "shadow-normal-offset=0",  "shadow-map-size=512",   "sphere-segments=24",
    "tessellation=12",   "root-finder=sturm",       "bound=box",             "root-tolerance=1e-09",
    "root-steps=64",     "ray-triangle=moller",     "precision=float",       "texture-filter=nearest",
    "spp=4",             "edge-functions=fixed4",   "top-left=false",        "affine=true",
    "accel=kdtree",      "raster-traversal=screen", "depth-format=int24",   "slip=last-hit"};

TEST(OptionSettings, EveryKeyIsReadAndSaidBack) {
  ASSERT_EQ(setting_keys().size(), kChanged.size()) << "a key without a test value";
  for (const std::string& text : kChanged) {
    RenderOptions o;
    apply_settings(o, {text}, "--left-set");
    std::vector<std::string> said = settings_that_differ(o, RenderOptions{});
    // shadow-epsilon and shadow-epsilon-fixed also select the epsilon offset.
    const bool selects_offset = text.rfind("shadow-epsilon", 0) == 0;
    ASSERT_EQ(said.size(), selects_offset ? 2u : 1u) << text;
    EXPECT_EQ(said.back(), text) << text;
  }
}

TEST(OptionSettings, AnExplicitOffsetWinsOverTheEpsilonsChoice) {
  RenderOptions o;
  apply_settings(o, {"shadow-epsilon=0", "shadow-offset=bound"}, "--left-set");
  EXPECT_EQ(o.shadow_offset, ShadowOffset::Bound);
  EXPECT_EQ(o.shadow_epsilon, 0.0);
  RenderOptions e;
  apply_settings(e, {"shadow-epsilon=0"}, "--left-set");
  EXPECT_EQ(e.shadow_offset, ShadowOffset::Epsilon);
}

TEST(OptionSettings, ABareSwitchIsTrueAndNoTopLeftIsItsOpposite) {
  RenderOptions o;
  apply_settings(o, {"affine", "no-top-left"}, "--right-set");
  EXPECT_FALSE(o.perspective_correct);
  EXPECT_FALSE(o.top_left_rule);
}

TEST(OptionSettings, BadTextNamesWhereItCameFrom) {
  auto message = [](const std::string& text) {
    RenderOptions o;
    try {
      apply_settings(o, {text}, "--left-set");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("spp=5"), "--left-set spp=5: expected a square from 1 to 256 (1, 4, 9, ...), got 5");
  EXPECT_EQ(message("accel=octree"),
            "--left-set accel=octree: expected one of none, sphere, box, grid, kdtree, bvh-median, bvh");
  EXPECT_EQ(message("threads=010"),
            "--left-set threads=010: expected an integer from 0 to 256, got 010 (no leading 0: it would be read as octal)");
  EXPECT_EQ(message("shadow-bias=nan"), "--left-set shadow-bias=nan: expected a finite number >= 0, got nan");
  EXPECT_EQ(message("size=64x48").rfind("--left-set size=64x48: expected KEY=VALUE with KEY one of threads, ", 0), 0u);
}

}  // namespace
}  // namespace rastray

namespace rastray {
namespace {

// A side's label names only what its own loop uses: the tessellation is the rasterizer's, epsilon the rays'.
TEST(OptionSettings, ASidesWordsKeepToItsKindOfLoop) {
  RenderOptions a, b;
  apply_settings(a, {"tessellation=12", "shadow-epsilon=0", "threads=2"}, "--left-set");
  EXPECT_EQ(settings_words(a, b, false), "threads=2, tessellation=12");
  EXPECT_EQ(settings_words(a, b, true), "threads=2, shadow-offset=epsilon, shadow-epsilon=0");
  for (std::string_view key : setting_keys()) (void)setting_scope(key);  // every key has a scope
  EXPECT_EQ(setting_scope("precision"), SettingScope::Rays);
  EXPECT_EQ(setting_scope("depth-format"), SettingScope::Raster);
  EXPECT_EQ(setting_scope("texture-filter"), SettingScope::Both);
}

}  // namespace
}  // namespace rastray
