#include "common/util/output_set.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "common/util/errors.h"

namespace rastray {

namespace {

std::string error_text(int error) { return std::strerror(error); }

std::filesystem::path folder_of(const std::filesystem::path& target) {
  return target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
}

// A name a manifest may list: a plain file name in its folder.
bool plain_name(const std::string& name) { return plain_file_name(name); }

FileId id_of(const struct stat& st) { return {uint64_t(st.st_dev), uint64_t(st.st_ino)}; }

// The identities of the files in `paths` that exist (after following links).
std::vector<FileId> identities(const std::vector<std::string>& paths) {
  std::vector<FileId> ids;
  for (const std::string& p : paths) {
    struct stat st {};
    if (!p.empty() && ::stat(p.c_str(), &st) == 0) ids.push_back(id_of(st));
  }
  return ids;
}

// The checksum of the file `name` in the folder open as `fd`, read without following a link.
uint64_t hash_of_file(int fd, const std::string& name, const std::filesystem::path& target) {
  int file = ::openat(fd, name.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (file < 0) throw std::runtime_error(target.string() + ": was not written");
  ContentHash hash;
  std::vector<char> buffer(1 << 20);
  ssize_t n = 0;
  while ((n = ::read(file, buffer.data(), buffer.size())) > 0) hash.add(buffer.data(), size_t(n));
  int error = errno;
  ::close(file);
  if (n < 0) throw std::runtime_error(target.string() + ": cannot be read back: " + error_text(error));
  return hash.value();
}

bool exists_at(int folder_fd, const std::string& name, struct stat& st) {
  return ::fstatat(folder_fd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0;
}

void write_all(int fd, const std::filesystem::path& target, const void* data, size_t size) {
  const char* bytes = static_cast<const char*>(data);
  for (size_t done = 0; done < size;) {
    ssize_t n = ::write(fd, bytes + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(target.string() + ": write failed: " + error_text(n < 0 ? errno : EIO));
    done += size_t(n);
  }
  if (::fsync(fd) != 0) throw std::runtime_error(target.string() + ": write failed: " + error_text(errno));
}

// Writes `name` (the new content of `target`) in the folder open as `dir_fd`, flushed to disk.
void write_file_at(int dir_fd, const std::string& name, const std::filesystem::path& target, const void* data,
                   size_t size) {
  int fd = ::openat(dir_fd, name.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) {
    std::string message = target.string() + ": cannot create the file: " + error_text(errno);
    if (errno == ENAMETOOLONG) throw InputError(message);
    throw std::runtime_error(message);
  }
  try {
    write_all(fd, target, data, size);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) throw std::runtime_error(target.string() + ": write failed: " + error_text(errno));
}

}  // namespace

OutputSet::OutputSet(const std::vector<std::string>& inputs, SetManifest manifest)
    : inputs_(identities(inputs)), manifest_(std::move(manifest)) {}

OutputSet::~OutputSet() {
  stages_.clear();  // removes every staging area (and the old files' links kept in them)
  if (!committed_)
    for (auto it = created_folders_.rbegin(); it != created_folders_.rend(); ++it) ::rmdir(it->c_str());
}

void OutputSet::create_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec)) return;
  if (::mkdir(dir.c_str(), 0777) == 0) {
    created_folders_.push_back(dir);
    return;
  }
  std::string message = dir.string() + ": cannot create the folder (" + error_text(errno) + ")";
  if (errno == ENOSPC || errno == EIO || errno == EDQUOT) throw std::runtime_error(message);
  throw InputError(message);
}

StagingFolder& OutputSet::stage_for(const std::filesystem::path& target) {
  std::filesystem::path folder = folder_of(target);
  for (const auto& stage : stages_)
    if (stage->folder() == folder) return *stage;
  stages_.push_back(std::make_unique<StagingFolder>(folder, target, inputs_));
  return *stages_.back();
}

OutputSet::Member& OutputSet::member_for(const std::filesystem::path& target) {
  std::string name = target.filename().string();
  if (!plain_name(name)) throw InputError(target.string() + ": expected a file name");
  StagingFolder& stage = stage_for(target);
  for (Member& m : members_)
    if (m.stage == &stage && m.name == name) return m;
  members_.push_back({&stage, name, target});
  return members_.back();
}

void OutputSet::add(const std::filesystem::path& target, const void* data, size_t size) {
  HeldSignals::throw_if_interrupted();
  std::string name = target.filename().string();
  if (!plain_name(name)) throw InputError(target.string() + ": expected a file name");
  StagingFolder& stage = stage_for(target);
  write_file_at(stage.new_fd(), name, target, data, size);
  member_for(target).hash = content_hash(data, size);  // a member only once its new content is complete
}

std::filesystem::path OutputSet::stage_path(const std::filesystem::path& target) {
  HeldSignals::throw_if_interrupted();
  std::string name = target.filename().string();
  if (!plain_name(name)) throw InputError(target.string() + ": expected a file name");
  return stage_for(target).area() / "new" / name;
}

void OutputSet::adopt(const std::filesystem::path& target) {
  HeldSignals::throw_if_interrupted();
  struct stat st {};
  StagingFolder& stage = stage_for(target);
  if (!exists_at(stage.new_fd(), target.filename().string(), st) || !S_ISREG(st.st_mode))
    throw std::runtime_error(target.string() + ": was not written");
  uint64_t hash = hash_of_file(stage.new_fd(), target.filename().string(), target);
  member_for(target).hash = hash;
}

std::filesystem::path OutputSet::scratch_path(const std::filesystem::path& folder, const std::string& name) {
  return stage_for(folder / "scratch").area() / name;
}

// The file `name` of the folder open as `folder_fd` is one of the run's inputs (itself, or where it links to).
bool OutputSet::is_input(int folder_fd, const std::string& name) const {
  struct stat st {};
  for (int flags : {AT_SYMLINK_NOFOLLOW, 0})
    if (::fstatat(folder_fd, name.c_str(), &st, flags) == 0 &&
        std::find(inputs_.begin(), inputs_.end(), id_of(st)) != inputs_.end())
      return true;
  return false;
}

// The previous set's files (from its manifest) that this set does not write again: names of this command's
// (a manifest found in the folder may have been put there by anyone: it cannot make rastray delete a file
// the command does not write), the manifest's own name left out.
std::vector<std::string> OutputSet::stale_names() {
  std::vector<std::string> stale;
  const std::filesystem::path& file = manifest_.file;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(std::filesystem::symlink_status(file, ec)) ||
      std::filesystem::file_size(file, ec) > (1u << 20))
    return stale;
  std::ifstream in(file);
  std::filesystem::path folder = folder_of(file);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || !plain_name(line) || line == file.filename().string()) continue;
    if (!manifest_.ours || !manifest_.ours(line)) continue;
    bool rewritten = std::any_of(members_.begin(), members_.end(),
                                 [&](const Member& m) { return m.name == line && m.stage->folder() == folder; });
    if (!rewritten && std::find(stale.begin(), stale.end(), line) == stale.end()) stale.push_back(line);
  }
  return stale;
}

