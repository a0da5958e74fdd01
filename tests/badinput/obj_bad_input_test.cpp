// Bad OBJ files: each gives exit status 2 and one line naming the file, the line and what was expected.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <cmath>

#include "badinput/bad_input_support.h"
#include "common/scene/load/scene_loader.h"

using namespace std::string_literals;

namespace rastray::test {
namespace {

// Writes `text` as bad.obj in a fresh folder, renders it, and checks the one-line error.
void expect_obj_error(const std::string& text, std::initializer_list<std::string> fragments) {
  auto dir = temp_dir();
  write_bytes(dir / "bad.obj", text);
  CommandResult r = render_keeping_previous(dir / "bad.obj", dir);
  expect_bad_input(r, fragments);
  EXPECT_NE(r.err.find("bad.obj"), std::string::npos) << r.err;
}

TEST(BadObj, MalformedNumberNamesLineAndToken) {
  expect_obj_error("v 0 0 0\nv 1 abc 0\nv 0 1 0\nf 1 2 3\n", {"bad.obj:2:", "\"abc\" is not a number", "x y z"});
}

TEST(BadObj, NumberWithTwoPoints) {
  expect_obj_error("v 0 0 0\nv 1.2.3 0 0\nv 0 1 0\nf 1 2 3\n", {"bad.obj:2:", "\"1.2.3\""});
}

TEST(BadObj, TooFewCoordinates) {
  expect_obj_error("v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", {"bad.obj:1:", "got 2 number(s)"});
}

TEST(BadObj, NaNAndInfinityAreRefused) {
  expect_obj_error("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", {"bad.obj:2:", "\"nan\" is not finite"});
  expect_obj_error("v 0 0 0\nv 1 0 0\nvn 0 inf 0\nv 0 1 0\nf 1 2 4\n", {"bad.obj:3:", "\"inf\" is not finite"});
  expect_obj_error("v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n", {"bad.obj:2:", "out of range for a 32-bit float"});
}

TEST(BadObj, NaNInATextureCoordinate) {
  expect_obj_error(triangle_obj("vt nan 0\nf 1/1 2/1 3/1\n"), {"bad.obj:5:", "vt: \"nan\" is not finite"});
}

TEST(BadObj, InfinityInTheMtl) {
  auto dir = temp_dir();
  write_bytes(dir / "bad.obj", "mtllib bad.mtl\nusemtl m\n" + triangle_obj());
  write_bytes(dir / "bad.mtl", "newmtl m\nKd inf 0 0\n");
  expect_bad_input(render_keeping_previous(dir / "bad.obj", dir), {"bad.mtl:2:", "Kd: \"inf\" is not finite"});
}

TEST(BadObj, IndexZero) {
  expect_obj_error(triangle_obj("f 0 1 2\n"), {"bad.obj:5:", "vertex index 0", "counts from 1"});
}

TEST(BadObj, IndexPastTheEnd) {
  expect_obj_error(triangle_obj("f 1 2 9\n"), {"bad.obj:5:", "vertex 9 does not exist, the file has 3"});
}

TEST(BadObj, NegativeIndexBeforeTheStart) {
  expect_obj_error("v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n",
                   {"bad.obj:3:", "relative vertex -3 reaches before the first, only 2 are defined above this line"});
}

TEST(BadObj, TextureAndNormalIndicesAreCheckedToo) {
  expect_obj_error(triangle_obj("vt 0 0\nf 1/2 2/1 3/1\n"),
                   {"bad.obj:6:", "texture coordinate 2 does not exist, the file has 1"});
  expect_obj_error(triangle_obj("f 1//1 2//1 3//1\n"), {"bad.obj:5:", "normal 1 does not exist, the file has 0"});
}

TEST(BadObj, IndexThatIsNotAnInteger) {
  expect_obj_error(triangle_obj("f 1 2 3.5\n"), {"bad.obj:5:", "vertex index \"3.5\" is not an integer"});
  expect_obj_error(triangle_obj("f 1 2 99999999999\n"), {"bad.obj:5:", "is too large"});
  expect_obj_error(triangle_obj("f 1 2/ 3\n"), {"bad.obj:5:", "\"2/\" is not a face corner"});
}

TEST(BadObj, FaceWithFewerThanThreeVertices) {
  expect_obj_error(triangle_obj("f 1 2\n"), {"bad.obj:5:", "a face needs at least 3 vertices, got 2"});
  expect_obj_error(triangle_obj("f\n"), {"bad.obj:5:", "got 0"});
}

TEST(BadObj, FaceWithTooManyVertices) {
  std::string obj;
  for (int i = 0; i < 1100; ++i)
    obj += "v " + std::to_string(std::cos(i * 0.0057)) + " " + std::to_string(std::sin(i * 0.0057)) + " 0\n";
  obj += "f";
  for (int i = 1; i <= 1100; ++i) (obj += ' ') += std::to_string(i);  // not " " + ...: a false -Wrestrict in g++ 12
  expect_obj_error(obj + "\n", {"bad.obj:1101:", "a face of 1100 vertices, at most 1024"});
}

TEST(BadObj, EmptyFile) { expect_obj_error("", {"bad.obj: empty file, expected OBJ text"}); }

TEST(BadObj, OnlyComments) { expect_obj_error("# nothing here\n\n", {"bad.obj: no vertices and no faces"}); }

TEST(BadObj, VerticesButNoFaces) {
  expect_obj_error("v 0 0 0\nv 1 0 0\n", {"bad.obj: no faces, expected at least one 'f' line"});
}

TEST(BadObj, EveryFaceDegenerate) {
  expect_obj_error("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", {"bad.obj: every face has zero area"});
}

TEST(BadObj, Utf16WithByteOrderMark) {
  std::string utf16 = "\xFF\xFE";
  for (char c : triangle_obj()) utf16 += std::string{c, '\0'};
  expect_obj_error(utf16, {"bad.obj: UTF-16 text", "save it as UTF-8"});
}

TEST(BadObj, Utf16WithoutByteOrderMark) {
  std::string utf16;
  for (char c : triangle_obj()) utf16 += std::string{c, '\0'};
  expect_obj_error(utf16, {"bad.obj: UTF-16 text"});
}

TEST(BadObj, BinaryContent) {
  std::string binary;
  for (int i = 0; i < 512; ++i) binary += char((i * 37 + 11) % 256);
  expect_obj_error(binary, {"bad.obj:1:", "is not text", "binary"});
}

TEST(BadObj, NulByteInsideText) {
  expect_obj_error("v 0 0 0\nv 1 0 0\nv 0 1\0 0\nf 1 2 3\n"s, {"bad.obj:3:", "byte 0x00 is not text"});
}

TEST(BadObj, MissingFile) {
  auto dir = temp_dir();
  CommandResult r = render_keeping_previous(dir / "nowhere.obj", dir);
  expect_bad_input(r, {"nowhere.obj: no such file"});
}

TEST(BadObj, AFolderNamedLikeAMesh) {
  auto dir = temp_dir();
  std::filesystem::create_directory(dir / "folder.obj");
  expect_bad_input(render_keeping_previous(dir / "folder.obj", dir), {"folder.obj: is a folder, expected an OBJ mesh"});
}

TEST(BadObj, AFifoIsRefusedWithoutWaiting) {
  auto dir = temp_dir();
  ASSERT_EQ(::mkfifo((dir / "pipe.obj").c_str(), 0644), 0);
  expect_bad_input(render_keeping_previous(dir / "pipe.obj", dir), {"pipe.obj: is a FIFO, expected an OBJ mesh"});
}

// What is accepted: the lenient parts of the format still load, with one warning where something is ignored.
TEST(ObjAccepted, CommentsContinuationsCrlfAndRelativeIndices) {
  auto dir = temp_dir();
  write_bytes(dir / "ok.obj",
              "# a quad\r\nv 0 0 0 # trailing comment\r\nv 1 0 0\r\nv 1 1 0\r\nv 0 1 \\\r\n 0\r\nf -4 -3 -2 -1\r\n");
  CommandResult r = render_keeping_previous(dir / "ok.obj", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

// OBJ lets positive indices point to vertices defined further down. tinyobjloader triangulates a group
// when it ends and silently dropped such a quad; the checked text it parses now has all vertices first.
TEST(ObjAccepted, FacesMayUseVerticesDefinedFurtherDown) {
  auto dir = temp_dir();
  write_bytes(dir / "forward.obj", "g a\nf 1 2 3 4\ng b\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\n");
  Scene scene = load_scene(dir / "forward.obj");
  EXPECT_EQ(scene.triangles.size(), 3u);  // the quad's two and the triangle
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(ObjAccepted, UnknownStatementsAreOneWarning) {
  auto dir = temp_dir();
  write_bytes(dir / "odd.obj", triangle_obj("frobnicate 1 2\nwibble\nl 1 2\n"));
  CommandResult r = render_keeping_previous(dir / "odd.obj", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("odd.obj:5: 2 unknown statement(s) ignored (first: \"frobnicate\")"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("odd.obj:7: 1 statement(s) rastray does not draw were ignored (first: 'l')"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace rastray::test
