// The name of an Assimp mesh format from its lower-case extension, for messages: the parent's checks and the
// importer child (src/import/) say it the same way.
#pragma once
#include <string>

namespace rastray {

inline std::string mesh_format_name(const std::string& ext) {
  if (ext == ".ply") return "PLY";
  if (ext == ".stl") return "STL";
  if (ext == ".off") return "OFF";
  return "glTF 2.0";
}

}  // namespace rastray
