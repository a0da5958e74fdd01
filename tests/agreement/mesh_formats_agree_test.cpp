// One mesh in four formats (Debian's assimp-testmodels: Wuson as OBJ, PLY, binary STL and OFF) gives the same
// triangles and the same compare figures; and every Debian model the formats issue names draws with no
// coverage mismatch between the two loops, as OBJ meshes do.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <tuple>

#include "common/scene/load/scene_loader.h"
#include "compare/diff.h"
#include "renderers/renderers.h"
#include "support/scenes.h"

namespace rastray {
namespace {

const std::filesystem::path kModels = "/usr/share/assimp/models";

#define SKIP_WITHOUT_MODELS() \
  if (!std::filesystem::exists(kModels)) GTEST_SKIP() << kModels << " missing: apt-get install assimp-testmodels"

// A corner in millionths: the text files write six decimals, and Assimp's number parser (fast_atof) is not
// correctly rounded, so 756 of Wuson's 3 732 PLY and OFF triangles have a corner a few float ulps (well below
// 5e-7) from the value strtod gives the OBJ. Rounding to the files' own precision makes them exactly equal.
using Corner = std::array<long long, 3>;
using Tri = std::array<Corner, 3>;

// A triangle by its corner positions, rotated so the smallest corner comes first (the winding is kept, or
// reversed when `flip`).
Tri canonical(const Scene& s, const Triangle& t, bool flip) {
  Tri tri;
  for (int k = 0; k < 3; ++k) {
    glm::vec3 p = s.positions[t.v[flip && k > 0 ? 3 - k : k]];
    tri[k] = {std::llround(p.x * 1e6), std::llround(p.y * 1e6), std::llround(p.z * 1e6)};
  }
  std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
  return tri;
}

// The scene's triangles as a sorted list of canonical triangles: independent of vertex order and welding.
std::vector<Tri> triangle_set(const Scene& s, bool flip = false) {
  std::vector<Tri> out;
  for (const Triangle& t : s.triangles) out.push_back(canonical(s, t, flip));
  std::sort(out.begin(), out.end());
  return out;
}

struct Figures {
  uint64_t covered = 0, coverage_mismatch = 0, prim_mismatch = 0;
};

Figures compare_figures(Scene scene, int width, int height) {
  resize_camera(scene, width, height);
  RenderOptions o;
  o.threads = 2;
  DiffReport d = diff(render_with("raster", scene, o).frame, render_with("raytrace", scene, o).frame);
  return {d.covered_a, d.coverage_mismatch, d.prim_mismatch};
}

TEST(MeshFormatsAgree, WusonInFourFormatsHasTheSameTrianglesAndFigures) {
  SKIP_WITHOUT_MODELS();
  Scene obj = load_scene(kModels / "OBJ/WusonOBJ.obj");
  std::vector<Tri> reference = triangle_set(obj);
  ASSERT_EQ(reference.size(), 3732u);
  Figures ref = compare_figures(obj, 96, 72);
  EXPECT_EQ(ref.coverage_mismatch, 0u);
  // Wuson.off lists every face's corners in the opposite order to the other three files (checked on the text);
  // Assimp keeps each file's order, so its triangles are compared with the winding reversed.
  for (auto [name, flip] : {std::pair{"PLY/Wuson.ply", false}, {"STL/Wuson.stl", false}, {"OFF/Wuson.off", true}}) {
    SCOPED_TRACE(name);
    auto start = std::chrono::steady_clock::now();
    Scene scene = load_scene(kModels / name);
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s: %zu triangles, %zu vertices, loaded in %.1f ms\n", name, scene.triangles.size(),
                scene.positions.size(), ms);
    // The same corners to the files' six decimals (the binary STL holds exactly the OBJ's floats).
    EXPECT_TRUE(triangle_set(scene, flip) == reference);
    // The same triangles and the same bounding box give the same framing, hence the same pixels covered.
    Figures f = compare_figures(scene, 96, 72);
    EXPECT_EQ(f.covered, ref.covered);
    EXPECT_EQ(f.coverage_mismatch, 0u);
    EXPECT_EQ(f.prim_mismatch, ref.prim_mismatch);
  }
}

class DebianModel : public ::testing::TestWithParam<const char*> {};

TEST_P(DebianModel, LoopsAgreeOnCoverage) {
  SKIP_WITHOUT_MODELS();
  auto start = std::chrono::steady_clock::now();
  Scene scene = load_scene(kModels / GetParam());
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %zu triangles, loaded in %.1f ms\n", GetParam(), scene.triangles.size(), ms);
  ASSERT_GT(scene.triangles.size(), 0u);
  Figures f = compare_figures(scene, 96, 72);
  EXPECT_GT(f.covered, 300u);  // the bare framing's bounding sphere leaves Wuson about 430 of 96x72 pixels
  EXPECT_EQ(f.coverage_mismatch, 0u);
}

INSTANTIATE_TEST_SUITE_P(Formats, DebianModel,
                         ::testing::Values("OBJ/WusonOBJ.obj", "PLY/Wuson.ply", "STL/Wuson.stl", "OFF/Wuson.off",
                                           "STL/Spider_ascii.stl", "STL/Spider_binary.stl",
                                           "glTF2/BoxTextured-glTF/BoxTextured.gltf",
                                           "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb",
                                           "glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf",
                                           "glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"));

}  // namespace
}  // namespace rastray
