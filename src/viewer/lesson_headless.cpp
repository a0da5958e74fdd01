#include "viewer/lesson_headless.h"

#include <imgui.h>
#include <cfloat>
#include <cmath>
#include <filesystem>

#include "common/util/errors.h"
#include "viewer/lab/lab_tab.h"
#include "viewer/orbit_camera.h"
#include "viewer/playground/playground_tab.h"
#include "viewer/shadow_view.h"
#include "viewer/soft_imgui.h"
#include "viewer/step_session.h"

namespace rastray::viewer {

namespace {
// The viewer's fonts and style (gui.cpp): DejaVu Sans and Sans Mono at 16 px times the scale, ImGui's own
// font without them; the dark style with its roundings.
struct HeadlessContext {
  ImGuiContext* context = nullptr;
  ImFont* mono = nullptr;
  AlphaTexture atlas;

  explicit HeadlessContext(float scale) {
    context = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    const char* sans = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
    const char* mono_file = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";
    static const ImWchar kRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x205E, 0x2190,
                                      0x21FF, 0x2200, 0x22FF, 0x25A0, 0x25FF, 0};
    const float pixels = std::round(16.0f * scale);
    if (std::filesystem::exists(sans) && std::filesystem::exists(mono_file)) {
      io.Fonts->AddFontFromFileTTF(sans, pixels, nullptr, kRanges);
      mono = io.Fonts->AddFontFromFileTTF(mono_file, pixels, nullptr, kRanges);
    } else {
      ImFontConfig config;
      config.SizePixels = std::round(13.0f * scale);
      io.Fonts->AddFontDefault(&config);
      mono = io.Fonts->AddFontDefault(&config);
    }
    unsigned char* pixels_out = nullptr;
    io.Fonts->GetTexDataAsAlpha8(&pixels_out, &atlas.width, &atlas.height);
    atlas.alpha = pixels_out;
    io.Fonts->SetTexID(ImTextureID(1));
    ImGuiStyle style;
    ImGui::StyleColorsDark(&style);
    style.WindowRounding = 0;
    style.FrameRounding = 3;
    style.GrabRounding = 3;
    style.ItemSpacing = ImVec2(8, 5);
    style.ScaleAllSizes(scale);
    ImGui::GetStyle() = style;
  }
  ~HeadlessContext() { ImGui::DestroyContext(context); }
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;
};

// One frame: the page alone in a window the size of the picture, no pointer.
template <class Draw>
void frame(int width, int height, Draw draw) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(width), float(height));
  io.DeltaTime = 1.0f / 60;
  io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(io.DisplaySize);
  ImGui::Begin("page", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  draw();
  ImGui::End();
  ImGui::Render();
}
}  // namespace

PageShot draw_page_headless(const LessonStep& step, int width, int height, float ui_scale) {
  HeadlessContext ctx(ui_scale);
  PageShot shot;
  // Three frames: the first lays out the windows and takes the step's handles, the last is drawn.
  constexpr int kFrames = 3;
  if (step.tab == "lab") {
    LabTab lab;
    if (!lab.select(step.page, step.lab_stiff)) throw InputError("no lab page " + step.page);
    lab.set_handles(step.lab_inputs);
    for (int i = 0; i < kFrames; ++i) {
      frame(width, height, [&] { lab.draw(ui_scale, ctx.mono, ctx.mono, false); });
      if (i == 0)
        if (std::string problem = lab.handle_problem(); !problem.empty())
          throw InputError("field \"handles\": " + problem);
    }
    nlohmann::json d = lab.describe();
    shot.numbers = d["numbers"];
    shot.inputs = d["inputs"];
    shot.title = d["title"];
  } else {
    PlaygroundTab playground;
    if (!step.page.empty()) playground.select(step.page);
    for (int i = 0; i < kFrames; ++i) frame(width, height, [&] { playground.draw(ui_scale, ctx.mono); });
    shot.title = "playground " + step.page;
  }
  shot.image = Image8(width, height, {20, 20, 23});  // the viewer's clear colour under the window
  rasterize_draw_data(*ImGui::GetDrawData(), ctx.atlas, shot.image);
  return shot;
}

Camera lesson_camera(const Camera& home, const LessonStep& s) {
  if (!s.camera_turned()) return home;
  OrbitCamera camera(home);
  const double h = home.height;
  camera.orbit(s.camera_yaw / 180.0 * h, s.camera_pitch / 180.0 * h, h);
  camera.zoom(s.camera_zoom);
  Camera turned = camera.camera();
  turned.width = home.width;
  turned.height = home.height;
  return turned;
}

void step_loops_headless(std::shared_ptr<const Scene> scene, const LessonStep& s,
                         const std::function<void(const LoopCursor*, const LoopCursor*)>& use) {
  StepSession session(std::move(scene), s.left, s.right, s.render);
  PlaySettings play;
  play.lockstep = s.lockstep;
  session.step(StepUnit::Outer, uint64_t(s.step_outer), play);
  use(session.cursor(0), session.cursor(1));
}

Image8 shadow_diff_picture(const FrameBuffer& left, const FrameBuffer& right) {
  ShadowCounts counts;
  return shadow_diff_image(left, right, counts);
}

}  // namespace rastray::viewer
