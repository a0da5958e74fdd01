#include "common/scene/load/gltf_check.h"

#include <algorithm>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "common/scene/load/assimp_loader.h"
#include "common/util/errors.h"
#include "common/util/line_tokenizer.h"

namespace rastray {

namespace {

// The count a primitive's faces come from: its index accessor's, else its POSITION accessor's (nullopt when
// either is not what the spec says; Assimp names those errors).
std::optional<uint64_t> vertex_count(const nlohmann::json& doc, const nlohmann::json& primitive) {
  const nlohmann::json* ref = nullptr;
  if (primitive.contains("indices"))
    ref = &primitive["indices"];
  else if (primitive.contains("attributes") && primitive["attributes"].is_object() &&
           primitive["attributes"].contains("POSITION"))
    ref = &primitive["attributes"]["POSITION"];
  auto accessors = doc.find("accessors");
  if (!ref || !ref->is_number_unsigned() || accessors == doc.end() || !accessors->is_array() ||
      ref->get<uint64_t>() >= accessors->size())
    return std::nullopt;
  const nlohmann::json& acc = (*accessors)[ref->get<size_t>()];
  if (!acc.is_object() || !acc.contains("count") || !acc["count"].is_number_unsigned()) return std::nullopt;
  return acc["count"].get<uint64_t>();
}

// Line loops are refused: rastray draws only triangles, and Assimp 5.2 read through a null pointer on a line
// loop whose indices are out of range (found by fuzz_mesh_formats; points, lines and strips it survives). A
// strip or fan of fewer vertices than one face needs is refused too: Assimp wrote its first face into an
// array of none (a fan of 2 indices wrote past a heap block).
void check_primitive_modes(const nlohmann::json& doc, const std::string& file) {
  auto meshes = doc.find("meshes");
  if (meshes == doc.end() || !meshes->is_array()) return;
  for (size_t m = 0; m < meshes->size(); ++m) {
    const nlohmann::json& mesh = (*meshes)[m];
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
    const nlohmann::json& primitives = mesh["primitives"];
    for (size_t p = 0; p < primitives.size(); ++p) {
      if (!primitives[p].is_object() || !primitives[p].contains("mode")) continue;
      const std::string where = file + ": meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "]";
      const nlohmann::json& mode = primitives[p]["mode"];
      if (mode == 2)
        throw InputError(where + ".mode: 2 (a line loop) is not read, expected triangles (mode 4, 5 or 6; points " +
                         "and lines are skipped)");
      uint64_t needed = mode == 3 ? 2 : mode == 5 || mode == 6 ? 3 : 0;
      std::optional<uint64_t> count = needed ? vertex_count(doc, primitives[p]) : std::nullopt;
      if (count && *count < needed)
        throw InputError(where + ": a " +
                         (mode == 3   ? "line strip"
                          : mode == 5 ? "triangle strip"
                                      : "triangle fan") +
                         " (mode " + mode.dump() + ") of " + std::to_string(*count) + " vertices, expected at least " +
                         std::to_string(needed));
    }
  }
}

// A non-negative integer field below 2^40 (far past any 1 GiB file, so sums cannot overflow), or `fallback`
// when absent; nullopt for one of another type (Assimp names that error).
std::optional<uint64_t> size_field(const nlohmann::json& object, const char* key, uint64_t fallback) {
  if (!object.contains(key)) return fallback;
  const nlohmann::json& v = object[key];
  if (!v.is_number_unsigned() || v.get<uint64_t>() >= (1ull << 40)) return std::nullopt;
  return v.get<uint64_t>();
}

uint64_t component_bytes(uint64_t type) {
  if (type == 5120 || type == 5121) return 1;
  if (type == 5122 || type == 5123) return 2;
  return 4;  // 5125, 5126; another type is Assimp's to refuse
}

uint64_t components(const std::string& type) {
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 1;
}

const nlohmann::json& array_field(const nlohmann::json& doc, const char* key) {
  static const nlohmann::json empty = nlohmann::json::array();
  return doc.contains(key) && doc[key].is_array() ? doc[key] : empty;
}

// Every accessor within its buffer view and every view within its buffer, as the spec asks: Assimp 5.2 read
// past a buffer's end for an accessor whose byteOffset pushed it 1 byte out (found by fuzz_mesh_formats).
void check_buffer_ranges(const nlohmann::json& doc, const std::string& file) {
  const nlohmann::json &buffers = array_field(doc, "buffers"), &views = array_field(doc, "bufferViews");
  for (size_t v = 0; v < views.size(); ++v) {
    if (!views[v].is_object()) continue;
    std::optional<uint64_t> buffer = size_field(views[v], "buffer", ~0ull),
                            offset = size_field(views[v], "byteOffset", 0),
                            length = size_field(views[v], "byteLength", 0);
    if (!buffer || !offset || !length || *buffer >= buffers.size() || !buffers[*buffer].is_object()) continue;
    std::optional<uint64_t> size = size_field(buffers[*buffer], "byteLength", 0);
    if (size && *offset + *length > *size)
      throw InputError(file + ": bufferViews[" + std::to_string(v) + "] ends at byte " +
                       std::to_string(*offset + *length) + ", past the " + std::to_string(*size) +
                       " bytes of buffers[" + std::to_string(*buffer) + "]");
  }
  const nlohmann::json& accessors = array_field(doc, "accessors");
  for (size_t a = 0; a < accessors.size(); ++a) {
    const nlohmann::json& acc = accessors[a];
    if (!acc.is_object() || !acc.contains("bufferView")) continue;
    std::optional<uint64_t> view = size_field(acc, "bufferView", 0), offset = size_field(acc, "byteOffset", 0),
                            count = size_field(acc, "count", 0), type = size_field(acc, "componentType", 5126);
    if (!view || !offset || !count || !type || *view >= views.size() || !views[*view].is_object()) continue;
    // A type that is not a string is Assimp's to name (nlohmann's value() would throw its own error on it).
    const bool typed = acc.contains("type") && acc["type"].is_string();
    uint64_t element = component_bytes(*type) * components(typed ? acc["type"].get<std::string>() : "SCALAR");
    std::optional<uint64_t> stride = size_field(views[*view], "byteStride", element),
                            length = size_field(views[*view], "byteLength", 0);
    if (!stride || !length || *count == 0 || *stride > 1024) continue;  // the spec's strides are at most 252
    uint64_t end = *offset + (*count - 1) * std::max(*stride, element) + element;  // below 2^51: no overflow
    if (end > *length)
      throw InputError(file + ": accessors[" + std::to_string(a) + "] needs " + std::to_string(end) +
                       " bytes of bufferViews[" + std::to_string(*view) + "], which has " + std::to_string(*length));
  }
}

// Nodes placed by the node graph: a node shared by several parents is copied by Assimp once per path (with a
// 1 KB name each), so 22 levels of two children sharing one node took Assimp past 10 GB. Counted here per
// node, memoized, before Assimp builds anything; deeper than kMaxNodeDepth is refused here too (Assimp
// recurses as deep as the file goes). A cycle is left to Assimp, which names it.
struct NodeCount {
  const nlohmann::json& nodes;
  const std::string& file;
  std::vector<uint64_t> placed;  // per node: the nodes of its subtree, counting copies; 0: not yet counted
  std::vector<bool> on_path;

