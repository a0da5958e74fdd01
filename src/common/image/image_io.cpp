// PNG through stb_image / stb_image_write, depth through PFM (own code) and EXR (tinyexr).
// The libraries are linked as system libraries, so no *_IMPLEMENTATION defines here.
#include "common/image/image_io.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#include <tinyexr.h>

#include "common/util/errors.h"
#include "common/image/exr_header_check.h"
#include "common/util/output_set.h"
#include "common/image/png_header_check.h"
#include "common/util/line_tokenizer.h"  // printable, quoted: stb names unknown chunks by raw bytes, PFM headers can hold any

namespace rastray {

// ---------------------------------------------------------------- Image8

Image8::Image8(int w, int h, glm::u8vec3 fill) : width(w), height(h), rgb(size_t(w) * h * 3) {
  for (size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill.r;
    rgb[i + 1] = fill.g;
    rgb[i + 2] = fill.b;
  }
}

glm::u8vec3 Image8::get(int x, int y) const {
  size_t o = offset(x, y);
  return {rgb[o], rgb[o + 1], rgb[o + 2]};
}

void Image8::set(int x, int y, glm::u8vec3 c) {
  if (!contains(x, y)) return;
  size_t o = offset(x, y);
  rgb[o] = c.r;
  rgb[o + 1] = c.g;
  rgb[o + 2] = c.b;
}

void Image8::fill_rect(int x, int y, int w, int h, glm::u8vec3 c) {
  int x0 = std::max(x, 0), y0 = std::max(y, 0);
  int x1 = std::min(x + w, width), y1 = std::min(y + h, height);
  for (int py = y0; py < y1; ++py)
    for (int px = x0; px < x1; ++px) set(px, py, c);
}

void Image8::blit(const Image8& src, int x, int y) {
  int x0 = std::max(0, -x), y0 = std::max(0, -y);
  int x1 = std::min(src.width, width - x), y1 = std::min(src.height, height - y);
  if (x1 <= x0) return;
  for (int sy = y0; sy < y1; ++sy)
    std::memcpy(&rgb[offset(x + x0, y + sy)], &src.rgb[src.offset(x0, sy)], size_t(x1 - x0) * 3);
}

// ---------------------------------------------------------------- sRGB

namespace {

// IEC 61966-2-1 by its formula: a linear segment near black, then a 1/2.4 power curve; rounded to 8 bits.
uint8_t srgb_encode_by_formula(float linear) {
  if (!(linear > 0.0f)) return 0;  // also catches NaN
  if (linear >= 1.0f) return 255;
  double c = linear <= 0.0031308f ? 12.92 * linear : 1.055 * std::pow(double(linear), 1.0 / 2.4) - 0.055;
  return uint8_t(std::lround(c * 255.0));
}

// The 255 decision points of the formula: step[k] is the smallest float that encodes to k + 1 or more.
// Found by bisection on the float's bit pattern (the formula is monotonic), so a lookup gives exactly the
// formula's byte for every float, at 8 comparisons instead of a pow (a 512x512 frame: 786 k of them).
std::array<float, 255> srgb_steps() {
  std::array<float, 255> step{};
  for (int k = 0; k < 255; ++k) {
    uint32_t lo = 0, hi = std::bit_cast<uint32_t>(1.0f);  // encode(lo) <= k < k + 1 <= encode(hi)
    while (hi - lo > 1) {
      uint32_t mid = lo + (hi - lo) / 2;
      if (srgb_encode_by_formula(std::bit_cast<float>(mid)) > k) hi = mid;
      else lo = mid;
    }
    step[k] = std::bit_cast<float>(hi);
  }
  return step;
}

}  // namespace

uint8_t srgb_encode(float linear) {
  static const std::array<float, 255> steps = srgb_steps();  // a constant, computed once on first use
  if (!(linear > 0.0f)) return 0;  // also catches NaN
  if (linear >= 1.0f) return 255;
  return uint8_t(std::upper_bound(steps.begin(), steps.end(), linear) - steps.begin());
}

float srgb_decode(uint8_t encoded) {
  double c = encoded / 255.0;
  return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

Image8 encode_srgb(int width, int height, const std::vector<glm::vec3>& linear_rgb) {
  if (width < 0 || height < 0 || linear_rgb.size() != size_t(width) * height)
    throw std::invalid_argument("encode_srgb: colour buffer does not match " + std::to_string(width) + "x" +
                                std::to_string(height));
  Image8 image(width, height);
  for (size_t i = 0; i < size_t(width) * height; ++i)
    for (int c = 0; c < 3; ++c) image.rgb[i * 3 + c] = srgb_encode(linear_rgb[i][c]);
  return image;
}

Image8 encode_srgb(const FrameBuffer& fb) { return encode_srgb(fb.width, fb.height, fb.color); }

Image8 drop_alpha(const ImageRGBA8& image) {
  Image8 out(image.width, image.height);
  for (size_t i = 0; i < size_t(image.width) * image.height; ++i)
    for (int c = 0; c < 3; ++c) out.rgb[i * 3 + c] = image.rgba[i * 4 + c];
  return out;
}

DepthImage depth_image(const FrameBuffer& fb) { return {fb.width, fb.height, fb.depth}; }

// ---------------------------------------------------------------- files

namespace {

std::string name_of(const std::filesystem::path& path) { return path.string(); }

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw InputError(name_of(path) + ": " + what);
}

std::vector<uint8_t> read_bytes(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(path, "is a folder, expected a file");
  // A FIFO or device (/dev/zero, /dev/stdin) would block or never end: only regular files are read,
  // and none larger than the largest image accepted could need.
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    fail(path, "is not a regular file (a device, FIFO or socket), expected an image file");
  if (std::uintmax_t size = std::filesystem::file_size(path, ec); !ec && size > (kMaxImagePixels * 16 + (1u << 20)))
    fail(path, "is " + std::to_string(size) + " bytes, larger than any image accepted");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot open: ") + std::strerror(errno));
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) fail(path, "read error");
  return bytes;
}

void check_size(const std::filesystem::path& path, int64_t width, int64_t height) {
  // Each side before the product: 2^32 x 2^32 is 2^64, which wraps to 0 in 64 bits. With both sides
  // at most 2^28 the product is at most 2^56 and exact.
  bool sides_fit = width > 0 && height > 0 && uint64_t(width) <= kMaxImagePixels && uint64_t(height) <= kMaxImagePixels;
  if (!sides_fit || uint64_t(width) * uint64_t(height) > kMaxImagePixels)
    fail(path, "absurd image size " + std::to_string(width) + "x" + std::to_string(height) +
                   " (at most 2^28 pixels)");
}

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, const void* data, size_t size) {
  OutputSet set;
  set.add(path, data, size);
  set.commit();
}

