#include "viewer/cli_equivalent.h"

#include <vector>

#include "common/shading/option_settings.h"

namespace rastray::viewer {

namespace {
// The worker count changes no number; the viewer chooses its own.
bool counts_change(const std::string& setting) { return setting.rfind("threads=", 0) != 0; }

// A side's settings as the shared options of a one-loop command: "--KEY VALUE", the switches as flags.
std::vector<std::string> as_flags(const std::vector<std::string>& settings) {
  std::vector<std::string> out;
  for (const std::string& s : settings) {
    const size_t eq = s.find('=');
    const std::string key = s.substr(0, eq), value = eq == std::string::npos ? "true" : s.substr(eq + 1);
    if (key == "top-left" || key == "affine" || key == "shadow-epsilon-fixed") {
      const bool on = value == "true";
      if (key == "top-left" && !on) out.push_back("--no-top-left");
      if (key != "top-left" && on) out.push_back("--" + key);
      continue;
    }
    out.push_back("--" + key);
    out.push_back(value);
  }
  return out;
}

std::vector<std::string> side_settings(const RenderOptions& o) {
  std::vector<std::string> out;
  for (const std::string& s : settings_that_differ(o, RenderOptions{}))
    if (counts_change(s)) out.push_back(s);
  return out;
}
}  // namespace

nlohmann::json cli_equivalent(const CliState& s) {
  std::vector<std::string> common;
  if (!s.scene.empty()) common.push_back(s.scene);
  common.push_back("--size");
  common.push_back(std::to_string(s.frame.x) + "x" + std::to_string(s.frame.y));
  if (!s.cursor[0] && !s.cursor[1]) {
    std::vector<std::string> args = {"compare"};
    args.insert(args.end(), common.begin(), common.end());
    for (const char* flag : {"--left", "--right"}) {
      args.push_back(flag);
      args.push_back(s.renderers[flag[2] == 'l' ? 0 : 1]);
    }
    for (int side = 0; side < 2; ++side)
      for (const std::string& setting : side_settings(s.options[size_t(side)])) {
        args.push_back(side ? "--right-set" : "--left-set");
        args.push_back(setting);
      }
    return {{"compare", args}};
  }
  nlohmann::json steps = nlohmann::json::array();
  for (int side = 0; side < 2; ++side) {
    if (!s.cursor[size_t(side)]) {
      steps.push_back(nullptr);
      continue;
    }
    std::vector<std::string> args = {"step"};
    args.insert(args.end(), common.begin(), common.end());
    const auto [outer, inner] = *s.cursor[size_t(side)];
    for (const std::string& a : {std::string("--renderer"), s.renderers[size_t(side)], std::string("--outer"),
                                 std::to_string(outer), std::string("--inner"), std::to_string(inner)})
      args.push_back(a);
    for (const std::string& f : as_flags(side_settings(s.options[size_t(side)]))) args.push_back(f);
    args.push_back("--json");
    steps.push_back(args);
  }
  return {{"step", steps}};
}

}  // namespace rastray::viewer
