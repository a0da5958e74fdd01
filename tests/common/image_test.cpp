// Image and depth files: round trips, PFM orientation, sRGB values, errors, atomic writes.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include <tinyexr.h>

#include "common/image/font.h"
#include "common/image/image_io.h"
#include "common/util/errors.h"
#include "support/test_support.h"

namespace rastray {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_all(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

// A depth image whose value names its pixel: depth(x, y) = y * 100 + x, with +inf at (1, 0).
DepthImage gradient_depth(int w, int h) {
  DepthImage d{w, h, std::vector<float>(size_t(w) * h)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) d.depth[size_t(y) * w + x] = float(y * 100 + x) + 0.25f;
  d.depth[1] = kInf;
  return d;
}

void expect_bit_exact(const DepthImage& a, const DepthImage& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  ASSERT_EQ(a.depth.size(), b.depth.size());
  EXPECT_EQ(std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)), 0);
}

// Expects `f` to throw an InputError whose message contains every one of `parts`.
template <class F>
void expect_input_error(F f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    std::string what = e.what();
    for (const auto& part : parts) EXPECT_NE(what.find(part), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}

std::vector<std::string> files_in(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(ImageSrgb, KnownValues) {
  EXPECT_EQ(srgb_encode(0.0f), 0);
  EXPECT_EQ(srgb_encode(1.0f), 255);
  EXPECT_EQ(srgb_encode(0.5f), 188);  // 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354 -> 187.5 -> 188
  EXPECT_EQ(srgb_encode(0.002f), 7);  // linear segment: 12.92 * 0.002 * 255 = 6.59 -> 7
  EXPECT_EQ(srgb_encode(0.216f), 128);  // mid grey (128 decodes to 0.2159)
  EXPECT_EQ(srgb_encode(-1.0f), 0);
  EXPECT_EQ(srgb_encode(7.0f), 255);
  EXPECT_EQ(srgb_encode(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(srgb_encode(kInf), 255);
}

TEST(ImageSrgb, DecodeInvertsEncode) {
  for (int v = 0; v < 256; ++v) EXPECT_EQ(srgb_encode(srgb_decode(uint8_t(v))), v) << v;
}

// The lookup must give the formula's byte for every float, not nearly: every 61st float in [0, 1] (16 M of
// them, all exponents), and every float within 64 ulps of each of the 255 places where the byte changes.
TEST(ImageSrgb, LookupEqualsTheFormulaExactly) {
  auto formula = [](float linear) -> int {
    if (!(linear > 0.0f)) return 0;
    if (linear >= 1.0f) return 255;
    double c = linear <= 0.0031308f ? 12.92 * linear : 1.055 * std::pow(double(linear), 1.0 / 2.4) - 0.055;
    return int(std::lround(c * 255.0));
  };
  const uint32_t one = std::bit_cast<uint32_t>(1.0f);
  int wrong = 0;
  for (uint32_t bits = 0; bits <= one; bits += 61)
    wrong += srgb_encode(std::bit_cast<float>(bits)) != formula(std::bit_cast<float>(bits));
  for (int v = 1; v < 256; ++v) {
    // The first float that encodes to v, by bisection against the formula.
    uint32_t lo = 0, hi = one;
    while (hi - lo > 1) {
      uint32_t mid = lo + (hi - lo) / 2;
      (formula(std::bit_cast<float>(mid)) >= v ? hi : lo) = mid;
    }
    for (uint32_t bits = hi - 64; bits <= hi + 64; ++bits)
      wrong += srgb_encode(std::bit_cast<float>(bits)) != formula(std::bit_cast<float>(bits));
  }
  EXPECT_EQ(wrong, 0);
}

TEST(ImagePng, RoundTripRgbExact) {
  auto dir = test::temp_dir();
  Image8 img(7, 5);
  for (size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = uint8_t(i * 37 + 11);
  write_png(dir / "a.png", img);
  ImageRGBA8 back = read_png(dir / "a.png");
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 5);
  EXPECT_EQ(drop_alpha(back).rgb, img.rgb);
  for (size_t i = 0; i < size_t(7 * 5); ++i) EXPECT_EQ(back.rgba[i * 4 + 3], 255);
}

TEST(ImagePng, RoundTripRgbaExact) {
  auto dir = test::temp_dir();
  ImageRGBA8 img{3, 2, std::vector<uint8_t>(24)};
  for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = uint8_t(255 - i * 9);
  write_png(dir / "a.png", img);
  EXPECT_EQ(read_png(dir / "a.png").rgba, img.rgba);
}

TEST(ImagePng, LinearIsSrgbEncoded) {
  auto dir = test::temp_dir();
  std::vector<glm::vec3> linear = {{0, 0.5f, 1}, {0.216f, 2, -1}};
  write_png(dir / "l.png", 2, 1, linear);
  ImageRGBA8 back = read_png(dir / "l.png");
  EXPECT_EQ(std::vector<uint8_t>(back.rgba.begin(), back.rgba.begin() + 8),
            (std::vector<uint8_t>{0, 188, 255, 255, 128, 255, 0, 255}));
}

TEST(ImagePng, NotAPngNamesTheFile) {
  auto dir = test::temp_dir();
  write_all(dir / "b.png", "hello, not an image");
  expect_input_error([&] { read_png(dir / "b.png"); }, {"b.png", "not a PNG"});
  expect_input_error([&] { read_png(dir / "missing.png"); }, {"missing.png", "cannot open"});
}

// A truncated PNG: refused before stb decodes it (its chunks claim more bytes than the file has).
TEST(ImagePng, CorruptPngNamesTheFile) {
  auto dir = test::temp_dir();
  write_png(dir / "a.png", Image8(16, 16, {1, 2, 3}));
  std::string bytes = read_all(dir / "a.png");
  write_all(dir / "cut.png", bytes.substr(0, 40));
  expect_input_error([&] { read_png(dir / "cut.png"); }, {"cut.png"});
}

TEST(ImagePng, AbsurdSizeRejectedBeforeDecoding) {
  auto dir = test::temp_dir();
  write_png(dir / "a.png", Image8(4, 4));
  std::string bytes = read_all(dir / "a.png");
  // IHDR width and height (big-endian) at bytes 16..23: claim 65536 x 65536 = 2^32 pixels.
  const char huge[8] = {0, 1, 0, 0, 0, 1, 0, 0};
  bytes.replace(16, 8, huge, 8);
  write_all(dir / "huge.png", bytes);
  EXPECT_THROW(read_png(dir / "huge.png"), InputError);
}

TEST(ImagePfm, RoundTripBitExactWithInf) {
  auto dir = test::temp_dir();
  DepthImage d = gradient_depth(5, 3);
  d.depth[7] = -0.0f;
  d.depth[8] = std::numeric_limits<float>::denorm_min();
  write_depth(dir / "d.pfm", d);
  DepthImage back = read_depth(dir / "d.pfm");
  expect_bit_exact(d, back);
  EXPECT_TRUE(std::isinf(back.depth[1]) && back.depth[1] > 0);
}

TEST(ImagePfm, HeaderAndBottomRowFirst) {
  auto dir = test::temp_dir();
  write_pfm(dir / "d.pfm", gradient_depth(4, 3));
  std::string bytes = read_all(dir / "d.pfm");
  const std::string header = "Pf\n4 3\n-1.0\n";
  ASSERT_EQ(bytes.substr(0, header.size()), header);
  ASSERT_EQ(bytes.size(), header.size() + 4 * 3 * 4);
  auto float_at = [&](size_t index) {  // little-endian float number `index` after the header
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + header.size() + index * 4);
    uint32_t bits = uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
  };
  // The first row in the file is the bottom image row (y = 2), the last is the top (y = 0).
  EXPECT_EQ(float_at(0), 200.25f);
  EXPECT_EQ(float_at(3), 203.25f);
  EXPECT_EQ(float_at(4), 100.25f);
  EXPECT_EQ(float_at(8), 0.25f);
  EXPECT_EQ(float_at(9), kInf);
}

TEST(ImagePfm, ReadsBigEndianToo) {
  auto dir = test::temp_dir();
  std::string bytes = "Pf\n2 1\n1.0\n";
  const unsigned char data[8] = {0x3f, 0x80, 0, 0, 0x7f, 0x80, 0, 0};  // 1.0f, +inf big-endian
  bytes.append(reinterpret_cast<const char*>(data), 8);
  write_all(dir / "be.pfm", bytes);
  DepthImage d = read_pfm(dir / "be.pfm");
  ASSERT_EQ(d.depth.size(), 2u);
  EXPECT_EQ(d.depth[0], 1.0f);
  EXPECT_EQ(d.depth[1], kInf);
}

TEST(ImagePfm, TruncatedNamesFileAndSizes) {
  auto dir = test::temp_dir();
  write_all(dir / "a.pfm", "Pf\n32 24\n-1.0\n" + std::string(1000, '\0'));
  expect_input_error([&] { read_depth(dir / "a.pfm"); }, {"a.pfm", "truncated", "32x24", "1000 bytes"});
}

TEST(ImagePfm, BadHeaders) {
  auto dir = test::temp_dir();
  write_all(dir / "colour.pfm", "PF\n1 1\n-1.0\n" + std::string(12, '\0'));
  expect_input_error([&] { read_pfm(dir / "colour.pfm"); }, {"colour.pfm", "PF"});
  write_all(dir / "magic.pfm", "P6\n1 1\n255\n");
  expect_input_error([&] { read_pfm(dir / "magic.pfm"); }, {"magic.pfm", "not a PFM"});
  write_all(dir / "neg.pfm", "Pf\n-4 4\n-1.0\n");
  expect_input_error([&] { read_pfm(dir / "neg.pfm"); }, {"neg.pfm", "width"});
  write_all(dir / "scale.pfm", "Pf\n1 1\nabc\n    ");
  expect_input_error([&] { read_pfm(dir / "scale.pfm"); }, {"scale.pfm", "scale"});
  write_all(dir / "short.pfm", "Pf\n1");
  expect_input_error([&] { read_pfm(dir / "short.pfm"); }, {"short.pfm", "truncated header"});
  // 2^15 x 2^15 = 2^30 pixels: refused from the header, before any allocation.
  write_all(dir / "huge.pfm", "Pf\n32768 32768\n-1.0\n");
  expect_input_error([&] { read_pfm(dir / "huge.pfm"); }, {"huge.pfm", "absurd image size 32768x32768"});
}

TEST(ImageExr, RoundTripBitExactWithInf) {
  auto dir = test::temp_dir();
  DepthImage d = gradient_depth(9, 6);
  d.depth[10] = 1e-30f;
  d.depth[11] = 3.4e38f;
  write_depth(dir / "d.exr", d);
  expect_bit_exact(d, read_depth(dir / "d.exr"));
}

TEST(ImageExr, ReadsTheRChannelOfAnRgbFile) {
  auto dir = test::temp_dir();
  std::vector<float> rgb = {1, 2, 3, 4, 5, 6};  // 2x1, interleaved RGB
  ASSERT_EQ(SaveEXR(rgb.data(), 2, 1, 3, 0, (dir / "rgb.exr").c_str(), nullptr), TINYEXR_SUCCESS);
  DepthImage d = read_depth(dir / "rgb.exr");
  EXPECT_EQ(d.depth, (std::vector<float>{1, 4}));
}

TEST(ImageExr, GarbageIsInputError) {
  auto dir = test::temp_dir();
  write_all(dir / "g.exr", "not an exr at all");
  expect_input_error([&] { read_depth(dir / "g.exr"); }, {"g.exr", "not an EXR"});
  write_depth(dir / "ok.exr", gradient_depth(8, 8));
  write_all(dir / "cut.exr", read_all(dir / "ok.exr").substr(0, 120));
  expect_input_error([&] { read_depth(dir / "cut.exr"); }, {"cut.exr"});
}

TEST(ImageDepth, UnknownExtension) {
  auto dir = test::temp_dir();
  expect_input_error([&] { write_depth(dir / "d.tiff", gradient_depth(2, 2)); }, {"d.tiff", ".pfm or .exr"});
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(ImageAtomic, NoTempFileLeftBehind) {
  auto dir = test::temp_dir();
  write_png(dir / "a.png", Image8(3, 3, {9, 9, 9}));
  write_depth(dir / "a.pfm", gradient_depth(3, 3));
  write_depth(dir / "a.exr", gradient_depth(3, 3));
  write_png(dir / "a.png", Image8(4, 4, {1, 1, 1}));  // replacing an existing file
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"a.exr", "a.pfm", "a.png"}));
  EXPECT_EQ(read_png(dir / "a.png").width, 4);
}

TEST(ImageAtomic, MissingFolderIsInputErrorAndKeepsOldFile) {
  auto dir = test::temp_dir();
  expect_input_error([&] { write_png(dir / "nope" / "a.png", Image8(2, 2)); }, {"a.png", "cannot create"});
  // A target that cannot be replaced (a folder) leaves the folder and no temporary behind.
  std::filesystem::create_directory(dir / "taken.png");
  EXPECT_THROW(write_png(dir / "taken.png", Image8(2, 2)), InputError);
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"taken.png"}));
}

