// Result sets written all or nothing (common/util/output_set.h), and the output paths around them: a failure
// on the last file of a set changes nothing, step --frames removes only frames it wrote, stale staging
// folders of killed runs are swept, names up to 255 bytes are written, bad folders say what they are.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>
#include <map>

#include "badinput/bad_input_support.h"
#include "common/image/image_io.h"
#include "common/util/errors.h"
#include "common/util/output_set.h"

namespace rastray::test {
namespace {

std::map<std::string, std::string> files_in(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    files[e.path().filename().string()] = e.is_directory() ? "<folder>" : read_bytes(e.path());
  return files;
}

std::string default_scene() { return quote(asset("scenes/default.json")); }

TEST(OutputSets, ACompareThatCannotWriteItsLastFileChangesNothing) {
  auto dir = temp_dir();
  auto out = dir / "out";
  ASSERT_EQ(run_cli("compare --left raytrace --right raster --size 16x12 --out " + quote(out)).exit_code, 0);
  std::filesystem::remove(out / "summary.json");
  std::filesystem::create_directory(out / "summary.json");  // the last file of the set cannot be written
  auto before = files_in(out);
  CommandResult r = run_cli("compare --left raytrace --right raster --size 32x24 --out " + quote(out));
  expect_bad_input(r, {"summary.json", "is a folder"});
  EXPECT_EQ(files_in(out), before) << "the other new files were moved in";
}

TEST(OutputSets, ACompareWithoutItsThirdSideRemovesTheFilesOnlyTheEarlierSetHad) {
  auto dir = temp_dir();
  auto out = dir / "out";
  ASSERT_EQ(run_cli("compare --left raytrace --right raster --size 16x12 --out " + quote(out)).exit_code, 0);
  // What a --three-way run adds, as its manifest lists it; and a file of the user's, which stays.
  write_bytes(out / "gl.png", "old");
  write_bytes(out / ".rastray-compare.files", read_bytes(out / ".rastray-compare.files") + "gl.png\n");
  write_bytes(out / "notes.txt", "mine");
  ASSERT_EQ(run_cli("compare --left raytrace --right raster --size 16x12 --out " + quote(out)).exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(out / "gl.png"));
  EXPECT_EQ(read_bytes(out / "notes.txt"), "mine");
}

TEST(OutputSets, StepFramesRemovesOnlyTheFramesItWrote) {
  auto dir = temp_dir();
  auto frames = dir / "frames";
  std::string step =
      "step " + default_scene() + " --renderer raytrace --size 40x30 --frames " + quote(frames) + " --every ";
  ASSERT_EQ(run_cli(step + "100").exit_code, 0);  // 13 frames: none, 100, ..., 1200 pixels
  ASSERT_TRUE(std::filesystem::exists(frames / "frame_00012.png"));
  write_bytes(frames / "frame_00099.png", "the user's own file");
  CommandResult r = run_cli(step + "600");  // 3 frames: none, 600, 1200
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(frames / "frame_00002.png"));
  EXPECT_FALSE(std::filesystem::exists(frames / "frame_00003.png")) << "a stale frame of the earlier run stayed";
  EXPECT_FALSE(std::filesystem::exists(frames / "frame_00012.png"));
  EXPECT_EQ(read_bytes(frames / "frame_00099.png"), "the user's own file");
}

TEST(OutputSets, StepFramesIntoAFileOrAReadOnlyFolderIsOneLine) {
  auto dir = temp_dir();
  write_bytes(dir / "afile", "x");
  std::string step = "step " + default_scene() + " --renderer raytrace --size 8x6 --every 10 --frames ";
  expect_bad_input(run_cli(step + quote(dir / "afile")), {"afile", "exists and is not a folder"});
  expect_bad_input(run_cli(step + quote(dir / "afile" / "frames")), {"afile", "is a file, not a folder"});
  if (running_as_root() && !can_drop_privileges()) GTEST_SKIP() << "root without setpriv: permissions mean nothing";
  auto locked = dir / "locked";
  std::filesystem::create_directory(locked);
  std::filesystem::permissions(dir, std::filesystem::perms::all);
  std::filesystem::permissions(locked, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec |
                                           std::filesystem::perms::group_read | std::filesystem::perms::group_exec |
                                           std::filesystem::perms::others_read | std::filesystem::perms::others_exec);
  CommandResult r = run_cli_unprivileged(step + quote(locked), dir);
  expect_bad_input(r, {"locked", "cannot be written"});
  EXPECT_TRUE(std::filesystem::is_empty(locked));
}

TEST(OutputSets, APathThroughAFileSaysSo) {
  auto dir = temp_dir();
  write_bytes(dir / "afile", "x");
  std::string render = "render " + default_scene() + " --renderer raster --size 8x6 --out ";
  expect_bad_input(run_cli(render + quote(dir / "afile" / "x.png")),
                   {"its folder", "afile", "is a file, not a folder"});
  expect_bad_input(run_cli(render + quote(dir / "afile" / "sub" / "x.png")), {"runs through", "afile", "is a file"});
  expect_bad_input(run_cli("compare --size 8x6 --out " + quote(dir / "afile" / "out")), {"its parent", "is a file"});
  expect_bad_input(run_cli(render + quote(dir / "nowhere" / "x.png")), {"nowhere", "does not exist"});
}

TEST(OutputSets, AnOutputNameOf255BytesIsWritten) {
  auto dir = temp_dir();
  std::string name = std::string(251, 'n') + ".png";  // the longest name a Linux file system takes
  CommandResult r = run_cli("render " + default_scene() + " --renderer raster --size 8x6 --out " + quote(dir / name));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_png(dir / name).width, 8);
  EXPECT_TRUE(temp_files_in(dir).empty());
}

