#include "common/image/image_decoder.h"

#include <stb/stb_image.h>
#include <memory>

#include "common/util/errors.h"
#include "common/util/line_tokenizer.h"
#include "common/util/reply_format.h"

namespace rastray {

DecodedImage decode_image_here(const uint8_t* data, size_t size, int channels) {
  DecodedImage out;
  if (size > size_t(INT32_MAX)) {
    out.failure = "more than 2 GiB of image data";
    return out;
  }
  int w = 0, h = 0, in_file = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(stbi_load_from_memory(data, int(size), &w, &h, &in_file, channels),
                                                   stbi_image_free);
  if (!pixels) {
    const char* why = stbi_failure_reason();
    out.failure = why && *why ? why : "no reason given";
    return out;
  }
  out.width = w;
  out.height = h;
  out.channels = channels;
  out.pixels.assign(pixels.get(), pixels.get() + size_t(w) * size_t(h) * size_t(channels));
  return out;
}

void write_image_reply(int fd, const DecodedImage& image) {
  if (!image.failure.empty()) return write_text_reply(fd, ReplyKind::DecodeFailure, image.failure);
  ReplyWriter w(fd, ReplyKind::Image);
  w.u32(uint32_t(image.width));
  w.u32(uint32_t(image.height));
  w.u32(uint32_t(image.channels));
  w.array(image.pixels);
  w.finish();
}

DecodedImage read_image_reply(std::string_view reply, int channels) {
  ReplyReader r(reply);
  ReplyKind kind = r.header();
  DecodedImage out;
  if (kind == ReplyKind::InputError) throw InputError(printable(r.text(kMaxReplyText, "the message")));
  if (kind == ReplyKind::DecodeFailure) {
    out.failure = printable(r.text(kMaxReplyText, "the decoder's reason"));
    r.expect_end();
    if (out.failure.empty()) out.failure = "no reason given";
    return out;
  }
  if (kind != ReplyKind::Image) throw BadReply("not an image reply");
  uint32_t w = r.u32("the width"), h = r.u32("the height"), c = r.u32("the channels");
  if (w == 0 || h == 0 || w > (1u << 28) || h > (1u << 28) || uint64_t(w) * h > (1ull << 28))
    throw BadReply("an image of " + std::to_string(w) + "x" + std::to_string(h));
  if (c != uint32_t(channels)) throw BadReply(std::to_string(c) + " channels, expected " + std::to_string(channels));
  out.width = int(w);
  out.height = int(h);
  out.channels = int(c);
  out.pixels = r.array<uint8_t>(uint64_t(w) * h * c, "the pixels");
  r.expect_end();
  return out;
}

DecodedImage decode_image_in_child(const std::filesystem::path& path, int channels, const ChildLimits& limits) {
  ChildPath child = child_path(path);
  ChildRun run = run_sandboxed(importer_executable(), {"image", child.open.string(), std::to_string(channels)}, limits,
                               kMaxImageReplyBytes);
  auto failed = [&](const std::string& why) {
    return InputError(path.string() + ": the image decoder (stb_image) failed on it: " + why);
  };
  if (run.end != ChildRun::End::Exited || run.exit_code != 0) throw failed(child_failure(run, limits));
  try {
    return read_image_reply(run.reply, channels);
  } catch (const BadReply& e) {
    throw failed("a malformed reply (" + printable(e.what()) + ")");
  } catch (const InputError& e) {
    throw InputError(child.shown(e.what()));
  }
}

}  // namespace rastray
