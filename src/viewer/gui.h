// Dear ImGui on the viewer's window: the context, the GLFW and OpenGL 3 backends, the fonts, and the type
// sizes. The fonts are TrueType (DejaVu), rasterized by ImGui at the pixel size asked for, never a bitmap
// scaled up: the normal layout asks for 16 px times the UI scale, the projector layout for sizes taken from
// the window's height (body text 2.8 % of it, call-outs 5 %), and a change of size rebuilds the atlas.
#pragma once
#include <string>

struct ImFont;

namespace rastray::viewer {

class Window;

// The type of one layout, in pixels (ImGui's font size: ascender to descender).
struct TypeSizes {
  float body = 16;  // every word but the call-outs
  float callout = 26;  // the few numbers in large type (a panel's headline figure)
  bool condensed = false;  // DejaVu Sans Condensed for the body (more words to a line of the same height)
  bool operator==(const TypeSizes&) const = default;
};

// The projector layout's type for a window `height` pixels high: body text at least 2.8 % of it (20 px at
// 720, 30 px at 1080), call-outs at least 5 %, condensed.
TypeSizes present_type(float height);
// The normal layout's: 16 px times the UI scale, call-outs 1.6 times that.
TypeSizes normal_type(float ui_scale);

class Gui {
 public:
  Gui(Window& window, float ui_scale);
  ~Gui();
  Gui(const Gui&) = delete;
  Gui& operator=(const Gui&) = delete;

  // Applies a pending type change, then starts an ImGui frame. Without the mouse (screenshot mode) the
  // pointer, wherever the X server put it, hovers nothing.
  void begin_frame(bool with_mouse = true);
  void end_frame();  // renders the ImGui draw data into the current framebuffer

  // The UI scale the controls were asked for (the normal layout's sizes follow it).
  float scale() const { return scale_; }
  void request_scale(float scale) { pending_scale_ = scale; }
  // The type to use from the next frame on (rebuilt only when it differs from the current one).
  void request_type(const TypeSizes& type) {
    pending_type_ = type;
    type_pending_ = true;
  }
  const TypeSizes& type() const { return type_; }
  // The style's sizes (padding, spacing) are scaled with the body type: body / 16.
  float style_scale() const { return type_.body / 16.0f; }
  ImFont* mono_font() const { return mono_; }  // for columns of numbers
  ImFont* callout_font() const { return callout_; }  // bold, for a panel's headline figure
  const std::string& font_name() const { return font_name_; }

 private:
  void build_fonts(const TypeSizes& type);

  float scale_ = 1, pending_scale_ = 0;
  TypeSizes type_, pending_type_;
  bool type_pending_ = false;
  ImFont* mono_ = nullptr;
  ImFont* callout_ = nullptr;
  std::string font_name_;
};

}  // namespace rastray::viewer
