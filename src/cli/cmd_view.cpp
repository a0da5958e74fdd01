// rastray view: the classroom viewer, when this build has it.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "rastray/build_features.h"

namespace rastray::cli {

Command add_view(CLI::App& app) {
  auto scene = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("view", "open the classroom viewer (needs a build with GLFW and ImGui)");
  sub->add_option("scene", *scene, "scene .json or bare .obj");
  sub->allow_extras();
  return [sub, scene] {
    if (!sub->parsed()) return -1;
    std::cerr << "rastray view: this rastray was built without the viewer (GLFW, Dear ImGui and epoxy were not found; "
                 "install libglfw3-dev libimgui-dev libepoxy-dev and rebuild)\n";
    return 1;
  };
}

}  // namespace rastray::cli
