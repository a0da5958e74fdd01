// Outputs that would overwrite one of the run's inputs: the images and depths of `diff`, the scene file, its
// OBJ, MTL and textures. Each is refused before anything is rendered or written (exit 2, one line naming the
// output and the input), whether the output is the same name, another spelling of it, a hard link or a
// symbolic link; and every input keeps its bytes. Each case exited 0 and replaced the input before.
#include <gtest/gtest.h>

#include <map>

#include "badinput/bad_input_support.h"
#include "common/image/image_io.h"

namespace rastray::test {
namespace {

// A scratch folder with a small textured scene: scene.json -> m.obj -> m.mtl -> tex.png, and two PNGs and
// two depths for `diff`. `texture` is where the MTL's map_Kd points (relative to the folder).
class Inputs {
 public:
  explicit Inputs(const std::string& texture = "tex.png") : dir_(temp_dir()) {
    std::filesystem::create_directories((dir_ / texture).parent_path());
    write_png(dir_ / texture, Image8(4, 4));
    write_bytes(dir_ / "m.mtl", "newmtl t\nKd 1 1 1\nmap_Kd " + texture + "\n");
    write_bytes(dir_ / "m.obj",
                "mtllib m.mtl\nusemtl t\nv -1 -1 0\nv 1 -1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n");
    write_bytes(dir_ / "scene.json",
                "{\"camera\": {\"eye\": [0, 0, 3], \"target\": [0, 0, 0], \"width\": 16, \"height\": 12},"
                " \"meshes\": [{\"obj\": \"m.obj\"}], \"lights\": [{\"position\": [0, 0, 3]}]}");
    Image8 b(4, 4);
    b.rgb[0] = 200;
    write_png(dir_ / "a.png", Image8(4, 4));
    write_png(dir_ / "b.png", b);
    write_depth(dir_ / "da.pfm", DepthImage{4, 4, std::vector<float>(16, 1.0f)});
    write_depth(dir_ / "db.pfm", DepthImage{4, 4, std::vector<float>(16, 2.0f)});
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir_))
      if (e.is_regular_file()) bytes_[e.path()] = read_bytes(e.path());
  }
  const std::filesystem::path& dir() const { return dir_; }
  std::string operator()(const std::string& name) const { return quote(dir_ / name); }

  // The command line (file names as i("name")) is refused naming `output` and `input`; no input changed.
  void expect_refused(const std::string& args, const std::string& output, const std::string& input) const {
    SCOPED_TRACE(args);
    CommandResult r = run_cli(args);
    expect_bad_input(r, {output, "is the input ", input, "(it would be overwritten)"});
    for (const auto& [path, bytes] : bytes_) EXPECT_EQ(read_bytes(path), bytes) << path << " was changed";
  }

 private:
  std::filesystem::path dir_;
  std::map<std::filesystem::path, std::string> bytes_;
};

TEST(InputOverwrite, DiffOutOntoAnImage) {
  Inputs i;
  i.expect_refused("diff " + i("a.png") + " " + i("b.png") + " --out " + i("a.png"), "a.png", "a.png");
  i.expect_refused("diff " + i("a.png") + " " + i("b.png") + " --out " + i("b.png"), "b.png", "b.png");
  // Another spelling of the same path.
  i.expect_refused("diff " + i("a.png") + " " + i("b.png") + " --out " + i("./b.png"), "./b.png", "b.png");
}

TEST(InputOverwrite, DiffOutOntoADepth) {
  Inputs i;
  std::string diff =
      "diff " + i("a.png") + " " + i("b.png") + " --depth-a " + i("da.pfm") + " --depth-b " + i("db.pfm");
  i.expect_refused(diff + " --out " + i("da.pfm"), "da.pfm", "da.pfm");
  i.expect_refused(diff + " --out " + i("db.pfm"), "db.pfm", "db.pfm");
}

TEST(InputOverwrite, ThroughAHardLinkOrASymbolicLink) {
  Inputs i;
  std::filesystem::create_hard_link(i.dir() / "a.png", i.dir() / "hard.png");
  std::filesystem::create_symlink(i.dir() / "b.png", i.dir() / "soft.png");
  const std::string a_hard = read_bytes(i.dir() / "hard.png");
  i.expect_refused("diff " + i("a.png") + " " + i("b.png") + " --out " + i("hard.png"), "hard.png", "a.png");
  i.expect_refused("diff " + i("a.png") + " " + i("b.png") + " --out " + i("soft.png"), "soft.png", "b.png");
  // The input named through the link, the output by its own name.
  i.expect_refused("diff " + i("soft.png") + " " + i("a.png") + " --out " + i("b.png"), "b.png", "soft.png");
  EXPECT_EQ(read_bytes(i.dir() / "hard.png"), a_hard);
  EXPECT_TRUE(std::filesystem::is_symlink(i.dir() / "soft.png"));
}

