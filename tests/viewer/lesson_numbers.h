// The numbers a lesson shows, held to the command line: each shot's sidecar says which command computes
// its frames (`cli`: `rastray compare ...`, or while stepping `rastray step ...` per side) and with which
// camera; these run it and compare every number the three columns hold with the command's JSON, exactly
// (the same code computes both, on the same frames). Numbers the command line does not compute (the probe's,
// the call-outs, which repeat a counter) are named in `kViewerOnly`, with the reason.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "common/scene/load/scene_loader.h"
#include "support/test_support.h"

namespace rastray::test {

// The key's prefixes that the command line has no number for, and why.
inline const std::map<std::string, std::string> kViewerOnly = {
    {"left.probe.", "the probe's pixel: held to the CLI's frame by the screenshot tests"},
    {"right.probe.", "the probe's pixel"},
    {"left.callout.", "a counter repeated in large type, compared under its own key"},
    {"right.callout.", "a counter repeated in large type"},
    {"diff.callout.", "a count repeated in large type"},
    {"left.cost.scale", "the shared scale: the larger of the two maxima, each compared"},
    {"right.cost.scale", "the shared scale"},
    {"diff.shadows.", "the shadow mode's own counts (compare writes no shadow masks)"},
    {"diff.drawn", "while stepping: the pixels both loops have drawn"},
};

inline bool viewer_only(const std::string& key) {
  for (const auto& [prefix, why] : kViewerOnly)
    if (key.rfind(prefix, 0) == 0) return true;
  return false;
}

inline std::string quoted(const std::string& s) { return "'" + s + "'"; }

// The scene to give the command: the sidecar's own file, or (the camera turned by the lesson) a copy of it
// with the sidecar's camera, written into `dir`. The built-in scene is never turned by a lesson.
inline std::string scene_for_cli(const nlohmann::json& sidecar, const std::string& scene,
                                 const std::filesystem::path& dir) {
  const nlohmann::json& c = sidecar["camera"];
  const Scene home = scene.empty() ? default_scene() : load_scene(scene);
  const Camera& h = home.camera;
  auto same = [](const nlohmann::json& v, const glm::dvec3& w) { return v[0] == w.x && v[1] == w.y && v[2] == w.z; };
  if (same(c["eye"], h.eye) && same(c["target"], h.target) && same(c["up"], h.up) && c["fovy"] == h.fovy_deg)
    return scene;
  EXPECT_FALSE(scene.empty()) << "the built-in scene with a turned camera: compare cannot be given it";
  nlohmann::json j = nlohmann::json::parse(std::ifstream(scene));
  for (const char* k : {"eye", "target", "up", "fovy", "near", "far"}) j["camera"][k] = c[k];
  const std::filesystem::path copy = dir / ("turned_" + std::filesystem::path(scene).filename().string());
  std::ofstream(copy) << j.dump();  // the doubles as the viewer's camera holds them, to the last digit
  return copy.string();
}

inline nlohmann::json run_cli_json(const std::vector<std::string>& args, const std::string& where) {
  std::string line;
  for (const std::string& a : args) line += quoted(a) + " ";
  const CommandResult r = run_cli(line);
  EXPECT_EQ(r.exit_code, 0) << where << ": rastray " << line << "\n" << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

// The compare summary's number for a viewer key, or null when it has none.
inline nlohmann::json compare_number(const nlohmann::json& j, const std::string& key) {
  const size_t dot = key.find('.');
  const std::string column = key.substr(0, dot), rest = key.substr(dot + 1);
  if (column == "left" || column == "right") {
    const nlohmann::json& side = j[column];
    if (rest == "covered") return side["covered"];
    if (rest == "frame") return {j["width"], j["height"]};
    if (rest == "cost.mean") return side["cost"]["all_kinds"]["mean"];
    if (rest == "cost.max") return side["cost"]["all_kinds"]["max"];
    if (side["counters"].contains(rest)) return side["counters"][rest];
    return nullptr;
  }
  const nlohmann::json& d = j["diff"];
  for (const char* k : {"coverage_mismatch", "prim_mismatch", "depth_mismatch"})
    if (rest == k) return d[k];
  if (rest == "depth_abs.mean" || rest == "depth_abs.max") return d["depth_abs"][rest.substr(10)];
  if (rest == "color.psnr" || rest == "color.max") return d["color"][rest.substr(6)];
  if (rest.rfind("referee.class.", 0) == 0) return j["mismatch_classes"][rest.substr(14)];
  if (rest.rfind("referee_by_kind.", 0) == 0) {
    const std::string kv = rest.substr(16);
    return d["referee_by_kind"][kv.substr(0, kv.find('.'))][kv.substr(kv.find('.') + 1)];
  }
  if (rest.rfind("referee.", 0) == 0) return d["referee"][rest.substr(8)];
  return nullptr;
}

// The step command's number for a viewer key of one side ("left.step.work" ...), or null.
inline nlohmann::json step_number(const nlohmann::json& j, const std::string& rest, const std::string& size) {
  if (rest == "frame") return {std::stoi(size), std::stoi(size.substr(size.find('x') + 1))};
  if (rest == "step.inner" || rest == "step.work" || rest == "step.prim") return j[rest.substr(5)];
  if (rest == "step.pixel") return j["pixel"];
  if (rest == "step.depth_tests")
    return j["counters"]["depth_tests_passed"].get<uint64_t>() + j["counters"]["depth_tests_failed"].get<uint64_t>();
  if (rest.rfind("step.", 0) == 0 && j["counters"].contains(rest.substr(5))) return j["counters"][rest.substr(5)];
  return nullptr;
}

// Every number of the shot against the command its sidecar names. Returns how many were compared.
inline size_t expect_numbers_are_the_clis(const nlohmann::json& sidecar, const std::filesystem::path& dir,
                                          const std::string& where) {
  const nlohmann::json& cli = sidecar["cli"];
  const nlohmann::json& values = sidecar["numbers"]["values"];
  size_t compared = 0;
  auto expect = [&](const std::string& key, const nlohmann::json& got, const nlohmann::json& want) {
    if (viewer_only(key)) return;
    EXPECT_FALSE(want.is_null()) << where << ": " << key << " has no number on the command line";
    EXPECT_EQ(got, want) << where << ": " << key;
    ++compared;
  };
  if (cli.contains("compare")) {
    std::vector<std::string> args = cli["compare"];
    // The scene is the first word after "compare" unless it is an option (the built-in scene).
    const bool has_scene = args.size() > 1 && args[1].rfind("--", 0) != 0;
    if (has_scene) args[1] = scene_for_cli(sidecar, args[1], dir);
    if (!has_scene) scene_for_cli(sidecar, "", dir);
    for (const std::string& a : {std::string("--out"), (dir / "cli").string(), std::string("--json")})
      args.push_back(a);
    const nlohmann::json j = run_cli_json(args, where);
    if (j.empty()) return 0;
    for (const auto& [key, v] : values.items()) expect(key, v, compare_number(j, key));
    return compared;
  }
  const char* sides[] = {"left", "right"};
  for (int side = 0; side < 2; ++side) {
    if (cli["step"][side].is_null()) continue;
    const std::vector<std::string> args = cli["step"][side];
    const nlohmann::json j = run_cli_json(args, where);
    if (j.empty()) continue;
    const std::string size = *(std::find(args.begin(), args.end(), "--size") + 1);
    const std::string p = std::string(sides[side]) + ".";
    for (const auto& [key, v] : values.items())
      if (key.rfind(p, 0) == 0) expect(key, v, step_number(j, key.substr(p.size()), size));
  }
  return compared;
}

}  // namespace rastray::test