// ---------------------------------------------------------------- PNG

namespace {

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
}

std::vector<uint8_t> encode_png(int width, int height, int channels, const uint8_t* pixels, size_t size) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("cannot write an empty image as PNG");
  if (size != size_t(width) * height * channels)
    throw std::invalid_argument("PNG: pixel buffer does not match the image size");
  std::vector<uint8_t> encoded;
  if (!stbi_write_png_to_func(append_bytes, &encoded, width, height, channels, pixels, width * channels))
    throw std::runtime_error("PNG encoding failed");
  return encoded;
}

}  // namespace

std::vector<uint8_t> png_bytes(const Image8& image) {
  return encode_png(image.width, image.height, 3, image.rgb.data(), image.rgb.size());
}

void write_png(const std::filesystem::path& path, const Image8& image) {
  std::vector<uint8_t> bytes = png_bytes(image);
  write_file_atomically(path, bytes.data(), bytes.size());
}

void write_png(const std::filesystem::path& path, const ImageRGBA8& image) {
  std::vector<uint8_t> bytes = encode_png(image.width, image.height, 4, image.rgba.data(), image.rgba.size());
  write_file_atomically(path, bytes.data(), bytes.size());
}

void write_png(const std::filesystem::path& path, int width, int height,
               const std::vector<glm::vec3>& linear_rgb) {
  write_png(path, encode_srgb(width, height, linear_rgb));
}

ImageRGBA8 read_png(const std::filesystem::path& path) {
  std::vector<uint8_t> bytes = read_bytes(path);
  static constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0)
    fail(path, "not a PNG (no PNG signature)");
  if (bytes.size() > size_t(INT32_MAX)) fail(path, "file too large");
  // Chunks that claim more bytes than the file holds would make stb allocate what they claim.
  if (std::string problem = png_structure_problem(bytes.data(), bytes.size()); !problem.empty()) fail(path, problem);
  int w = 0, h = 0, channels = 0;
  // Read the header first so an absurd size is refused before stb allocates.
  if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels))
    fail(path, "not a PNG or unreadable (stb: " + printable(stbi_failure_reason()) + ")");
  check_size(path, w, h);
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels, 4), stbi_image_free);
  if (!pixels) fail(path, "not a PNG or unreadable (stb: " + printable(stbi_failure_reason()) + ")");
  ImageRGBA8 image{w, h, {}};
  image.rgba.assign(pixels.get(), pixels.get() + size_t(w) * h * 4);
  return image;
}

// ---------------------------------------------------------------- PFM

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
  header.data_offset = pos + 1;      // exactly one whitespace byte ends the header
  check_size(path, header.width, header.height);
  return header;
}

