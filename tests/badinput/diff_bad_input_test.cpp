// `rastray diff` inputs that are truncated, not images, or of different sizes: exit 2 (not 1, which
// means "different"), one line naming the file, and no --out written.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <limits>

#include "badinput/bad_input_support.h"
#include "common/image/image_io.h"

namespace rastray::test {
namespace {

struct DiffFiles {
  std::filesystem::path dir, a, b, da, db;
};

// Two equal 32x24 images with depths.
DiffFiles write_pair() {
  DiffFiles f;
  f.dir = temp_dir();
  f.a = f.dir / "a.png";
  f.b = f.dir / "b.png";
  f.da = f.dir / "a.pfm";
  f.db = f.dir / "b.pfm";
  Image8 image(32, 24, glm::u8vec3(90, 120, 200));
  write_png(f.a, image);
  write_png(f.b, image);
  DepthImage depth{32, 24, std::vector<float>(32 * 24, 2.5f)};
  write_pfm(f.da, depth);
  write_pfm(f.db, depth);
  return f;
}

CommandResult diff(const DiffFiles& f, bool depths = false) {
  std::string args = "diff " + quote(f.a) + " " + quote(f.b) + " --out " + quote(f.dir / "diff.png");
  if (depths) args += " --depth-a " + quote(f.da) + " --depth-b " + quote(f.db);
  CommandResult r = run_cli(args);
  if (r.exit_code == 2) {
    EXPECT_FALSE(std::filesystem::exists(f.dir / "diff.png")) << "a failed diff wrote its --out";
  }
  EXPECT_TRUE(temp_files_in(f.dir).empty());
  return r;
}

void truncate_to_half(const std::filesystem::path& p) {
  std::string bytes = read_bytes(p);
  write_bytes(p, bytes.substr(0, bytes.size() / 2));
}

TEST(BadDiff, GoodPairIsTheSame) {
  DiffFiles f = write_pair();
  CommandResult r = diff(f, true);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(BadDiff, TruncatedPng) {
  DiffFiles f = write_pair();
  truncate_to_half(f.b);
  expect_bad_input(diff(f), {"b.png: "});
}

TEST(BadDiff, PngCutInsideItsHeader) {
  DiffFiles f = write_pair();
  write_bytes(f.a, read_bytes(f.a).substr(0, 20));
  expect_bad_input(diff(f), {"a.png: "});
}

TEST(BadDiff, NotAPng) {
  DiffFiles f = write_pair();
  write_bytes(f.a, "P6\n32 24\n255\n");
  expect_bad_input(diff(f), {"a.png: not a PNG (no PNG signature)"});
}

TEST(BadDiff, EmptyPng) {
  DiffFiles f = write_pair();
  write_bytes(f.b, "");
  expect_bad_input(diff(f), {"b.png: not a PNG"});
}

TEST(BadDiff, MissingPng) {
  DiffFiles f = write_pair();
  std::filesystem::remove(f.b);
  expect_bad_input(diff(f), {"b.png: cannot open"});
}

TEST(BadDiff, PngsOfDifferentSizes) {
  DiffFiles f = write_pair();
  write_png(f.b, Image8(16, 24));
  expect_bad_input(diff(f), {"b.png: is 16x24, ", "a.png is 32x24"});
}

TEST(BadDiff, TruncatedPfm) {
  DiffFiles f = write_pair();
  truncate_to_half(f.db);
  expect_bad_input(diff(f, true), {"b.pfm: truncated: expected 32x24 floats (3072 bytes), found "});
}

TEST(BadDiff, PfmWithABrokenHeader) {
  DiffFiles f = write_pair();
  write_bytes(f.da, "Pf\n32 twenty-four\n-1.0\n");
  expect_bad_input(diff(f, true), {"a.pfm: bad header: height \"twenty-four\" is not a positive integer"});
}

TEST(BadDiff, PfmOfAnotherSize) {
  DiffFiles f = write_pair();
  write_pfm(f.db, DepthImage{8, 8, std::vector<float>(64, 1.0f)});
  expect_bad_input(diff(f, true), {"b.pfm: is 8x8, the images are 32x24"});
}

TEST(BadDiff, PfmClaimingAnAbsurdSize) {
  DiffFiles f = write_pair();
  write_bytes(f.da, "Pf\n1000000 1000000\n-1.0\n");
  expect_bad_input(diff(f, true), {"a.pfm: absurd image size 1000000x1000000"});
}

// A depth is a distance, +inf where nothing is hit: NaN and -inf are refused, naming the pixel (they
// used to count silently as uncovered pixels, exit 1).
TEST(BadDiff, PfmWithNaN) {
  DiffFiles f = write_pair();
  DepthImage depth{32, 24, std::vector<float>(32 * 24, 2.5f)};
  depth.depth[5 * 32 + 7] = std::numeric_limits<float>::quiet_NaN();
  write_pfm(f.db, depth);
  expect_bad_input(diff(f, true), {"b.pfm: pixel (7, 5) is NaN, expected a depth (or +inf where nothing is hit)"});
}

TEST(BadDiff, PfmWithMinusInfinity) {
  DiffFiles f = write_pair();
  DepthImage depth{32, 24, std::vector<float>(32 * 24, std::numeric_limits<float>::infinity())};
  depth.depth[0] = -std::numeric_limits<float>::infinity();
  write_pfm(f.da, depth);
  expect_bad_input(diff(f, true), {"a.pfm: pixel (0, 0) is -inf"});
}

TEST(BadDiff, PfmOfInfinityIsNothingHit) {
  DiffFiles f = write_pair();
  write_pfm(f.da, DepthImage{32, 24, std::vector<float>(32 * 24, std::numeric_limits<float>::infinity())});
  write_pfm(f.db, DepthImage{32, 24, std::vector<float>(32 * 24, std::numeric_limits<float>::infinity())});
  CommandResult r = diff(f, true);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(BadDiff, TruncatedExr) {
  DiffFiles f = write_pair();
  f.db = f.dir / "b.exr";
  write_exr(f.db, DepthImage{32, 24, std::vector<float>(32 * 24, 2.5f)});
  truncate_to_half(f.db);
  expect_bad_input(diff(f, true), {"b.exr: "});
}

TEST(BadDiff, ExrOfAnotherSize) {
  DiffFiles f = write_pair();
  f.da = f.dir / "a.exr";
  write_exr(f.da, DepthImage{8, 6, std::vector<float>(48, 2.5f)});
  expect_bad_input(diff(f, true), {"a.exr: is 8x6, the images are 32x24"});
}

TEST(BadDiff, ExrWithNaN) {
  DiffFiles f = write_pair();
  f.da = f.dir / "a.exr";
  DepthImage depth{32, 24, std::vector<float>(32 * 24, 2.5f)};
  depth.depth[32 * 24 - 1] = std::numeric_limits<float>::quiet_NaN();
  write_exr(f.da, depth);
  expect_bad_input(diff(f, true), {"a.exr: pixel (31, 23) is NaN"});
}

TEST(BadDiff, NotAnExr) {
  DiffFiles f = write_pair();
  f.db = f.dir / "b.exr";
  write_bytes(f.db, "this is not an OpenEXR file");
  expect_bad_input(diff(f, true), {"b.exr: not an EXR"});
}

TEST(BadDiff, OutIntoAMissingFolder) {
  DiffFiles f = write_pair();
  CommandResult r =
      run_cli("diff " + quote(f.a) + " " + quote(f.b) + " --out " + quote(f.dir / "missing" / "heat.png"));
  expect_bad_input(r, {"heat.png: ", "missing"});
  EXPECT_FALSE(std::filesystem::exists(f.dir / "missing"));
}

TEST(BadDiff, FifoIsRefusedWithoutWaiting) {
  DiffFiles f = write_pair();
  std::filesystem::remove(f.a);
  ASSERT_EQ(::mkfifo(f.a.c_str(), 0644), 0);
  expect_bad_input(diff(f), {"a.png: is not a regular file"});
}

}  // namespace
}  // namespace rastray::test
