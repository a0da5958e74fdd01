// The open scene: loaded from the catalog, the mouse-driven camera on it, and the scene to render (a copy
// with that camera at the chosen frame size, made once per change and shared by both loops).
#pragma once
#include <memory>
#include <string>

#include "common/scene/scene.h"
#include "viewer/orbit_camera.h"
#include "viewer/scene_catalog.h"

namespace rastray::viewer {

class SceneState {
 public:
  explicit SceneState(SceneCatalog catalog) : catalog_(std::move(catalog)) {}

  // Opens catalog entry `index`; when loading fails, keeps the scene open before and sets error().
  bool open(size_t index);
  // Adds a file (dropped, or from the command line) to the catalog and opens it.
  bool open_path(const std::string& path);

  const SceneCatalog& catalog() const { return catalog_; }
  size_t current() const { return current_; }
  const std::string& error() const { return error_; }
  const Scene* base() const { return base_.get(); }

  OrbitCamera& camera() { return camera_; }
  void camera_changed() { render_scene_.reset(); }
  void reset_camera();

  // The scene with the orbit camera at w x h (0: the scene's own size). Cached until something changes.
  std::shared_ptr<const Scene> render_scene(int width, int height);

 private:
  SceneCatalog catalog_;
  size_t current_ = 0;
  std::string error_;
  std::shared_ptr<const Scene> base_;
  OrbitCamera camera_;
  std::shared_ptr<const Scene> render_scene_;
  int render_width_ = -1, render_height_ = -1;
};

}  // namespace rastray::viewer
