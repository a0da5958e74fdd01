#include "common/util/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "common/util/errors.h"

namespace rastray {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw InputError(path.string() + ": " + what);
}

// Closes the descriptor however the read ends.
struct FileDescriptor {
  int fd = -1;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  return "not a regular file";
}

}  // namespace

std::string byte_size_text(uint64_t bytes) {
  char text[64];
  if (bytes < 1024)
    std::snprintf(text, sizeof text, "%llu bytes", (unsigned long long)bytes);
  else if (bytes < (1ull << 20))
    std::snprintf(text, sizeof text, "%.1f KiB", bytes / 1024.0);
  else if (bytes < (1ull << 30))
    std::snprintf(text, sizeof text, "%.1f MiB", bytes / double(1ull << 20));
  else
    std::snprintf(text, sizeof text, "%.1f GiB", bytes / double(1ull << 30));
  return text;
}

std::string read_input_file(const std::filesystem::path& path, const std::string& kind, uint64_t max_bytes) {
  if (path.empty()) throw InputError("an empty file name, expected " + kind);
  // What is not a regular file is refused before it is opened (opening a device can have effects); O_NONBLOCK:
  // should it have been swapped for a FIFO since, opening must not wait for a writer, and fstat refuses it.
  struct stat before {};
  if (::stat(path.c_str(), &before) == 0 && !S_ISREG(before.st_mode))
    fail(path, "is " + kind_of(before.st_mode) + ", expected " + kind);
  FileDescriptor file;
  file.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (file.fd < 0) {
    if (errno == ENOENT || errno == ENOTDIR) fail(path, "no such file");
    fail(path, std::string("cannot be read (") + std::strerror(errno) + ")");
  }
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) fail(path, std::string("cannot be read (") + std::strerror(errno) + ")");
  if (!S_ISREG(info.st_mode)) fail(path, "is " + kind_of(info.st_mode) + ", expected " + kind);
  uint64_t size = uint64_t(info.st_size);
  if (size > max_bytes)
    fail(path,
         "is " + byte_size_text(size) + ", larger than the limit of " + byte_size_text(max_bytes) + " for " + kind);
  std::string bytes(size_t(size), '\0');
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::read(file.fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0) fail(path, std::string("cannot be read (") + std::strerror(errno) + ")");
    if (n == 0) break;  // shrank while we read: keep what is there
    done += size_t(n);
  }
  bytes.resize(done);
  return bytes;
}

std::optional<std::string> missing_or_unreadable(const std::filesystem::path& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) return "no such file";
    return std::string("cannot be read (") + std::strerror(errno) + ")";
  }
  if (!S_ISREG(info.st_mode)) return std::nullopt;  // the wrong kind of file: an error, not a loss
  int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::string("cannot be read (") + std::strerror(errno) + ")";
  ::close(fd);
  return std::nullopt;
}

}  // namespace rastray
