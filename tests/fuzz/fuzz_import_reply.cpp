// rastray's side of the importer sandbox: the replies of rastray-import (mesh_reply.h, image_decoder.h) read
// from arbitrary bytes, as from a child that is broken or hostile. A reply may only be refused (BadReply, or an
// InputError the child "sent"); one that is taken must be consistent: every index in range, every array the
// length its count says. The first byte picks the reader.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "common/image/image_decoder.h"
#include "common/scene/load/mesh_reply.h"
#include "common/util/errors.h"
#include "common/util/reply_format.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rastray;
  if (size == 0) return 0;
  std::string_view reply(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (data[0] & 1) {
      DecodedImage image = read_image_reply(reply, 3 + (data[0] >> 1 & 1));
      if (image.failure.empty() &&
          image.pixels.size() != size_t(image.width) * size_t(image.height) * size_t(image.channels))
        fuzz::invariant_failed("an image reply taken with the wrong number of pixels");
      return 0;
    }
    ImportedMesh m = read_mesh_reply(reply, 0);
    const size_t n = m.mesh.positions.size();
    if (m.mesh.normals.size() != n || (!m.mesh.uvs.empty() && m.mesh.uvs.size() != n))
      fuzz::invariant_failed("vertex arrays of different lengths");
    if (m.mesh.materials.size() != m.mesh.triangles.size()) fuzz::invariant_failed("per-triangle materials");
    for (const auto& t : m.mesh.triangles)
      if (t.x >= n || t.y >= n || t.z >= n) fuzz::invariant_failed("a triangle past the vertices");
    for (int mat : m.mesh.materials)
      if (mat < -1 || mat >= int(m.materials.size())) fuzz::invariant_failed("a material past the list");
    for (const ImportedTexture& t : m.textures)
      if (t.srgb.rgb.size() != size_t(t.srgb.width) * size_t(t.srgb.height) * 3) fuzz::invariant_failed("texels");
  } catch (const BadReply&) {
  } catch (const InputError& e) {
    if (std::string_view(e.what()).find('\n') != std::string_view::npos) fuzz::invariant_failed("a multi-line error");
  }
  return 0;
}
