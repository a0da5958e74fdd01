// EXR depth files through tinyexr (linked as a system library): one FLOAT channel "Z".
#include <tinyexr.h>
#include <cstring>
#include <memory>
#include <string>

#include "common/image/depth_file.h"
#include "common/image/exr_header_check.h"
#include "common/image/file_bytes.h"

namespace rastray {

namespace {

std::string exr_message(int code, const char* err) {
  std::string message = err ? err : ("tinyexr error " + std::to_string(code));
  if (err) FreeEXRErrorMessage(err);
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back()))) message.pop_back();
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';  // tinyexr joins messages with newlines: keep one line
  return message;
}

int pick_depth_channel(const EXRHeader& header) {
  for (const char* wanted : {"Z", "R", "Y"})
    for (int c = 0; c < header.num_channels; ++c)
      if (std::strcmp(header.channels[c].name, wanted) == 0) return c;
  return header.num_channels == 1 ? 0 : -1;
}

}  // namespace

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
  if (int code = ParseEXRHeaderFromMemory(&header, &version, bytes.data(), bytes.size(), &err); code != TINYEXR_SUCCESS)
    fail(path, "bad EXR header (" + exr_message(code, err) + ")");
  if (header.tiled) fail(path, "tiled EXR is not supported");
  // tinyexr 1.0.1's PIZ decoder copies the chunk's bitmap without checking it is in the file: a
  // 488-byte file made it read past a heap buffer (fuzz_exr). rastray writes ZIP.
  if (header.compression_type == TINYEXR_COMPRESSIONTYPE_PIZ)
    fail(path,
         "PIZ-compressed EXR is not supported (its decoder is not safe on damaged files); save it with ZIP or no "
         "compression");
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
    fail(path, std::to_string(width) + "x" + std::to_string(height) + " pixels in " +
                   std::to_string(header.num_channels) + " channel(s) cannot be held by " +
                   std::to_string(bytes.size()) + " bytes (truncated or corrupt EXR)");
  if (values > 2 * kMaxImagePixels)
    fail(path, std::to_string(header.num_channels) + " channels of " + std::to_string(width) + "x" +
                   std::to_string(height) + " pixels, more than the 2^29 values rastray reads from one EXR");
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

}  // namespace rastray
