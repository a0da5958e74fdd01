// A refactoring guard: every renderer's frame (colour, depth, prim, counters) written to a folder once,
// and compared bit for bit on later runs. Set RASTRAY_RECORDED_FRAMES=DIR: the first run records,
// later runs compare. Used to check that turning the loops into cursors changed no bit of render().
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "common/scene/load/scene_loader.h"
#include "renderers/renderers.h"
#include "support/test_support.h"

namespace rastray {
namespace {

// The frame as raw bytes: sizes, colour, depth, prim and every counter.
std::string frame_bytes(const FrameBuffer& f) {
  std::string out;
  auto put = [&](const void* p, size_t n) { out.append(static_cast<const char*>(p), n); };
  put(&f.width, sizeof f.width);
  put(&f.height, sizeof f.height);
  put(f.color.data(), f.color.size() * sizeof(glm::vec3));
  put(f.depth.data(), f.depth.size() * sizeof(float));
  put(f.prim.data(), f.prim.size() * sizeof(uint32_t));
  put(&f.counters, sizeof f.counters);
  return out;
}

TEST(StepRefactor, FramesMatchRecordedOnes) {
  const char* dir_env = std::getenv("RASTRAY_RECORDED_FRAMES");
  if (!dir_env) GTEST_SKIP() << "set RASTRAY_RECORDED_FRAMES=DIR to record (first run) or compare frames";
  std::filesystem::path dir(dir_env);
  std::filesystem::create_directories(dir);
  struct Case {
    std::string name;
    Scene scene;
  };
  std::vector<Case> cases;
  for (auto [w, h] : {std::pair{64, 48}, std::pair{160, 120}}) {
    Scene s = default_scene();
    resize_camera(s, w, h);
    cases.push_back({"default_" + std::to_string(w), s});
  }
  Scene cube = load_scene(test::asset("meshes/cube.obj"));
  resize_camera(cube, 96, 72);
  cases.push_back({"cube_96", cube});
  for (const Case& c : cases) {
    for (std::string renderer : {"raster", "raster-naive", "raytrace", "raytrace-naive"}) {
      for (int threads : {1, 2}) {
        RenderOptions options;
        options.threads = threads;
        std::string bytes = frame_bytes(render_with(renderer, c.scene, options).frame);
        auto file = dir / (c.name + "_" + renderer + "_t" + std::to_string(threads) + ".bin");
        if (!std::filesystem::exists(file)) {
          std::ofstream(file, std::ios::binary) << bytes;
          continue;
        }
        std::ifstream in(file, std::ios::binary);
        std::string recorded((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        EXPECT_TRUE(recorded == bytes) << file << ": the frame differs from the recorded one";
      }
    }
  }
}

}  // namespace
}  // namespace rastray
