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
// The projector layout's shares of the window height: body text and call-outs (issue 31's figures).
constexpr float kPresentBodyShare = 0.028f, kPresentCalloutShare = 0.05f;
const char* kSansFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
const char* kSansCondensedFont = "/usr/share/fonts/truetype/dejavu/DejaVuSansCondensed.ttf";  // fonts-dejavu-extra
const char* kBoldFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";
const char* kBoldCondensedFont = "/usr/share/fonts/truetype/dejavu/DejaVuSansCondensed-Bold.ttf";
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

bool exists(const char* path) { return std::filesystem::exists(path); }
}  // namespace

TypeSizes present_type(float height) {
  TypeSizes t;
  t.body = std::ceil(kPresentBodyShare * height);
  t.callout = std::ceil(kPresentCalloutShare * height);
  t.condensed = true;
  return t;
}

TypeSizes normal_type(float ui_scale) {
  TypeSizes t;
  t.body = std::round(kBaseFontPixels * ui_scale);
  t.callout = std::round(1.6f * kBaseFontPixels * ui_scale);
  return t;
}

Gui::Gui(Window& window, float ui_scale) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is computed, nothing to remember
  ImGui_ImplGlfw_InitForOpenGL(window.handle(), true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  scale_ = std::clamp(ui_scale, 0.5f, 4.0f);
  type_ = normal_type(scale_);
  build_fonts(type_);
  apply_style(style_scale());
}

Gui::~Gui() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void Gui::build_fonts(const TypeSizes& type) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  const float body = std::round(type.body), callout = std::round(type.callout);
  const char* sans = type.condensed && exists(kSansCondensedFont) ? kSansCondensedFont : kSansFont;
  bool have_ttf = exists(sans) && exists(kMonoFont);
  // Latin-1, Greek (epsilon), punctuation, arrows, mathematical operators, geometric shapes.
  static const ImWchar kRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x205E, 0x2190,
                                    0x21FF, 0x2200, 0x22FF, 0x25A0, 0x25FF, 0};
  if (have_ttf) {
    io.Fonts->AddFontFromFileTTF(sans, body, nullptr, kRanges);
    mono_ = io.Fonts->AddFontFromFileTTF(kMonoFont, body, nullptr, kRanges);
    const char* bold = type.condensed && exists(kBoldCondensedFont) ? kBoldCondensedFont
                       : exists(kBoldFont)                          ? kBoldFont
                                                                    : sans;
    callout_ = io.Fonts->AddFontFromFileTTF(bold, callout, nullptr, kRanges);
    font_name_ = sans == kSansCondensedFont ? "DejaVu Sans Condensed" : "DejaVu Sans";
  } else {
    ImFontConfig config;
    config.SizePixels = body;
    io.Fonts->AddFontDefault(&config);
    mono_ = io.Fonts->AddFontDefault(&config);  // ProggyClean is monospaced already
    config.SizePixels = callout;
    callout_ = io.Fonts->AddFontDefault(&config);
    font_name_ = "ProggyClean (built in)";
  }
}

void Gui::begin_frame(bool with_mouse) {
  if (pending_scale_ > 0 && pending_scale_ != scale_) {
    scale_ = std::clamp(pending_scale_, 0.5f, 4.0f);
    if (!type_pending_ || !pending_type_.condensed) {  // the normal layout follows the scale
      pending_type_ = normal_type(scale_);
      type_pending_ = true;
    }
  }
  pending_scale_ = 0;
  if (type_pending_ && !(pending_type_ == type_)) {
    type_ = pending_type_;
    build_fonts(type_);
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
    apply_style(style_scale());
  }
  type_pending_ = false;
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
