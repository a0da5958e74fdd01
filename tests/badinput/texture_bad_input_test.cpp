// Materials and textures. The policy (common/scene/load/texture_file.h): a missing or unreadable .mtl or texture
// is one warning and a fallback colour; a texture that is there but broken is an error, exit 2.
#include <gtest/gtest.h>

#include "badinput/bad_input_support.h"
#include "common/image/image_io.h"

using namespace std::string_literals;

namespace rastray::test {
namespace {

// A textured quad: mesh.obj uses material "wood" from mesh.mtl, whose map_Kd is `texture`.
void write_textured_quad(const std::filesystem::path& dir, const std::string& texture,
                         const std::string& mtl_extra = "") {
  write_bytes(dir / "mesh.obj",
              "mtllib mesh.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
              "usemtl wood\nf 1/1 2/2 3/3 4/4\n");
  write_bytes(dir / "mesh.mtl", "newmtl wood\nKd 0.8 0.6 0.4\n" + mtl_extra + "map_Kd " + texture + "\n");
}

void write_small_png(const std::filesystem::path& path) { write_png(path, Image8(4, 4, glm::u8vec3(200, 100, 50))); }

// A PNG whose header claims width x height; the pixel data is junk.
std::string png_claiming(uint32_t width, uint32_t height) {
  auto be32 = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  return "\x89PNG\r\n\x1a\n"s + be32(13) + "IHDR" + be32(width) + be32(height) + "\x08\x02\x00\x00\x00"s + be32(0) +
         be32(4) + "IDATjunk" + be32(0);
}

// One JSON scene: a sphere whose material's texture is `texture`.
void write_textured_json(const std::filesystem::path& dir, const std::string& texture) {
  write_bytes(dir / "scene.json", R"({"materials": {"wood": {"texture": ")" + texture + R"("}},
    "spheres": [{"center": [0, 0, 0], "radius": 1, "material": "wood"}],
    "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}})");
}

TEST(Materials, MissingMtlIsAWarningAndTheDefaultGrey) {
  auto dir = temp_dir();
  write_textured_quad(dir, "wood.png");
  std::filesystem::remove(dir / "mesh.mtl");
  CommandResult r = render_keeping_previous(dir / "mesh.obj", dir);
  expect_one_warning(r, {"mesh.obj:1: material library", "mesh.mtl: no such file", "default grey"});
}

TEST(Materials, UnreadableMtlIsAWarning) {
  if (running_as_root() && !can_drop_privileges()) GTEST_SKIP() << "root ignores permissions and setpriv is missing";
  auto dir = temp_dir();
  std::filesystem::permissions(dir, std::filesystem::perms::all);  // the unprivileged run writes its output here
  write_textured_quad(dir, "wood.png");
  write_small_png(dir / "wood.png");
  std::filesystem::permissions(dir / "mesh.mtl", std::filesystem::perms::none);
  CommandResult r = run_cli_unprivileged(
      "render " + quote(dir / "mesh.obj") + " --renderer raytrace --size 32x24 --out " + quote(dir / "out.png"), dir);
  expect_one_warning(r, {"mesh.mtl: cannot be read (Permission denied)", "default grey"});
}

TEST(Materials, MalformedMtlNumberIsAnError) {
  auto dir = temp_dir();
  write_textured_quad(dir, "wood.png", "Ks 0.5 zero 0.5\n");
  write_small_png(dir / "wood.png");
  expect_bad_input(render_keeping_previous(dir / "mesh.obj", dir), {"mesh.mtl:3:", "Ks: \"zero\" is not a number"});
}

TEST(Materials, UndefinedMaterialIsOneWarning) {
  auto dir = temp_dir();
  write_textured_quad(dir, "wood.png");
  write_small_png(dir / "wood.png");
  write_bytes(dir / "mesh.obj", read_bytes(dir / "mesh.obj") + "usemtl oak\nf 1 3 4\nusemtl pine\nf 1 2 4\n");
  expect_one_warning(render_keeping_previous(dir / "mesh.obj", dir),
                     {"mesh.obj:12: usemtl oak (and 1 more): not defined in mesh.mtl", "default grey"});
}

TEST(Textures, ObjTextureLoads) {
  auto dir = temp_dir();
  write_textured_quad(dir, "wood.png");
  write_small_png(dir / "wood.png");
  CommandResult r = render_keeping_previous(dir / "mesh.obj", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST(Textures, MissingObjTextureIsAWarningAndTheDiffuseColour) {
  auto dir = temp_dir();
  write_textured_quad(dir, "lost.png");
  expect_one_warning(render_keeping_previous(dir / "mesh.obj", dir),
                     {"mesh.obj: material wood: texture", "lost.png: no such file", "diffuse colour"});
}

TEST(Textures, MissingJsonTextureIsTheSameWarning) {
  auto dir = temp_dir();
  write_textured_json(dir, "lost.png");
  expect_one_warning(render_keeping_previous(dir / "scene.json", dir),
                     {"scene.json: materials.wood: texture", "lost.png: no such file", "diffuse colour"});
}

TEST(Textures, UnreadableTextureIsAWarning) {
  if (running_as_root() && !can_drop_privileges()) GTEST_SKIP() << "root ignores permissions and setpriv is missing";
  auto dir = temp_dir();
  std::filesystem::permissions(dir, std::filesystem::perms::all);
  write_textured_quad(dir, "wood.png");
  write_small_png(dir / "wood.png");
  std::filesystem::permissions(dir / "wood.png", std::filesystem::perms::none);
  CommandResult r = run_cli_unprivileged(
      "render " + quote(dir / "mesh.obj") + " --renderer raytrace --size 32x24 --out " + quote(dir / "out.png"), dir);
  expect_one_warning(r, {"wood.png: cannot be read (Permission denied)", "diffuse colour"});
}

TEST(Textures, CorruptTextureIsAnError) {
  auto dir = temp_dir();
  write_textured_quad(dir, "wood.png");
  write_bytes(dir / "wood.png", "\x89PNG\r\n\x1a\nthis is not really a PNG at all, only its signature"s);
  expect_bad_input(render_keeping_previous(dir / "mesh.obj", dir), {"wood.png: "});
}

TEST(Textures, TruncatedTextureIsAnError) {
  auto dir = temp_dir();
  write_textured_quad(dir, "wood.png");
  write_png(dir / "whole.png", Image8(64, 64, glm::u8vec3(10, 200, 30)));
  std::string whole = read_bytes(dir / "whole.png");
  write_bytes(dir / "wood.png", whole.substr(0, whole.size() / 2));
  expect_bad_input(render_keeping_previous(dir / "mesh.obj", dir), {"wood.png: "});
}

TEST(Textures, ZeroByZeroTextureIsAnError) {
  auto dir = temp_dir();
  write_textured_quad(dir, "wood.png");
  write_bytes(dir / "wood.png", png_claiming(0, 0));
  expect_bad_input(render_keeping_previous(dir / "mesh.obj", dir),
                   {"wood.png: the image is 0x0, expected at least 1x1"});
}

TEST(Textures, TextureOverTheLimitIsRefusedBeforeDecoding) {
  auto dir = temp_dir();
  write_textured_quad(dir, "wood.png");
  write_bytes(dir / "wood.png", png_claiming(100000, 9000));
  expect_bad_input(render_keeping_previous(dir / "mesh.obj", dir),
                   {"wood.png: the image is 100000x9000, larger than the texture limit of 8192x8192"});
}

TEST(Textures, EmptyTextureFileIsAnError) {
  auto dir = temp_dir();
  write_textured_json(dir, "empty.png");
  write_bytes(dir / "empty.png", "");
  expect_bad_input(render_keeping_previous(dir / "scene.json", dir), {"empty.png: empty file, expected an image"});
}

TEST(Textures, CorruptJsonTextureIsTheSameError) {
  auto dir = temp_dir();
  write_textured_json(dir, "bad.png");
  write_bytes(dir / "bad.png", "GIF89a but then nothing");
  expect_bad_input(render_keeping_previous(dir / "scene.json", dir), {"bad.png: "});
}

TEST(Textures, AFolderIsNotATexture) {
  auto dir = temp_dir();
  std::filesystem::create_directory(dir / "folder.png");
  write_textured_json(dir, "folder.png");
  expect_bad_input(render_keeping_previous(dir / "scene.json", dir), {"folder.png: is a folder, expected an image"});
}

}  // namespace
}  // namespace rastray::test
