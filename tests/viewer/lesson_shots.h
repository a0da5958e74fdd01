// Every lesson shot by one viewer run (`--lesson all --screenshot-layouts ...`): the same state in each
// layout, rendered once. The lessons' own files, in order, and each shot's PNG and sidecar.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/test_support.h"
#include "viewer/viewer_test_util.h"

namespace rastray::test {

struct LessonFile {
  std::string name;  // as --lesson takes it
  nlohmann::json json;
};

// The lessons of assets/lessons, in the order of their file names.
inline std::vector<LessonFile> lesson_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(asset("lessons")))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<LessonFile> out;
  for (const auto& f : files) {
    std::string stem = f.stem().string();
    out.push_back({stem.substr(stem.find('_') + 1), nlohmann::json::parse(std::ifstream(f))});
  }
  return out;
}

// Runs the viewer once over every lesson in `layouts` (WxH or WxH:present) into `dir`; the shots are
// dir/l-NAME-WxH[-present].png. Returns the exit status; the log in `log`.
inline int shoot_lessons(const std::filesystem::path& dir, const std::vector<std::string>& layouts, std::string& log) {
  std::string list;
  for (const std::string& l : layouts) list += (list.empty() ? "" : ",") + l;
  return run_viewer("--lesson all --screenshot \"" + (dir / "l.png").string() + "\" --screenshot-layouts " + list, log,
                    "2000x1200");
}

// The shot of lesson `name` in `layout` ("1280x720", "1280x720-present", ...).
inline Screenshot lesson_shot(const std::filesystem::path& dir, const std::string& name, const std::string& layout) {
  return read_screenshot(dir / ("l-" + name + "-" + layout + ".png"));
}

inline const nlohmann::json* panel_named(const nlohmann::json& sidecar, const std::string& name) {
  for (const nlohmann::json& p : sidecar["panels"])
    if (p["name"] == name) return &p;
  return nullptr;
}

}  // namespace rastray::test
