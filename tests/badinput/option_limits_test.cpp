// The command line's numbers and parse errors: every value an option cannot use is refused before anything
// is loaded, rendered or created, with exit status 2 and one line `rastray: ...` naming the option and the
// range it accepts. Each row below was accepted (or gave two lines, or the wrong name) before.
#include <gtest/gtest.h>

#include <set>

#include "badinput/bad_input_support.h"
#include "common/image/image_io.h"

namespace rastray::test {
namespace {

struct BadCommandLine {
  std::string args;  // "{D}" stands for the test's scratch folder
  std::vector<std::string> fragments;  // the key words of the one line on stderr
};

std::string expand(std::string text, const std::filesystem::path& dir) {
  for (size_t at; (at = text.find("{D}")) != std::string::npos;) text.replace(at, 3, quote(dir));
  return text;
}

std::set<std::string> names_in(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) names.insert(e.path().string());
  return names;
}

// Runs each command line in a folder holding two small PNGs (a.png, b.png) and a triangle (m.obj): exit 2,
// one line with the prefix and every fragment, and not one file or folder created.
void expect_all_refused(const std::vector<BadCommandLine>& rows) {
  auto dir = temp_dir();
  write_png(dir / "a.png", Image8(4, 4));
  write_png(dir / "b.png", Image8(4, 4));
  write_bytes(dir / "m.obj", triangle_obj());
  const std::set<std::string> before = names_in(dir);
  for (const BadCommandLine& row : rows) {
    for (const std::string& name : names_in(dir))  // what an earlier row left (before the fix): each row stands alone
      if (!before.count(name)) std::filesystem::remove_all(name);
    std::string args = expand(row.args, dir);
    SCOPED_TRACE(args);
    CommandResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(one_line(r.err));
    EXPECT_EQ(r.err.rfind("rastray: ", 0), 0u) << r.err;
    for (const std::string& f : row.fragments)
      EXPECT_NE(r.err.find(f), std::string::npos) << "missing \"" << f << "\" in: " << r.err;
    EXPECT_EQ(names_in(dir), before) << "a refused command created something";
  }
}

TEST(OptionLimits, DiffTolerance) {
  expect_all_refused({
      {"diff {D}/a.png {D}/b.png --tolerance inf", {"--tolerance", "from 0 to 255", "inf"}},
      {"diff {D}/a.png {D}/b.png --tolerance 256", {"--tolerance", "from 0 to 255", "256"}},
      {"diff {D}/a.png {D}/b.png --tolerance -1", {"--tolerance", "from 0 to 255"}},
      {"diff {D}/a.png {D}/b.png --tolerance nan --out {D}/heat.png", {"--tolerance", "from 0 to 255"}},
      {"diff {D}/a.png {D}/b.png --depth-tolerance inf", {"--depth-tolerance", "finite number >= 0"}},
  });
}

TEST(OptionLimits, ThreadsOneRuleForEveryCommand) {
  const std::string range = "from 0 to 256";
  expect_all_refused({
      {"accuracy --size 16x12 --threads -1 --out {D}/acc", {"--threads", range, "-1"}},
      {"accuracy --size 16x12 --threads 10000 --out {D}/acc", {"--threads", range, "10000"}},
      {"check {D}/m.obj --threads -3", {"--threads", range}},
      {"render {D}/m.obj --size 16x12 --renderer raytrace --threads 1000 --out {D}/r.png", {"--threads", range}},
      {"compare --size 16x12 --threads 257 --out {D}/out", {"--threads", range}},
      {"step --size 16x12 --renderer raster --outer 1 --threads -1 --out {D}/s.png", {"--threads", range}},
      {"bench --size 16x12 --threads 99999 --out {D}/bench", {"--threads", range}},
      {"compare --size 16x12 --threads 010 --out {D}/out", {"--threads", "got 010"}},  // no octal surprise (8)
      // diff took no --threads at all ("The following argument was not expected"), though every command does.
      {"diff {D}/a.png {D}/b.png --threads 257 --out {D}/d.png", {"--threads", range, "257"}},
      {"diff {D}/a.png {D}/b.png --threads -1", {"--threads", range}},
  });
  auto dir = temp_dir();
  write_png(dir / "a.png", Image8(4, 4));
  CommandResult r = run_cli("diff " + quote(dir / "a.png") + " " + quote(dir / "a.png") + " --threads 2");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(OptionLimits, StepCounts) {
  const std::string range = "from 0 to 9007199254740992";
  const std::string step = "step --size 16x12 --renderer raster ";
  expect_all_refused({
      {step + "--outer -1 --out {D}/s.png", {"--outer", range, "-1"}},
      {step + "--outer 1e23 --out {D}/s.png", {"--outer", range, "1e23"}},
      {step + "--inner -1 --out {D}/s.png", {"--inner", range}},
      {step + "--work 99999999999999999999 --out {D}/s.png", {"--work", range}},
      {step + "--every -1 --frames {D}/frames", {"--every", range}},
      {step + "--every 2.5 --gif {D}/s.gif", {"--every", range}},
      {step + "--outer 1 --trace {D}/t.jsonl --trace-limit -1", {"--trace-limit", "from 0 to 10000000"}},
  });
}

TEST(OptionLimits, BenchValidatesEverythingBeforeCreatingItsOut) {
  expect_all_refused({
      {"bench --size 16x12 --naive-budget nan --out {D}/bench", {"--naive-budget", "finite number >= 0", "nan"}},
      {"bench --size 16x12 --naive-budget -1 --out {D}/bench", {"--naive-budget", "finite number >= 0"}},
      {"bench --size 16x12 --runs 0 --out {D}/bench", {"--runs", "from 1 to 1000"}},
      {"bench --size 16x12 --loops nope --out {D}/bench", {"--loops nope"}},
      {"bench {D}/missing.obj --size 16x12 --out {D}/bench", {"missing.obj: no such file"}},
  });
}

TEST(OptionLimits, ViewNumbersAreCheckedBeforeAWindowOpens) {
  // Checked as the command line is parsed, so also where this rastray was built without the viewer.
  expect_all_refused({
      {"view --ui-scale nan", {"--ui-scale", "from 0.5 to 4", "nan"}},
      {"view --ui-scale 0", {"--ui-scale", "from 0.5 to 4"}},
      {"view --ui-scale -2", {"--ui-scale", "from 0.5 to 4"}},
      {"view --ui-scale 1e30", {"--ui-scale", "from 0.5 to 4"}},
      {"view --frames 0 --screenshot {D}/v.png", {"--frames", "from 1 to 100000"}},
      {"view --step-outer -1", {"--step-outer", "from 0 to 9007199254740992"}},
      {"view --orbit-steps 1e9 --screenshot {D}/v.png", {"--orbit-steps", "from 0 to 10000"}},
      {"view --probe 99999999999,1", {"--probe", "X,Y"}},
      {"view --window 0x0", {"--window 0x0", "at least 1"}},
  });
}

TEST(OptionLimits, RenderingNumbers) {
  const std::string render = "render {D}/m.obj --size 16x12 --renderer raytrace --out {D}/r.png ";
  expect_all_refused({
      {"compare --size 16x12 --spp 3 --out {D}/out", {"--spp", "1, 4, 9, 16"}},
      {render + "--spp 0", {"--spp"}},
      {render + "--shadow-epsilon nan", {"--shadow-epsilon", "finite number >= 0"}},
      {render + "--shadow-bias inf", {"--shadow-bias", "finite number >= 0"}},
      {render + "--shadow-map-size -1", {"--shadow-map-size", "from 0 to 8192"}},
      {render + "--sphere-segments 1e9", {"--sphere-segments", "from 0 to 4096"}},
      {render + "--tessellation -1", {"--tessellation", "from 0 to 4096"}},
      {render + "--root-finder bisect", {"--root-finder bisect", "isolate, closed-form, sturm, newton, march"}},
      {render + "--bound ball", {"--bound ball", "none, sphere, box"}},
      {render + "--root-tolerance -1e-3", {"--root-tolerance", "finite number >= 0"}},
      {render + "--root-steps 0", {"--root-steps", "from 1 to 1000000"}},
      {"accuracy {D}/m.obj --roots --size 16x12 --out {D}/acc", {"m.obj", "--roots needs a scene with tori"}},
      {"step --size 16x12 --renderer raster --outer 1 --zoom 65 --out {D}/s.png", {"--zoom", "from 1 to 64"}},
      {"step --size 16x12 --renderer raster --frames {D}/f --every 1 --delay 0", {"--delay", "from 1 to 6000"}},
      {"step --size 16x12 --renderer raster --frames {D}/f --every 1 --max-frames 1", {"--max-frames"}},
  });
}

// A zoomed step frame must fit in memory like any image: refused before the loop is set up.
TEST(OptionLimits, ZoomedStepFrameTooLarge) {
  expect_all_refused({
      {"step --size 2000x1100 --renderer raster --outer 1 --zoom 64 --out {D}/s.png", {"--zoom 64", "128000x70400"}},
  });
}

TEST(OptionLimits, ParseErrorsAreOneLineWithThePrefix) {
  expect_all_refused({
      {"render --out {D}/r.png", {"scene is required"}},
      {"render {D}/m.obj --out {D}/r.png --no-such-option", {"--no-such-option"}},
      {"diff {D}/a.png {D}/b.png --tolerance abc", {"--tolerance", "abc"}},
      {"compare --threads two --out {D}/out", {"--threads", "two"}},
      {"nosuchcommand", {"subcommand"}},
      {"", {"subcommand"}},
  });
}

TEST(OptionLimits, SizeMessagesNameTheOptionAndAUsefulUnit) {
  expect_all_refused({
      {"render {D}/m.obj --size 100000x1 --renderer raytrace --out {D}/r.png", {"--size 100000x1", "65536"}},
      {"render {D}/m.obj --size 60000x60000 --renderer raytrace --out {D}/r.png", {"--size 60000x60000", "360.0 GB"}},
      {"accuracy --size 0x5 --out {D}/acc", {"--size 0x5"}},
  });
  // 100000x1 needs 10 MB: the refusal is about the side, not "about 0.0 GB".
  auto dir = temp_dir();
  write_bytes(dir / "m.obj", triangle_obj());
  CommandResult r =
      run_cli("render " + quote(dir / "m.obj") + " --size 100000x1 --renderer raytrace --out " + quote(dir / "r.png"));
  EXPECT_EQ(r.err.find("0.0 GB"), std::string::npos) << r.err;
}

// One image-size limit for --size and a JSON camera: sides up to 65536 within the memory limit.
TEST(OptionLimits, OneSideLimitForSizeAndCamera) {
  auto dir = temp_dir();
  auto scene = [&](int width, int height) {
    write_bytes(dir / "s.json", "{\"camera\": {\"eye\": [0, 0, 3], \"target\": [0, 0, 0], \"width\": " +
                                    std::to_string(width) + ", \"height\": " + std::to_string(height) +
                                    "}, \"spheres\": [{\"center\": [0, 0, 0], \"radius\": 1}]}");
    return run_cli("render " + quote(dir / "s.json") + " --renderer raytrace --threads 2 --out " +
                   quote(dir / "r.png"));
  };
  CommandResult wide = scene(20000, 2);  // a side over 16384, 4 MB of frame
  EXPECT_EQ(wide.exit_code, 0) << wide.err;
  CommandResult too_wide = scene(65537, 1);
  expect_bad_input(too_wide, {"camera.width", "65537", "65536"});
}

// Results that could not be written to standard output are a failure (exit 1, one line), not a success.
TEST(OptionLimits, FullStandardOutputIsAFailure) {
  auto dir = temp_dir();
  write_png(dir / "a.png", Image8(4, 4));
  auto err = dir / "err";
  for (const std::string& args : {"diff " + quote(dir / "a.png") + " " + quote(dir / "a.png") + " --json",
                                  "diff " + quote(dir / "a.png") + " " + quote(dir / "a.png"),
                                  "compare --size 16x12 --json --out " + quote(dir / "out")}) {
    SCOPED_TRACE(args);
    std::string cmd = std::string("\"") + RASTRAY_CLI + "\" " + args + " >/dev/full 2>" + quote(err) + " </dev/null";
    int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1);
    std::string message = read_bytes(err);
    EXPECT_TRUE(one_line(message));
    EXPECT_NE(message.find("rastray: standard output could not be written"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace rastray::test
