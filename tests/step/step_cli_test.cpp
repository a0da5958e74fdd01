// rastray step from the outside: one frame with its state, a plain frame equal to `render`, frame sequences
// and a GIF, two loops in lockstep, a trace, and bad input refused with exit status 2.
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/image/image_io.h"
#include "step_test_util.h"

namespace rastray {
namespace {

using test::run_cli;

std::string q(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

TEST(StepCli, OneFrameAndItsState) {
  auto dir = test::temp_dir();
  auto r = run_cli("step --renderer raster --size 64x48 --outer 200 --inner 7 --out " + q(dir / "f.png") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["renderer"], "raster");
  EXPECT_EQ(j["phase"], "loop");
  EXPECT_GE(j["outer"].get<int>(), 200);
  EXPECT_TRUE(j["last_test"]["performed"].get<bool>());
  EXPECT_TRUE(j["pixel"].is_array());
  EXPECT_EQ(j["work"], j["counters"]["intersection_tests"]);
  ImageRGBA8 png = read_png(dir / "f.png");
  EXPECT_EQ(png.width, 64);
  EXPECT_GT(png.height, 48);  // the caption band above the frame
}

// --plain past the end is exactly the frame `render` writes.
TEST(StepCli, PlainFrameAtTheEndIsRender) {
  auto dir = test::temp_dir();
  for (std::string loop : {"raster", "raytrace-naive"}) {
    auto s = run_cli("step " + q(test::asset("meshes/cube.obj")) + " --renderer " + loop +
                     " --size 40x30 --outer 100000000 --plain --out " + q(dir / "s.png"));
    auto r = run_cli("render " + q(test::asset("meshes/cube.obj")) + " --renderer " + loop + " --size 40x30 --out " +
                     q(dir / "r.png"));
    ASSERT_EQ(s.exit_code, 0) << s.err;
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(read_png(dir / "s.png").rgba, read_png(dir / "r.png").rgba) << loop;
  }
}

TEST(StepCli, FramesAndGif) {
  auto dir = test::temp_dir();
  auto r = run_cli("step --renderer raytrace --size 32x24 --every 100 --frames " + q(dir / "frames") + " --gif " +
                   q(dir / "a.gif") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  // The empty frame, one every 100 pixels, and the last: 0, 100, ..., 700, 768.
  EXPECT_EQ(j["frames"], 9);
  EXPECT_EQ(j["final"]["phase"], "done");
  size_t pngs = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "frames")) pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, 9u);
  EXPECT_TRUE(std::filesystem::exists(dir / "frames" / "frame_00008.png"));
  std::ifstream gif(dir / "a.gif", std::ios::binary);
  char header[6];
  gif.read(header, 6);
  EXPECT_EQ(std::string(header, 6), "GIF89a");
  // Run again with fewer frames: the stale ones of the first run are gone.
  r = run_cli("step --renderer raytrace --size 32x24 --every 400 --frames " + q(dir / "frames"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "frames" / "frame_00004.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "frames" / "frame_00002.png"));
}

TEST(StepCli, TooManyFramesJumpToTheEnd) {
  auto dir = test::temp_dir();
  auto r = run_cli("step --renderer raster-naive --size 16x12 --every 1 --unit inner --max-frames 5 --frames " +
                   q(dir / "f") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 5);
  EXPECT_TRUE(j["cut_short"].get<bool>());
  EXPECT_EQ(j["final"]["phase"], "done");
  EXPECT_NE(r.err.find("larger --every"), std::string::npos);
}

TEST(StepCli, LockstepPair) {
  auto dir = test::temp_dir();
  auto r = run_cli("step --left raster --right raytrace-naive --size 48x36 --work 5000 --out " + q(dir / "pair.png") +
                   " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_GE(j["left"]["work"].get<int>(), 5000);
  EXPECT_GE(j["right"]["work"].get<int>(), 5000);
  EXPECT_LE(j["right"]["work"].get<int>(), 5000 + 20000);  // one pixel's shadow rays at most past it
  EXPECT_GT(read_png(dir / "pair.png").width, 2 * 48);
}

TEST(StepCli, TraceAsJsonLines) {
  auto dir = test::temp_dir();
  auto r = run_cli("step --renderer raster-naive --size 32x24 --outer 1 --inner 10 --trace " + q(dir / "e.jsonl") +
                   " --trace-limit 50 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["events"]["kept"], 50);
  std::ifstream in(dir / "e.jsonl");
  std::string line, last;
  int lines = 0;
  while (std::getline(in, line)) {
    EXPECT_NO_THROW(nlohmann::json::parse(line)) << line;
    last = line;
    ++lines;
  }
  EXPECT_EQ(lines, 50);
  EXPECT_EQ(nlohmann::json::parse(last)["prim"], 1);  // the last kept event is the last one: primitive 1
}

TEST(StepCli, BadInput) {
  auto dir = test::temp_dir();
  struct Case {
    std::string args, says;
  };
  const Case cases[] = {
      {"--renderer nope --out x.png", "unknown renderer"},
      {"--renderer gl --out x.png", "no loop"},
      {"--out x.png", "--renderer"},
      {"--renderer raster --left raytrace --right raster --out x.png", "--renderer"},
      {"--left raster --out x.png", "both"},
      {"--renderer raster --out x.jpg", ".png"},
      {"--renderer raster --frames d", "--every"},
      {"--renderer raster --frames d --every 5 --outer 3", "from the start"},
      {"--renderer raster --every 5 --out x.png", "--frames"},
      {"--renderer raster --frames d --every 5 --unit sideways", "--unit"},
      {"--renderer raster", "nothing to write"},
      {"--renderer raster --out x.png --zoom 0", "--zoom"},
      {"--renderer raster --out x.png --spp 4", "--spp"},
  };
  for (const Case& c : cases) {
    auto r = run_cli("step --size 16x12 " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
  }
}

}  // namespace
}  // namespace rastray
