// Result sets written all or nothing (common/util/output_set.h), and the output paths around them: a failure
// on the last file of a set changes nothing, step --frames removes only frames it wrote, stale staging
// folders of killed runs are swept and their commits finished (but never over an input, and deleting
// nothing), names up to 255 bytes are written, bad folders say what they are. Planted staging folders:
// tests/badinput/planted_staging_test.cpp.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>
#include <map>

#include "badinput/bad_input_support.h"
#include "common/image/image_io.h"
#include "common/util/errors.h"
#include "common/util/output_set.h"
#include "common/util/staging_manifest.h"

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

// Runs `work` in a child process, which must end by ::_exit(0) while its objects live (no destructor runs:
// as a SIGKILL leaves things).
template <class Work>
void in_a_killed_run(Work work) {
  std::fflush(nullptr);
  pid_t pid = ::fork();
  if (pid == 0) {
    work();
    ::_exit(1);  // `work` returned
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

// The commit of a[i] -> bytes in `dir`, killed after its first `renamed` renames: what OutputSet::commit
// does, step by step (its staging folder's manifest, the rename to .rastray.commit-TOKEN, the moves).
void killed_commit(const std::filesystem::path& dir, const std::vector<std::pair<std::string, std::string>>& files,
                   size_t renamed) {
  in_a_killed_run([&] {
    StagingFolder stage(dir, dir / files[0].first, {});
    std::vector<StagedFile> staged;
    for (const auto& [name, bytes] : files) {
      int fd = ::openat(stage.new_fd(), name.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd < 0 || ::write(fd, bytes.data(), bytes.size()) != ssize_t(bytes.size())) ::_exit(1);
      ::close(fd);
      staged.push_back({name, 0, 0, content_hash(bytes.data(), bytes.size())});
    }
    stage.mark_committing(staged);
    for (size_t i = 0; i < renamed; ++i)
      if (::renameat(stage.new_fd(), files[i].first.c_str(), stage.folder_fd(), files[i].first.c_str()) != 0)
        ::_exit(1);
    ::_exit(0);  // killed here
  });
}

TEST(OutputSets, TheNextRunSweepsTheStagingFolderOfAKilledOne) {
  auto dir = temp_dir();
  write_bytes(dir / "out.png", "old");
  in_a_killed_run([&] {
    OutputSet set;
    set.add(dir / "out.png", std::string("half of a set"));
    ::_exit(0);  // killed before its commit
  });
  ASSERT_EQ(temp_files_in(dir).size(), 1u);
  auto live = dir / ".rastray.tmp-live01";  // a run still writing: it holds the lock
  std::filesystem::create_directories(live);
  int fd = ::open(live.c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  ::testing::internal::CaptureStderr();
  write_png(dir / "other.png", Image8(2, 2));
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "a live run's folder is not worth a warning";
  EXPECT_EQ(read_bytes(dir / "out.png"), "old");
  EXPECT_EQ(temp_files_in(dir), std::vector<std::string>{".rastray.tmp-live01"});
  ::close(fd);
}

TEST(OutputSets, TheNextRunFinishesACommitThatWasKilledHalfWay) {
  auto dir = temp_dir();
  write_bytes(dir / "a.txt", "old a");
  write_bytes(dir / "b.txt", "old b");
  killed_commit(dir, {{"b.txt", "new b"}, {"a.txt", "new a"}}, 1);  // b.txt moved in, a.txt not yet
  ASSERT_EQ(read_bytes(dir / "b.txt"), "new b");
  ASSERT_EQ(read_bytes(dir / "a.txt"), "old a");
  ::testing::internal::CaptureStderr();
  write_png(dir / "other.png", Image8(2, 2));  // any run writing into the folder
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(read_bytes(dir / "a.txt"), "new a");
  EXPECT_EQ(read_bytes(dir / "b.txt"), "new b");
  EXPECT_TRUE(temp_files_in(dir).empty());
}

TEST(OutputSets, AKilledCommitIsNotFinishedOverAnInputOfTheNextRun) {
  auto dir = temp_dir();
  write_bytes(dir / "a.txt", "old a");
  killed_commit(dir, {{"a.txt", "new a"}}, 0);
  ::testing::internal::CaptureStderr();
  {
    OutputSet set({(dir / "a.txt").string()});  // a run that reads a.txt
    set.add(dir / "other.txt", std::string("x"));
    set.commit();
  }
  std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("left as it is (moving its files in would replace a.txt, an input of this run)"),
            std::string::npos)
      << err;
  EXPECT_EQ(read_bytes(dir / "a.txt"), "old a");
  write_png(dir / "other.png", Image8(2, 2));  // a run that does not read it finishes the commit
  EXPECT_EQ(read_bytes(dir / "a.txt"), "new a");
  EXPECT_TRUE(temp_files_in(dir).empty());
}

TEST(OutputSets, TheFilesAKilledCommitWasToRemoveGoWithTheNextSet) {
  // The recovery deletes nothing; the new manifest lists the earlier set's files the commit was to remove,
  // so the next set of the same folder removes them (only names of the command's, never an input).
  auto dir = temp_dir();
  write_bytes(dir / "x1", "old x1");
  write_bytes(dir / "x2", "old x2, not in the new set");
  write_bytes(dir / ".m.files", "x1\nx2\n");
  killed_commit(dir, {{".m.files", "x1\nx2\n"}, {"x1", "new x1"}}, 0);
  SetManifest manifest{dir / ".m.files", [](const std::string& name) { return name[0] == 'x'; }};
  {
    OutputSet set({}, manifest);
    set.add(dir / "y", std::string("other"));  // recovers the killed commit first
    EXPECT_EQ(read_bytes(dir / "x1"), "new x1");
    EXPECT_TRUE(std::filesystem::exists(dir / "x2")) << "the recovery deleted a file";
    set.add(dir / "x1", std::string("newer x1"));
    set.commit();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "x2"));
  EXPECT_EQ(read_bytes(dir / "x1"), "newer x1");
}

TEST(OutputSets, APlantedManifestRemovesOnlyNamesOfTheCommand) {
  auto dir = temp_dir();
  write_bytes(dir / "thesis.tex", "mine");
  write_bytes(dir / "x2", "an earlier set's");
  write_bytes(dir / ".m.files", "thesis.tex\nx2\n");  // unpacked from an archive, say
  OutputSet set({}, {dir / ".m.files", [](const std::string& name) { return name[0] == 'x'; }});
  set.add(dir / "x1", std::string("new"));
  set.commit();
  EXPECT_EQ(read_bytes(dir / "thesis.tex"), "mine");
  EXPECT_FALSE(std::filesystem::exists(dir / "x2"));
}

// The staged files' checksum is XXH64 (seed 0): its published values, and the same fed in pieces.
TEST(OutputSets, TheStagedFilesChecksumIsXxh64) {
  EXPECT_EQ(content_hash("", 0), 0xEF46DB3751D8E999ull);
  EXPECT_EQ(content_hash("abc", 3), 0x44BC2CF5AD770999ull);
  std::string text(1000, 'x');
  for (size_t i = 0; i < text.size(); ++i) text[i] = char(i * 37 % 251);
  ContentHash pieces;
  for (size_t at = 0, step = 1; at < text.size(); at += step, step = step * 2 % 61 + 1)
    pieces.add(text.data() + at, std::min(step, text.size() - at));
  EXPECT_EQ(pieces.value(), content_hash(text.data(), text.size()));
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
