// PFM depth files, by our own code: the header "Pf <w> <h> <scale>", then little- or big-endian floats.
#include <bit>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>

#include "common/image/depth_file.h"
#include "common/image/file_bytes.h"
#include "common/util/line_tokenizer.h"  // printable, quoted: a PFM header can hold any byte

namespace rastray {

namespace {

uint32_t byte_swap(uint32_t v) { return __builtin_bswap32(v); }  // std::byteswap is C++23
uint32_t to_little_endian(uint32_t v) { return std::endian::native == std::endian::little ? v : byte_swap(v); }

// Reads the PFM header "Pf <w> <h> <scale>" followed by exactly one whitespace byte.
struct PfmHeader {
  int64_t width = 0, height = 0;
  bool little_endian = true;
  size_t data_offset = 0;
};

PfmHeader parse_pfm_header(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != 'f' && bytes[1] != 'F'))
    fail(path, "not a PFM (expected \"Pf\" at the start)");
  if (bytes[1] == 'F') fail(path, "colour PFM (\"PF\"); a depth file is grayscale \"Pf\"");
  size_t pos = 2;
  auto skip_space = [&] {
    while (pos < bytes.size() && std::isspace(bytes[pos])) ++pos;
  };
  auto token = [&](const char* what) {
    skip_space();
    size_t start = pos;
    while (pos < bytes.size() && !std::isspace(bytes[pos]) && pos - start < 32) ++pos;
    if (pos == start || pos >= bytes.size()) fail(path, std::string("truncated header: missing ") + what);
    return std::string(bytes.begin() + start, bytes.begin() + pos);
  };
  auto integer = [&](const char* what) {
    std::string t = token(what);
    if (t.size() > 10 || !std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isdigit(c); }))
      fail(path, std::string("bad header: ") + what + " " + rastray::quoted(t) + " is not a positive integer");
    return std::stoll(t);
  };
  PfmHeader header;
  header.width = integer("width");
  header.height = integer("height");
  std::string scale_text = token("scale");
  char* end = nullptr;
  double scale = std::strtod(scale_text.c_str(), &end);
  if (*end != '\0' || !std::isfinite(scale) || scale == 0.0)
    fail(path, "bad header: scale " + rastray::quoted(scale_text) + " is not a non-zero number");
  header.little_endian = scale < 0;  // the sign of the scale gives the byte order; |scale| is ignored
  header.data_offset = pos + 1;  // exactly one whitespace byte ends the header
  check_size(path, header.width, header.height);
  return header;
}

}  // namespace

void check_depth_buffer(const std::filesystem::path& path, const DepthImage& depth) {
  if (depth.width <= 0 || depth.height <= 0 || depth.depth.size() != size_t(depth.width) * depth.height)
    throw std::invalid_argument(name_of(path) + ": depth buffer does not match " + std::to_string(depth.width) + "x" +
                                std::to_string(depth.height));
}
// A depth is a distance, +inf where nothing is hit (what rastray writes); NaN and -inf are no depth,
// and diff would otherwise count them silently as uncovered pixels.
void check_depth_values(const std::filesystem::path& path, const DepthImage& depth) {
  for (size_t i = 0; i < depth.depth.size(); ++i) {
    float v = depth.depth[i];
    if (std::isnan(v) || (std::isinf(v) && v < 0))
      fail(path, "pixel (" + std::to_string(i % size_t(depth.width)) + ", " + std::to_string(i / size_t(depth.width)) +
                     ") is " + (std::isnan(v) ? "NaN" : "-inf") + ", expected a depth (or +inf where nothing is hit)");
  }
}

std::vector<uint8_t> pfm_bytes(const std::filesystem::path& path, const DepthImage& depth) {
  check_depth_buffer(path, depth);
  std::string header = "Pf\n" + std::to_string(depth.width) + " " + std::to_string(depth.height) + "\n-1.0\n";
  std::vector<uint8_t> bytes(header.begin(), header.end());
  bytes.reserve(header.size() + size_t(depth.width) * depth.height * 4);
  for (int y = depth.height - 1; y >= 0; --y)  // PFM stores the bottom row first
    for (int x = 0; x < depth.width; ++x) {
      uint32_t bits = to_little_endian(std::bit_cast<uint32_t>(depth.depth[size_t(y) * depth.width + x]));
      const auto* b = reinterpret_cast<const uint8_t*>(&bits);
      bytes.insert(bytes.end(), b, b + 4);
    }
  return bytes;
}

void write_pfm(const std::filesystem::path& path, const DepthImage& depth) {
  std::vector<uint8_t> bytes = pfm_bytes(path, depth);
  write_file_atomically(path, bytes.data(), bytes.size());
}

DepthImage read_pfm(const std::filesystem::path& path) {
  std::vector<uint8_t> bytes = read_bytes(path);
  PfmHeader header = parse_pfm_header(path, bytes);
  size_t count = size_t(header.width) * size_t(header.height);
  size_t available = bytes.size() >= header.data_offset ? bytes.size() - header.data_offset : 0;
  if (available < count * 4)
    fail(path, "truncated: expected " + std::to_string(header.width) + "x" + std::to_string(header.height) +
                   " floats (" + std::to_string(count * 4) + " bytes), found " + std::to_string(available) + " bytes");
  DepthImage depth{int(header.width), int(header.height), std::vector<float>(count)};
  const uint8_t* data = bytes.data() + header.data_offset;
  for (int64_t row = 0; row < header.height; ++row) {
    int64_t y = header.height - 1 - row;  // file row 0 is the bottom image row
    for (int64_t x = 0; x < header.width; ++x) {
      uint32_t bits;
      std::memcpy(&bits, data + (size_t(row) * header.width + x) * 4, 4);
      bool swap = header.little_endian != (std::endian::native == std::endian::little);
      depth.depth[size_t(y) * header.width + x] = std::bit_cast<float>(swap ? byte_swap(bits) : bits);
    }
  }
  check_depth_values(path, depth);
  return depth;
}

}  // namespace rastray
