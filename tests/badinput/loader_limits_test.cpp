// The loaders at their limits (issue 14): sizes that would wrap, lists that grow with the input
// (warnings, self-intersecting pairs), names megabytes long, texture memory, numbers rastray ignores.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "badinput/bad_input_support.h"
#include "common/image/image_io.h"

using namespace std::string_literals;

namespace rastray::test {
namespace {

size_t lines_in(const std::string& text) { return size_t(std::count(text.begin(), text.end(), '\n')); }

// `rastray diff` of two PNGs with b.pfm as the second depth: the depth under test.
CommandResult diff_with_depth(const std::filesystem::path& dir, const std::string& pfm_bytes) {
  write_png(dir / "a.png", Image8(4, 4, glm::u8vec3(10, 20, 30)));
  write_png(dir / "b.png", Image8(4, 4, glm::u8vec3(10, 20, 30)));
  write_pfm(dir / "a.pfm", DepthImage{4, 4, std::vector<float>(16, 1.0f)});
  write_bytes(dir / "b.pfm", pfm_bytes);
  return run_cli("diff " + quote(dir / "a.png") + " " + quote(dir / "b.png") + " --depth-a " + quote(dir / "a.pfm") +
                 " --depth-b " + quote(dir / "b.pfm") + " --out " + quote(dir / "diff.png"));
}

TEST(LoaderLimits, PfmSidesWhoseProductWrapsAreRefused) {
  // 2^32 x 2^32 = 2^64 wraps to 0 in 64 bits: it passed the 2^28-pixel check and diff segfaulted.
  auto dir = temp_dir();
  std::string header = "Pf\n4294967296 4294967296\n-1\n";
  CommandResult r = diff_with_depth(dir, header + std::string(30 - header.size(), '\0'));
  expect_bad_input(r, {"b.pfm", "absurd image size 4294967296x4294967296"});
  // One side alone past 2^28, the other 1: refused by the side, not by the product.
  expect_bad_input(diff_with_depth(dir, "Pf\n268435457 1\n-1\n" + std::string(8, '\0')),
                   {"b.pfm", "absurd image size"});
}

TEST(LoaderLimits, PfmHeaderControlBytesAreEscaped) {
  auto dir = temp_dir();
  CommandResult r = diff_with_depth(dir, "Pf\n\x0e\x1b 4\n-1\n" + std::string(64, '\0'));
  expect_bad_input(r, {"b.pfm", "width \"\\x0E\\x1B\" is not a positive integer"});
  EXPECT_EQ(r.err.find('\x0e'), std::string::npos) << "a raw control byte in the message";
  r = diff_with_depth(dir, "Pf\n4 4\n\x07\n" + std::string(64, '\0'));
  expect_bad_input(r, {"b.pfm", "scale \"\\x07\""});
}

// A textured quad: mesh.obj uses material "wood" from mesh.mtl, which has `mtl_extra` after its Kd.
void write_quad(const std::filesystem::path& dir, const std::string& mtl_extra, const std::string& obj_extra = "") {
  write_bytes(dir / "mesh.obj",
              obj_extra +
                  "mtllib mesh.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                  "usemtl wood\nf 1/1 2/2 3/3 4/4\n");
  write_bytes(dir / "mesh.mtl", "newmtl wood\nKd 0.8 0.6 0.4\n" + mtl_extra);
}

CommandResult render(const std::filesystem::path& scene, const std::filesystem::path& dir) {
  return run_cli("render " + quote(scene) + " --renderer raytrace --size 16x12 --out " + quote(dir / "out.png"));
}

TEST(LoaderLimits, NonFiniteNumbersInMtlStatementsRastrayIgnoresAreRefused) {
  // Line 3 of mesh.mtl each time; rastray does not use these values, but refuses NaN everywhere else.
  for (const std::string& line : {"Ka nan 0 0"s, "Ka 0 0 inf"s, "d NaN"s, "Ni -inf"s, "Tf 1 1 1e999"s, "illum inf"s,
                                  "map_Kd -s 1 nan 1 wood.png"s, "bump -bm inf bump.png"s}) {
    auto dir = temp_dir();
    write_quad(dir, line + "\n");
    std::string keyword = line.substr(0, line.find(' '));
    expect_bad_input(render(dir / "mesh.obj", dir), {"mesh.mtl:3: " + keyword + ": ", "expected a finite number"});
  }
  // Finite values, names and option flags stay accepted.
  auto dir = temp_dir();
  write_quad(dir, "Ka 0.1 0.1 0.1\nd 0.5\nNi 1.45\nillum 2\nmap_Ka -s 1 1 1 -o 0 0 0 ka.png\nKa spectral nan.rfl 1\n");
  EXPECT_EQ(render(dir / "mesh.obj", dir).exit_code, 0);
}

TEST(LoaderLimits, TenThousandMissingMaterialLibrariesAreFourWarningLines) {
  auto dir = temp_dir();
  std::string libraries;
  for (int i = 0; i < 10000; ++i) libraries += "mtllib missing" + std::to_string(i) + ".mtl\n";
  write_quad(dir, "", libraries);
  CommandResult r = render(dir / "mesh.obj", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(lines_in(r.err), 4u) << r.err.substr(0, 2000);
  EXPECT_NE(r.err.find("missing0.mtl: no such file"), std::string::npos);
  EXPECT_NE(r.err.find("mesh.obj: and 9997 more missing or unreadable material libraries"), std::string::npos) << r.err;
}

TEST(LoaderLimits, ManyUnknownJsonFieldsAreAFewLines) {
  auto dir = temp_dir();
  // 500 unknown keys in one object: the first 3 and one line for the rest.
  nlohmann::json scene = {{"camera", {{"eye", {0, 0, 5}}, {"target", {0, 0, 0}}}},
                          {"spheres", {{{"center", {0, 0, 0}}, {"radius", 1}}}}};
  for (int i = 0; i < 500; ++i) scene["camera"]["extra" + std::to_string(i)] = i;
  write_bytes(dir / "scene.json", scene.dump());
  CommandResult r = render(dir / "scene.json", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err.substr(0, 2000);
  EXPECT_EQ(lines_in(r.err), 4u) << r.err.substr(0, 4000);
  EXPECT_NE(r.err.find("scene.json: camera: and 497 more unknown fields, ignored"), std::string::npos) << r.err;
  // 500 spheres with one unknown key each: 19 warnings and one line for the other 481.
  for (int i = 0; i < 499; ++i) scene["spheres"].push_back({{"center", {0, 0, 0}}, {"radius", 1}, {"colour", i}});
  scene["camera"] = {{"eye", {0, 0, 5}}, {"target", {0, 0, 0}}};
  write_bytes(dir / "scene.json", scene.dump());
  r = render(dir / "scene.json", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err.substr(0, 2000);
  EXPECT_EQ(lines_in(r.err), 20u) << r.err.substr(0, 4000);
  EXPECT_NE(r.err.find("scene.json: and 480 more warnings"), std::string::npos) << r.err;
}

TEST(LoaderLimits, AMegabyteLongKeyIsShortenedInItsWarning) {
  auto dir = temp_dir();
  std::string key(5 << 20, 'k');
  write_bytes(dir / "scene.json", R"({"spheres": [{"center": [0, 0, 0], "radius": 1}], ")" + key +
                                      R"(": 1, "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}})");
  CommandResult r = render(dir / "scene.json", dir);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(one_line(r.err));
  const size_t room = dir.string().size() + 200;  // the file's path, and the message around the name
  EXPECT_LT(r.err.size(), room);
  EXPECT_NE(r.err.find(std::string(60, 'k') + "...: unknown field, ignored"), std::string::npos) << r.err;
  // And in an error: a material reference to a name that long.
  write_bytes(dir / "scene.json", R"({"spheres": [{"center": [0, 0, 0], "radius": 1, "material": ")" + key +
                                      R"("}], "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}})");
  r = render(dir / "scene.json", dir);
  expect_bad_input(r, {"no material named '" + std::string(60, 'k') + "...'"});
  EXPECT_LT(r.err.size(), room);
}

// A PNG whose header claims width x height and whose data is junk: a cost only if it is decoded.
std::string png_claiming(uint32_t width, uint32_t height) {
  auto be32 = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  return "\x89PNG\r\n\x1a\n"s + be32(13) + "IHDR" + be32(width) + be32(height) + "\x08\x02\x00\x00\x00"s + be32(0) +
         be32(4) + "IDATjunk" + be32(0) + be32(0) + "IEND" + be32(0);
}

TEST(LoaderLimits, TexturesOfUnusedMaterialsAreNotRead) {
  auto dir = temp_dir();
  write_bytes(dir / "broken.png", png_claiming(64, 64));  // refused when decoded
  write_quad(dir, "newmtl unused\nmap_Kd broken.png\n");
  CommandResult r = render(dir / "mesh.obj", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  write_bytes(dir / "scene.json",
              R"({"materials": {"unused": {"texture": "broken.png"}, "lost": {"texture": "lost.png"}},
    "spheres": [{"center": [0, 0, 0], "radius": 1}], "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}})");
  r = render(dir / "scene.json", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // not even the missing texture of an unused material is looked for
  // Used, the same file is refused.
  write_quad(dir, "map_Kd broken.png\n");
  expect_bad_input(render(dir / "mesh.obj", dir), {"broken.png: "});
}

TEST(LoaderLimits, TexturesPastTheMemoryLimitAreRefusedBeforeDecoding) {
  // Two 8192x8192 textures are 1.5 GiB of texels: the second is refused from its header, before either is decoded.
  auto dir = temp_dir();
  write_bytes(dir / "first.png", png_claiming(8192, 8192));
  write_bytes(dir / "second.png", png_claiming(8192, 8192));
  write_bytes(dir / "mesh.obj",
              "mtllib mesh.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
              "usemtl a\nf 1/1 2/2 3/3\nusemtl b\nf 1/1 3/3 4/4\n");
  write_bytes(dir / "mesh.mtl", "newmtl a\nmap_Kd first.png\nnewmtl b\nmap_Kd second.png\n");
  expect_bad_input(render(dir / "mesh.obj", dir),
                   {"second.png: a 8192x8192 texture needs 768.0 MiB", "texture memory limit of 1.0 GiB"});
  // The same through a JSON scene, with procedural textures counted too: 768 + 192 MiB fit, 192 more do not.
  write_bytes(dir / "scene.json", R"({"materials": {"a": {"texture": "first.png"},
      "b": {"texture": {"procedural": "checker", "size": 4096}}, "c": {"texture": {"procedural": "uv_grid", "size": 4096}}},
    "spheres": [{"center": [0, 0, 0], "radius": 1, "material": "a"}, {"center": [3, 0, 0], "radius": 1, "material": "b"},
                {"center": [-3, 0, 0], "radius": 1, "material": "c"}],
    "camera": {"eye": [0, 0, 9], "target": [0, 0, 0]}})");
  expect_bad_input(render(dir / "scene.json", dir),
                   {"scene.json: materials.c.texture: a 4096x4096 texture needs 192.0 MiB",
                    "960.0 MiB of the scene's other textures", "texture memory limit of 1.0 GiB"});
}

TEST(LoaderLimits, AGifTextureSaysWhatItIsAndWhatIsExpected) {
  auto dir = temp_dir();
  write_bytes(dir / "wood.gif", "GIF89a\x04\x00\x04\x00\x80\x00\x00"s + std::string(40, '\x01'));
  write_quad(dir, "map_Kd wood.gif\n");
  expect_bad_input(render(dir / "mesh.obj", dir),
                   {"wood.gif: a GIF image that cannot be", "expected a PNG or JPEG texture"});
}

// `rastray check --json` of one triangle repeated `copies` times.
nlohmann::json check_repeated_triangle(const std::filesystem::path& dir, int copies) {
  std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (int i = 0; i < copies; ++i) obj += "f 1 2 3\n";
  write_bytes(dir / "repeated.obj", obj);
  CommandResult r = run_cli("check " + quote(dir / "repeated.obj") + " --size 32x32 --json");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_LT(r.out.size(), 20000u) << "the report grows with the pairs";
  return r.exit_code == 1 ? nlohmann::json::parse(r.out) : nlohmann::json{};
}

TEST(LoaderLimits, CheckReportsRepeatedTrianglesAsOneGroupNotPairs) {
  auto dir = temp_dir();
  nlohmann::json j = check_repeated_triangle(dir, 3000);  // 4 498 500 pairs before, stored and printed
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["duplicate_groups"], 1);
  EXPECT_EQ(j["duplicate_triangles"], 3000);
  EXPECT_EQ(j["duplicates"][0]["copies"], 3000);
  EXPECT_EQ(j["duplicates"][0]["triangles"], nlohmann::json::array({0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(j["self_intersection_count"], 0);  // between distinct triangles: there is only one
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_EQ(j["pixels"]["on_self_intersections"], j["pixels"]["covered"]);  // every pixel shows a copy
  EXPECT_FALSE(j["clean"].get<bool>());
}

}  // namespace
}  // namespace rastray::test
