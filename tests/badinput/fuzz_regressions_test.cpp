// Inputs the fuzz targets (tests/fuzz) found, kept so the fix stays fixed. Each names the target
// and what went wrong before the fix.
#include <gtest/gtest.h>

#include "badinput/bad_input_support.h"
#include "common/image/image_io.h"

using namespace std::string_literals;

namespace rastray::test {
namespace {

// `rastray diff` of a 4x3 PNG against itself with dir/a.exr as both depth images (the EXR regressions).
CommandResult diff_with_exr_depths(const std::filesystem::path& dir) {
  write_png(dir / "a.png", Image8(4, 3));
  return run_cli("diff " + quote(dir / "a.png") + " " + quote(dir / "a.png") + " --depth-a " + quote(dir / "a.exr") +
                 " --depth-b " + quote(dir / "a.exr"));
}

// A 2x2 PNG whose second chunk is a critical chunk of unknown type "\nEND": stb_image's failure
// reason quotes the four raw type bytes, newline included.
std::string png_with_unknown_chunk() {
  auto be32 = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  return "\x89PNG\r\n\x1a\n"s + be32(13) + "IHDR" + be32(2) + be32(2) + "\x08\x02\x00\x00\x00"s + be32(0) + be32(4) +
         "\nENDjunk" + be32(0) + be32(0) + "IEND" + be32(0);
}

// fuzz_obj: "tex.png: corrupt image (\nEND PNG chunk not known)" was an error of two lines.
TEST(FuzzRegression, TextureErrorFromStbStaysOnOneLine) {
  auto dir = temp_dir();
  write_bytes(dir / "mesh.obj", "mtllib mesh.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nusemtl m\nf 1/1 2/1 3/1\n");
  write_bytes(dir / "mesh.mtl", "newmtl m\nmap_Kd tex.png\n");
  write_bytes(dir / "tex.png", png_with_unknown_chunk());
  expect_bad_input(render_keeping_previous(dir / "mesh.obj", dir), {"tex.png: ", "\\x0AEND PNG chunk not known"});
}

// The same stb message reached `rastray diff` through read_png.
TEST(FuzzRegression, DiffInputErrorFromStbStaysOnOneLine) {
  auto dir = temp_dir();
  write_png(dir / "a.png", Image8(2, 2));
  write_bytes(dir / "b.png", png_with_unknown_chunk());
  expect_bad_input(run_cli("diff " + quote(dir / "a.png") + " " + quote(dir / "b.png")),
                   {"b.png: ", "\\x0AEND PNG chunk not known"});
}

std::string be32(uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; }
std::string chunk(const std::string& type, const std::string& data) {
  return be32(uint32_t(data.size())) + type + data + be32(0);
}

// fuzz_diff_png: an empty IDAT chunk made stb_image memcpy zero bytes to a null buffer (undefined
// behaviour inside stb, see tests/fuzz/CMakeLists.txt). The file is still read, or refused cleanly.
TEST(FuzzRegression, PngWithAnEmptyIdatChunkIsRead) {
  auto dir = temp_dir();
  // 1x1 grey, 8 bits: one filter byte and one sample, stored (uncompressed) in a zlib stream.
  std::string zlib = "\x78\x01\x01\x02\x00\xfd\xff\x00\x80\x00\x82\x00\x81"s;
  std::string png = "\x89PNG\r\n\x1a\n"s + chunk("IHDR", be32(1) + be32(1) + "\x08\x00\x00\x00\x00"s) +
                    chunk("IDAT", "") + chunk("IDAT", zlib) + chunk("IEND", "");
  write_bytes(dir / "a.png", png);
  write_bytes(dir / "b.png", png);
  CommandResult r = run_cli("diff " + quote(dir / "a.png") + " " + quote(dir / "b.png"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(FuzzRegression, PngCutAfterAnEmptyIdatChunkIsRefused) {
  auto dir = temp_dir();
  std::string png =
      "\x89PNG\r\n\x1a\n"s + chunk("IHDR", be32(1) + be32(2) + "\x08\x06\x00\x00\x00"s) + be32(0) + "IDATx";
  write_png(dir / "a.png", Image8(1, 2));
  write_bytes(dir / "b.png", png);
  expect_bad_input(
      run_cli("diff " + quote(dir / "a.png") + " " + quote(dir / "b.png")),
      {"b.png: truncated PNG: the IDAT chunk at byte 33 needs 0 + 4 bytes (data and CRC), the file has 1 left"});
}

// fuzz_diff_png: a 95-byte PNG whose IDAT chunk claims 2 GB made stb_image allocate 2 GB before
// finding the data missing. Chunks are now checked against the file size first (common/image/png_header_check.h).
std::string png_with_lying_idat() {
  return "\x89PNG\r\n\x1a\n"s + chunk("IHDR", be32(8) + be32(1) + "\x01\x00\x00\x00\x00"s) + be32(0x7a000000u) +
         "IDATx\x9c";
}

TEST(FuzzRegression, PngChunkClaimingMoreThanTheFileIsRefusedBeforeAllocating) {
  auto dir = temp_dir();
  write_png(dir / "a.png", Image8(8, 1));
  write_bytes(dir / "b.png", png_with_lying_idat());
  expect_bad_input(run_cli("diff " + quote(dir / "a.png") + " " + quote(dir / "b.png")),
                   {"b.png: truncated PNG: the IDAT chunk at byte 33 needs 2046820352 + 4 bytes (data and CRC), the "
                    "file has 2 left"});
}

TEST(FuzzRegression, TextureChunkClaimingMoreThanTheFileIsRefused) {
  auto dir = temp_dir();
  write_bytes(
      dir / "scene.json",
      R"({"materials": {"m": {"texture": "tex.png"}}, "spheres": [{"center": [0, 0, 0], "radius": 1, "material": "m"}]})");
  write_bytes(dir / "tex.png", png_with_lying_idat());
  expect_bad_input(render_keeping_previous(dir / "scene.json", dir), {"tex.png: truncated PNG: the IDAT chunk"});
}

// fuzz_exr: a 325-byte EXR whose pixel data does not decode. tinyexr freed none of the channel
// buffers it had allocated (a leak, which the asan preset's LeakSanitizer turns into a failure of
// the CLI); read_exr now sets num_channels first. The file is refused on one line either way.
const std::string kUndecodableExr = std::string(
    "\x76\x2f\x31\x01\x02\x00\x00\x00\x63\x68\x61\x6e\x6e\x65\x6c\x73\x00\x63\x68\x6c\x69\x73\x74\x00"
    "\x13\x00\x00\x00\x5a\x00\x02\x00\x00\x00\x00\x00\x00\x00\x01\x00\x00\x00\x01\x00\x00\x00\x00\x63"
    "\x6f\x6d\x70\x72\x65\x73\x73\x69\x6f\x6e\x00\x63\x6f\x6d\x70\x72\x65\x73\x73\x69\x6f\x6e\x00\x01"
    "\x00\x00\x00\x03\x64\x61\x74\x61\x57\x69\x6e\x64\x6f\x77\x00\x62\x6f\x78\x32\x69\x00\x10\x00\x00"
    "\x00\x00\x00\x00\x00\x00\x00\x00\x00\x03\x00\x00\x00\x02\x00\x00\x00\x64\x69\x73\x70\x6c\x61\x79"
    "\x57\x69\x6e\x64\x6f\x77\x00\x62\x6f\x78\x32\x69\x00\x10\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
    "\x00\x03\x00\x00\x00\x02\x00\x00\x00\x6c\x69\x6e\x65\x4f\x72\x64\x65\x72\x00\x6c\x69\x6e\x65\x4f"
    "\x72\x64\x65\x72\x00\x01\x00\x00\x00\x00\x70\x69\x78\x65\x6c\x41\x73\x70\x65\x63\x74\x52\x61\x74"
    "\x69\x6f\x00\x66\x6c\x6f\x61\x74\x00\x04\x00\x00\x00\x00\x00\x80\x3f\x73\x63\x72\x65\x65\x6e\x57"
    "\x69\x6e\x64\x6f\x77\x43\x65\x6e\x74\x65\x72\x00\x76\x33\x66\x00\x08\x00\x00\x00\x00\x00\x00\x00"
    "\x00\x00\x00\x00\x73\x63\x72\x65\x65\x6e\x57\x69\x6e\x64\x6f\x77\x57\x69\x64\x74\x68\x00\x66\x6c"
    "\x6f\x61\x74\x00\x04\x00\x00\x00\x00\x00\x80\x3f\x00\x1d\x01\x00\x00\x00\x00\x00\x00\x00\x00\x00"
    "\x00\x20\x80\x60\x9c\x00\x00\x00\x63\x78\x80\xd3\x2b\xc3\xc1\xb0\x95\xed\x17\x18\x32\xfe\x87\x40"
    "\x86\x83\xf6\x60\x98\x32\x07\x02\x01\x97\xa3\x13\xc1",
    325);

TEST(FuzzRegression, UndecodableExrIsRefusedWithoutLeaking) {
  auto dir = temp_dir();
  write_bytes(dir / "a.exr", kUndecodableExr);
  expect_bad_input(diff_with_exr_depths(dir), {"a.exr: unreadable EXR data ("});
}

// fuzz_exr: a 58-byte tiled EXR whose "tiles" attribute is 2 bytes long. tinyexr reads 9 (it only
// asserts the size), a heap-buffer overflow; the header's attributes are now checked first
// (common/image/exr_header_check.h).
const std::string kShortTilesExr = std::string(
    "\x76\x2f\x31\x01\x02\x07\x00\x00\x74\x69\x6c\x65\x73\x00\x2c\x6c\x73\x80\x63\x68\x6c\x69\x69\x6e"
    "\x73\x63\x72\x65\x65\x6e\x57\x69\x6e\x64\x6f\x77\x57\x69\x64\x28\x68\x65\x4f\x72\x64\x65\x72\x00"
    "\x01\x00\x00\x00\x00\x70\x57\x7e\x13\xc1",
    58);

TEST(FuzzRegression, ExrWithAShortTilesAttributeIsRefusedBeforeTinyexrReadsIt) {
  auto dir = temp_dir();
  write_bytes(dir / "a.exr", kShortTilesExr);
  expect_bad_input(diff_with_exr_depths(dir), {"a.exr: bad EXR header: the tiles attribute has"});
}

TEST(FuzzRegression, ExrWrittenByRastrayStillReads) {
  auto dir = temp_dir();
  write_exr(dir / "a.exr", DepthImage{4, 3, std::vector<float>(12, 1.5f)});
  CommandResult r = diff_with_exr_depths(dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// fuzz_exr: a 325-byte EXR claiming 4390786x10 pixels of one half channel (ZIP). tinyexr allocated
// and filled buffers for all of them before finding the data missing: 6 s and 700 MB for one file.
// Pixel data that no EXR codec could pack into the file's size is now refused first.
const std::string kHugeClaimExr = std::string(
    "\x76\x2f\x31\x01\x02\x00\x00\x00\x63\x68\x61\x6e\x6e\x65\x6c\x73\x00\x63\x68\x6c\x69\x73\x74\x00"
    "\x13\x00\x00\x00\x01\x00\x00\x00\x00\x00\x00\x85\x00\x00\x01\x00\x00\x00\x01\x00\x00\x00\x00\x63"
    "\x6f\x6d\x70\x72\x65\x73\x73\x69\x6f\x6e\x00\x63\x6f\x6d\x70\x72\x65\x73\x73\x69\x6f\x6e\x00\x01"
    "\x00\x00\x00\x03\x64\x61\x74\x61\x57\x69\x6e\x64\x6f\x77\x00\x62\x6f\x78\x32\x69\x00\x10\x00\x00"
    "\x00\x7f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x43\x00\x09\x00\x00\x00\x64\x69\x73\x70\x6c\x61\x79"
    "\x57\x69\x6e\x64\x6f\x77\x00\x62\x6f\x78\x32\x69\x00\x10\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
    "\x00\x03\x00\x00\x00\x02\x00\x00\x00\x6c\x69\x6e\x65\x4f\x72\x64\x65\x72\x00\x6c\x69\x6e\x65\x4f"
    "\x72\x64\x65\x72\x00\x01\x00\x00\x00\x02\x70\x69\x78\x65\x6c\x41\x73\x70\x65\x63\x74\x52\x61\x74"
    "\x69\x6f\x00\x66\x6c\x6f\x61\x74\x00\x04\x00\x00\x00\x00\x00\x80\x3f\x73\x63\x72\x65\x65\x6e\x57"
    "\x69\x6e\x64\x6f\x77\x43\x65\x6e\x74\x65\x72\x00\x76\x32\x66\x00\x08\x00\x00\x00\x00\x00\x00\x00"
    "\x00\x00\x00\x00\x73\x63\x72\x65\x65\x6e\x57\x69\x6e\x64\x6f\x77\x57\x69\x64\x74\x68\x00\x66\x6c"
    "\x6f\x61\x74\x00\x04\x00\x00\x00\x00\x00\x80\x3f\x00\x1d\x01\x00\x00\x00\x00\x00\x00\x00\x00\x00"
    "\x00\x20\x00\x00\x00\x78\x9c\x63\x60\x80\x80\xd3\x2b\xc3\xc1\xb0\x95\xed\x17\x18\x32\xfe\x87\x40"
    "\x86\x83\xf6\x60\x98\x32\x07\x02\x01\x97\xa3\x13\xc1",
    325);

TEST(FuzzRegression, ExrClaimingMorePixelsThanItsBytesCouldHoldIsRefusedAtOnce) {
  auto dir = temp_dir();
  write_bytes(dir / "a.exr", kHugeClaimExr);
  expect_bad_input(diff_with_exr_depths(dir), {"a.exr: 4390786x10 pixels in 1 channel(s) cannot be held by 325 bytes"});
}

// The same bound lets a large EXR that rastray wrote (ZIP: constant depth compresses well) through.
TEST(FuzzRegression, LargeExrWrittenByRastrayStillReads) {
  auto dir = temp_dir();
  write_exr(dir / "big.exr", DepthImage{2048, 1024, std::vector<float>(2048 * 1024, 3.0f)});
  DepthImage depth = read_exr(dir / "big.exr");
  EXPECT_EQ(depth.width, 2048);
  EXPECT_EQ(depth.depth[12345], 3.0f);
}

// fuzz_exr: a 488-byte PIZ-compressed EXR whose chunk claims a longer bitmap than the file holds.
// tinyexr's DecompressPiz copied it anyway, a heap-buffer over-read; PIZ files are now refused.
const std::string kPizOverreadExr = std::string(
    "\x76\x2f\x31\x01\x02\x00\x00\x00\x63\x68\x61\x6e\x6e\x65\x6c\x73\x00\x63\x68\x6c\x69\x73\x74\x00"
    "\x13\x00\x00\x00\x5a\x00\x01\x00\x00\x00\x00\x00\x00\x00\x01\x00\x00\x00\x01\x00\x00\x00\x00\x63"
    "\x6f\x6d\x70\x72\x65\x73\x73\x69\x6f\x6e\x00\x63\x6f\x6d\x70\x72\x65\x73\x73\x69\x6f\x6e\x00\x01"
    "\x00\x00\x00\x04\x64\x61\x74\x61\x57\x69\x6e\x64\x6f\x77\x00\x62\x6f\x78\x32\x69\x00\x10\x00\x00"
    "\x00\xfc\xfd\x01\x00\xff\xff\xff\xff\xff\xf9\x03\x00\x00\x00\x00\x00\x64\x69\x73\x70\x6c\x61\x79"
    "\x57\x69\x6e\x64\x6f\x77\x00\x62\x6f\x82\x32\x69\x00\x10\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
    "\x00\x03\x00\x00\x00\x02\x00\x00\x00\x6c\x69\x6e\x65\x4f\x72\x64\x65\x72\x00\x6c\x69\x6e\x65\x4f"
    "\x72\x64\x65\x72\x00\x01\x00\x00\x00\x24\x70\x69\x78\x65\x6c\x41\x73\x70\x65\x63\x74\x52\x61\x74"
    "\x69\x6f\x00\x66\x6c\x6f\x61\x74\x00\x04\x00\x00\x00\x00\x00\x80\x3f\x73\x63\x72\x65\x65\x6e\x57"
    "\x69\x6e\x64\x6f\x77\x43\x65\x6e\x74\x65\x72\x00\x76\x31\x66\x00\x08\x00\x00\x00\x00\x00\x00\x00"
    "\x00\x00\x00\x00\x73\x63\x72\x65\x65\x6e\x57\x69\x6e\x64\x6f\x77\x57\x69\x64\x74\x68\x00\x66\x6c"
    "\x6f\x61\x74\x00\x04\x00\x00\x00\x00\x00\x80\x3f\x00\x1d\x01\x00\x00\x00\x00\x00\x00\x00\x00\x00"
    "\x00\x20\x00\x00\x00\x00\x0d\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f"
    "\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f"
    "\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f"
    "\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f"
    "\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f\x0f"
    "\x0f\x0f\x0f\x0f\x0f\x00\x00\x00\x00\x00\x00\x3f\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
    "\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00"
    "\x69\x6f\x6e\x00\x01\x00\x78\x9c\x63\x60\x80\x80\xd3\x2b\xc3\xc1\xb0\x95\xed\x17\x83\xf6\x60\x98"
    "\x31\x07\x02\x01\x97\xa3\x13\xc1",
    488);

TEST(FuzzRegression, PizExrIsRefusedBeforeTinyexrDecodesIt) {
  auto dir = temp_dir();
  write_bytes(dir / "a.exr", kPizOverreadExr);
  expect_bad_input(diff_with_exr_depths(dir), {"a.exr: PIZ-compressed EXR is not supported"});
}

}  // namespace
}  // namespace rastray::test
