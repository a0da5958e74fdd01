// The scenes the picker offers: the built-in default, every assets/scenes/*.json of the source tree, the
// scene given on the command line, and any .obj or .json dropped on the window.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace rastray::viewer {

struct SceneEntry {
  std::string label;  // what the picker shows
  std::string path;  // empty: the built-in default scene
};

class SceneCatalog {
 public:
  // Lists the built-in scene and `scenes_dir`/*.json (sorted), if that folder exists.
  explicit SceneCatalog(const std::filesystem::path& scenes_dir);
  // Adds `path` (unless listed already) and returns its index.
  size_t add(const std::string& path);
  const std::vector<SceneEntry>& entries() const { return entries_; }
  // Can the viewer open this file (by extension)?
  static bool loadable(const std::filesystem::path& path);

 private:
  std::vector<SceneEntry> entries_;
};

}  // namespace rastray::viewer
