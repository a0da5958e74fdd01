#include "common/scene/load/gltf_check.h"

#include <nlohmann/json.hpp>

#include "common/util/errors.h"
#include "common/util/line_tokenizer.h"

namespace rastray {

namespace {

// Line loops are refused: rastray draws only triangles, and Assimp 5.2 read through a null pointer on a line
// loop whose indices are out of range (found by fuzz_mesh_formats; points, lines and strips it survives).
void check_primitive_modes(const nlohmann::json& doc, const std::string& file) {
  auto meshes = doc.find("meshes");
  if (meshes == doc.end() || !meshes->is_array()) return;
  for (size_t m = 0; m < meshes->size(); ++m) {
    const nlohmann::json& mesh = (*meshes)[m];
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
    const nlohmann::json& primitives = mesh["primitives"];
    for (size_t p = 0; p < primitives.size(); ++p)
      if (primitives[p].is_object() && primitives[p].contains("mode") && primitives[p]["mode"] == 2)
        throw InputError(file + ": meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) +
                         "].mode: 2 (a line loop) is not read, expected triangles (mode 4, 5 or 6; points and "
                         "lines are skipped)");
  }
}

}  // namespace

void check_gltf_json(const std::string& json, const std::string& file) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(json);
  } catch (const nlohmann::json::exception& e) {
    // The spec asks for UTF-8 JSON; Assimp's parser takes ill-formed UTF-8, and crashed on it in a mimeType.
    std::string msg = e.what();
    size_t from = msg.find("] ");
    msg = from == std::string::npos ? msg : msg.substr(from + 2);
    size_t last = msg.find("; last read");
    throw InputError(file + ": the glTF JSON is not valid (" + printable(msg.substr(0, last)) + ")");
  }
  if (!doc.is_object()) return;
  check_primitive_modes(doc, file);
  auto images = doc.find("images");
  if (images == doc.end() || !images->is_array()) return;
  for (size_t i = 0; i < images->size(); ++i) {
    const nlohmann::json& image = (*images)[i];
    if (!image.is_object() || !image.contains("mimeType")) continue;
    const nlohmann::json& mime = image["mimeType"];
    if (mime != "image/png" && mime != "image/jpeg")
      throw InputError(file + ": images[" + std::to_string(i) +
                       "].mimeType: expected \"image/png\" or \"image/jpeg\", got " +
                       (mime.is_string() ? rastray::quoted(mime.get<std::string>()) : std::string(mime.type_name())));
  }
}

}  // namespace rastray
