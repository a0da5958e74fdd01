// Issue 29's classes of mesh files that crashed, aborted or hung rastray behind the checks in front of Assimp:
// each now exits 2 with one line naming the file. Some are refused by a check that now reads the file as
// Assimp does (line ends, case, glTF 1.0, data: URIs, JSON depth, strips and fans, OFF comments, FIFOs);
// whatever gets past the checks runs in rastray-import, and a child that dies is one line too (tested with
// stand-in importers, $RASTRAY_IMPORT).
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include "badinput/bad_input_support.h"
#include "common/util/sandboxed_child.h"  // RASTRAY_ASAN

namespace rastray::test {
namespace {

const std::filesystem::path kModels = "/usr/share/assimp/models";

#define SKIP_WITHOUT_MODELS() \
  if (!std::filesystem::exists(kModels)) GTEST_SKIP() << kModels << " missing: apt-get install assimp-testmodels"

// The CLI with an environment variable set first ("" for none).
CommandResult run_cli_with(const std::string& env, const std::string& args) {
  if (env.empty()) return run_cli(args);
  auto dir = std::filesystem::path(RASTRAY_BINARY_DIR) / "test_output" / "env_capture" / std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::string cmd = env + " \"" + std::string(RASTRAY_CLI) + "\" " + args + " >" + quote(dir / "out") + " 2>" +
                    quote(dir / "err") + " </dev/null";
  int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_bytes(dir / "out");
  r.err = read_bytes(dir / "err");
  return r;
}

// `rastray check` on `bytes` written as `name`: exit 2, one line naming the file, with every fragment.
void expect_refused(const std::string& name, const std::string& bytes, std::initializer_list<std::string> fragments,
                    const std::string& env = "") {
  auto dir = temp_dir();
  write_bytes(dir / name, bytes);
  CommandResult r = run_cli_with(env, "check " + quote(dir / name));
  expect_bad_input(r, fragments);
  EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
}

std::string ply_with_faces(const std::string& faces, int face_count) {
  return "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face " +
         std::to_string(face_count) +
         "\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 0\n1 0 0\n0 1 0\n" +
         faces;
}

// One triangle in a data: buffer; `primitive` and `extra` are spliced in.
std::string triangle_gltf(const std::string& primitive = "", const std::string& extra = "",
                          const std::string& uri =
                              "data:application/octet-stream;base64,"
                              "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA") {
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0})" +
         primitive +
         R"(}]}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","max":[1,1,0],"min":[0,0,0]},)"
         R"({"bufferView":0,"componentType":5125,"count":2,"type":"SCALAR"}],)"
         R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
         R"("buffers":[{"byteLength":36,"uri":")" +
         uri + R"("}])" + extra + "}";
}

// Assimp reads a text PLY one element a line: "3 0 1 2 3\n0 1 2\n" is two faces of 3 by tokens, but to Assimp
// a face of 3 (the last "3" ignored) and a face of none, on which its triangulation aborted (exit 134).
TEST(ImporterSandbox, PlyFacesAreReadALineEach) {
  expect_refused("lf.ply", ply_with_faces("3 0 1 2 3\n0 1 2\n", 2),
                 {"PLY face 1: a face needs at least 3 vertices, got 0"});
  // A lone CR ends a line for Assimp: "3 0 1\r2" is a face whose line holds two of its three indices.
  expect_refused("cr.ply", ply_with_faces("3 0 1\r2\n3 0 1 2\n", 2), {"the line ends before the values"});
  // The same file with CRLF or CR line ends throughout loads.
  auto dir = temp_dir();
  std::string crlf = ply_with_faces("3 0 1 2\n", 1), cr = crlf;
  for (size_t at = crlf.find('\n'); at != std::string::npos; at = crlf.find('\n', at + 2)) crlf.insert(at, "\r");
  for (char& c : cr)
    if (c == '\n') c = '\r';
  cr += "\n";  // Assimp does not read a last line without its line end
  write_bytes(dir / "crlf.ply", crlf);
  write_bytes(dir / "cr.ply", cr);
  EXPECT_EQ(run_cli("check " + quote(dir / "crlf.ply")).exit_code, 0);
  EXPECT_EQ(run_cli("check " + quote(dir / "cr.ply")).exit_code, 0);
}

