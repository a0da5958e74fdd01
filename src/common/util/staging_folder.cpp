#include "common/util/staging_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <utility>
#include <vector>

#include "common/util/errors.h"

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

// `.NAME.tmp-PID-HEX`, as earlier versions named a file being written: the PID, or 0 when it is not one.
pid_t old_temporary_pid(const std::string& name) {
  size_t tag = name.rfind(".tmp-");
  if (name.size() < 2 || name[0] != '.' || tag == std::string::npos || tag == 0) return 0;
  size_t dash = name.find('-', tag + 5);
  if (dash == std::string::npos || dash == tag + 5 || dash + 1 == name.size()) return 0;
  for (size_t i = tag + 5; i < dash; ++i)
    if (name[i] < '0' || name[i] > '9') return 0;
  return pid_t(std::stol(name.substr(tag + 5, dash - tag - 5)));
}

// The area at `path` belongs to a run that is gone when its lock can be taken.
bool is_abandoned(const std::filesystem::path& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return false;
  bool unlocked = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);  // a run that created it just now retries if it finds it gone (see the constructor)
  return unlocked;
}

// A commit killed half-way: its new/ holds the files not moved yet, each complete. Moves them in and
// removes the files it lists as stale, as the commit would have.
void finish_commit(const std::filesystem::path& folder, const std::filesystem::path& area) {
  int folder_fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  int new_fd = ::open((area / "new").c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  std::error_code ec;
  if (folder_fd >= 0 && new_fd >= 0) {
    for (std::filesystem::directory_iterator it(area / "new", ec), end; !ec && it != end; it.increment(ec)) {
      std::string name = it->path().filename().string();
      struct stat st {};
      if (::fstatat(folder_fd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISDIR(st.st_mode))
        ::renameat(new_fd, name.c_str(), folder_fd, name.c_str());
    }
    std::ifstream stale(area / "stale");
    for (std::string name; std::getline(stale, name);) {
      struct stat st {};
      if (!name.empty() && name.find('/') == std::string::npos &&
          ::fstatat(folder_fd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && !S_ISDIR(st.st_mode))
        ::unlinkat(folder_fd, name.c_str(), 0);
    }
  }
  if (new_fd >= 0) ::close(new_fd);
  if (folder_fd >= 0) ::close(folder_fd);
}

}  // namespace

void sweep_stale_staging(const std::filesystem::path& folder) {
  std::error_code ec;
  std::vector<std::filesystem::path> stale;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::string name = it->path().filename().string();
    std::filesystem::file_status status = it->symlink_status(ec);
    if (ec) continue;
    bool ours = name.rfind(kStagingPrefix, 0) == 0 || name.rfind(kCommittingPrefix, 0) == 0;
    if (ours && std::filesystem::is_directory(status) && is_abandoned(it->path())) {
      if (name.rfind(kCommittingPrefix, 0) == 0) finish_commit(folder, it->path());
      stale.push_back(it->path());
    } else if (pid_t pid = old_temporary_pid(name);
               pid > 0 && std::filesystem::is_regular_file(status) && ::kill(pid, 0) != 0 && errno == ESRCH)
      stale.push_back(it->path());
  }
  for (const std::filesystem::path& p : stale) std::filesystem::remove_all(p, ec);
}

StagingFolder::StagingFolder(const std::filesystem::path& folder, const std::filesystem::path& target)
    : folder_(folder.empty() ? std::filesystem::path(".") : folder) {
  try {
    create(target);
  } catch (...) {
    release();
    throw;
  }
}

void StagingFolder::create(const std::filesystem::path& target) {
  folder_fd_ = ::open(folder_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folder_fd_ < 0) fail_in(folder_, target, errno);
  sweep_stale_staging(folder_);
  while (true) {
    std::string pattern = (folder_ / (std::string(kStagingPrefix) + "XXXXXX")).string();
    if (!::mkdtemp(pattern.data())) fail_in(folder_, target, errno);
    area_ = pattern;
    area_fd_ = ::open(area_.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (area_fd_ >= 0 && ::flock(area_fd_, LOCK_EX) == 0) {
      // Another run's sweep may have taken it for stale between mkdtemp and flock: then it is gone, try again.
      struct stat locked {
      }, named{};
      if (::fstat(area_fd_, &locked) == 0 && ::lstat(area_.c_str(), &named) == 0 && locked.st_ino == named.st_ino &&
          locked.st_dev == named.st_dev)
        break;
    }
    if (area_fd_ >= 0) ::close(area_fd_);
    area_fd_ = -1;
  }
  for (auto [name, fd] : {std::pair{"new", &new_fd_}, std::pair{"old", &old_fd_}}) {
    if (::mkdirat(area_fd_, name, 0700) != 0) fail_in(folder_, target, errno);
    *fd = ::openat(area_fd_, name, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (*fd < 0) fail_in(folder_, target, errno);
  }
}

void StagingFolder::mark_committing(const std::string& stale) {
  int fd = ::openat(area_fd_, "stale", O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  bool written = fd >= 0 && ::write(fd, stale.data(), stale.size()) == ssize_t(stale.size()) && ::fsync(fd) == 0;
  if (fd >= 0) ::close(fd);
  std::string name = area_.filename().string();
  std::filesystem::path committing = folder_ / (kCommittingPrefix + name.substr(std::strlen(kStagingPrefix)));
  if (!written || ::rename(area_.c_str(), committing.c_str()) != 0)
    throw std::runtime_error(folder_.string() + ": cannot start moving the new files in: " + error_text(errno));
  area_ = committing;
}

StagingFolder::~StagingFolder() { release(); }

void StagingFolder::release() {
  std::error_code ec;
  if (!area_.empty()) std::filesystem::remove_all(area_, ec);
  for (int fd : {new_fd_, old_fd_, area_fd_, folder_fd_})  // the lock goes with area_fd_, after the area is gone
    if (fd >= 0) ::close(fd);
  new_fd_ = old_fd_ = area_fd_ = folder_fd_ = -1;
}

}  // namespace rastray
