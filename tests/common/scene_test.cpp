// The scene model: JSON fields, OBJ loading, bare-mesh framing, features.
#include <gtest/gtest.h>

#include <cmath>

#include "common/scene/load/scene_loader.h"
#include "common/scene/scene_builder.h"
#include "common/util/errors.h"
#include "support/test_support.h"

namespace rastray {
namespace {

Scene parse(const std::string& json) {
  return parse_scene_json(json, test::source_dir() / "assets" / "scenes", "t.json");
}

const char* kTriangle = R"({"meshes": [{"positions": [[0,0,0],[1,0,0],[0,1,0]], "triangles": [[0,1,2]]}],
  "camera": {"eye": [0,0,5], "target": [0,0,0]}})";

TEST(SceneJson, InlineTriangleWithDefaults) {
  Scene s = parse(kTriangle);
  ASSERT_EQ(s.triangles.size(), 1u);
  EXPECT_EQ(s.camera.width, 640);
  EXPECT_EQ(s.camera.fovy_deg, 45);
  EXPECT_TRUE(s.warnings.empty());
  Features f = s.features();
  EXPECT_FALSE(f.textures);
  EXPECT_FALSE(f.shadows);  // no lights
  EXPECT_FALSE(f.vertex_normals);
  std::vector<std::string> skipped = skipped_stages(f);
  EXPECT_NE(std::find(skipped.begin(), skipped.end(), "shadows (no shadow map, no shadow rays)"), skipped.end());
}

TEST(SceneJson, UnknownFieldIsAWarningNamingIt) {
  Scene s = parse(R"({"meshes": [{"positions": [[0,0,0],[1,0,0],[0,1,0]], "triangles": [[0,1,2]], "colour": 1}],
    "camera": {"eye": [0,0,5], "target": [0,0,0]}})");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0], "t.json: meshes[0].colour: unknown field, ignored");
}

TEST(SceneJson, WrongTypeNamesTheField) {
  try {
    parse(
        R"({"meshes": [], "spheres": [{"center": [0,0,0], "radius": 1}], "camera": {"eye": [0,0,5], "target": [0,0,0], "fovy": "wide"}})");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t.json: camera.fovy: expected a number, got a string");
  }
}

TEST(SceneJson, SyntaxErrorGivesLineAndColumn) {
  try {
    parse("{\n  \"meshes\": [,]\n}");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.json: line 2, column 14"), std::string::npos) << e.what();
  }
}

TEST(SceneJson, TransformMovesTheMesh) {
  Scene s = parse(R"({"meshes": [{"positions": [[1,0,0],[0,1,0],[0,0,1]], "triangles": [[0,1,2]],
    "transform": {"translate": [10, 0, 0], "rotate": [0, 0, 1, 90], "scale": 2}}], "camera": {"eye": [0,0,5], "target": [0,0,0]}})");
  // Scale, then rotate 90 degrees about z (x -> y), then translate: (1,0,0) -> (2,0,0) -> (0,2,0) -> (10,2,0).
  EXPECT_NEAR(s.positions[0].x, 10, 1e-6);
  EXPECT_NEAR(s.positions[0].y, 2, 1e-6);
}

TEST(SceneJson, DegenerateTrianglesAreDroppedAndCounted) {
  Scene s =
      parse(R"({"meshes": [{"positions": [[0,0,0],[1,0,0],[2,0,0],[0,1,0]], "triangles": [[0,1,2],[0,0,3],[0,1,3]]}],
    "camera": {"eye": [0,0,5], "target": [0,0,0]}})");
  EXPECT_EQ(s.triangles.size(), 1u);
  EXPECT_EQ(s.degenerate_triangles, 2);
}

TEST(SceneJson, CameraLookingAlongUpIsRejected) {
  EXPECT_THROW(
      parse(R"({"spheres": [{"center": [0,0,0], "radius": 1}], "camera": {"eye": [0,5,0], "target": [0,0,0]}})"),
      InputError);
}

TEST(SceneObj, CubeWithMtlAndTexture) {
  Scene s = load_scene(test::asset("meshes/cube.obj"));
  EXPECT_EQ(s.triangles.size(), 12u);  // six quads, triangulated
  EXPECT_EQ(s.textures.size(), 1u);
  Features f = s.features();
  EXPECT_TRUE(f.textures);
  EXPECT_TRUE(f.uvs);
  EXPECT_TRUE(f.vertex_normals);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings[0];
}

// docs/conventions.md, "Bare OBJ framing": eye = c + normalize(0.3, 0.4, 1) r / sin(fovy/2),
// near = max(1e-3 r, |eye - c| - 2r), far = |eye - c| + 2r.
TEST(SceneObj, BareMeshFramingConvention) {
  Scene s = load_scene(test::asset("meshes/cube.obj"));
  const Camera& c = s.camera;
  double r = 0.5 * std::sqrt(3.0);  // half the diagonal of the unit cube
  double distance = r / std::sin(glm::radians(22.5));
  glm::dvec3 eye = glm::normalize(glm::dvec3(0.3, 0.4, 1.0)) * distance;
  EXPECT_NEAR(glm::length(c.eye - eye), 0.0, 1e-6);
  EXPECT_NEAR(glm::length(c.target), 0.0, 1e-9);
  EXPECT_EQ(c.fovy_deg, 45.0);
  EXPECT_NEAR(c.near_plane, std::max(1e-3 * r, distance - 2 * r), 1e-9);
  EXPECT_NEAR(c.far_plane, distance + 2 * r, 1e-9);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_NEAR(glm::length(glm::dvec3(s.lights[0].position) - c.eye), 0.0, 1e-5);
}

TEST(SceneBuilder, AreaWeightedNormals) {
  // Two triangles sharing vertex 0: a big one in the xy plane and a small one in the xz plane.
  std::vector<glm::dvec3> p = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 1}, {1, 0, 0}};
  std::vector<glm::uvec3> t = {{0, 1, 2}, {0, 3, 4}};
  std::vector<glm::vec3> n = area_weighted_normals(p, t);
  // Weights are the areas (2 and 0.5): n0 ~ 2 (0,0,1) + 0.5 (0,1,0), normalized.
  glm::vec3 expected = glm::normalize(glm::vec3(0, 0.5f, 2.0f));
  EXPECT_NEAR(glm::length(n[0] - expected), 0.0f, 1e-6f);
}

TEST(SceneDefault, HasEverythingTheDefaultSceneShouldShow) {
  Scene s = default_scene();
  Features f = s.features();
  EXPECT_TRUE(f.textures && f.shadows && f.spheres && f.vertex_normals);
  EXPECT_GT(s.triangles.size(), 1000u);
  EXPECT_TRUE(s.warnings.empty());
}

}  // namespace
}  // namespace rastray
