#include "cli/grade/student_outputs.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/image/depth_file.h"
#include "common/image/file_bytes.h"
#include "common/image/png_file.h"
#include "common/util/errors.h"

namespace rastray::cli::grade {

namespace {

std::string size_words(int64_t w, int64_t h) { return std::to_string(w) + "x" + std::to_string(h); }

// The width and height a PNG's IHDR claims (bytes 16..23, big-endian), before stb sees the file.
void check_png_size(const std::filesystem::path& path, int width, int height) {
  std::ifstream in(path, std::ios::binary);
  unsigned char head[24] = {};
  if (!in.read(reinterpret_cast<char*>(head), 24)) fail(path, "not a PNG (shorter than a PNG header)");
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (std::memcmp(head, kSignature, 8) != 0 || std::memcmp(head + 12, "IHDR", 4) != 0)
    fail(path, "not a PNG (no PNG signature and IHDR chunk)");
  auto be32 = [&](int at) {
    return int64_t(head[at]) << 24 | int64_t(head[at + 1]) << 16 | int64_t(head[at + 2]) << 8 | head[at + 3];
  };
  if (be32(16) != width || be32(20) != height)
    fail(path,
         "the header says " + size_words(be32(16), be32(20)) + " pixels, the scene is " + size_words(width, height));
}

Image8 read_sized_png(const std::filesystem::path& path, int width, int height) {
  check_png_size(path, width, height);
  return drop_alpha(read_png(path));
}

std::vector<uint32_t> read_prim_png(const std::filesystem::path& path, int width, int height, uint32_t primitives) {
  Image8 im = read_sized_png(path, width, height);
  std::vector<uint32_t> ids(size_t(width) * height);
  for (size_t i = 0; i < ids.size(); ++i) {
    ids[i] = id_of_colour(im.rgb[3 * i], im.rgb[3 * i + 1], im.rgb[3 * i + 2]);
    if (ids[i] != 0xFFFFFFFFu && ids[i] >= primitives)
      fail(path, "pixel (" + std::to_string(i % size_t(width)) + ", " + std::to_string(i / size_t(width)) +
                     ") has id " + std::to_string(ids[i]) + "; the scene has " + std::to_string(primitives) +
                     " primitives (ids 0.." + std::to_string(primitives - 1) + ", black for none)");
  }
  return ids;
}

DepthImage read_sized_pfm(const std::filesystem::path& path, int width, int height) {
  DepthImage d = read_pfm(path);
  if (d.width != width || d.height != height)
    fail(path, size_words(d.width, d.height) + " pixels, the scene is " + size_words(width, height));
  return d;
}

std::vector<uint32_t> read_prim_pfm(const std::filesystem::path& path, int width, int height, uint32_t primitives) {
  DepthImage d = read_sized_pfm(path, width, height);
  std::vector<uint32_t> ids(d.depth.size());
  for (size_t i = 0; i < ids.size(); ++i) {
    float v = d.depth[i];
    if (v == -1.0f || std::isinf(v)) {
      ids[i] = 0xFFFFFFFFu;
      continue;
    }
    if (!(v >= 0) || v != std::floor(v) || v >= float(primitives))
      fail(path, "pixel (" + std::to_string(i % size_t(width)) + ", " + std::to_string(i / size_t(width)) + ") holds " +
                     std::to_string(v) + "; expected an id 0.." + std::to_string(primitives - 1) + " or -1 for none");
    ids[i] = uint32_t(v);
  }
  return ids;
}

std::vector<uint8_t> read_shadow_png(const std::filesystem::path& path, int width, int height) {
  Image8 im = read_sized_png(path, width, height);
  std::vector<uint8_t> bits(size_t(width) * height);
  for (size_t i = 0; i < bits.size(); ++i) bits[i] = im.rgb[3 * i];  // grey: red holds the value
  return bits;
}

}  // namespace

uint32_t id_of_colour(uint8_t r, uint8_t g, uint8_t b) {
  uint32_t code = uint32_t(r) << 16 | uint32_t(g) << 8 | b;
  return code == 0 ? 0xFFFFFFFFu : code - 1;
}

StudentOutputs read_student_outputs(const std::filesystem::path& dir, int width, int height, uint32_t primitives) {
  StudentOutputs s;
  const std::filesystem::path image = dir / "image.png";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(image, ec))
    fail(image, "missing: the student's program writes its image there (docs/grading.md)");
  s.image = read_sized_png(image, width, height);
  s.files.push_back(image.string());
  auto present = [&](const char* name) { return std::filesystem::is_regular_file(dir / name, ec); };
  if (present("prim.png") && present("prim.pfm"))
    fail(dir / "prim.png", "and prim.pfm are both there; write one primitive id buffer");
  if (present("prim.png")) s.prim = read_prim_png(dir / "prim.png", width, height, primitives);
  if (present("prim.pfm")) s.prim = read_prim_pfm(dir / "prim.pfm", width, height, primitives);
  if (present("depth.pfm")) s.depth = read_sized_pfm(dir / "depth.pfm", width, height).depth;
  if (present("shadow.png")) s.shadow = read_shadow_png(dir / "shadow.png", width, height);
  if (present("trace.jsonl")) {
    s.trace = read_trace(dir / "trace.jsonl", kMaxStudentTraceEvents);
    s.has_trace = true;
  }
  for (const char* name : {"prim.png", "prim.pfm", "depth.pfm", "shadow.png", "trace.jsonl"})
    if (present(name)) s.files.push_back((dir / name).string());
  return s;
}

}  // namespace rastray::cli::grade
