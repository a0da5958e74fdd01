// The GLFW window with its OpenGL 3.3 core context, and the files dropped on it. GLFW's callbacks reach this
// object through the window's user pointer (no global state).
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

struct GLFWwindow;

namespace rastray::viewer {

class Window {
 public:
  // Initializes GLFW, opens the window and makes its context current; throws std::runtime_error naming
  // what failed (no display, no OpenGL 3.3 core).
  Window(int width, int height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }
  bool should_close() const;
  void swap_buffers();
  glm::ivec2 framebuffer_size() const;
  glm::ivec2 window_size() const;
  void set_size(int width, int height);
  // Paths dropped on the window since the last call.
  std::vector<std::string> take_dropped_files();
  std::string gl_version() const;

  // The work area of the primary monitor (the screen less panels and docks), or 0x0 when unknown.
  static glm::ivec2 work_area();
  // The primary monitor's content scale (1 on an ordinary screen, 2 on a HiDPI one), after init.
  float content_scale() const;

 private:
  static void on_drop(GLFWwindow* window, int count, const char** paths);

  GLFWwindow* window_ = nullptr;
  std::vector<std::string> dropped_;
};

}  // namespace rastray::viewer