TEST(ImageImage8, BlitAndFillClip) {
  Image8 dst(4, 3, {0, 0, 0});
  dst.fill_rect(-2, -2, 3, 3, {1, 2, 3});  // only (0,0) inside
  EXPECT_EQ(dst.get(0, 0), glm::u8vec3(1, 2, 3));
  EXPECT_EQ(dst.get(1, 0), glm::u8vec3(0, 0, 0));
  Image8 src(2, 2, {7, 7, 7});
  dst.blit(src, 3, 2);  // only (3,2) inside
  EXPECT_EQ(dst.get(3, 2), glm::u8vec3(7, 7, 7));
  EXPECT_EQ(dst.get(2, 2), glm::u8vec3(0, 0, 0));
  dst.set(10, 10, {5, 5, 5});  // ignored
}

TEST(TextDraw, DrawsInsideItsBox) {
  Image8 img(80, 30, {0, 0, 0});
  draw_text(img, 5, 4, "Hi 42", {255, 255, 255}, 2);
  int w = text_width("Hi 42", 2), h = text_height("Hi 42", 2);
  EXPECT_EQ(h, 20);
  int lit = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.get(x, y).r) {
        ++lit;
        EXPECT_TRUE(x >= 5 && x < 5 + w && y >= 4 && y < 4 + h) << x << "," << y;
      }
  EXPECT_GT(lit, 40);
  draw_text(img, 70, 25, "clipped \x01\xff", {255, 0, 0}, 3);  // must neither crash nor write outside
}

}  // namespace
}  // namespace rastray
