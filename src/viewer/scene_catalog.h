// The scenes the picker offers: the built-in default, every .json under assets/scenes of the source tree, the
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
  // Lists the built-in scene and every .json under `scenes_dir` and its subfolders (sorted), if it exists.
  explicit SceneCatalog(const std::filesystem::path& scenes_dir);
  // Adds every .json under `folder` (and its subfolders) not listed yet, labelled by its path in the folder.
  void add_folder(const std::filesystem::path& folder);
  // Adds `path` (unless listed already) and returns its index.
  size_t add(const std::string& path);
  const std::vector<SceneEntry>& entries() const { return entries_; }
  // Can the viewer open this file (by extension)?
  static bool loadable(const std::filesystem::path& path);

 private:
  std::vector<SceneEntry> entries_;
};

}  // namespace rastray::viewer