TEST(InputOverwrite, RenderOntoTheScenesOwnFiles) {
  Inputs i;
  std::string render = "render " + i("scene.json") + " --renderer raytrace ";
  i.expect_refused(render + "--out " + i("tex.png"), "tex.png", "tex.png");
  // Names with other extensions, reached through links: the scene, the OBJ and the MTL.
  std::filesystem::create_symlink(i.dir() / "scene.json", i.dir() / "scene.png");
  std::filesystem::create_hard_link(i.dir() / "m.obj", i.dir() / "mesh.png");
  std::filesystem::create_symlink(i.dir() / "m.mtl", i.dir() / "mtl.pfm");
  i.expect_refused(render + "--out " + i("scene.png"), "scene.png", "scene.json");
  i.expect_refused(render + "--out " + i("mesh.png"), "mesh.png", "m.obj");
  i.expect_refused(render + "--out " + i("r.png") + " --depth " + i("mtl.pfm"), "mtl.pfm", "m.mtl");
  EXPECT_FALSE(std::filesystem::exists(i.dir() / "r.png"));
  // A bare OBJ: its own MTL and texture.
  i.expect_refused("render " + i("m.obj") + " --renderer raster --out " + i("tex.png"), "tex.png", "tex.png");
}

TEST(InputOverwrite, CompareIntoTheFolderOfATexture) {
  Inputs i("out/left.png");
  i.expect_refused("compare " + i("scene.json") + " --out " + i("out"), "out/left.png", "out/left.png");
  EXPECT_EQ(std::filesystem::directory_iterator(i.dir() / "out")->path().filename(), "left.png");
}

TEST(InputOverwrite, StepOutputs) {
  Inputs i("frames/frame_00001.png");
  std::string step = "step " + i("scene.json") + " --renderer raster ";
  i.expect_refused(step + "--outer 1 --out " + i("frames/frame_00001.png"), "frame_00001.png", "frame_00001.png");
  i.expect_refused(step + "--outer 1 --trace " + i("scene.json"), "scene.json", "scene.json");
  std::filesystem::create_symlink(i.dir() / "m.obj", i.dir() / "m.gif");
  i.expect_refused(step + "--every 1 --gif " + i("m.gif"), "m.gif", "m.obj");
  // --frames removes and rewrites frame_NNNNN.png: one of them is the texture.
  i.expect_refused(step + "--every 1 --frames " + i("frames"), "frames/frame_00001.png", "frame_00001.png");
}

TEST(InputOverwrite, AccuracyAndBenchFolders) {
  Inputs i("acc/accuracy.png");
  i.expect_refused("accuracy " + i("scene.json") + " --size 16x12 --out " + i("acc"), "acc/accuracy.png",
                   "accuracy.png");
  // The scene file is bench.json in the folder bench writes.
  std::filesystem::create_directory(i.dir() / "b");
  std::filesystem::copy_file(i.dir() / "scene.json", i.dir() / "b" / "bench.json");
  const std::string scene = read_bytes(i.dir() / "b" / "bench.json");
  CommandResult r =
      run_cli("bench " + i("b/bench.json") + " --size 16x12 --runs 1 --warmup 0 --no-naive --out " + i("b"));
  expect_bad_input(r, {"b/bench.json is the input", "(it would be overwritten)"});
  EXPECT_EQ(read_bytes(i.dir() / "b" / "bench.json"), scene);
}

TEST(InputOverwrite, ViewScreenshotAndItsSidecar) {
  Inputs i;
  i.expect_refused("view " + i("scene.json") + " --screenshot " + i("tex.png"), "tex.png", "tex.png");
  // The panel rectangles go to a .json beside the PNG: here, the scene itself.
  i.expect_refused("view " + i("scene.json") + " --screenshot " + i("scene.png"), "scene.json", "scene.json");
}

// A lesson is read like a scene, and its files are the run's inputs too: the lesson file, its scene, the
// scene's mesh and texture, by name, by hard link and by symbolic link. Before, `view --lesson l.json
// --screenshot l.png` replaced the lesson with the sidecar l.json (exit 0), and so for its scene and texture.
TEST(InputOverwrite, ViewLessonScreenshotOntoTheLessonsFiles) {
  Inputs i;
  const auto lesson = i.dir() / "l.json";
  const std::string text = R"({"caption": "x", "scene": ")" + (i.dir() / "scene.json").string() + R"("})";
  write_bytes(lesson, text);
  std::filesystem::create_hard_link(i.dir() / "m.obj", i.dir() / "mesh.png");
  std::filesystem::create_symlink(lesson, i.dir() / "soft.png");
  const std::string view = "view --lesson " + i("l.json") + " --screenshot ";
  i.expect_refused(view + i("l.png"), "l.json", "l.json");  // the sidecar
  i.expect_refused(view + i("scene.png"), "scene.json", "scene.json");  // the lesson's scene, by its sidecar
  i.expect_refused(view + i("tex.png"), "tex.png", "tex.png");  // its texture, by name
  i.expect_refused(view + i("mesh.png"), "mesh.png", "m.obj");  // its mesh, by a hard link
  i.expect_refused(view + i("soft.png"), "soft.png", "l.json");  // the lesson, by a symbolic link
  EXPECT_EQ(read_bytes(lesson), text);
}

}  // namespace
}  // namespace rastray::test