  uint64_t subtree(size_t n, int depth) {
    if (n >= nodes.size() || on_path[n]) return 1;
    if (depth > kMaxNodeDepth)
      throw InputError(file + ": the node tree is deeper than " + std::to_string(kMaxNodeDepth) + " levels");
    if (placed[n]) return placed[n];
    uint64_t total = 1;
    on_path[n] = true;
    const nlohmann::json& children = nodes[n].is_object() ? array_field(nodes[n], "children") : nodes[n];
    for (const nlohmann::json& c : children)
      if (c.is_number_unsigned()) total = std::min(total + subtree(c.get<size_t>(), depth + 1), kMaxNodePlacements + 1);
    on_path[n] = false;
    return placed[n] = total;
  }
};

void check_node_placements(const nlohmann::json& doc, const std::string& file) {
  const nlohmann::json& nodes = array_field(doc, "nodes");
  NodeCount count{nodes, file, std::vector<uint64_t>(nodes.size(), 0), std::vector<bool>(nodes.size(), false)};
  uint64_t total = 0;
  for (const nlohmann::json& scene : array_field(doc, "scenes"))
    if (scene.is_object())
      for (const nlohmann::json& root : array_field(scene, "nodes"))
        if (root.is_number_unsigned())
          total = std::min(total + count.subtree(root.get<size_t>(), 1), kMaxNodePlacements + 1);
  if (total > kMaxNodePlacements)
    throw InputError(file + ": its scenes place more than " + std::to_string(kMaxNodePlacements) +
                     " nodes (nodes shared by several parents are placed once per path), the limit for one glTF");
}

// Assimp 5.2 reads glTF 1.0 with an older importer that no check here covers (one-field edits of Debian's
// TwoBoxes.gltf crashed it in five ways): only asset.version "2.x" is read.
void check_version(const nlohmann::json& doc, const std::string& file) {
  auto asset = doc.find("asset");
  const nlohmann::json* version =
      asset != doc.end() && asset->is_object() && asset->contains("version") ? &(*asset)["version"] : nullptr;
  if (version && version->is_string() && version->get<std::string>().rfind("2", 0) == 0) return;
  std::string got = !version               ? "no asset.version"
                    : version->is_string() ? "asset.version " + rastray::quoted(version->get<std::string>())
                                           : "asset.version " + printable(version->dump());
  bool old = version && (version->is_number() ? version->get<double>() < 2
                                              : version->is_string() && version->get<std::string>().rfind("1", 0) == 0);
  throw InputError(file + ": " + got + (old ? ": glTF 1.0 is not read" : "") +
                   ", expected \"2.0\" (glTF 2.0; convert an older file with a glTF 1.0 to 2.0 converter)");
}

// A data: URI as Assimp 5.2 can take it: "data:TYPE/SUBTYPE[;...],DATA" with its header (up to the comma) short
// enough for the one-byte offsets Assimp keeps in it. Assimp took the subtype after the '/' as the image's
// format without looking, and read through address 0x1 when there was none.
void check_data_uri(const std::string& uri, const std::string& where) {
  size_t comma = uri.find(',');
  size_t end = std::min(comma, uri.find(';'));
  std::string type = uri.substr(5, end == std::string::npos ? std::string::npos : end - 5);
  size_t slash = type.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == type.size())
    throw InputError(where + ": a data: URI of media type " + rastray::quoted(type) +
                     ", expected TYPE/SUBTYPE (image/png)");
  if (comma == std::string::npos || comma > kMaxDataUriHeader)
    throw InputError(where + ": a data: URI " +
                     (comma == std::string::npos ? std::string("without the comma before its data")
                                                 : "whose header is " + std::to_string(comma) + " bytes long") +
                     ", expected data:TYPE/SUBTYPE;base64, and the data (a header of at most " +
                     std::to_string(kMaxDataUriHeader) + " bytes)");
}