// The manifest's text: the set's files in the manifest's folder.
std::string OutputSet::manifest_list() const {
  const std::filesystem::path& file = manifest_.file;
  std::string list =
      "# these files were written together by one rastray run; the next run into this folder replaces them\n";
  for (const Member& m : members_)
    if (m.stage->folder() == folder_of(file) && m.name != file.filename().string()) list += m.name + "\n";
  return list;
}

// The new manifest, with the stale files still there, which the commit removes: listed, they are removed by
// the next run if this one is killed before it removes them (a recovered commit deletes nothing:
// staging_recovery.h). True when it lists some.
bool OutputSet::add_manifest(const std::vector<std::string>& stale) {
  std::string list = manifest_list();
  int folder_fd = stage_for(manifest_.file).folder_fd();
  bool carried = false;
  for (const std::string& name : stale) {
    struct stat st {};
    if (exists_at(folder_fd, name, st)) list += name + "\n", carried = true;
  }
  add(manifest_.file, list);
  return carried;
}

// Once the stale files are gone: the manifest again with the set's files only, by a small commit of its
// own. Best effort: the set is in place, and a longer list only names files the next run finds gone.
void OutputSet::rewrite_manifest() const {
  const std::filesystem::path& file = manifest_.file;
  const std::string name = file.filename().string(), list = manifest_list();
  try {
    StagingFolder stage(folder_of(file), file, inputs_, false);  // the folder was swept for this set
    write_file_at(stage.new_fd(), name, file, list.data(), list.size());
    stage.mark_committing({{name, 0, 0, content_hash(list.data(), list.size())}});
    ::renameat(stage.new_fd(), name.c_str(), stage.folder_fd(), name.c_str());
  } catch (const std::exception&) {}
}

