// The shaders in shaders/: the built-in copies equal the files, and the lookup order and its errors.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/scene/load/scene_loader.h"
#include "glref/glref.h"
#include "glref/shader_library.h"
#include "renderers/renderers.h"
#include "support/test_support.h"

namespace rastray {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Sets an environment variable for one scope (tests run one at a time in this binary).
struct ScopedEnv {
  explicit ScopedEnv(const std::string& value) { setenv("RASTRAY_SHADER_DIR", value.c_str(), 1); }
  ~ScopedEnv() { unsetenv("RASTRAY_SHADER_DIR"); }
};

std::vector<std::string> shader_files() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(test::source_dir() / "shaders"))
    if (e.path().extension() == ".vert" || e.path().extension() == ".frag") names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// An installed rastray has only the built-in copies: they must be exactly the files (CMake re-reads a file
// when it changes, so a mismatch means the build is stale).
TEST(GlrefShaders, BuiltInCopiesEqualTheFiles) {
  std::vector<std::string> files = shader_files();
  ASSERT_FALSE(files.empty());
  EXPECT_EQ(glref::builtin_shader_names(), files);
  for (const std::string& name : files) {
    const std::string* builtin = glref::builtin_shader(name);
    ASSERT_NE(builtin, nullptr) << name;
    EXPECT_EQ(*builtin, slurp(test::source_dir() / "shaders" / name)) << name;
  }
  // The shaders the viewer shares are among them.
  for (const char* shared : {"display.vert", "display.frag", "heatmap.frag"})
    EXPECT_NE(glref::builtin_shader(shared), nullptr) << shared;
}

// Without RASTRAY_SHADER_DIR, a source-tree build reads the files themselves (edits show without a rebuild).
TEST(GlrefShaders, SourceTreeFilesComeFirst) {
  unsetenv("RASTRAY_SHADER_DIR");
  glref::ShaderText s = glref::load_shader("scene.frag");
  EXPECT_EQ(s.origin, (test::source_dir() / "shaders" / "scene.frag").string());
  EXPECT_EQ(s.text, slurp(test::source_dir() / "shaders" / "scene.frag"));
}

// An installed rastray, whose source tree is gone, falls back to the built-in copies.
TEST(GlrefShaders, BuiltInWhenTheSourceTreeIsGone) {
  glref::ShaderSearch installed{"", (test::temp_dir() / "no-such-source-tree" / "shaders").string()};
  for (const std::string& name : shader_files()) {
    glref::ShaderText s = glref::load_shader(name, installed);
    EXPECT_EQ(s.origin, "built-in") << name;
    EXPECT_EQ(s.text, slurp(test::source_dir() / "shaders" / name)) << name;
  }
  try {
    glref::load_shader("no_such.frag", installed);
    FAIL() << "expected an error for an unknown shader";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such.frag"), std::string::npos) << e.what();
  }
}

TEST(GlrefShaders, EnvironmentFolderWinsAndMustHoldTheFile) {
  auto dir = test::temp_dir();
  { std::ofstream(dir / "display.frag") << "#version 330 core\n// a local edit\n"; }
  ScopedEnv env(dir.string());
  glref::ShaderText s = glref::load_shader("display.frag");
  EXPECT_EQ(s.origin, (dir / "display.frag").string());
  EXPECT_NE(s.text.find("a local edit"), std::string::npos);
  try {
    glref::load_shader("scene.vert");
    FAIL() << "expected an error for a shader missing from RASTRAY_SHADER_DIR";
  } catch (const std::runtime_error& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("scene.vert"), std::string::npos) << what;
    EXPECT_NE(what.find((dir / "scene.vert").string()), std::string::npos) << what;
    EXPECT_NE(what.find("RASTRAY_SHADER_DIR"), std::string::npos) << what;
  }
}

// A shader that does not compile fails the render with the file's path and the compiler's message.
TEST(GlrefShaders, CompileErrorNamesTheFile) {
  auto dir = test::temp_dir();
  for (const std::string& name : shader_files())
    std::filesystem::copy_file(test::source_dir() / "shaders" / name, dir / name);
  { std::ofstream(dir / "scene.frag") << "#version 330 core\nvoid main() { this is not glsl; }\n"; }
  ScopedEnv env(dir.string());
  Scene scene = default_scene();
  resize_camera(scene, 32, 24);
  try {
    glref::render(scene, RenderOptions{});
    FAIL() << "expected a compile error";
  } catch (const std::runtime_error& e) {
    std::string what = e.what();
    EXPECT_NE(what.find((dir / "scene.frag").string()), std::string::npos) << what;
    EXPECT_NE(what.find("does not compile"), std::string::npos) << what;
  }
}

// The run says where its shaders came from.
TEST(GlrefShaders, NotesNameTheShaderOrigin) {
  unsetenv("RASTRAY_SHADER_DIR");
  Scene scene = default_scene();
  resize_camera(scene, 32, 24);
  RenderRun run = render_with("gl", scene, RenderOptions{});
  bool found = false;
  for (const std::string& n : run.notes)
    found = found || n.find("shaders: " + (test::source_dir() / "shaders").string()) == 0;
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace rastray
