#include "viewer/window.h"

#include <stdexcept>
#include <utility>

#include "viewer/gl/gl_include.h"

namespace rastray::viewer {

namespace {
std::string last_glfw_error() {
  const char* text = nullptr;
  glfwGetError(&text);
  return text ? text : "unknown error";
}
}  // namespace

Window::Window(int width, int height, const std::string& title) {
  if (!glfwInit())
    throw std::runtime_error("cannot open a window (" + last_glfw_error() +
                             "): run it on a desktop, or under xvfb-run for --screenshot");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 0);  // images are shown pixel for pixel
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    std::string why = last_glfw_error();
    glfwTerminate();
    throw std::runtime_error("cannot open an OpenGL 3.3 core window: " + why);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  glfwSetWindowUserPointer(window_, this);
  glfwSetDropCallback(window_, &Window::on_drop);
}

Window::~Window() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::should_close() const { return glfwWindowShouldClose(window_); }
void Window::swap_buffers() { glfwSwapBuffers(window_); }

glm::ivec2 Window::framebuffer_size() const {
  glm::ivec2 s;
  glfwGetFramebufferSize(window_, &s.x, &s.y);
  return s;
}

glm::ivec2 Window::window_size() const {
  glm::ivec2 s;
  glfwGetWindowSize(window_, &s.x, &s.y);
  return s;
}

void Window::set_size(int width, int height) { glfwSetWindowSize(window_, width, height); }

std::vector<std::string> Window::take_dropped_files() { return std::exchange(dropped_, {}); }

std::string Window::gl_version() const {
  const GLubyte* v = glGetString(GL_VERSION);
  const GLubyte* r = glGetString(GL_RENDERER);
  return std::string(v ? reinterpret_cast<const char*>(v) : "?") + ", " + (r ? reinterpret_cast<const char*>(r) : "?");
}

glm::ivec2 Window::work_area() {
  // Called before the window exists: GLFW must be initialized for the monitor query (init is refcount-free
  // but idempotent; the Window constructor's glfwInit then does nothing new).
  if (!glfwInit()) return {0, 0};
  GLFWmonitor* monitor = glfwGetPrimaryMonitor();
  if (!monitor) return {0, 0};
  int x = 0, y = 0, w = 0, h = 0;
  glfwGetMonitorWorkarea(monitor, &x, &y, &w, &h);
  return {w, h};
}

float Window::content_scale() const {
  float sx = 1, sy = 1;
  glfwGetWindowContentScale(window_, &sx, &sy);
  return sx > 0 ? sx : 1.0f;
}

void Window::on_drop(GLFWwindow* window, int count, const char** paths) {
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(window));
  if (!self) return;
  for (int i = 0; i < count; ++i) self->dropped_.emplace_back(paths[i]);
}

}  // namespace rastray::viewer