// Assimp takes "PLY" too; the check ran only for "ply", and this 38-byte file kept Assimp reading past its
// end for ever.
TEST(ImporterSandbox, AnUpperCasePlyIsCheckedToo) {
  expect_refused("upper.ply", "PLY\nformat ascii 1.0\nelement vertex 3\r", {"the PLY header has no end_header line"});
  std::string ok = ply_with_faces("3 0 1 2\n", 1);
  ok.replace(0, 3, "PLY");
  auto dir = temp_dir();
  write_bytes(dir / "ok.ply", ok);
  EXPECT_EQ(run_cli("check " + quote(dir / "ok.ply")).exit_code, 0);
}

// glTF 1.0 went to Assimp's older importer, which no check covered: one-field edits of TwoBoxes.gltf crashed it.
TEST(ImporterSandbox, Gltf1IsRefused) {
  SKIP_WITHOUT_MODELS();
  std::string two_boxes = read_bytes(kModels / "glTF/TwoBoxes/TwoBoxes.gltf");
  expect_refused("two.gltf", two_boxes, {"asset.version \"1.0\": glTF 1.0 is not read, expected \"2.0\""});
  size_t at = two_boxes.find("\"children\": []");  // BottomBox's: made its own child, which crashed Assimp
  ASSERT_NE(at, std::string::npos);
  expect_refused("own_child.gltf", two_boxes.insert(at + 13, "\"BottomBox\""), {"glTF 1.0 is not read"});
  expect_refused("v1.glb", read_bytes(kModels / "glTF/BoxTextured-glTF-Binary/BoxTextured.glb"),
                 {"a binary glTF of version 1 (glTF 1.0 is not read)"});
}

// Assimp took the part after the '/' of a data: URI's media type as the image format, and read through address
// 0x1 when there was no '/'.
TEST(ImporterSandbox, DataUrisNeedATypeAndASubtype) {
  SKIP_WITHOUT_MODELS();
  std::string gltf = read_bytes(kModels / "glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf");
  size_t at = gltf.find("data:image/png");
  ASSERT_NE(at, std::string::npos);
  expect_refused("mime.gltf", gltf.replace(at, 14, "data:imagepng"),
                 {"images[0].uri: a data: URI of media type \"imagepng\", expected TYPE/SUBTYPE"});
  expect_refused("passwd.gltf", triangle_gltf("", "", "/etc/passwd"), {"buffers[0].uri", "is an absolute path"});
}

// 200 000 nested arrays overflowed the stack of Assimp's JSON parser.
TEST(ImporterSandbox, DeeplyNestedJsonIsRefused) {
  std::string deep = std::string(200000, '[') + std::string(200000, ']');
  expect_refused("deep.gltf", triangle_gltf("", ",\"extras\":" + deep),
                 {"the glTF JSON nests arrays and objects deeper than 256 levels"});
}

// A buffer naming a FIFO hung Assimp in DefaultIOSystem::Exists, which opened it; rastray-import's file system
// only stats it.
TEST(ImporterSandbox, AFifoBufferIsNeverOpened) {
  auto dir = temp_dir();
  ASSERT_EQ(::mkfifo((dir / "pipe.bin").c_str(), 0600), 0);
  write_bytes(dir / "fifo.gltf", triangle_gltf("", "", "pipe.bin"));
  CommandResult r = run_cli("check " + quote(dir / "fifo.gltf"));
  expect_bad_input(r, {"fifo.gltf", "pipe.bin: is a FIFO"});
}

// A fan whose index accessor has 2 indices made Assimp write its first face into an array of none (valgrind:
// a write past a heap block; exit 0).
TEST(ImporterSandbox, StripsAndFansTooShortForOneFaceAreRefused) {
  expect_refused("fan.gltf", triangle_gltf(R"(,"indices":1,"mode":6)"),
                 {"meshes[0].primitives[0]: a triangle fan (mode 6) of 2 vertices, expected at least 3"});
  expect_refused("strip.gltf", triangle_gltf(R"(,"indices":1,"mode":5)"), {"a triangle strip (mode 5) of 2"});
}

