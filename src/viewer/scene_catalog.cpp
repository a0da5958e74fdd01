#include "viewer/scene_catalog.h"

#include "common/image/file_bytes.h"
#include "common/scene/load/mesh_file.h"

#include <algorithm>
#include <cctype>
#include <system_error>

namespace rastray::viewer {

namespace {
std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

SceneCatalog::SceneCatalog(const std::filesystem::path& scenes_dir) {
  entries_.push_back({"default (built in)", ""});
  add_folder(scenes_dir);
}

void SceneCatalog::add_folder(const std::filesystem::path& folder) {
  // Every scene file in the folder and its subfolders (assets/scenes/stress/...), labelled by its path in it.
  std::error_code ec;
  std::vector<std::filesystem::path> found;
  for (auto it = std::filesystem::recursive_directory_iterator(folder, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
    if (it->is_regular_file(ec) && lower(it->path().extension().string()) == ".json") found.push_back(it->path());
  std::sort(found.begin(), found.end());
  for (const auto& p : found) {
    bool listed = false;
    for (const SceneEntry& e : entries_) listed |= e.path == p.string();
    if (!listed) entries_.push_back({std::filesystem::relative(p, folder, ec).generic_string(), p.string()});
  }
}

size_t SceneCatalog::add(const std::string& path) {
  std::error_code ec;
  auto canonical = std::filesystem::weakly_canonical(path, ec);
  for (size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].path.empty()) {
      if (path.empty()) return i;
      continue;
    }
    if (std::filesystem::weakly_canonical(entries_[i].path, ec) == canonical) return i;
  }
  std::filesystem::path p(path);
  entries_.push_back({p.filename().string() + (lower(p.extension().string()) != ".json" ? "  (mesh)" : ""), path});
  return entries_.size() - 1;
}

bool SceneCatalog::loadable(const std::filesystem::path& path) {
  // A scene, or a mesh in any format the loaders read (common/scene/load/mesh_file.h).
  return lower_extension(path) == ".json" || is_mesh_file(path);
}

}  // namespace rastray::viewer
