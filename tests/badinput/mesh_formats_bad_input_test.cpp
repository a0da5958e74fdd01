// Bad PLY, STL, OFF and glTF files (read through Assimp): each gives exit status 2 and one line naming the file
// and what is wrong, never a crash; truncated and corrupted copies of Debian's test models are generated here.
#include <gtest/gtest.h>

#include <random>

#include "badinput/bad_input_support.h"
#include "common/scene/load/scene_loader.h"
#include "common/util/errors.h"

namespace rastray::test {
namespace {

const std::filesystem::path kModels = "/usr/share/assimp/models";

#define SKIP_WITHOUT_MODELS() \
  if (!std::filesystem::exists(kModels)) GTEST_SKIP() << kModels << " missing: apt-get install assimp-testmodels"

// Writes `bytes` as `name` in a fresh folder, renders it, and checks the one-line error names the file.
void expect_mesh_error(const std::string& name, const std::string& bytes,
                       std::initializer_list<std::string> fragments) {
  auto dir = temp_dir();
  write_bytes(dir / name, bytes);
  CommandResult r = render_keeping_previous(dir / name, dir);
  expect_bad_input(r, fragments);
  EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
}

// A Debian model rendered as it is: exit 2, one line with the fragments.
void expect_model_error(const std::string& model, std::initializer_list<std::string> fragments) {
  auto dir = temp_dir();
  CommandResult r = render_keeping_previous(kModels / model, dir);
  expect_bad_input(r, fragments);
  EXPECT_NE(r.err.find(model), std::string::npos) << r.err;
}

std::string ascii_ply(const std::string& vertices, int vertex_count, const std::string& faces, int face_count) {
  return "ply\nformat ascii 1.0\nelement vertex " + std::to_string(vertex_count) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(face_count) +
         "\nproperty list uchar int vertex_indices\nend_header\n" + vertices + faces;
}

// A glTF with one triangle in a data: buffer and the given nodes (the scene shows node 0).
std::string gltf_with_nodes(const std::string& nodes) {
  // Three float positions (0,0,0), (1,0,0), (0,1,0): 36 bytes, base64.
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":)" + nodes +
         R"(,"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","max":[1,1,0],"min":[0,0,0]}],)"
         R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
         R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";
}

TEST(BadMeshFormats, ATriangleGltfLoads) {  // the fixture the node tests below break
  auto dir = temp_dir();
  write_bytes(dir / "ok.gltf", gltf_with_nodes(R"([{"mesh":0}])"));
  CommandResult r = render_keeping_previous(dir / "ok.gltf", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(BadMeshFormats, TruncatedBinaryStlNamesItsDeclaredCount) {
  SKIP_WITHOUT_MODELS();
  std::string stl = read_bytes(kModels / "STL/Wuson.stl");
  expect_mesh_error("cut.stl", stl.substr(0, stl.size() - 7),
                    {"a binary STL whose header declares 3732 triangles (186684 bytes)", "186677 bytes"});
  expect_mesh_error("short.stl", stl.substr(0, 40), {"40 bytes, shorter than a binary STL's 84-byte header"});
}

TEST(BadMeshFormats, HugeCountsAreRefusedBeforeAssimpAllocates) {
  SKIP_WITHOUT_MODELS();
  expect_model_error("invalid/OutOfMemory.off", {"the OFF header declares 353535235358 vertices and 6 faces"});
  expect_mesh_error("huge.ply", ascii_ply("0 0 0\n1 0 0\n0 1 0\n", 3, "3 0 1 2\n", 2000000000),
                    {"the PLY header declares 2000000000 face elements", "bytes follow the header"});
  expect_mesh_error("digits.ply", ascii_ply("", 3, "", 1).replace(36, 1, "9999999999999999999999"),
                    {"PLY header line 3", "a whole count of at most 18 digits"});
  // Debian's pond.0.ply really is 69 bytes short of its 70 051 binary vertices.
  expect_model_error("PLY/pond.0.ply", {"the PLY data ends inside vertex 70048 of the 70051 its header declares"});
}

// Assimp 5.2 read the first one forever and crashed on the third (found by the truncation sweep below).
TEST(BadMeshFormats, APlyHeaderCutShortIsRefusedNotReadForever) {
  expect_mesh_error("cut.ply", "ply\nformat binary_little", {"the PLY header has no end_header line"});
  expect_mesh_error("cut2.ply", "ply\nformat ascii 1.0\nelement vertex 3\n", {"no end_header"});
  SKIP_WITHOUT_MODELS();
  std::string cube = read_bytes(kModels / "PLY/cube_binary.ply");
  size_t end = cube.find("\nend_header");
  ASSERT_NE(end, std::string::npos);
  cube[end] = '+';  // "vertex_indices+end_header": no end_header line
  expect_mesh_error("joined.ply", cube, {"the PLY header has no end_header line"});
}

TEST(BadMeshFormats, PlyDataIsWalkedBeforeAssimpReadsIt) {
  SKIP_WITHOUT_MODELS();
  std::string cube = read_bytes(kModels / "PLY/cube_binary.ply");
  expect_mesh_error("short.ply", cube.substr(0, cube.size() - 3), {"the PLY data ends inside face 11 of the 12"});
  expect_mesh_error("index.ply", ascii_ply("0 0 0\n1 0 0\n0 1 0\n", 3, "3 0 1 3\n", 1),
                    {"PLY face 0: vertex 3 does not exist, the file has 3"});
  // Assimp's triangulation aborted on this one (an assertion; found by fuzz_mesh_formats).
  expect_mesh_error("empty_face.ply", ascii_ply("0 0 0\n1 0 0\n0 1 0\n", 3, "3 0 1 2\n0\n", 2),
                    {"PLY face 1: a face needs at least 3 vertices, got 0"});
  expect_mesh_error("line.ply", ascii_ply("0 0 0\n1 0 0\n0 1 0\n", 3, "2 0 1\n", 1),
                    {"PLY face 0: a face needs at least 3 vertices, got 2"});
  expect_mesh_error("count.ply", ascii_ply("0 0 0\n1 0 0\n0 1 0\n", 3, "3.5 0 1 2\n", 1),
                    {"\"3.5\" is not a whole number where the header declares an integer"});
  expect_mesh_error("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float3 x\nend_header\n0\n",
                    {"PLY header line 4", "property TYPE NAME, with a PLY type"});
}

TEST(BadMeshFormats, TruncatedGlbNamesItsDeclaredLength) {
  SKIP_WITHOUT_MODELS();
  std::string glb = read_bytes(kModels / "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb");
  expect_mesh_error("cut.glb", glb.substr(0, 1000), {"the .glb header declares 4696 bytes, but the file has 1000"});
  expect_mesh_error("notglb.glb", "{\"asset\":{}}", {"not a binary glTF"});
}

TEST(BadMeshFormats, AssimpsErrorsBecomeOneLine) {
  SKIP_WITHOUT_MODELS();
  expect_model_error("invalid/empty.ply", {"could not be read as PLY", "is empty"});
  expect_model_error("invalid/empty.off", {"could not be read as OFF", "File is empty"});
  expect_model_error("glTF2/MissingBin/BoxTextured.gltf", {"could not be read as glTF 2.0", "BoxTextured0.bin"});
  expect_model_error("glTF2/SchemaFailures/sceneWrongType.gltf", {"Member \"scene\" was not of type \"uint\""});
  expect_model_error("glTF2/RecursiveNodes/RecursiveNodes.gltf", {"recursive reference"});
  expect_model_error("glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf", {"has no faces"});
  expect_model_error("PLY/points.ply", {"contains no faces"});
  expect_model_error("STL/triangle_with_empty_solid.stl", {"contains no vertices"});
  expect_mesh_error("text.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nendloop\nendfacet\nendsolid\n",
                    {"text.stl: "});
}

// Assimp's glTF importer read through a null pointer on a mimeType without '/' (found by fuzz_mesh_formats in
// BoxTextured.glb with the mimeType's bytes changed, as below).
TEST(BadMeshFormats, GltfImageTypesAreCheckedBeforeAssimp) {
  SKIP_WITHOUT_MODELS();
  std::string glb = read_bytes(kModels / "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb");
  size_t at = glb.find("image/png");
  ASSERT_NE(at, std::string::npos);
  std::string no_slash = glb, not_utf8 = glb;
  no_slash.replace(at, 9, "imagexpng");  // the same length: the .glb's lengths still hold
  not_utf8.replace(at, 9, "image\xd6\x8f\x91\x98");
  expect_mesh_error("mime.glb", no_slash,
                    {"images[0].mimeType: expected \"image/png\" or \"image/jpeg\", got \"imagexpng\""});
  expect_mesh_error("utf8.glb", not_utf8, {"the glTF JSON is not valid", "ill-formed UTF-8"});
  expect_mesh_error("text.gltf", "{\"asset\": ", {"the glTF JSON is not valid"});
}

// Assimp read through a null pointer on a line loop with out-of-range indices (found by fuzz_mesh_formats in
// BoxBadNormals.glb with mode 2 and its index bytes changed); line loops are refused before Assimp reads them.
TEST(BadMeshFormats, GltfLineLoopsAreRefused) {
  SKIP_WITHOUT_MODELS();
  std::string glb = read_bytes(kModels / "glTF2/BoxBadNormals-glTF-Binary/BoxBadNormals.glb");
  size_t at = glb.find("\"mode\":4");
  ASSERT_NE(at, std::string::npos);
  glb[at + 7] = '2';
  size_t json = 20 + (uint8_t(glb[12]) | uint8_t(glb[13]) << 8);  // the BIN chunk's data follows the JSON chunk
  for (size_t i = json + 8 + 576; i < json + 8 + 720; ++i) glb[i] = char(0x7f);  // every index far out of range
  expect_mesh_error("loop.glb", glb, {"meshes[0].primitives[0].mode: 2 (a line loop) is not read"});
}

// Assimp read one byte past the buffer for an accessor whose byteOffset pushed it out of its view (found by
// fuzz_mesh_formats in BoxWithInfinites.glb with an accessor's byteOffset 0 made 1); the same for a view.
TEST(BadMeshFormats, GltfAccessorsStayWithinTheirBuffers) {
  SKIP_WITHOUT_MODELS();
  std::string glb = read_bytes(kModels / "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb");
  size_t at = glb.find("\"bufferView\":2,\"byteOffset\":0");
  ASSERT_NE(at, std::string::npos);
  std::string accessor = glb, view = glb;
  accessor[at + 28] = '1';
  expect_mesh_error("accessor.glb", accessor, {"accessors[2] needs 289 bytes of bufferViews[2], which has 288"});
  size_t length = view.find("\"byteLength\":288", view.find("\"byteOffset\":432"));
  ASSERT_NE(length, std::string::npos);
  view[length + 13] = '9';  // 988 bytes from byte 432 of a 720-byte buffer
  expect_mesh_error("view.glb", view, {"bufferViews[2] ends at byte 1420, past the 720 bytes of buffers[0]"});
}

TEST(BadMeshFormats, NonFiniteNumbersAreRefusedAsInObj) {
  SKIP_WITHOUT_MODELS();
  expect_model_error("glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
                     {"vertex 0: its position is not finite"});
  expect_mesh_error("far.ply", ascii_ply("0 0 0\n1e19 0 0\n0 1 0\n", 3, "3 0 1 2\n", 1),
                    {"a vertex lands too far out", "within +-1e18"});
  // 1e30 squared passes float: the node's matrix, kept by Assimp in float, is infinite.
  expect_mesh_error("scale.gltf", gltf_with_nodes(R"([{"mesh":0,"matrix":[1e30,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1e39]}])"),
                    {"its transform is not finite"});
}

// Before the JSON was checked, Assimp overflowed its stack on a chain of 100 000 nodes and went past 10 GB
// copying 2^22 paths through nodes shared by two parents; both are refused before Assimp reads the file.
TEST(BadMeshFormats, DeepNodeTreesAreRefused) {
  auto chain = [](int n) {
    std::string nodes = "[";
    for (int i = 0; i < n; ++i) nodes += R"({"children":[)" + std::to_string(i + 1) + "]},";
    return nodes + R"({"mesh":0}])";
  };
  expect_mesh_error("deep.gltf", gltf_with_nodes(chain(300)), {"the node tree is deeper than 256 levels"});
  expect_mesh_error("chain.gltf", gltf_with_nodes(chain(100000)), {"the node tree is deeper than 256 levels"});
  std::string shared = "[";
  for (int i = 0; i < 22; ++i)
    shared += R"({"children":[)" + std::to_string(i + 1) + "," + std::to_string(i + 1) + "]},";
  expect_mesh_error("shared.gltf", gltf_with_nodes(shared + R"({"mesh":0}])"),
                    {"its scenes place more than 1048576 nodes", "once per path"});
}

TEST(BadMeshFormats, PointsAndLinesAreSkippedWithACount) {
  auto dir = temp_dir();
  std::string gltf = gltf_with_nodes(R"([{"mesh":0}])");
  std::string triangle = R"({"attributes":{"POSITION":0}})";
  // The triangle again as points (mode 0: 3) and as lines (mode 1: the first two corners, 1 line).
  gltf.replace(gltf.find(triangle), triangle.size(),
               triangle + R"(,{"attributes":{"POSITION":0},"mode":0},{"attributes":{"POSITION":0},"mode":1})");
  write_bytes(dir / "lines.gltf", gltf);
  expect_one_warning(render_keeping_previous(dir / "lines.gltf", dir), {"lines.gltf: 4 points and lines skipped"});
}

// Debian's IncorrectVertexArrays is what its name says: a view past its buffer's end, where Assimp read on.
TEST(BadMeshFormats, IncorrectVertexArraysIsRefused) {
  SKIP_WITHOUT_MODELS();
  expect_model_error("glTF2/IncorrectVertexArrays/Cube.gltf", {"bufferViews[2] ends at byte 936, past the 514 bytes"});
}

TEST(BadMeshFormats, AMissingGltfTextureIsAWarning) {
  SKIP_WITHOUT_MODELS();
  auto dir = temp_dir();
  std::filesystem::copy(kModels / "glTF2/BoxTextured-glTF/BoxTextured.gltf", dir / "box.gltf");
  std::filesystem::copy(kModels / "glTF2/BoxTextured-glTF/BoxTextured0.bin", dir / "BoxTextured0.bin");
  expect_one_warning(render_keeping_previous(dir / "box.gltf", dir),
                     {"box.gltf: texture", "CesiumLogoFlat.png: no such file", "uses its diffuse colour"});
}

// A glTF's buffers and images are inputs: no output may overwrite them (a buffer named like a PNG here).
TEST(BadMeshFormats, AGltfBufferIsAnInputNoOutputOverwrites) {
  SKIP_WITHOUT_MODELS();
  auto dir = temp_dir();
  std::string gltf = read_bytes(kModels / "glTF2/BoxTextured-glTF/BoxTextured.gltf");
  gltf.replace(gltf.find("BoxTextured0.bin"), 16, "buffer.png");
  write_bytes(dir / "box.gltf", gltf);
  std::filesystem::copy(kModels / "glTF2/BoxTextured-glTF/BoxTextured0.bin", dir / "buffer.png");
  std::filesystem::copy(kModels / "glTF2/BoxTextured-glTF/CesiumLogoFlat.png", dir / "CesiumLogoFlat.png");
  CommandResult r = run_cli("render " + quote(dir / "box.gltf") + " --size 8x6 --out " + quote(dir / "buffer.png"));
  expect_bad_input(r, {"buffer.png", "it would be overwritten"});
  EXPECT_EQ(read_bytes(dir / "buffer.png"), read_bytes(kModels / "glTF2/BoxTextured-glTF/BoxTextured0.bin"));
}

TEST(BadMeshFormats, SceneJsonMeshKey) {
  SKIP_WITHOUT_MODELS();
  auto dir = temp_dir();
  std::string stl = (kModels / "STL/Spider_binary.stl").string();
  write_bytes(dir / "ok.json", R"({"meshes":[{"mesh":")" + stl + R"("}]})");
  EXPECT_EQ(render_keeping_previous(dir / "ok.json", dir).exit_code, 0);
  write_bytes(dir / "both.json", R"({"meshes":[{"mesh":")" + stl + R"(","obj":")" + stl + R"("}]})");
  expect_bad_input(render_keeping_previous(dir / "both.json", dir), {"both.json: meshes[0].obj", "not both"});
  write_bytes(dir / "model.fbx", "x");
  write_bytes(dir / "fbx.json", R"({"meshes":[{"mesh":"model.fbx"}]})");
  expect_bad_input(render_keeping_previous(dir / "fbx.json", dir),
                   {"fbx.json: meshes[0].mesh", "an .obj, .ply, .stl, .off, .gltf or .glb mesh"});
}

// Every truncation and many corruptions of small models of each format load or fail with one InputError line.
TEST(BadMeshFormats, TruncatedAndCorruptedModelsNeverCrash) {
  SKIP_WITHOUT_MODELS();
  auto dir = temp_dir();
  std::mt19937 random(20);
  size_t loaded = 0, refused = 0;
  for (const char* model :
       {"STL/Spider_binary.stl", "STL/triangle.stl", "PLY/cube_binary.ply", "PLY/cube_uv.ply", "OFF/Cube.off",
        "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb", "glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf"}) {
    std::string bytes = read_bytes(kModels / model);
    std::filesystem::path path = dir / ("m" + std::filesystem::path(model).extension().string());
    std::vector<std::string> variants;
    for (size_t cut = 0; cut < bytes.size(); cut += 1 + bytes.size() / 40) variants.push_back(bytes.substr(0, cut));
    for (int k = 0; k < 40; ++k) {
      std::string bad = bytes;
      for (int flips = 0; flips < 4; ++flips) bad[random() % bad.size()] = char(random());
      variants.push_back(bad);
    }
    for (const std::string& v : variants) {
      write_bytes(path, v);
      try {
        Scene scene = load_scene(path);
        ++loaded;
        for (const Triangle& t : scene.triangles)
          for (uint32_t i : t.v) ASSERT_LT(i, scene.positions.size()) << model;
      } catch (const InputError& e) {
        ++refused;
        std::string what = e.what();
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        EXPECT_EQ(what.rfind(path.string(), 0), 0u) << what;
      }
    }
  }
  std::printf("truncated and corrupted models: %zu loaded, %zu refused with one line\n", loaded, refused);
  EXPECT_GT(refused, 200u);
}

}  // namespace
}  // namespace rastray::test
