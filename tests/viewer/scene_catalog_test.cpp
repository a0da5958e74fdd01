// The viewer's scene picker: the built-in scene first, then every .json under assets/scenes sorted; a dropped file is
// added once, however its path is spelled.
#include <gtest/gtest.h>

#include "support/test_support.h"
#include "viewer/scene_catalog.h"

namespace rastray::viewer {
namespace {

TEST(ViewerSceneCatalog, ListsTheBuiltInSceneThenTheAssetScenes) {
  SceneCatalog catalog(test::asset("scenes"));
  const auto& e = catalog.entries();
  ASSERT_GE(e.size(), 4u);
  EXPECT_TRUE(e[0].path.empty());
  for (size_t i = 1; i < e.size(); ++i) {
    EXPECT_EQ(std::filesystem::path(e[i].path).extension(), ".json");
    if (i > 1) EXPECT_LT(e[i - 1].path, e[i].path);
  }
}

TEST(ViewerSceneCatalog, ListsTheSubfoldersScenesByTheirPathInTheFolder) {
  SceneCatalog catalog(test::asset("scenes"));
  bool acne = false;
  for (const SceneEntry& e : catalog.entries()) acne |= e.label == "stress/shadow_acne.json";
  EXPECT_TRUE(acne) << "the stress scenes are in the menu";
  // Another folder adds its scenes once, however often it is added.
  size_t before = catalog.entries().size();
  catalog.add_folder(test::asset("scenes/stress"));
  EXPECT_EQ(catalog.entries().size(), before);
}

TEST(ViewerSceneCatalog, ADroppedFileIsAddedOnce) {
  SceneCatalog catalog(test::asset("scenes"));
  size_t before = catalog.entries().size();
  auto mesh = test::asset("meshes/cube.obj");
  size_t i = catalog.add(mesh.string());
  EXPECT_EQ(catalog.entries().size(), before + 1);
  EXPECT_EQ(catalog.add((mesh.parent_path() / "." / mesh.filename()).string()), i);
  // An asset scene is listed already.
  size_t listed = 0;
  for (size_t k = 0; k < catalog.entries().size(); ++k)
    if (std::filesystem::path(catalog.entries()[k].path).filename() == "default.json") listed = k;
  ASSERT_GT(listed, 0u);
  EXPECT_EQ(catalog.add(test::asset("scenes/default.json").string()), listed);
  EXPECT_EQ(catalog.entries().size(), before + 1);
}

TEST(ViewerSceneCatalog, OpensScenesAndMeshesOnly) {
  EXPECT_TRUE(SceneCatalog::loadable("a/b/mesh.OBJ"));
  EXPECT_TRUE(SceneCatalog::loadable("scene.json"));
  for (const char* mesh : {"bunny.ply", "part.STL", "cube.off", "box.gltf", "box.glb"})
    EXPECT_TRUE(SceneCatalog::loadable(mesh)) << mesh;
  EXPECT_FALSE(SceneCatalog::loadable("texture.png"));
  EXPECT_FALSE(SceneCatalog::loadable("README"));
}

}  // namespace
}  // namespace rastray::viewer
