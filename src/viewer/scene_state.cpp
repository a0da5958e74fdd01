#include "viewer/scene_state.h"

#include <exception>

#include "common/scene/load/scene_loader.h"

namespace rastray::viewer {

bool SceneState::open(size_t index) {
  if (index >= catalog_.entries().size()) return false;
  const SceneEntry& entry = catalog_.entries()[index];
  try {
    auto scene = std::make_shared<Scene>(entry.path.empty() ? default_scene() : load_scene(entry.path));
    base_ = std::move(scene);
    current_ = index;
    error_.clear();
    camera_.reset(base_->camera);
    render_scene_.reset();
    return true;
  } catch (const std::exception& e) {
    error_ = e.what();
    return false;
  }
}

bool SceneState::open_path(const std::string& path) { return open(catalog_.add(path)); }

void SceneState::reset_camera() {
  if (base_) camera_.reset(base_->camera);
  render_scene_.reset();
}

std::shared_ptr<const Scene> SceneState::render_scene(int width, int height) {
  if (!base_) return nullptr;
  int w = width > 0 ? width : base_->camera.width, h = height > 0 ? height : base_->camera.height;
  if (render_scene_ && w == render_width_ && h == render_height_) return render_scene_;
  auto scene = std::make_shared<Scene>(*base_);
  scene->camera = camera_.camera();
  scene->camera.width = w;
  scene->camera.height = h;
  render_scene_ = std::move(scene);
  render_width_ = w;
  render_height_ = h;
  return render_scene_;
}

}  // namespace rastray::viewer
