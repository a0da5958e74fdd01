// GIF89a per the W3C/CompuServe specification; LZW with the encoder's code-size schedule kept one entry
// ahead of the decoder's, as in Charlie Tangora's public-domain gif.h.
#include "common/image/gif_writer.h"

#include <algorithm>
#include <initializer_list>
#include <stdexcept>

namespace rastray {

namespace {

void put(std::vector<uint8_t>& out, std::initializer_list<uint8_t> bytes) {
  for (uint8_t b : bytes) out.push_back(b);
}

void put16(std::vector<uint8_t>& out, int v) {
  out.push_back(uint8_t(v & 0xff));
  out.push_back(uint8_t((v >> 8) & 0xff));
}

// 5 bits a channel: the histogram's bins.
int bin_of(glm::u8vec3 c) { return (c.r >> 3) << 10 | (c.g >> 3) << 5 | (c.b >> 3); }

struct Bin {
  uint32_t count = 0;
  uint64_t sum[3] = {0, 0, 0};  // of the exact 8-bit colours in the bin
};

// A median-cut box: a run of bin ids, sorted along its widest axis when it is split.
struct Box {
  std::vector<int> bins;
  uint64_t count = 0;
  int widest_axis = 0, extent = 0;
};

void measure(Box& box, const std::vector<Bin>& hist) {
  int lo[3] = {31, 31, 31}, hi[3] = {0, 0, 0};
  box.count = 0;
  for (int b : box.bins) {
    int c[3] = {b >> 10, (b >> 5) & 31, b & 31};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], c[a]);
      hi[a] = std::max(hi[a], c[a]);
    }
    box.count += hist[b].count;
  }
  box.extent = -1;
  for (int a = 0; a < 3; ++a)
    if (hi[a] - lo[a] > box.extent) {
      box.extent = hi[a] - lo[a];
      box.widest_axis = a;
    }
}

}  // namespace

IndexedImage quantize(const Image8& image, const std::vector<glm::u8vec3>& exact) {
  IndexedImage out;
  out.palette = exact;
  const size_t pixels = size_t(image.width) * image.height;
  auto exact_index = [&](glm::u8vec3 c) -> int {
    for (size_t k = 0; k < exact.size(); ++k)
      if (exact[k] == c) return int(k);
    return -1;
  };
  std::vector<Bin> hist(1 << 15);
  for (size_t i = 0; i < pixels; ++i) {
    glm::u8vec3 c(image.rgb[3 * i], image.rgb[3 * i + 1], image.rgb[3 * i + 2]);
    if (exact_index(c) >= 0) continue;
    Bin& b = hist[size_t(bin_of(c))];
    ++b.count;
    b.sum[0] += c.r, b.sum[1] += c.g, b.sum[2] += c.b;
  }
  // Median cut: split the box with the most pixels times extent (a proxy of its error) at its median, until full.
  std::vector<Box> boxes(1);
  for (int b = 0; b < (1 << 15); ++b)
    if (hist[size_t(b)].count) boxes[0].bins.push_back(b);
  measure(boxes[0], hist);
  const size_t budget = 256 - exact.size();
  while (boxes.size() < budget) {
    Box* pick = nullptr;
    for (Box& b : boxes)
      if (b.extent > 0 && (!pick || b.count * uint64_t(b.extent) > pick->count * uint64_t(pick->extent))) pick = &b;
    if (!pick) break;
    int shift = pick->widest_axis == 0 ? 10 : pick->widest_axis == 1 ? 5 : 0;
    std::sort(pick->bins.begin(), pick->bins.end(),
              [&](int a, int b) { return ((a >> shift) & 31) < ((b >> shift) & 31); });
    uint64_t half = pick->count / 2, seen = 0;
    size_t cut = 0;
    while (cut + 1 < pick->bins.size() && seen + hist[size_t(pick->bins[cut])].count <= half)
      seen += hist[size_t(pick->bins[cut++])].count;
    cut = std::max<size_t>(cut, 1);
    Box right;
    right.bins.assign(pick->bins.begin() + long(cut), pick->bins.end());
    pick->bins.resize(cut);
    measure(*pick, hist);
    measure(right, hist);
    boxes.push_back(std::move(right));
  }
  // Each box's colour is the mean of its pixels; each bin maps to its box.
  std::vector<int16_t> bin_index(1 << 15, -1);
  for (const Box& box : boxes) {
    if (box.bins.empty()) continue;
    uint64_t s[3] = {0, 0, 0}, n = 0;
    for (int b : box.bins) {
      for (int a = 0; a < 3; ++a) s[a] += hist[size_t(b)].sum[a];
      n += hist[size_t(b)].count;
      bin_index[size_t(b)] = int16_t(out.palette.size());
    }
    out.palette.push_back(
        glm::u8vec3(uint8_t((s[0] + n / 2) / n), uint8_t((s[1] + n / 2) / n), uint8_t((s[2] + n / 2) / n)));
  }
  if (out.palette.empty()) out.palette.push_back(glm::u8vec3(0));
  out.index.resize(pixels);
  for (size_t i = 0; i < pixels; ++i) {
    glm::u8vec3 c(image.rgb[3 * i], image.rgb[3 * i + 1], image.rgb[3 * i + 2]);
    int e = exact_index(c);
    out.index[i] = uint8_t(e >= 0 ? e : bin_index[size_t(bin_of(c))]);
  }
  return out;
}

