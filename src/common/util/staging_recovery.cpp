#include "common/util/staging_recovery.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <optional>
#include <string>

#include "common/util/errors.h"
#include "common/util/staging_folder.h"

namespace rastray {

namespace {

constexpr off_t kMaxManifestBytes = 1 << 20;  // a manifest line is about 100 bytes a file

FileId id_of(const struct stat& st) { return {uint64_t(st.st_dev), uint64_t(st.st_ino)}; }

// The names in the folder open as `fd`, without "." and "..".
std::vector<std::string> names_in(int fd) {
  std::vector<std::string> names;
  int listing = ::dup(fd);
  DIR* dir = listing >= 0 ? ::fdopendir(listing) : nullptr;
  if (!dir) {
    if (listing >= 0) ::close(listing);
    return names;
  }
  ::rewinddir(dir);
  while (dirent* e = ::readdir(dir))
    if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0) names.push_back(e->d_name);
  ::closedir(dir);
  return names;
}

void warn_left_alone(const std::filesystem::path& folder, const std::string& name, const std::string& why) {
  std::cerr << one_line("warning: " + (folder / name).string() + ": left as it is (" + why + ")") << "\n";
}

// The area's manifest, read without following a link; nothing (and `problem`) if it is not a readable file of ours.
std::optional<StagingManifest> read_manifest(int area_fd, std::string& problem) {
  int fd = ::openat(area_fd, kManifestName, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  struct stat st {};
  if (fd < 0 || ::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_uid != ::geteuid() ||
      st.st_size > kMaxManifestBytes) {
    if (fd >= 0) ::close(fd);
    problem = "it has no manifest of this rastray's";
    return std::nullopt;
  }
  std::string text(size_t(st.st_size), '\0');
  ssize_t n = ::pread(fd, text.data(), text.size(), 0);
  ::close(fd);
  if (n != ssize_t(text.size())) return problem = "its manifest cannot be read", std::nullopt;
  return parse_manifest(text, problem);
}

// Why the area `name` (open and locked as `area_fd`) is not provably one this program made, or "".
std::string not_ours(int folder_fd, const std::string& token, int area_fd, bool committing,
                     std::optional<StagingManifest>& manifest) {
  struct stat area {
  }, folder{};
  if (!is_token(token)) return "its name does not end in a 128-bit token";
  if (::fstat(area_fd, &area) != 0 || ::fstat(folder_fd, &folder) != 0) return "it cannot be examined";
  if (area.st_uid != ::geteuid()) return "it belongs to another user";
  std::string problem;
  manifest = read_manifest(area_fd, problem);
  if (!manifest) return problem;
  if (manifest->token != token || manifest->uid != area.st_uid) return "its manifest is of another staging folder";
  if (manifest->area != id_of(area)) return "its manifest names another folder: this one is a copy or was unpacked";
  if (manifest->folder != id_of(folder)) return "its manifest was written in another folder: it was moved here";
  if (committing && !manifest->committing) return "its manifest is not that of a commit";
  return "";
}

bool is_input(const std::vector<FileId>& inputs, const struct stat& st) {
  return std::find(inputs.begin(), inputs.end(), id_of(st)) != inputs.end();
}

// The staged file `f` in new/ is still the one staged: a regular file of its inode, size and checksum.
bool still_as_staged(int new_fd, const StagedFile& f, const struct stat& st) {
  if (!S_ISREG(st.st_mode) || uint64_t(st.st_ino) != f.ino || uint64_t(st.st_size) != f.size) return false;
  int fd = ::openat(new_fd, f.name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  struct stat opened {};
  if (fd < 0 || ::fstat(fd, &opened) != 0 || opened.st_ino != st.st_ino) {
    if (fd >= 0) ::close(fd);
    return false;
  }
  ContentHash hash;
  std::vector<char> buffer(1 << 20);
  ssize_t n = 0;
  while ((n = ::read(fd, buffer.data(), buffer.size())) > 0) hash.add(buffer.data(), size_t(n));
  ::close(fd);
  return n == 0 && hash.value() == f.hash;
}

// Why the commit's files cannot all be moved in as they are, or "". `pending` gets the ones still in new/.
std::string cannot_move_in(int folder_fd, int new_fd, const StagingManifest& m, const std::vector<FileId>& inputs,
                           std::vector<std::string>& pending) {
  for (const std::string& name : names_in(new_fd))
    if (std::none_of(m.files.begin(), m.files.end(), [&](const StagedFile& f) { return f.name == name; }))
      return "new/" + name + " is not in its manifest";
  for (const StagedFile& f : m.files) {
    struct stat staged {
    }, target{}, followed{};
    if (::fstatat(new_fd, f.name.c_str(), &staged, AT_SYMLINK_NOFOLLOW) != 0) continue;  // moved in before the kill
    if (!still_as_staged(new_fd, f, staged)) return "new/" + f.name + " is not the file that was staged there";
    if (::fstatat(folder_fd, f.name.c_str(), &target, AT_SYMLINK_NOFOLLOW) == 0) {
      if (S_ISDIR(target.st_mode)) return f.name + " is a folder";
      if (is_input(inputs, target) ||
          (::fstatat(folder_fd, f.name.c_str(), &followed, 0) == 0 && is_input(inputs, followed)))
        return "moving its files in would replace " + f.name + ", an input of this run";
    }
    pending.push_back(f.name);
  }
  return "";
}

// Recovers the commit area `name` (already proven ours, open and locked as `area_fd`).
void finish_commit(const std::filesystem::path& folder, int folder_fd, const std::string& name, int area_fd,
                   const StagingManifest& m, const std::vector<FileId>& inputs) {
  int new_fd = ::openat(area_fd, "new", O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (new_fd < 0) return warn_left_alone(folder, name, "it has no new/ folder");
  std::vector<std::string> pending;
  std::string problem = cannot_move_in(folder_fd, new_fd, m, inputs, pending);
  for (size_t i = 0; problem.empty() && i < pending.size(); ++i)
    if (::renameat(new_fd, pending[i].c_str(), folder_fd, pending[i].c_str()) != 0)
      problem = "cannot move " + pending[i] + " in: " + std::strerror(errno);
  ::close(new_fd);
  if (!problem.empty()) return warn_left_alone(folder, name, problem);
  remove_area(folder_fd, name, area_fd);
}

// One entry of the folder named like a staging area: removed, recovered, or left alone with a warning.
void sweep_area(const std::filesystem::path& folder, int folder_fd, const std::string& name, bool committing,
                const std::vector<FileId>& inputs) {
  struct stat named {
  }, opened{};
  if (::fstatat(folder_fd, name.c_str(), &named, AT_SYMLINK_NOFOLLOW) != 0) return;  // gone meanwhile
  if (!S_ISDIR(named.st_mode)) return warn_left_alone(folder, name, "not a folder");
  int fd = ::openat(folder_fd, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0 || ::fstat(fd, &opened) != 0 || id_of(opened) != id_of(named)) {
    ::close(fd);  // a live run's area, or one replaced since it was looked at
    return;
  }
  const std::string token = name.substr(std::strlen(committing ? kCommittingPrefix : kStagingPrefix));
  std::optional<StagingManifest> manifest;
  std::string problem = not_ours(folder_fd, token, fd, committing, manifest);
  if (!manifest && is_token(token) && opened.st_uid == ::geteuid() && names_in(fd).empty()) {
    ::unlinkat(folder_fd, name.c_str(), AT_REMOVEDIR);  // made by a run killed before it wrote anything
  } else if (!problem.empty()) {
    warn_left_alone(folder, name, problem);
  } else if (committing) {
    finish_commit(folder, folder_fd, name, fd, *manifest, inputs);
  } else {
    remove_area(folder_fd, name, fd);  // nothing of it was moved in: the old files are as they were
  }
  ::close(fd);
}

}  // namespace

void sweep_stale_staging(const std::filesystem::path& folder, int folder_fd, const std::vector<FileId>& inputs) {
  for (const std::string& name : names_in(folder_fd)) {
    if (name.rfind(kStagingPrefix, 0) == 0)
      sweep_area(folder, folder_fd, name, false, inputs);
    else if (name.rfind(kCommittingPrefix, 0) == 0)
      sweep_area(folder, folder_fd, name, true, inputs);
  }
}

}  // namespace rastray