void check_depth_buffer(const std::filesystem::path& path, const DepthImage& depth) {
  if (depth.width <= 0 || depth.height <= 0 || depth.depth.size() != size_t(depth.width) * depth.height)
    throw std::invalid_argument(name_of(path) + ": depth buffer does not match " + std::to_string(depth.width) +
                                "x" + std::to_string(depth.height));
}
// A depth is a distance, +inf where nothing is hit (what rastray writes); NaN and -inf are no depth,
// and diff would otherwise count them silently as uncovered pixels.
void check_depth_values(const std::filesystem::path& path, const DepthImage& depth) {
  for (size_t i = 0; i < depth.depth.size(); ++i) {
    float v = depth.depth[i];
    if (std::isnan(v) || (std::isinf(v) && v < 0))
      fail(path, "pixel (" + std::to_string(i % size_t(depth.width)) + ", " + std::to_string(i / size_t(depth.width)) + ") is " +
                     (std::isnan(v) ? "NaN" : "-inf") + ", expected a depth (or +inf where nothing is hit)");
  }
}
}  // namespace

namespace {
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
}  // namespace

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
                   " floats (" + std::to_string(count * 4) + " bytes), found " + std::to_string(available) +
                   " bytes");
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

// ---------------------------------------------------------------- EXR

namespace {

std::string exr_message(int code, const char* err) {
  std::string message = err ? err : ("tinyexr error " + std::to_string(code));
  if (err) FreeEXRErrorMessage(err);
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back()))) message.pop_back();
  for (char& c : message) if (c == '\n' || c == '\r') c = ' ';  // tinyexr joins messages with newlines: keep one line
  return message;
}

int pick_depth_channel(const EXRHeader& header) {
  for (const char* wanted : {"Z", "R", "Y"})
    for (int c = 0; c < header.num_channels; ++c)
      if (std::strcmp(header.channels[c].name, wanted) == 0) return c;
  return header.num_channels == 1 ? 0 : -1;
}

}  // namespace

namespace {
std::vector<uint8_t> exr_bytes(const std::filesystem::path& path, const DepthImage& depth) {
  check_depth_buffer(path, depth);
  EXRHeader header;
  InitEXRHeader(&header);
  EXRChannelInfo channel{};
  std::strcpy(channel.name, "Z");  // the OpenEXR name for depth
  int pixel_type = TINYEXR_PIXELTYPE_FLOAT;  // full float: +inf and every bit preserved
  header.num_channels = 1;
  header.channels = &channel;
  header.pixel_types = &pixel_type;
  header.requested_pixel_types = &pixel_type;
  header.compression_type = TINYEXR_COMPRESSIONTYPE_ZIP;  // lossless

  EXRImage image;
  InitEXRImage(&image);
  const float* planes[1] = {depth.depth.data()};
  image.images = reinterpret_cast<unsigned char**>(const_cast<float**>(planes));
  image.num_channels = 1;
  image.width = depth.width;
  image.height = depth.height;

  unsigned char* memory = nullptr;
  const char* err = nullptr;
  size_t size = SaveEXRImageToMemory(&image, &header, &memory, &err);
  if (size == 0) throw std::runtime_error(name_of(path) + ": EXR encoding failed: " + exr_message(0, err));
  std::unique_ptr<unsigned char, void (*)(void*)> owned(memory, std::free);
  return std::vector<uint8_t>(memory, memory + size);
}
}  // namespace

void write_exr(const std::filesystem::path& path, const DepthImage& depth) {
  std::vector<uint8_t> bytes = exr_bytes(path, depth);
  write_file_atomically(path, bytes.data(), bytes.size());
}

