#include "common/util/reply_format.h"

#include <unistd.h>
#include <cerrno>

namespace rastray {

std::string_view ReplyReader::take(size_t n, const char* what) {
  if (n > rest_.size()) throw BadReply(std::string(what) + ": the reply ends early");
  std::string_view out = rest_.substr(0, n);
  rest_.remove_prefix(n);
  return out;
}

uint32_t ReplyReader::u32(const char* what) {
  uint32_t v;
  std::memcpy(&v, take(sizeof v, what).data(), sizeof v);
  return v;
}

uint64_t ReplyReader::u64(const char* what) {
  uint64_t v;
  std::memcpy(&v, take(sizeof v, what).data(), sizeof v);
  return v;
}

ReplyKind ReplyReader::header() {
  if (rest_.empty()) throw BadReply("no reply");
  if (u32("the reply's magic number") != kReplyMagic) throw BadReply("the reply does not start as one");
  if (uint32_t v = u32("the reply's version"); v != kReplyVersion)
    throw BadReply("a reply of version " + std::to_string(v) + ", expected " + std::to_string(kReplyVersion));
  uint32_t kind = u32("the reply's kind");
  if (kind < uint32_t(ReplyKind::Mesh) || kind > uint32_t(ReplyKind::DecodeFailure))
    throw BadReply("a reply of unknown kind " + std::to_string(kind));
  return ReplyKind(kind);
}

uint64_t ReplyReader::count(uint64_t limit, uint64_t element_bytes, const char* what) {
  uint64_t n = u64(what);
  if (n > limit)
    throw BadReply(std::string(what) + ": " + std::to_string(n) + ", over the limit of " + std::to_string(limit));
  if (element_bytes > 0 && n > rest_.size() / element_bytes)
    throw BadReply(std::string(what) + ": " + std::to_string(n) + ", more than the reply holds");
  return n;
}

std::string ReplyReader::text(uint32_t max_length, const char* what) {
  uint32_t n = u32(what);
  if (n > max_length) throw BadReply(std::string(what) + ": a text of " + std::to_string(n) + " bytes");
  return std::string(take(n, what));
}

void ReplyReader::expect_end() const {
  if (!rest_.empty()) throw BadReply(std::to_string(rest_.size()) + " bytes after the reply's last field");
}

ReplyWriter::ReplyWriter(int fd, ReplyKind kind) : fd_(fd) {
  u32(kReplyMagic);
  u32(kReplyVersion);
  u32(uint32_t(kind));
}

void ReplyWriter::text(std::string_view s) {
  s = s.substr(0, kMaxReplyText);
  u32(uint32_t(s.size()));
  bytes(s.data(), s.size());
}

namespace {
void write_all(int fd, const char* data, size_t size) {
  size_t done = 0;
  while (done < size) {
    ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("the reply pipe cannot be written");
    done += size_t(n);
  }
}
}  // namespace

// Small fields gather in the buffer; a large array goes straight to the pipe (no second copy of it).
void ReplyWriter::bytes(const void* data, size_t size) {
  if (size >= (64u << 10)) {
    finish();
    write_all(fd_, static_cast<const char*>(data), size);
    return;
  }
  buffer_.append(static_cast<const char*>(data), size);
  if (buffer_.size() >= (64u << 10)) finish();
}

void ReplyWriter::finish() {
  write_all(fd_, buffer_.data(), buffer_.size());
  buffer_.clear();
}

void write_text_reply(int fd, ReplyKind kind, std::string_view text) {
  ReplyWriter w(fd, kind);
  w.text(text);
  w.finish();
}

}  // namespace rastray