TEST(OutputSets, TheNextRunSweepsTheStagingFolderOfAKilledOne) {
  auto dir = temp_dir();
  auto stale = dir / ".rastray.tmp-dead01";  // as a SIGKILL leaves it: nobody holds its lock
  std::filesystem::create_directories(stale / "new");
  write_bytes(stale / "new" / "out.png", "half");
  auto old_style = dir / ".out.png.tmp-999999999-abc";  // an earlier version's temporary, its process gone
  write_bytes(old_style, "half");
  auto live = dir / ".rastray.tmp-live01";  // a run still writing: it holds the lock
  std::filesystem::create_directories(live);
  int fd = ::open(live.c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  write_png(dir / "out.png", Image8(2, 2));
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_FALSE(std::filesystem::exists(old_style));
  EXPECT_TRUE(std::filesystem::exists(live)) << "a live run's staging folder was removed";
  ::close(fd);
}

TEST(OutputSets, TheNextRunFinishesACommitThatWasKilledHalfWay) {
  auto dir = temp_dir();
  write_bytes(dir / "a.txt", "old a");
  write_bytes(dir / "b.txt", "new b");  // moved in before the kill
  write_bytes(dir / "gone.txt", "of the previous set only");
  auto committing = dir / ".rastray.commit-dead03";
  std::filesystem::create_directories(committing / "new");
  write_bytes(committing / "new" / "a.txt", "new a");  // not moved yet
  write_bytes(committing / "stale", "gone.txt\n");
  write_png(dir / "other.png", Image8(2, 2));  // any run writing into the folder
  EXPECT_EQ(read_bytes(dir / "a.txt"), "new a");
  EXPECT_EQ(read_bytes(dir / "b.txt"), "new b");
  EXPECT_FALSE(std::filesystem::exists(dir / "gone.txt"));
  EXPECT_TRUE(temp_files_in(dir).empty());
}

TEST(OutputSets, AnAbandonedSetLeavesTheOldFilesAndNothingElse) {
  auto dir = temp_dir();
  write_bytes(dir / "a.txt", "old a");
  write_bytes(dir / "b.txt", "old b");
  {
    OutputSet set;
    set.add(dir / "a.txt", std::string("new a"));
    set.add(dir / "b.txt", std::string("new b"));
    // No commit: an error was thrown meanwhile.
  }
  EXPECT_EQ(read_bytes(dir / "a.txt"), "old a");
  EXPECT_EQ(read_bytes(dir / "b.txt"), "old b");
  EXPECT_TRUE(temp_files_in(dir).empty());
  {
    OutputSet set;
    set.add(dir / "a.txt", std::string("new a"));
    set.add(dir / "b.txt", std::string("new b"));
    set.commit();
  }
  EXPECT_EQ(read_bytes(dir / "a.txt"), "new a");
  EXPECT_EQ(read_bytes(dir / "b.txt"), "new b");
  EXPECT_TRUE(temp_files_in(dir).empty());
}

}  // namespace
}  // namespace rastray::test