std::vector<uint8_t> gif_lzw(const std::vector<uint8_t>& indices) {
  constexpr int kMinCodeSize = 8, kClear = 256, kEnd = 257, kMaxCode = 4095;
  constexpr size_t kSlots = 1 << 14;  // open-addressed dictionary of (prefix code, next index) -> code
  std::vector<int32_t> keys(kSlots, -1);
  std::vector<int16_t> codes(kSlots);
  std::vector<uint8_t> data;
  uint32_t bit_buffer = 0;
  int bit_count = 0, code_size = kMinCodeSize + 1, max_code = kEnd;
  auto emit = [&](int code) {  // codes are packed least significant bit first
    bit_buffer |= uint32_t(code) << bit_count;
    bit_count += code_size;
    while (bit_count >= 8) {
      data.push_back(uint8_t(bit_buffer & 0xff));
      bit_buffer >>= 8;
      bit_count -= 8;
    }
  };
  auto reset = [&] {
    std::fill(keys.begin(), keys.end(), -1);
    code_size = kMinCodeSize + 1;
    max_code = kEnd;
  };
  emit(kClear);
  if (!indices.empty()) {
    int prefix = indices[0];
    for (size_t i = 1; i < indices.size(); ++i) {
      int32_t key = prefix << 8 | indices[i];
      size_t slot = (size_t(key) * 2654435761u) & (kSlots - 1);
      while (keys[slot] != -1 && keys[slot] != key) slot = (slot + 1) & (kSlots - 1);
      if (keys[slot] == key) {  // the string goes on
        prefix = codes[slot];
        continue;
      }
      emit(prefix);
      keys[slot] = key;
      codes[slot] = int16_t(++max_code);
      if (max_code >= (1 << code_size)) ++code_size;  // the decoder widens its codes at the same point
      if (max_code == kMaxCode) {
        emit(kClear);
        reset();
      }
      prefix = indices[i];
    }
    emit(prefix);
    // The decoder adds an entry for this last code too: widen as it will before the end code.
    if (max_code < kMaxCode && ++max_code >= (1 << code_size) && code_size < 12) ++code_size;
  }
  emit(kEnd);
  if (bit_count > 0) data.push_back(uint8_t(bit_buffer & 0xff));
  // Sub-blocks of at most 255 bytes, then the zero-length terminator.
  std::vector<uint8_t> out;
  out.push_back(kMinCodeSize);
  for (size_t at = 0; at < data.size(); at += 255) {
    size_t n = std::min<size_t>(255, data.size() - at);
    out.push_back(uint8_t(n));
    out.insert(out.end(), data.begin() + long(at), data.begin() + long(at + n));
  }
  out.push_back(0);
  return out;
}

GifEncoder::GifEncoder(int width, int height, std::vector<glm::u8vec3> exact)
    : width_(width), height_(height), exact_(std::move(exact)) {
  if (width < 1 || height < 1 || width > 65535 || height > 65535) throw std::invalid_argument("GIF size out of range");
  if (exact_.size() > 64) exact_.resize(64);
  put(out_, {'G', 'I', 'F', '8', '9', 'a'});
  put16(out_, width);
  put16(out_, height);
  out_.push_back(0x70);  // no global colour table; 8 bits of colour resolution
  out_.push_back(0);  // background colour index
  out_.push_back(0);  // pixel aspect ratio: unspecified
  // NETSCAPE2.0 application extension: loop forever.
  put(out_, {0x21, 0xff, 0x0b, 'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0', 0x03, 0x01, 0x00, 0x00, 0x00});
}

void GifEncoder::add_frame(const Image8& frame, int delay_cs) {
  if (frame.width != width_ || frame.height != height_) throw std::invalid_argument("GIF frame of another size");
  IndexedImage image = quantize(frame, exact_);
  // Graphic control extension: the delay; disposal 1 (leave the frame in place), no transparency.
  put(out_, {0x21, 0xf9, 0x04, 0x04});
  put16(out_, std::clamp(delay_cs, 0, 65535));
  out_.push_back(0);
  out_.push_back(0);
  // Image descriptor with a local colour table of 256 entries.
  out_.push_back(0x2c);
  put16(out_, 0);
  put16(out_, 0);
  put16(out_, width_);
  put16(out_, height_);
  out_.push_back(0x87);
  for (size_t k = 0; k < 256; ++k) {
    glm::u8vec3 c = k < image.palette.size() ? image.palette[k] : glm::u8vec3(0);
    out_.push_back(c.r);
    out_.push_back(c.g);
    out_.push_back(c.b);
  }
  std::vector<uint8_t> lzw = gif_lzw(image.index);
  out_.insert(out_.end(), lzw.begin(), lzw.end());
  ++frames_;
}

std::vector<uint8_t> GifEncoder::finish() {
  out_.push_back(0x3b);  // trailer
  return std::move(out_);
}

}  // namespace rastray
