// Every lesson shot by one viewer run (`--lesson all --screenshot-layouts ...`): the same state in each
// layout, rendered once, and kept for the next test of the same build. The lessons' own files, in order,
// and each shot's PNG and sidecar.
#pragma once
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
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

// Every lesson in the four layouts the tests look at (1280x720 and 1920x1080, normal and present), shot
// once for all the tests of a build: the shots are kept in build/test_output/lesson_shots with a stamp of
// what made them (the rastray binary and every file under assets/), and a test finding them stale shoots
// them again. A lock file makes a second test process (ctest -j) wait for the first one's shots.
inline const std::vector<std::string> kLessonLayouts = {"1280x720", "1280x720:present", "1920x1080",
                                                        "1920x1080:present"};

inline std::string lesson_shots_stamp() {
  auto stamp_of = [](const std::filesystem::path& f) {
    return f.string() + " " + std::to_string(std::filesystem::file_size(f)) + " " +
           std::to_string(std::filesystem::last_write_time(f).time_since_epoch().count()) + "\n";
  };
  std::vector<std::string> lines = {stamp_of(RASTRAY_CLI)};
  for (const auto& e : std::filesystem::recursive_directory_iterator(asset("")))
    if (e.is_regular_file()) lines.push_back(stamp_of(e.path()));
  std::sort(lines.begin(), lines.end());
  std::string out;
  for (const std::string& l : lines) out += l;
  return out;
}

// The folder of the shots (l-NAME-WxH[-present].png and .json); fails the test if the viewer failed.
inline std::filesystem::path shared_lesson_shots() {
  const auto dir = std::filesystem::path(RASTRAY_BINARY_DIR) / "test_output" / "lesson_shots";
  std::filesystem::create_directories(dir);
  const int lock = ::open((dir / "lock").c_str(), O_CREAT | O_RDWR, 0644);
  EXPECT_GE(lock, 0);
  ::flock(lock, LOCK_EX);
  const std::string stamp = lesson_shots_stamp();
  std::stringstream old;
  old << std::ifstream(dir / "stamp").rdbuf();
  if (old.str() != stamp) {
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().filename() != "lock") std::filesystem::remove_all(e.path());
    std::string log;
    const int status = shoot_lessons(dir, kLessonLayouts, log);
    EXPECT_EQ(status, 0) << log;
    if (status == 0) std::ofstream(dir / "stamp") << stamp;
  }
  ::flock(lock, LOCK_UN);
  ::close(lock);
  return dir;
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