// Every uri of a buffer or an image: a data: URI as above, or a path relative to the glTF's folder.
void check_uris(const nlohmann::json& doc, const std::string& file) {
  for (const char* key : {"buffers", "images"}) {
    const nlohmann::json& list = array_field(doc, key);
    for (size_t i = 0; i < list.size(); ++i) {
      if (!list[i].is_object() || !list[i].contains("uri") || !list[i]["uri"].is_string()) continue;
      const std::string uri = list[i]["uri"].get<std::string>();
      const std::string where = file + ": " + key + "[" + std::to_string(i) + "].uri";
      if (uri.rfind("data:", 0) == 0)
        check_data_uri(uri, where);
      else if (!uri.empty() && uri[0] == '/')
        throw InputError(where + ": " + rastray::quoted(uri) +
                         " is an absolute path, expected a path relative to the " + "glTF's folder or a data: URI");
    }
  }
}

// JSON nested deeper than kMaxJsonDepth, found by counting brackets outside strings before any parser runs.
void check_json_depth(const std::string& json, const std::string& file) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < json.size(); ++i) {
    char c = json[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw InputError(file + ": the glTF JSON nests arrays and objects deeper than " +
                         std::to_string(kMaxJsonDepth) + " levels (at byte " + std::to_string(i) + ")");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

}  // namespace

void check_gltf_json(const std::string& json, const std::string& file) {
  check_json_depth(json, file);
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
  check_version(doc, file);
  check_uris(doc, file);
  check_primitive_modes(doc, file);
  check_buffer_ranges(doc, file);
  check_node_placements(doc, file);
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
