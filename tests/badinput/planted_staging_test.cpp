// Staging folders that this rastray did not make, found in an output folder (unpacked from an archive,
// copied, moved, or written by hand): the next run must leave every file as it was, the planted folder too,
// and say so in one warning line. Before, `render m.obj --out o.png` "recovered" the first of these: it
// replaced m.obj with the folder's copy and deleted the texture t.png and thesis.tex, which its `stale`
// named (exit 0). A real killed commit of ours is still recovered: tests/cli/output_sets_test.cpp.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>
#include <fstream>
#include <map>

#include "badinput/bad_input_support.h"
#include "common/image/image_io.h"
#include "common/util/staging_manifest.h"

namespace rastray::test {
namespace {

using Files = std::map<std::string, std::string>;  // path under the folder -> bytes, or "-> TARGET" for a link

Files snapshot(const std::filesystem::path& root) {
  Files files;
  for (auto it = std::filesystem::recursive_directory_iterator(root); it != decltype(it)(); ++it) {
    std::string relative = std::filesystem::relative(it->path(), root).string();
    if (it->is_symlink())
      files[relative] = "-> " + std::filesystem::read_symlink(it->path()).string();
    else if (it->is_directory())
      files[relative + "/"] = "";
    else
      files[relative] = read_bytes(it->path());
  }
  return files;
}

FileId id_of(const std::filesystem::path& p) {
  struct stat st {};
  EXPECT_EQ(::lstat(p.c_str(), &st), 0) << p;
  return {uint64_t(st.st_dev), uint64_t(st.st_ino)};
}

const std::string kToken = "0123456789abcdef0123456789abcdef";

// A folder with a bare OBJ, its MTL and texture, a file of the user's and an earlier render.
class Victim {
 public:
  Victim() : dir_(temp_dir() / "work") {
    std::filesystem::create_directories(dir_);
    write_png(dir_ / "t.png", Image8(4, 4));
    write_bytes(dir_ / "m.mtl", "newmtl a\nKd 1 1 1\nmap_Kd t.png\n");
    write_bytes(dir_ / "m.obj",
                "mtllib m.mtl\nusemtl a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                "f 1/1 2/2 3/3\n");
    write_bytes(dir_ / "thesis.tex", "\\documentclass{book} four years of work");
    write_bytes(dir_ / "o.png", "an earlier render");
  }
  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path area(const std::string& prefix = ".rastray.commit-") const { return dir_ / (prefix + kToken); }

  // A commit area with new/NAME holding `bytes` for each file, and a manifest of them; `ids_right` makes the
  // area and folder identities and each file's inode and checksum the true ones (what an archive cannot know).
  std::filesystem::path plant_commit(const std::map<std::string, std::string>& files, bool ids_right,
                                     const std::string& prefix = ".rastray.commit-") const {
    std::filesystem::path a = area(prefix);
    std::filesystem::create_directories(a / "new");
    StagingManifest m;
    m.token = kToken;
    m.uid = ::geteuid();
    m.committing = prefix == ".rastray.commit-";
    m.area = ids_right ? id_of(a) : FileId{2049, 131077};
    m.folder = ids_right ? id_of(dir_) : FileId{2049, 131073};
    for (const auto& [name, bytes] : files) {
      if (name.find('/') == std::string::npos && name != "..") write_bytes(a / "new" / name, bytes);
      uint64_t ino = std::filesystem::exists(a / "new" / name) ? id_of(a / "new" / name).ino : 4242;
      if (m.committing) m.files.push_back({name, bytes.size(), ino, content_hash(bytes.data(), bytes.size())});
    }
    write_bytes(a / "manifest", manifest_text(m));
    return a;
  }

  // The run: exit 0, every file as it was but the new o.png, one warning line naming the folder.
  void expect_left_alone(const std::string& why) const {
    SCOPED_TRACE(why);
    write_bytes(dir_ / "o.png", "an earlier render");
    Files before = snapshot(dir_);
    CommandResult r =
        run_cli("render " + quote(dir_ / "m.obj") + " --renderer raster --size 8x6 --out " + quote(dir_ / "o.png"));
    expect_one_warning(r, {".rastray.", "left as it is", why});
    Files after = snapshot(dir_);
    EXPECT_NE(after["o.png"], before["o.png"]);
    after.erase("o.png");
    before.erase("o.png");
    EXPECT_EQ(after, before) << "a planted staging folder changed the files";
  }

 private:
  std::filesystem::path dir_;
};

TEST(PlantedStaging, TheIssuesFolderReplacesNothingAndDeletesNothing) {
  Victim v;
  std::filesystem::create_directories(v.dir() / ".rastray.commit-abc" / "new");
  write_bytes(v.dir() / ".rastray.commit-abc" / "new" / "m.obj", "v 0 0 0\n");
  write_bytes(v.dir() / ".rastray.commit-abc" / "stale", "t.png\nthesis.tex\n");
  v.expect_left_alone("its name does not end in a 128-bit token");
}

TEST(PlantedStaging, ANameLikeOursWithAForgedManifest) {
  Victim v;
  v.plant_commit({{"m.obj", "v 0 0 0\n"}, {"thesis.tex", "replaced"}}, false);
  v.expect_left_alone("this one is a copy or was unpacked");
  // With no manifest, or one that is not ours.
  std::filesystem::remove(v.area() / "manifest");
  v.expect_left_alone("it has no manifest");
  write_bytes(v.area() / "manifest", "token " + kToken + "\n");
  v.expect_left_alone("its manifest is not one this rastray writes");
}

TEST(PlantedStaging, AManifestWhoseFilesAreTheRunsInputs) {
  // Even with every identity right (made on this machine, by this user), the recovery would replace inputs.
  Victim v;
  v.plant_commit({{"m.obj", "v 0 0 0\n"}, {"t.png", "not a png"}}, true);
  v.expect_left_alone("an input of this run");
}

TEST(PlantedStaging, FilesOutsideTheFolderThroughSymbolicLinks) {
  Victim v;
  std::filesystem::path a = v.plant_commit({{"notes.txt", "x"}}, true);
  // new/notes.txt becomes a link to the user's thesis; new/ a link to another folder; the manifest a link.
  std::filesystem::remove(a / "new" / "notes.txt");
  std::filesystem::create_symlink(v.dir() / "thesis.tex", a / "new" / "notes.txt");
  v.expect_left_alone("new/notes.txt is not the file that was staged there");
  std::filesystem::remove_all(a / "new");
  std::filesystem::create_directories(v.dir() / "elsewhere");
  write_bytes(v.dir() / "elsewhere" / "notes.txt", "x");
  std::filesystem::create_directory_symlink(v.dir() / "elsewhere", a / "new");
  v.expect_left_alone("it has no new/ folder");
  std::filesystem::rename(a / "manifest", v.dir() / "elsewhere" / "manifest");
  std::filesystem::create_symlink(v.dir() / "elsewhere" / "manifest", a / "manifest");
  v.expect_left_alone("it has no manifest");
}

TEST(PlantedStaging, TheAreaItselfIsASymbolicLink) {
  Victim v;
  std::filesystem::path a = v.plant_commit({{"o.png", "recovered?"}}, true);
  std::filesystem::rename(a, v.dir() / "real_area");
  std::filesystem::create_directory_symlink(v.dir() / "real_area", a);
  v.expect_left_alone("not a folder");
}

TEST(PlantedStaging, DotDotAndAbsolutePathsInTheManifest) {
  for (const std::string& name : {std::string(".."), std::string("../thesis.tex"),
                                  (std::filesystem::absolute(temp_dir()) / "work" / "thesis.tex").string()}) {
    Victim v;
    v.plant_commit({{name, "gone"}}, true);
    v.expect_left_alone("of its manifest is wrong");
  }
}

TEST(PlantedStaging, AManifestForFilesOfAnotherFolder) {
  // A real area of this machine's, made for another folder and moved here: its manifest names that folder.
  Victim v;
  std::filesystem::path other = v.dir().parent_path() / "other";
  std::filesystem::create_directories(other);
  std::filesystem::path a = v.plant_commit({{"o.png", "from another folder"}}, true);
  std::string problem;
  std::optional<StagingManifest> read = parse_manifest(read_bytes(a / "manifest"), problem);
  ASSERT_TRUE(read) << problem;
  read->folder = id_of(other);
  write_bytes(a / "manifest", manifest_text(*read));
  v.expect_left_alone("it was moved here");
}

TEST(PlantedStaging, ExtraOrChangedFilesInANewFolder) {
  Victim v;
  std::filesystem::path a = v.plant_commit({{"notes.txt", "staged"}}, true);
  write_bytes(a / "new" / "thesis.tex", "not in the manifest");
  v.expect_left_alone("new/thesis.tex is not in its manifest");
  std::filesystem::remove(a / "new" / "thesis.tex");
  { std::ofstream(a / "new" / "notes.txt", std::ios::in | std::ios::out | std::ios::binary) << "STAGED"; }
  v.expect_left_alone("new/notes.txt is not the file that was staged there");
}

TEST(PlantedStaging, AStagingFolderOfTheUsersFilesIsNotRemoved) {
  // Before, any unlocked .rastray.tmp-* folder was removed with everything in it.
  Victim v;
  std::filesystem::path a = v.area(".rastray.tmp-");
  std::filesystem::create_directories(a);
  write_bytes(a / "chapter1.tex", "the user's");
  v.expect_left_alone("it has no manifest");
  v.plant_commit({}, false, ".rastray.tmp-");
  v.expect_left_alone("this one is a copy or was unpacked");
}

// The manifest of a folder of outputs (.rastray-COMMAND.files) lists the files the next run of the command
// removes when it does not write them again: one found in the folder may name only the command's own names.
// Before, a planted one made `step --frames` delete thesis.tex.
TEST(PlantedStaging, APlantedSetManifestDeletesOnlyTheCommandsOwnFiles) {
  auto dir = temp_dir() / "frames";
  std::filesystem::create_directories(dir);
  write_bytes(dir / "thesis.tex", "mine");
  write_bytes(dir / "frame_00042.png", "an earlier run's frame");
  write_bytes(dir / ".rastray-frames.files", "thesis.tex\nframe_00042.png\n");
  CommandResult r = run_cli("step " + quote(asset("scenes/default.json")) +
                            " --renderer raytrace --size 8x6 --every 40 --frames " + quote(dir));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_bytes(dir / "thesis.tex"), "mine");
  EXPECT_FALSE(std::filesystem::exists(dir / "frame_00042.png"));
}

}  // namespace
}  // namespace rastray::test
