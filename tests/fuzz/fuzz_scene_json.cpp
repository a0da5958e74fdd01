// The JSON scene loader: parse_scene_json on the input, with relative paths resolved in a scratch
// folder that holds a small mesh.obj (+ .mtl) and tex.png, so scenes may refer to them. Inputs that
// could name a file outside that folder ('/' or a JSON escape) are skipped, not to read the machine's
// files (/dev/zero, ...); reading devices and FIFOs is covered by the bad-input tests instead.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/image/image_io.h"
#include "common/scene/load/scene_loader.h"
#include "common/util/errors.h"
#include "fuzz_support.h"

namespace {
const std::filesystem::path& scene_dir() {
  static const std::filesystem::path dir = [] {
    using namespace rastray;
    std::filesystem::path d = fuzz::scratch_dir();
    fuzz::write_file(d / "mesh.obj",
                     "mtllib mesh.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nusemtl m\nf 1/1 2/2 3/3\n");
    fuzz::write_file(d / "mesh.mtl", "newmtl m\nKd 1 0.5 0.2\nmap_Kd tex.png\n");
    write_png(d / "tex.png", Image8(2, 2, glm::u8vec3(30, 60, 90)));
    return d;
  }();
  return dir;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rastray;
  std::string text(reinterpret_cast<const char*>(data), size);
  if (text.find('/') != std::string::npos || text.find('\\') != std::string::npos) return -1;  // not kept in the corpus
  try {
    Scene scene = parse_scene_json(text, scene_dir(), "fuzz.json");
    if (scene.materials.empty()) fuzz::invariant_failed("a scene without its default material");
    if (scene.triangles.empty() && scene.spheres.empty()) fuzz::invariant_failed("a scene with nothing to draw");
    for (const Triangle& t : scene.triangles) {
      if (t.material < 0 || size_t(t.material) >= scene.materials.size()) fuzz::invariant_failed("triangle material");
      for (uint32_t v : t.v)
        if (v >= scene.positions.size()) fuzz::invariant_failed("a triangle indexes past the positions");
    }
    for (const Material& m : scene.materials)
      if (m.texture >= int(scene.textures.size())) fuzz::invariant_failed("material texture index");
    if (scene.camera.width <= 0 || scene.camera.height <= 0) fuzz::invariant_failed("camera size");
  } catch (const InputError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos)
      fuzz::invariant_failed(std::string("multi-line error: ") + e.what());
  }
  return 0;
}
