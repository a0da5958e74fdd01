#include "common/util/staging_folder.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <utility>

#include "common/util/errors.h"
#include "common/util/staging_recovery.h"

namespace rastray {

namespace {

std::string error_text(int error) { return std::strerror(error); }

// A folder that is not there or not ours to write is the user's path; anything else (a full disk) is not.
[[noreturn]] void fail_in(const std::filesystem::path& folder, const std::filesystem::path& target, int error) {
  std::string message = target.string() + ": cannot create file in " + folder.string() + ": " + error_text(error);
  if (error == ENOENT || error == ENOTDIR || error == EACCES || error == EPERM || error == EROFS)
    throw InputError(message);
  throw std::runtime_error(message);
}

FileId id_of(int fd) {
  struct stat st {};
  return ::fstat(fd, &st) == 0 ? FileId{uint64_t(st.st_dev), uint64_t(st.st_ino)} : FileId{};
}

// Unlinks every entry of the folder open as `fd` that is not a folder; false if one could not be removed.
bool unlink_files_in(int fd) {
  int listing = ::dup(fd);
  DIR* dir = listing >= 0 ? ::fdopendir(listing) : nullptr;
  if (!dir) {
    if (listing >= 0) ::close(listing);
    return false;
  }
  ::rewinddir(dir);
  bool all = true;
  while (dirent* e = ::readdir(dir)) {
    std::string name = e->d_name;
    if (name == "." || name == "..") continue;
    struct stat st {};
    if (::fstatat(fd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0) continue;
    if (S_ISDIR(st.st_mode) || ::unlinkat(fd, name.c_str(), 0) != 0) all = false;
  }
  ::closedir(dir);
  return all;
}

}  // namespace

void remove_area(int folder_fd, const std::string& name, int area_fd) {
  for (const char* sub : {"new", "old"}) {
    int fd = ::openat(area_fd, sub, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) continue;
    if (unlink_files_in(fd)) ::unlinkat(area_fd, sub, AT_REMOVEDIR);
    ::close(fd);
  }
  if (unlink_files_in(area_fd)) ::unlinkat(folder_fd, name.c_str(), AT_REMOVEDIR);
}

StagingFolder::StagingFolder(const std::filesystem::path& folder, const std::filesystem::path& target,
                             const std::vector<FileId>& inputs, bool sweep)
    : folder_(folder.empty() ? std::filesystem::path(".") : folder) {
  try {
    folder_fd_ = ::open(folder_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (folder_fd_ < 0) fail_in(folder_, target, errno);
    if (sweep) sweep_stale_staging(folder_, folder_fd_, inputs);
    create(target);
  } catch (...) {
    release();
    throw;
  }
}

void StagingFolder::create(const std::filesystem::path& target) {
  manifest_.uid = ::geteuid();
  manifest_.folder = id_of(folder_fd_);
  std::string name;
  while (true) {
    manifest_.token = random_token();
    name = kStagingPrefix + manifest_.token;
    if (::mkdirat(folder_fd_, name.c_str(), 0700) != 0) {
      if (errno == EEXIST) continue;
      fail_in(folder_, target, errno);
    }
    area_ = folder_ / name;
    area_fd_ = ::openat(folder_fd_, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    // Another run's sweep removes an empty area whose lock it can take (one killed as it was made): if it
    // took this one between mkdirat and flock, the name is gone or another's; then make another.
    struct stat named {};
    manifest_.area = id_of(area_fd_);
    if (area_fd_ >= 0 && ::flock(area_fd_, LOCK_EX) == 0 &&
        ::fstatat(folder_fd_, name.c_str(), &named, AT_SYMLINK_NOFOLLOW) == 0 &&
        FileId{uint64_t(named.st_dev), uint64_t(named.st_ino)} == manifest_.area)
      break;
    if (area_fd_ >= 0) ::close(area_fd_);
    area_fd_ = -1;
    area_.clear();
  }
  write_manifest(manifest_);
  for (auto [sub, fd] : {std::pair{"new", &new_fd_}, std::pair{"old", &old_fd_}}) {
    if (::mkdirat(area_fd_, sub, 0700) != 0) fail_in(folder_, target, errno);
    *fd = ::openat(area_fd_, sub, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (*fd < 0) fail_in(folder_, target, errno);
  }
}

// The manifest is written whole beside the old one and renamed over it: a reader sees one or the other.
void StagingFolder::write_manifest(const StagingManifest& m) {
  const std::string text = manifest_text(m);
  int fd = ::openat(area_fd_, "manifest.next", O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0600);
  bool written = fd >= 0 && ::write(fd, text.data(), text.size()) == ssize_t(text.size()) && ::fsync(fd) == 0;
  int error = errno;
  if (fd >= 0) ::close(fd);
  if (!written || ::renameat(area_fd_, "manifest.next", area_fd_, kManifestName) != 0)
    throw std::runtime_error(folder_.string() +
                             ": cannot write in its staging folder: " + error_text(written ? errno : error));
}

void StagingFolder::mark_committing(const std::vector<StagedFile>& files) {
  StagingManifest m = manifest_;
  m.committing = true;
  for (StagedFile f : files) {
    struct stat st {};
    if (::fstatat(new_fd_, f.name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0)
      throw std::runtime_error(folder_.string() + "/" + f.name + ": its staged file is gone");
    f.size = uint64_t(st.st_size);
    f.ino = uint64_t(st.st_ino);
    m.files.push_back(f);
  }
  write_manifest(m);
  std::string from = kStagingPrefix + m.token, to = kCommittingPrefix + m.token;
  if (::renameat(folder_fd_, from.c_str(), folder_fd_, to.c_str()) != 0)
    throw std::runtime_error(folder_.string() + ": cannot start moving the new files in: " + error_text(errno));
  manifest_ = m;
  area_ = folder_ / to;
}

StagingFolder::~StagingFolder() { release(); }

void StagingFolder::release() {
  if (area_fd_ >= 0 && !area_.empty()) remove_area(folder_fd_, area_.filename().string(), area_fd_);
  for (int fd : {new_fd_, old_fd_, area_fd_, folder_fd_})  // the lock goes with area_fd_, after the area is gone
    if (fd >= 0) ::close(fd);
  new_fd_ = old_fd_ = area_fd_ = folder_fd_ = -1;
}

}  // namespace rastray
