// The GIF encoder against a decoder written here from the GIF89a specification: the LZW stream decodes to
// the indices it was given, and a whole file decodes to frames close to the rendered images (exact colours
// exact).
#include <gtest/gtest.h>

#include <random>

#include "common/image/gif_writer.h"
#include "common/scene/load/scene_loader.h"
#include "raster/raster.h"

namespace rastray {
namespace {

struct BitReader {
  const std::vector<uint8_t>& data;
  size_t bit = 0;
  int read(int n) {
    int v = 0;
    for (int i = 0; i < n; ++i, ++bit) {
      if (bit / 8 >= data.size()) return -1;
      v |= ((data[bit / 8] >> (bit % 8)) & 1) << i;
    }
    return v;
  }
};

// The decoder side of GIF's LZW: the table grows by one entry a code and codes widen when it fills.
std::vector<uint8_t> lzw_decode(const std::vector<uint8_t>& data, int min_code_size) {
  const int clear = 1 << min_code_size, end = clear + 1;
  std::vector<std::vector<uint8_t>> table;
  int code_size = 0, prev = -1;
  auto reset = [&] {
    table.assign(size_t(clear + 2), {});
    for (int i = 0; i < clear; ++i) table[size_t(i)] = {uint8_t(i)};
    code_size = min_code_size + 1;
    prev = -1;
  };
  reset();
  std::vector<uint8_t> out;
  BitReader bits{data};
  while (true) {
    int code = bits.read(code_size);
    if (code < 0) ADD_FAILURE() << "the stream ends without an end code";
    if (code < 0 || code == end) break;
    if (code == clear) {
      reset();
      continue;
    }
    std::vector<uint8_t> entry;
    if (prev < 0) {
      entry = table.at(size_t(code));
    } else {
      if (code < int(table.size()))
        entry = table[size_t(code)];
      else if (code == int(table.size())) {
        entry = table[size_t(prev)];
        entry.push_back(table[size_t(prev)][0]);
      } else {
        ADD_FAILURE() << "code " << code << " beyond the table (" << table.size() << ")";
        break;
      }
      if (table.size() < 4096) {
        std::vector<uint8_t> added = table[size_t(prev)];
        added.push_back(entry[0]);
        table.push_back(added);
      }
    }
    out.insert(out.end(), entry.begin(), entry.end());
    if (prev >= 0 && int(table.size()) == (1 << code_size) && code_size < 12) ++code_size;
    prev = code;
  }
  return out;
}

// The data sub-blocks after the minimum code size, concatenated.
std::vector<uint8_t> unblock(const std::vector<uint8_t>& blocks, size_t& at) {
  std::vector<uint8_t> data;
  while (at < blocks.size() && blocks[at] != 0) {
    size_t n = blocks[at++];
    data.insert(data.end(), blocks.begin() + long(at), blocks.begin() + long(at + n));
    at += n;
  }
  ++at;  // the terminator
  return data;
}

struct DecodedGif {
  int width = 0, height = 0;
  bool loops = false;
  std::vector<Image8> frames;
  std::vector<int> delays;
};

DecodedGif decode_gif(const std::vector<uint8_t>& f) {
  DecodedGif g;
  EXPECT_EQ(std::string(f.begin(), f.begin() + 6), "GIF89a");
  auto u16 = [&](size_t at) { return int(f[at]) | int(f[at + 1]) << 8; };
  g.width = u16(6);
  g.height = u16(8);
  size_t at = 13 + ((f[10] & 0x80) ? 3u * (2u << (f[10] & 7)) : 0u);
  int delay = 0;
  while (at < f.size()) {
    uint8_t b = f[at++];
    if (b == 0x3b) return g;
    if (b == 0x21) {
      uint8_t label = f[at++];
      if (label == 0xf9) delay = u16(at + 2);
      if (label == 0xff) g.loops = std::string(f.begin() + long(at + 1), f.begin() + long(at + 12)) == "NETSCAPE2.0";
      unblock(f, at);
      continue;
    }
    EXPECT_EQ(b, 0x2c) << "unexpected block";
    if (b != 0x2c) return g;
    int w = u16(at + 4), h = u16(at + 6);
    uint8_t packed = f[at + 8];
    at += 9;
    std::vector<glm::u8vec3> palette;
    if (packed & 0x80) {
      size_t n = 2u << (packed & 7);
      for (size_t k = 0; k < n; ++k, at += 3) palette.push_back({f[at], f[at + 1], f[at + 2]});
    }
    int min_code_size = f[at++];
    std::vector<uint8_t> indices = lzw_decode(unblock(f, at), min_code_size);
    EXPECT_EQ(indices.size(), size_t(w) * h);
    Image8 image(w, h);
    for (size_t i = 0; i < indices.size() && i < size_t(w) * h; ++i)
      image.set(int(i % size_t(w)), int(i / size_t(w)), palette.at(indices[i]));
    g.frames.push_back(image);
    g.delays.push_back(delay);
  }
  ADD_FAILURE() << "no trailer";
  return g;
}

TEST(StepGif, LzwRoundTrips) {
  std::mt19937 random(7);
  std::vector<std::vector<uint8_t>> cases = {{}, {42}, std::vector<uint8_t>(100000, 0), {}, {}};
  for (int i = 0; i < 300000; ++i) cases[3].push_back(uint8_t(random()));  // many table resets
  for (int i = 0; i < 300000; ++i) cases[4].push_back(uint8_t(random() % 3));  // long strings
  for (const auto& indices : cases) {
    std::vector<uint8_t> blocks = gif_lzw(indices);
    ASSERT_EQ(blocks[0], 8);
    size_t at = 1;
    EXPECT_EQ(lzw_decode(unblock(blocks, at), 8), indices);
    EXPECT_EQ(at, blocks.size());
  }
}

TEST(StepGif, FewColoursAreKeptExactly) {
  Image8 image(50, 40);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 50; ++x) image.set(x, y, glm::u8vec3(uint8_t(8 * (x % 20)), uint8_t(8 * (y % 10)), 200));
  IndexedImage q = quantize(image, {{255, 0, 255}});
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 50; ++x) ASSERT_EQ(q.palette[q.index[size_t(y) * 50 + x]], image.get(x, y));
}