// An accessor "type" that is not a string made the glTF check itself throw nlohmann's type error (exit 1, found
// by the mutation run); it is Assimp's to refuse, in one line.
TEST(ImporterSandbox, AnAccessorTypeOfTheWrongKindIsOneLine) {
  std::string gltf = triangle_gltf();
  gltf.replace(gltf.find(R"("type":"VEC3")"), 13, R"("type":5)");
  expect_refused("type.gltf", gltf, {"type.gltf: "});
}

// The OFF check skipped a comment up to LF where Assimp stops at CR too, and took the counts after it from the
// wrong place: 2e8 faces took Assimp to 3 GB.
TEST(ImporterSandbox, OffCountsAreFoundWhereAssimpFindsThem) {
  expect_refused("cr.off", "OFF\n# made by hand\r3 200000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                 {"the OFF header declares 3 vertices and 200000000 faces"});
  expect_refused("bare.off", "3 200000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", {"200000000 faces"});
}

// A 600-byte glTF whose sparse accessor declares 2e8 positions (2.4 GB of zeros before its one value): Assimp
// allocated them; the child now stops at its memory limit. (Under AddressSanitizer the child has no
// address-space limit: the sanitizer needs terabytes of it; ASan's resident-memory cap stops it instead.)
TEST(ImporterSandbox, AGltfThatWouldTakeGigabytesEndsAtTheChildsMemoryLimit) {
#if defined(RASTRAY_ASAN)
  GTEST_SKIP() << "no RLIMIT_AS under AddressSanitizer";
#endif
  std::string gltf = triangle_gltf();
  const std::string accessor = R"({"bufferView":0,"componentType":5126,"count":3,)";
  gltf.replace(gltf.find(accessor), accessor.size(),
               R"({"componentType":5126,"count":200000000,"sparse":{"count":1,"indices":{"bufferView":0,)"
               R"("componentType":5125},"values":{"bufferView":0}},)");
  expect_refused("sparse.gltf", gltf,
                 {"the glTF 2.0 importer (Assimp) failed on it: ran out of its 2.0 GiB memory limit"});
}

// Stand-ins for rastray-import: a child that crashes, aborts, exits without a reply or replies garbage.
TEST(ImporterSandbox, AChildThatDiesIsOneLine) {
  // Not the test's temp_dir(): expect_refused empties that for each file.
  auto dir = std::filesystem::path(RASTRAY_BINARY_DIR) / "test_output" / "stand_ins" / std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  auto stand_in = [&](const std::string& name, const std::string& body) {
    write_bytes(dir / name, "#!/bin/sh\n" + body + "\n");
    std::filesystem::permissions(dir / name, std::filesystem::perms::owner_all);
    return "RASTRAY_IMPORT=" + quote(dir / name);
  };
  std::string ply = ply_with_faces("3 0 1 2\n", 1);
  expect_refused("segv.ply", ply, {"the PLY importer (Assimp) failed on it: killed by signal 11 (SIGSEGV)"},
                 stand_in("segv", "kill -SEGV $$"));
  expect_refused("abort.ply", ply, {"failed on it: killed by signal 6 (SIGABRT)"}, stand_in("abrt", "kill -ABRT $$"));
  expect_refused("cpu.ply", ply, {"failed on it: took more than 60 s of CPU time"}, stand_in("xcpu", "kill -XCPU $$"));
  expect_refused("oom.ply", ply, {"failed on it: ran out of its 2.0 GiB memory limit"}, stand_in("oom", "exit 86"));
  expect_refused("junk.ply", ply, {"failed on it: a malformed reply"}, stand_in("junk", "echo junk"));
  // rastray diff's PNG inputs are decoded in the child too.
  std::filesystem::copy(asset("textures/crate.png"), dir / "a.png");
  CommandResult r =
      run_cli_with(stand_in("segv2", "kill -SEGV $$"), "diff " + quote(dir / "a.png") + " " + quote(dir / "a.png"));
  expect_bad_input(r, {"a.png: the image decoder (stb_image) failed on it: killed by signal 11 (SIGSEGV)"});
}

}  // namespace
}  // namespace rastray::test