// Which targets exist now; a target that is a folder or an input is refused before anything moves.
std::vector<bool> OutputSet::existing_targets() const {
  std::vector<bool> existed(members_.size());
  for (size_t i = 0; i < members_.size(); ++i) {
    struct stat st {};
    existed[i] = exists_at(members_[i].stage->folder_fd(), members_[i].name, st);
    if (existed[i] && S_ISDIR(st.st_mode))
      throw InputError(members_[i].target.string() + ": is a folder, expected a file");
    if (existed[i] && is_input(members_[i].stage->folder_fd(), members_[i].name))
      throw InputError(members_[i].target.string() + ": is one of the run's inputs (it would be overwritten)");
  }
  return existed;
}

// A second link to each file about to be replaced, to put it back if a later rename fails (file systems
// without hard links, such as FAT, cannot keep one: there a failed rename leaves the files before it new).
std::vector<bool> OutputSet::keep_old_files(const std::vector<bool>& existed) const {
  std::vector<bool> kept(members_.size());
  for (size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    if (!existed[i]) continue;
    kept[i] = ::linkat(m.stage->folder_fd(), m.name.c_str(), m.stage->old_fd(), m.name.c_str(), 0) == 0;
    if (!kept[i] && errno != EPERM && errno != EOPNOTSUPP && errno != EMLINK)
      throw std::runtime_error(m.target.string() +
                               ": cannot keep the old file while replacing it: " + error_text(errno));
  }
  return kept;
}

// Renames every staged file over its target; if one fails, the ones before it are put back.
void OutputSet::move_in(const std::vector<bool>& existed, const std::vector<bool>& kept) const {
  for (size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    if (::renameat(m.stage->new_fd(), m.name.c_str(), m.stage->folder_fd(), m.name.c_str()) == 0) continue;
    int error = errno;
    for (size_t j = 0; j < i; ++j) {
      const Member& back = members_[j];
      if (kept[j])
        ::renameat(back.stage->old_fd(), back.name.c_str(), back.stage->folder_fd(), back.name.c_str());
      else if (!existed[j])
        ::unlinkat(back.stage->folder_fd(), back.name.c_str(), 0);
    }
    throw std::runtime_error(m.target.string() + ": cannot move the new file into place: " + error_text(error));
  }
}

// Each staging area's manifest lists its files with their checksums; then it is renamed to a commit.
void OutputSet::mark_committing() const {
  for (const auto& stage : stages_) {
    std::vector<StagedFile> files;
    for (const Member& m : members_)
      if (m.stage == stage.get()) files.push_back({m.name, 0, 0, m.hash});
    stage->mark_committing(files);
  }
}

void OutputSet::commit() {
  HeldSignals::throw_if_interrupted();
  std::vector<std::string> stale;
  bool carried = false;
  if (!manifest_.file.empty()) {
    stale = stale_names();
    carried = add_manifest(stale);
  }
  std::vector<bool> existed = existing_targets();
  std::vector<bool> kept = keep_old_files(existed);
  // From here a killed run's next run finishes the move (staging_recovery.h).
  mark_committing();
  move_in(existed, kept);
  committed_ = true;
  // The previous set's files that this one does not have: removed, if they are still files and not inputs.
  int folder_fd = stale.empty() ? -1 : stage_for(manifest_.file).folder_fd();
  for (const std::string& name : stale) {
    struct stat st {};
    if (exists_at(folder_fd, name, st) && !S_ISDIR(st.st_mode) && !is_input(folder_fd, name))
      ::unlinkat(folder_fd, name.c_str(), 0);
  }
  if (carried) rewrite_manifest();
}

}  // namespace rastray