TEST(StepGif, FramesDecodeCloseToTheImages) {
  const glm::u8vec3 exact{255, 214, 0};
  GifEncoder gif(96, 64, {exact});
  std::vector<Image8> images;
  for (int f = 0; f < 3; ++f) {
    Scene scene = default_scene();
    resize_camera(scene, 96, 64);
    scene.camera.eye.x += 0.3 * f;  // frames that differ
    Image8 image = encode_srgb(raster::render_fast(scene, RenderOptions{}));
    image.fill_rect(10 + f, 10, 30, 2, exact);
    gif.add_frame(image, 10 + f);
    images.push_back(image);
  }
  DecodedGif g = decode_gif(gif.finish());
  EXPECT_EQ(g.width, 96);
  EXPECT_EQ(g.height, 64);
  EXPECT_TRUE(g.loops);
  ASSERT_EQ(g.frames.size(), 3u);
  EXPECT_EQ(g.delays, (std::vector<int>{10, 11, 12}));
  for (size_t f = 0; f < 3; ++f) {
    double total = 0;
    int worst = 0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 96; ++x) {
        glm::ivec3 d = glm::abs(glm::ivec3(g.frames[f].get(x, y)) - glm::ivec3(images[f].get(x, y)));
        total += d.x + d.y + d.z;
        worst = std::max({worst, d.x, d.y, d.z});
        if (images[f].get(x, y) == exact) {
          EXPECT_EQ(g.frames[f].get(x, y), exact);
        }
      }
    EXPECT_LT(total / (96 * 64 * 3), 2.0) << "mean error per channel, frame " << f;
    EXPECT_LT(worst, 40) << "frame " << f;
  }
}

}  // namespace
}  // namespace rastray
