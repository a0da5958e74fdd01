// The child-process runner (sandboxed_child.h) and the replies rastray reads from rastray-import: a child's
// every way of ending is reported, and a reply that is cut, bit-flipped or lies about its counts is refused
// (BadReply) without reading outside it, never taken half.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>
#include <fstream>
#include <random>
#include <sstream>

#include "common/image/image_decoder.h"
#include "common/scene/load/mesh_reply.h"
#include "common/util/errors.h"
#include "common/util/reply_format.h"
#include "common/util/sandboxed_child.h"
#include "support/test_support.h"

namespace rastray::test {
namespace {

ChildRun shell(const std::string& script, ChildLimits limits = {}, uint64_t max_reply = 1 << 20) {
  return run_sandboxed("/bin/sh", {"-c", script}, limits, max_reply);
}

TEST(SandboxedChild, CollectsTheReplyAndTheExitStatus) {
  ChildRun run = shell("printf hello; echo oops >&2; exit 3");
  EXPECT_EQ(run.end, ChildRun::End::Exited);
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_EQ(run.reply, "hello");
  EXPECT_EQ(run.errors, "oops\n");
  EXPECT_EQ(child_failure(run, {}), "exited with status 3 without a reply");
}

TEST(SandboxedChild, NamesTheSignalThatEndedIt) {
  ChildRun run = shell("kill -SEGV $$");
  EXPECT_EQ(run.end, ChildRun::End::Signalled);
  EXPECT_EQ(run.signal, SIGSEGV);
  EXPECT_EQ(child_failure(run, {}), "killed by signal 11 (SIGSEGV)");
  EXPECT_EQ(child_failure(shell("kill -XCPU $$"), {}), "took more than 60 s of CPU time");
  EXPECT_EQ(child_failure(shell("exit 86"), {}), "ran out of its 2.0 GiB memory limit");
}

TEST(SandboxedChild, KillsAChildPastItsWallTime) {
  ChildLimits limits;
  limits.wall_seconds = 1;
  ChildRun run = shell("exec sleep 30", limits);
  EXPECT_EQ(run.end, ChildRun::End::TimedOut);
  EXPECT_EQ(child_failure(run, limits), "took more than 1 s");
}

TEST(SandboxedChild, StopsAReplyPastItsLimit) {
  ChildRun run = shell("exec yes", {}, 1 << 16);
  EXPECT_EQ(run.end, ChildRun::End::ReplyTooLarge);
  EXPECT_LE(run.reply.size(), size_t(1 << 16));
}

TEST(SandboxedChild, RunsInAFreshFolderRemovedAfterwards) {
  ChildRun run = shell("pwd; ls -A | wc -l; touch left-behind");
  std::istringstream lines(run.reply);
  std::string folder, entries;
  std::getline(lines, folder);
  std::getline(lines, entries);
  EXPECT_NE(folder.find("rastray-import-"), std::string::npos) << folder;
  EXPECT_EQ(entries, "0");
  EXPECT_FALSE(std::filesystem::exists(folder));
}

TEST(SandboxedChild, PathsInTheChildsTextsAreShownAsGiven) {
  ChildPath p = child_path("models/m.ply");
  EXPECT_TRUE(p.open.is_absolute());
  EXPECT_EQ(p.shown(p.open.string() + ": bad, see " + (p.open.parent_path() / "m.bin").string()),
            "models/m.ply: bad, see models/m.bin");
  EXPECT_EQ(child_path("/abs/m.ply").shown("/abs/m.ply: bad"), "/abs/m.ply: bad");
}

// A reply written by the child's writer, read back as the parent reads it.
std::string written(const std::function<void(int)>& write) {
  auto path = temp_dir() / "reply";
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  write(fd);
  ::close(fd);
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

ImportedMesh two_triangles() {
  ImportedMesh m;
  m.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  m.mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 0}, {0, 0, 1}};
  m.mesh.uvs = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  m.mesh.triangles = {{0, 1, 2}, {1, 3, 2}};
  m.mesh.materials = {0, -1};
  m.materials = {{"wood", {0.5f, 0.25f, 1}, 0}};
  ImportedTexture t{"wood.png", {}};
  t.srgb.width = 2;
  t.srgb.height = 1;
  t.srgb.rgb = {1, 2, 3, 4, 5, 6};
  m.textures = {t};
  m.warnings = {"m.gltf: 3 points and lines skipped"};
  m.input_files = {"/x/m.bin"};
  return m;
}

TEST(MeshReply, RoundTrips) {
  ImportedMesh back = read_mesh_reply(written([](int fd) { write_mesh_reply(fd, two_triangles()); }), 0);
  ImportedMesh m = two_triangles();
  EXPECT_EQ(back.mesh.positions, m.mesh.positions);
  EXPECT_EQ(back.mesh.normals, m.mesh.normals);
  EXPECT_EQ(back.mesh.uvs, m.mesh.uvs);
  EXPECT_EQ(back.mesh.triangles, m.mesh.triangles);
  EXPECT_EQ(back.mesh.materials, m.mesh.materials);
  ASSERT_EQ(back.materials.size(), 1u);
  EXPECT_EQ(back.materials[0].name, "wood");
  EXPECT_EQ(back.materials[0].diffuse, m.materials[0].diffuse);
  ASSERT_EQ(back.textures.size(), 1u);
  EXPECT_EQ(back.textures[0].srgb.rgb, m.textures[0].srgb.rgb);
  EXPECT_EQ(back.warnings, m.warnings);
  EXPECT_EQ(back.input_files, m.input_files);
}

TEST(MeshReply, AnInputErrorReplyIsTheChildsMessageOnOneLine) {
  std::string reply = written([](int fd) { write_text_reply(fd, ReplyKind::InputError, "m.ply: bad\nsecond"); });
  try {
    read_mesh_reply(reply, 0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "m.ply: bad\\x0Asecond");
  }
}

// Every cut of a good reply is refused; so is a triangle, material or texture index out of range and a count
// larger than the reply, each before anything that size is allocated.
TEST(MeshReply, ACutOrLyingReplyIsRefused) {
  const std::string good = written([](int fd) { write_mesh_reply(fd, two_triangles()); });
  for (size_t cut = 0; cut < good.size(); ++cut) EXPECT_THROW(read_mesh_reply(good.substr(0, cut), 0), BadReply) << cut;
  EXPECT_THROW(read_mesh_reply(good + "x", 0), BadReply);
  auto with = [](const std::function<void(ImportedMesh&)>& change) {
    ImportedMesh m = two_triangles();
    change(m);
    return written([&](int fd) { write_mesh_reply(fd, m); });
  };
  EXPECT_THROW(read_mesh_reply(with([](ImportedMesh& m) { m.mesh.triangles[1].y = 4; }), 0), BadReply);
  EXPECT_THROW(read_mesh_reply(with([](ImportedMesh& m) { m.mesh.materials[1] = 1; }), 0), BadReply);
  EXPECT_THROW(read_mesh_reply(with([](ImportedMesh& m) { m.materials[0].texture = 1; }), 0), BadReply);
  EXPECT_THROW(read_mesh_reply(with([](ImportedMesh& m) { m.mesh.positions[0].x = NAN; }), 0), BadReply);
  std::string huge = good;
  uint64_t count = uint64_t(1) << 23;  // the vertex count (after the 12-byte header), within the limit
  std::memcpy(huge.data() + 12, &count, sizeof count);
  EXPECT_THROW(read_mesh_reply(huge, 0), BadReply);
}

// Random flips of a good reply: refused, or read into a mesh whose every index is in range.
TEST(MeshReply, FlippedRepliesNeverYieldABrokenMesh) {
  const std::string good = written([](int fd) { write_mesh_reply(fd, two_triangles()); });
  std::mt19937 random(29);
  int refused = 0;
  for (int k = 0; k < 20000; ++k) {
    std::string bad = good;
    for (int f = 0; f < 3; ++f) bad[random() % bad.size()] = char(random());
    try {
      ImportedMesh m = read_mesh_reply(bad, 0);
      for (const glm::uvec3& t : m.mesh.triangles)
        ASSERT_TRUE(t.x < m.mesh.positions.size() && t.y < m.mesh.positions.size() && t.z < m.mesh.positions.size());
      ASSERT_EQ(m.mesh.normals.size(), m.mesh.positions.size());
    } catch (const BadReply&) {
      ++refused;
    } catch (const InputError&) {
      ++refused;  // a flipped kind byte can make it an error reply, or a texture past the memory limit
    }
  }
  EXPECT_GT(refused, 1000);
}

TEST(ImageReply, RoundTripsAndRefusesALyingSize) {
  DecodedImage image{2, 1, 4, {1, 2, 3, 4, 5, 6, 7, 8}, ""};
  std::string good = written([&](int fd) { write_image_reply(fd, image); });
  EXPECT_EQ(read_image_reply(good, 4).pixels, image.pixels);
  EXPECT_THROW(read_image_reply(good, 3), BadReply);
  for (size_t cut = 0; cut < good.size(); ++cut) EXPECT_THROW(read_image_reply(good.substr(0, cut), 4), BadReply);
  std::string wide = good;
  uint32_t w = 1u << 14;
  std::memcpy(wide.data() + 12, &w, sizeof w);
  EXPECT_THROW(read_image_reply(wide, 4), BadReply);
  DecodedImage failed;
  failed.failure = "bad zlib header";
  EXPECT_EQ(read_image_reply(written([&](int fd) { write_image_reply(fd, failed); }), 3).failure, "bad zlib header");
}

}  // namespace
}  // namespace rastray::test
