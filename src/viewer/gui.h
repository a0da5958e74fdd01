// Dear ImGui on the viewer's window: the context, the GLFW and OpenGL 3 backends, the fonts, and the UI
// scale (for projectors: the fonts are rebuilt at the new size, not stretched, and every size is scaled).
#pragma once
#include <string>

struct ImFont;

namespace rastray::viewer {

class Window;

class Gui {
 public:
  Gui(Window& window, float ui_scale);
  ~Gui();
  Gui(const Gui&) = delete;
  Gui& operator=(const Gui&) = delete;

  // Applies a pending scale change, then starts an ImGui frame. Without the mouse (screenshot mode) the
  // pointer, wherever the X server put it, hovers nothing.
  void begin_frame(bool with_mouse = true);
  void end_frame();  // renders the ImGui draw data into the current framebuffer

  float scale() const { return scale_; }
  void request_scale(float scale) { pending_scale_ = scale; }
  ImFont* mono_font() const { return mono_; }  // for columns of numbers
  const std::string& font_name() const { return font_name_; }

 private:
  void build_fonts(float scale);

  float scale_ = 1, pending_scale_ = 0;
  ImFont* mono_ = nullptr;
  std::string font_name_;
};

}  // namespace rastray::viewer
