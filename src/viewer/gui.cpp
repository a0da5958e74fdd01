#include "viewer/gui.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <filesystem>

#include "viewer/gl/gl_include.h"
#include "viewer/window.h"

namespace rastray::viewer {

namespace {
constexpr float kBaseFontPixels = 16.0f;
const char* kSansFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
const char* kMonoFont = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";

void apply_style(float scale) {
  ImGuiStyle style;
  ImGui::StyleColorsDark(&style);
  style.WindowRounding = 0;
  style.FrameRounding = 3;
  style.GrabRounding = 3;
  style.ItemSpacing = ImVec2(8, 5);
  style.ScaleAllSizes(scale);
  ImGui::GetStyle() = style;
}
}  // namespace

Gui::Gui(Window& window, float ui_scale) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is computed, nothing to remember
  ImGui_ImplGlfw_InitForOpenGL(window.handle(), true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  scale_ = std::clamp(ui_scale, 0.5f, 4.0f);
  build_fonts(scale_);
  apply_style(scale_);
}

Gui::~Gui() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void Gui::build_fonts(float scale) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  const float pixels = std::round(kBaseFontPixels * scale);
  bool have_ttf = std::filesystem::exists(kSansFont) && std::filesystem::exists(kMonoFont);
  // Latin-1, Greek (epsilon), punctuation, arrows, mathematical operators, geometric shapes.
  static const ImWchar kRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x205E, 0x2190,
                                    0x21FF, 0x2200, 0x22FF, 0x25A0, 0x25FF, 0};
  if (have_ttf) {
    io.Fonts->AddFontFromFileTTF(kSansFont, pixels, nullptr, kRanges);
    mono_ = io.Fonts->AddFontFromFileTTF(kMonoFont, pixels, nullptr, kRanges);
    font_name_ = "DejaVu Sans";
  } else {
    ImFontConfig config;
    config.SizePixels = std::round(13.0f * scale);
    io.Fonts->AddFontDefault(&config);
    mono_ = io.Fonts->AddFontDefault(&config);  // ProggyClean is monospaced already
    font_name_ = "ProggyClean (built in)";
  }
}

void Gui::begin_frame(bool with_mouse) {
  if (pending_scale_ > 0 && pending_scale_ != scale_) {
    scale_ = std::clamp(pending_scale_, 0.5f, 4.0f);
    build_fonts(scale_);
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
    apply_style(scale_);
  }
  pending_scale_ = 0;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  if (!with_mouse) ImGui::GetIO().MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
  ImGui::NewFrame();
}

void Gui::end_frame() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace rastray::viewer
