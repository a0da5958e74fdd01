// The Assimp mesh loader (PLY, STL, OFF, glTF 2.0): load_scene on one file whose extension comes from the
// input's first bytes ("ply", "OFF", "glTF", "{" for .gltf, anything else .stl), so the seeds are the
// model files themselves. Bad input may only end in InputError; any other exception, crash, hang, leak or
// sanitizer report is a finding. Assimp itself is Debian's build, not instrumented: the fuzzer is guided by
// the coverage of our checks, and sees a crash inside Assimp only as a crash.
#include <cstddef>
#include <cstdint>

#include "common/scene/load/scene_loader.h"
#include "common/util/errors.h"
#include "fuzz_support.h"

// Assimp 5.2 leaks the mesh it was building when a loader throws (an ASCII STL with a broken vertex line, a
// PLY number it cannot parse: found by this target in its first second); the leak is Assimp's, in Debian's
// library, so it is suppressed here for the whole module, as scripts/lsan-suppressions.txt does for the tests.
extern "C" const char* __lsan_default_suppressions() { return "leak:libassimp.so\n"; }

namespace {

const char* extension_of(std::string_view bytes) {
  auto starts = [&](std::string_view magic) { return bytes.substr(0, magic.size()) == magic; };
  if (starts("ply")) return ".ply";
  if (starts("OFF") || starts("COFF") || starts("NOFF")) return ".off";
  if (starts("glTF")) return ".glb";
  if (starts("{")) return ".gltf";
  return ".stl";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rastray;
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path path = fuzz::scratch_dir() / (std::string("mesh") + extension_of(bytes));
  fuzz::write_file(path, bytes);
  try {
    Scene scene = load_scene(path);
    if (scene.triangles.empty()) fuzz::invariant_failed("a mesh loaded without triangles");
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
  std::filesystem::remove(path);
  return 0;
}
