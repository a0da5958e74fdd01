// Bad command lines and output folders: refused before any rendering, one line, exit status 2.
#include <gtest/gtest.h>

#include "badinput/bad_input_support.h"
#include "common/image/image_io.h"

namespace rastray::test {
namespace {

void expect_size_refused(const std::string& size, std::initializer_list<std::string> fragments) {
  auto dir = temp_dir();
  CommandResult r = run_cli("render --renderer raytrace --size=" + size + " --out " + quote(dir / "out.png") + " " +
                            quote(asset("scenes/default.json")));
  expect_bad_input(r, fragments);
  EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
}

TEST(BadSize, Zero) { expect_size_refused("0x0", {"--size 0x0: width and height must be at least 1"}); }
TEST(BadSize, Negative) { expect_size_refused("-5x10", {"--size -5x10: width and height must be at least 1"}); }
TEST(BadSize, NotASize) {
  expect_size_refused("ten", {"--size ten: expected WxH"});
  expect_size_refused("10x", {"--size 10x: expected WxH"});
  expect_size_refused("1e3x5", {"--size 1e3x5: expected WxH"});
}

TEST(BadSize, TooLargeSaysWhatItWouldNeed) {
  // Refused before allocating: this returns at once instead of trying for 1 TB.
  expect_size_refused("100000x100000", {"--size 100000x100000: a side of 100000 pixels, over the limit of 65536"});
  expect_size_refused("70000x10", {"--size 70000x10: a side of 70000 pixels, over the limit of 65536"});
  expect_size_refused("99999999999999999999x1",
                      {"--size 99999999999999999999x1: a side has more digits than any image could"});
}

// compare refuses a bad --size before it creates its --out folder; so do step and the sizes of a JSON camera.
TEST(BadSize, CompareCreatesNoOutputFolder) {
  auto dir = temp_dir();
  for (const std::string size : {"0x0", "-1x-1", "100000x100000", "60000x60000"}) {
    SCOPED_TRACE(size);
    CommandResult r = run_cli("compare --size=" + size + " --out " + quote(dir / "out"));
    expect_bad_input(r, {"--size " + size + ": "});
    EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  }
}

TEST(BadSize, FrameTooLargeForMemorySaysWhatItWouldNeed) {
  // Sides within 65536, but the frame buffers would not fit: refused before allocating (under ASan an
  // allocation this large would itself be reported), saying how much it would need.
  expect_size_refused("60000x60000", {"--size 60000x60000: would need about 360.0 GB (limit 16 GB"});
}

TEST(BadSize, StepRefusesItToo) {
  auto dir = temp_dir();
  CommandResult r = run_cli("step --renderer raster --outer 1 --size 0x0 --out " + quote(dir / "frame.png"));
  expect_bad_input(r, {"--size 0x0: width and height must be at least 1"});
  EXPECT_FALSE(std::filesystem::exists(dir / "frame.png"));
}

// NaN and infinity on the command line: refused like any other bad number.
TEST(BadNumber, NaNOrInfinityInAnOption) {
  auto dir = temp_dir();
  const std::string render = "render --renderer raytrace --size 16x12 --out " + quote(dir / "out.png") + " " +
                             quote(asset("scenes/default.json"));
  expect_bad_input(run_cli(render + " --shadow-epsilon nan"), {"--shadow-epsilon: expected a finite number >= 0"});
  expect_bad_input(run_cli(render + " --shadow-bias inf"), {"--shadow-bias: expected a finite number >= 0"});
  EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
  write_png(dir / "a.png", Image8(4, 4));
  expect_bad_input(run_cli("diff " + quote(dir / "a.png") + " " + quote(dir / "a.png") + " --tolerance nan"),
                   {"--tolerance: expected a number from 0 to 255, got nan"});
}

TEST(BadOutput, FolderWhoseParentDoesNotExist) {
  auto dir = temp_dir();
  CommandResult r = run_cli("compare --size 16x12 --out " + quote(dir / "no" / "such" / "folder"));
  expect_bad_input(r, {"folder: cannot create it, its parent folder", "does not exist"});
  EXPECT_FALSE(std::filesystem::exists(dir / "no"));
}

TEST(BadOutput, OutIsAFile) {
  auto dir = temp_dir();
  write_bytes(dir / "file", "not a folder");
  expect_bad_input(run_cli("compare --size 16x12 --out " + quote(dir / "file")), {"file: exists and is not a folder"});
  EXPECT_EQ(read_bytes(dir / "file"), "not a folder");
}

TEST(BadOutput, FolderThatCannotBeWritten) {
  if (running_as_root() && !can_drop_privileges()) GTEST_SKIP() << "root ignores permissions and setpriv is missing";
  auto dir = temp_dir();
  std::filesystem::create_directory(dir / "locked");
  std::filesystem::permissions(dir / "locked", std::filesystem::perms::owner_all | std::filesystem::perms::group_read |
                                                   std::filesystem::perms::group_exec |
                                                   std::filesystem::perms::others_read |
                                                   std::filesystem::perms::others_exec);
  std::filesystem::permissions(dir, std::filesystem::perms::all);
  if (!running_as_root())
    std::filesystem::permissions(dir / "locked",
                                 std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  CommandResult r = run_cli_unprivileged("compare --size 16x12 --out " + quote(dir / "locked"), dir);
  expect_bad_input(r, {"locked: the folder cannot be written (Permission denied)"});
  EXPECT_TRUE(std::filesystem::is_empty(dir / "locked"));
}

TEST(BadOutput, RenderIntoAFolderThatCannotBeWritten) {
  if (running_as_root() && !can_drop_privileges()) GTEST_SKIP() << "root ignores permissions and setpriv is missing";
  auto dir = temp_dir();
  std::filesystem::create_directory(dir / "locked");
  std::filesystem::permissions(dir, std::filesystem::perms::all);
  std::filesystem::permissions(dir / "locked",
                               std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec |
                                   std::filesystem::perms::group_read | std::filesystem::perms::group_exec |
                                   std::filesystem::perms::others_read | std::filesystem::perms::others_exec);
  CommandResult r =
      run_cli_unprivileged("render --renderer raytrace --size 16x12 --out " + quote(dir / "locked" / "out.png") + " " +
                               quote(asset("scenes/default.json")),
                           dir);
  expect_bad_input(r, {"out.png: ", "Permission denied"});
  EXPECT_TRUE(std::filesystem::is_empty(dir / "locked"));
}

TEST(BadOutput, BadSceneCreatesNoOutputFolder) {
  auto dir = temp_dir();
  write_bytes(dir / "bad.obj", "v 0 0 0\nf 1 1\n");
  CommandResult r = run_cli("compare " + quote(dir / "bad.obj") + " --out " + quote(dir / "out"));
  expect_bad_input(r, {"bad.obj:2:"});
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(BadOutput, RenderIntoAMissingFolder) {
  auto dir = temp_dir();
  CommandResult r = run_cli("render --renderer raytrace --size 16x12 --out " + quote(dir / "missing" / "out.png") +
                            " " + quote(asset("scenes/default.json")));
  expect_bad_input(r, {"out.png"});
  EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
}

}  // namespace
}  // namespace rastray::test
