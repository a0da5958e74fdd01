// Running the viewer under a real X server (Xvfb) and reading its screenshots panel by panel.
#pragma once
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/image/image_io.h"

namespace rastray::test {

struct Screenshot {
  Image8 image;
  nlohmann::json sidecar;
  // The rectangle of panel `name` ("left", "right", "diff") as an image; fails the test if it is missing.
  Image8 panel(const std::string& name) const;
  // The same at one screen pixel per frame pixel: a panel magnified by a whole factor (the viewer enlarges a
  // small frame so) is read at the centre of each frame pixel's block.
  Image8 frame(const std::string& name) const;
};

struct ImageAgreement {
  int max_difference = 0;
  double identical_fraction = 0;
  size_t compared = 0;  // pixels not masked out
};

// The pixels of a panel that the viewer draws over (the sidecar's "overlays": outlines up to 4 px wide, pixel
// boxes with outlines at least 5 px across), with a margin for antialiasing: true where masked.
inline std::vector<bool> overlay_mask(const nlohmann::json& panel) {
  const int w = panel.at("frame_width"), h = panel.at("frame_height");
  std::vector<bool> mask(size_t(w) * h, false);
  if (!panel.contains("overlays")) return mask;
  const auto& o = panel["overlays"];
  for (const auto& s : o["segments"]) {
    glm::dvec2 a(s[0].get<double>(), s[1].get<double>()), b(s[2].get<double>(), s[3].get<double>());
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        glm::dvec2 p(x + 0.5, y + 0.5), d = b - a;
        double t = glm::dot(d, d) > 0 ? std::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0, 1.0) : 0.0;
        if (glm::length(p - (a + t * d)) <= 3.5) mask[size_t(y) * w + x] = true;
      }
  }
  for (const auto& b : o["pixel_boxes"]) {
    const int x0 = b[0], y0 = b[1], x1 = b[2], y1 = b[3], m = 4;
    for (int y = std::max(0, y0 - m); y <= std::min(h - 1, y1 + m); ++y)
      for (int x = std::max(0, x0 - m); x <= std::min(w - 1, x1 + m); ++x) {
        bool inner = x > x0 + m && x < x1 - m && y > y0 + m && y < y1 - m;  // a big box's inside is not drawn on
        if (!inner) mask[size_t(y) * w + x] = true;
      }
  }
  return mask;
}

// Is xvfb-run on the PATH? (The viewer tests skip without it.)
inline bool have_xvfb_run() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

// Runs `rastray view ARGS` under xvfb-run with a 1600x900 screen (or `screen`, WxH, for larger windows);
// returns the exit status, with stdout and stderr in `log`.
inline int run_viewer(const std::string& args, std::string& log, const std::string& screen = "1600x900") {
  auto dir = std::filesystem::path(RASTRAY_BINARY_DIR) / "test_output" / "viewer_capture";
  std::filesystem::create_directories(dir);
  static int counter = 0;  // one test binary, one thread
  auto log_path = dir / ("log_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::string cmd = std::string("xvfb-run -a -s \"-screen 0 " + screen + "x24\" \"") + RASTRAY_CLI + "\" view " + args +
                    " >\"" + log_path.string() + "\" 2>&1 </dev/null";
  int status = std::system(cmd.c_str());
  std::ifstream in(log_path);
  std::stringstream ss;
  ss << in.rdbuf();
  log = ss.str();
  std::filesystem::remove(log_path);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The PNG and its sidecar (FILE.json).
inline Screenshot read_screenshot(const std::filesystem::path& png) {
  Screenshot s;
  s.image = drop_alpha(read_png(png));
  std::filesystem::path json = png;
  json.replace_extension(".json");
  std::ifstream in(json);
  s.sidecar = nlohmann::json::parse(in);
  return s;
}

inline Image8 Screenshot::panel(const std::string& name) const {
  for (const auto& p : sidecar.at("panels")) {
    if (p.at("name") != name) continue;
    int x = p.at("x"), y = p.at("y"), w = p.at("width"), h = p.at("height");
    Image8 out(w, h);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) out.set(i, j, image.get(x + i, y + j));
    return out;
  }
  ADD_FAILURE() << "the sidecar has no panel " << name;
  return {};
}

inline Image8 Screenshot::frame(const std::string& name) const {
  for (const auto& p : sidecar.at("panels")) {
    if (p.at("name") != name) continue;
    const int x = p.at("x"), y = p.at("y"), w = p.at("frame_width"), h = p.at("frame_height");
    const double scale = p.at("scale");
    Image8 out(w, h);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        out.set(i, j, image.get(x + int((i + 0.5) * scale), y + int((j + 0.5) * scale)));
    return out;
  }
  ADD_FAILURE() << "the sidecar has no panel " << name;
  return {};
}

// The largest channel difference and the share of identical pixels of two images of one size, leaving out
// the pixels `mask` marks (if given).
inline ImageAgreement compare_images(const Image8& a, const Image8& b, const std::vector<bool>* mask = nullptr) {
  ImageAgreement r;
  if (a.width != b.width || a.height != b.height || a.rgb.empty()) {
    r.max_difference = 256;
    return r;
  }
  size_t same = 0;
  for (size_t i = 0; i < a.rgb.size(); i += 3) {
    if (mask && (*mask)[i / 3]) continue;
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.rgb[i + c]) - int(b.rgb[i + c])));
    r.max_difference = std::max(r.max_difference, d);
    same += d == 0;
    ++r.compared;
  }
  r.identical_fraction = r.compared ? double(same) / double(r.compared) : 0;
  return r;
}

// How many distinct colours an image has (a blank panel has one).
inline size_t distinct_colours(const Image8& image) {
  std::set<uint32_t> colours;
  for (size_t i = 0; i + 2 < image.rgb.size(); i += 3)
    colours.insert(uint32_t(image.rgb[i]) << 16 | uint32_t(image.rgb[i + 1]) << 8 | image.rgb[i + 2]);
  return colours.size();
}

}  // namespace rastray::test