DepthImage read_exr(const std::filesystem::path& path) {
  std::vector<uint8_t> bytes = read_bytes(path);
  EXRVersion version;
  if (int code = ParseEXRVersionFromMemory(&version, bytes.data(), bytes.size()); code != TINYEXR_SUCCESS)
    fail(path, "not an EXR or unreadable (tinyexr error " + std::to_string(code) + ")");
  if (version.multipart || version.non_image) fail(path, "multi-part or deep EXR is not supported");
  // Attributes tinyexr would read past the end of (fuzz_exr found them): refused first.
  if (std::string problem = exr_header_problem(bytes.data(), bytes.size()); !problem.empty()) fail(path, problem);

  EXRHeader header;
  InitEXRHeader(&header);
  std::unique_ptr<EXRHeader, int (*)(EXRHeader*)> header_guard(&header, FreeEXRHeader);
  const char* err = nullptr;
  if (int code = ParseEXRHeaderFromMemory(&header, &version, bytes.data(), bytes.size(), &err);
      code != TINYEXR_SUCCESS)
    fail(path, "bad EXR header (" + exr_message(code, err) + ")");
  if (header.tiled) fail(path, "tiled EXR is not supported");
  // tinyexr 1.0.1's PIZ decoder copies the chunk's bitmap without checking it is in the file: a
  // 488-byte file made it read past a heap buffer (fuzz_exr). rastray writes ZIP.
  if (header.compression_type == TINYEXR_COMPRESSIONTYPE_PIZ)
    fail(path, "PIZ-compressed EXR is not supported (its decoder is not safe on damaged files); save it with ZIP or no compression");
  int64_t width = int64_t(header.data_window.max_x) - header.data_window.min_x + 1;
  int64_t height = int64_t(header.data_window.max_y) - header.data_window.min_y + 1;
  check_size(path, width, height);
  int channel = pick_depth_channel(header);
  if (channel < 0) fail(path, "no depth channel (expected \"Z\", \"R\" or a single channel)");
  // tinyexr allocates and fills every channel before it finds the data missing: a 325-byte file
  // claiming 4390786x10 pixels took 6 s and 700 MB (fuzz_exr). EXR's codecs compress at most about
  // 1400:1 (zlib's 1032:1, times 4/3 for PXR24), so pixel data over 4096 times the file's size cannot
  // be there; and all channels together are held to 2^29 values (2 GiB as floats).
  uint64_t values = 0, stored_bytes = 0;
  for (int c = 0; c < header.num_channels; ++c) {
    values += uint64_t(width) * uint64_t(height);
    stored_bytes += uint64_t(width) * uint64_t(height) * (header.pixel_types[c] == TINYEXR_PIXELTYPE_HALF ? 2 : 4);
  }
  if (stored_bytes > 4096 * uint64_t(bytes.size()))
    fail(path, std::to_string(width) + "x" + std::to_string(height) + " pixels in " + std::to_string(header.num_channels) +
                   " channel(s) cannot be held by " + std::to_string(bytes.size()) + " bytes (truncated or corrupt EXR)");
  if (values > 2 * kMaxImagePixels)
    fail(path, std::to_string(header.num_channels) + " channels of " + std::to_string(width) + "x" + std::to_string(height) +
                   " pixels, more than the 2^29 values rastray reads from one EXR");
  for (int c = 0; c < header.num_channels; ++c)
    if (header.pixel_types[c] == TINYEXR_PIXELTYPE_HALF) header.requested_pixel_types[c] = TINYEXR_PIXELTYPE_FLOAT;

  EXRImage image;
  InitEXRImage(&image);
  // tinyexr 1.0.1 sets num_channels only on success, and on a decoding error frees that many channel
  // buffers: set it first, or a corrupt file leaks them (found by tests/fuzz/fuzz_exr).
  image.num_channels = header.num_channels;
  if (int code = LoadEXRImageFromMemory(&image, &header, bytes.data(), bytes.size(), &err); code != TINYEXR_SUCCESS)
    fail(path, "unreadable EXR data (" + exr_message(code, err) + ")");
  std::unique_ptr<EXRImage, int (*)(EXRImage*)> image_guard(&image, FreeEXRImage);
  if (int64_t(image.width) != width || int64_t(image.height) != height || !image.images)
    fail(path, "EXR data does not match its header");

  DepthImage depth{image.width, image.height, std::vector<float>(size_t(width) * height)};
  const unsigned char* plane = image.images[channel];
  if (header.requested_pixel_types[channel] == TINYEXR_PIXELTYPE_UINT) {
    const auto* values = reinterpret_cast<const uint32_t*>(plane);
    for (size_t i = 0; i < depth.depth.size(); ++i) depth.depth[i] = float(values[i]);
  } else {
    std::memcpy(depth.depth.data(), plane, depth.depth.size() * sizeof(float));
  }
  check_depth_values(path, depth);
  return depth;
}

// ---------------------------------------------------------------- by extension

std::vector<uint8_t> depth_bytes(const std::filesystem::path& path, const DepthImage& depth) {
  std::string ext = lower_extension(path);
  if (ext == ".pfm") return pfm_bytes(path, depth);
  if (ext == ".exr") return exr_bytes(path, depth);
  fail(path, "unknown depth format \"" + ext + "\" (expected .pfm or .exr)");
}

void write_depth(const std::filesystem::path& path, const DepthImage& depth) {
  std::vector<uint8_t> bytes = depth_bytes(path, depth);
  write_file_atomically(path, bytes.data(), bytes.size());
}

DepthImage read_depth(const std::filesystem::path& path) {
  std::string ext = lower_extension(path);
  if (ext == ".pfm") return read_pfm(path);
  if (ext == ".exr") return read_exr(path);
  fail(path, "unknown depth format \"" + ext + "\" (expected .pfm or .exr)");
}

}  // namespace rastray
