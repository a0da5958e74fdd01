// The small binary format rastray-import replies in (sandboxed_child.h): a header (magic, version, kind),
// then the kind's fields: integers, arrays of plain numbers and length-prefixed texts, in the machine's byte
// order (the parent and the child are the same build). The reader is written for a child that may be
// broken or hostile: every count is checked against its limit and against the bytes actually received
// before anything is allocated, and every read stays inside the reply.
#pragma once
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rastray {

inline constexpr uint32_t kReplyMagic = 0x49525352;  // "RSRI" in memory on a little-endian machine
inline constexpr uint32_t kReplyVersion = 1;

enum class ReplyKind : uint32_t {
  Mesh = 1,  // mesh_reply.h
  Image = 2,  // image_decoder.h
  InputError = 3,  // one text: the whole one-line message, naming the file
  DecodeFailure = 4,  // one text: why the image decoder refused the bytes
};

// A reply that does not follow the format: the parent treats it like a crash of the child.
struct BadReply : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ReplyReader {
 public:
  explicit ReplyReader(std::string_view bytes) : rest_(bytes) {}
  // The header: magic, version, and the kind (one of ReplyKind, else BadReply).
  ReplyKind header();
  uint32_t u32(const char* what);
  uint64_t u64(const char* what);
  // A count of at most `limit` elements; `element_bytes` each must still be in the reply.
  uint64_t count(uint64_t limit, uint64_t element_bytes, const char* what);
  // `count` values of T (a plain number type or a struct of them), after checking the bytes are there.
  template <class T>
  std::vector<T> array(uint64_t count, const char* what) {
    if (count > rest_.size() / sizeof(T)) throw BadReply(std::string(what) + ": the reply ends early");
    std::vector<T> out(static_cast<size_t>(count));
    if (count) std::memcpy(out.data(), rest_.data(), size_t(count) * sizeof(T));
    rest_.remove_prefix(size_t(count) * sizeof(T));
    return out;
  }
  // A text of at most max_length bytes.
  std::string text(uint32_t max_length, const char* what);
  // Throws when bytes are left after the last field.
  void expect_end() const;

 private:
  std::string_view take(size_t n, const char* what);
  std::string_view rest_;
};

// Writes a reply to a file descriptor (the child's pipe), buffered; finish() flushes. Throws
// std::runtime_error when the pipe cannot be written.
class ReplyWriter {
 public:
  ReplyWriter(int fd, ReplyKind kind);
  void u32(uint32_t v) { bytes(&v, sizeof v); }
  void u64(uint64_t v) { bytes(&v, sizeof v); }
  template <class T>
  void array(const std::vector<T>& values) {
    bytes(values.data(), values.size() * sizeof(T));
  }
  void text(std::string_view s);
  void bytes(const void* data, size_t size);
  void finish();

 private:
  int fd_;
  std::string buffer_;
};

// The whole reply of a child that refused its input: ReplyKind::InputError or DecodeFailure with one text.
void write_text_reply(int fd, ReplyKind kind, std::string_view text);

// Texts longer than this are cut by the writer (a path is at most 4096 bytes on Linux).
inline constexpr uint32_t kMaxReplyText = 8192;

}  // namespace rastray
