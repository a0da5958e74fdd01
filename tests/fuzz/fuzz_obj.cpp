// The OBJ + MTL loader: load_scene on mesh.obj, its mesh.mtl and a texture tex.png, all three cut
// from one input at "\n=====\n" (a missing part means a missing file). Bad input may only end in
// InputError; any other exception, crash, leak or sanitizer report is a finding.
#include <cstddef>
#include <cstdint>

#include "common/scene/load/scene_loader.h"
#include "common/util/errors.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rastray;
  const std::filesystem::path& dir = fuzz::scratch_dir();
  std::vector<std::string_view> parts = fuzz::split(data, size, "\n=====\n", 3);
  const char* names[3] = {"mesh.obj", "mesh.mtl", "tex.png"};
  for (size_t i = 0; i < 3; ++i) {
    if (i < parts.size())
      fuzz::write_file(dir / names[i], parts[i]);
    else
      std::filesystem::remove(dir / names[i]);
  }
  try {
    Scene scene = load_scene(dir / "mesh.obj");
    if (scene.triangles.empty()) fuzz::invariant_failed("an OBJ loaded without triangles");
    for (const Triangle& t : scene.triangles)
      for (uint32_t v : t.v)
        if (v >= scene.positions.size()) fuzz::invariant_failed("a triangle indexes past the positions");
    if (!scene.normals.empty() && scene.normals.size() != scene.positions.size()) fuzz::invariant_failed("normals");
    if (!scene.uvs.empty() && scene.uvs.size() != scene.positions.size()) fuzz::invariant_failed("uvs");
    for (const std::string& w : scene.warnings)
      if (w.find('\n') != std::string::npos) fuzz::invariant_failed("a warning of more than one line: " + w);
  } catch (const InputError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos)
      fuzz::invariant_failed(std::string("multi-line error: ") + e.what());
  }
  return 0;
}
