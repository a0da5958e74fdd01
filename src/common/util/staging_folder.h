// One folder's hidden staging area for a result set: FOLDER/.rastray.tmp-TOKEN/ holding a manifest (what
// proves the area is ours: staging_manifest.h), new/ (the files to move in, under their final names) and
// old/ (links to the files they replace, to put them back if the move fails). TOKEN is 128 random bits in
// hex. The area is locked (flock) for as long as the run that made it lives: a later run sweeps the areas
// whose lock it can take, i.e. those of runs that were killed (SIGKILL, power loss), and only those whose
// manifest proves them ours (staging_recovery.h).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "common/util/staging_manifest.h"

namespace rastray {

inline constexpr const char* kStagingPrefix = ".rastray.tmp-";
// A staging area whose files are being moved into place is renamed to this first: if the run is killed
// then, the next run finishes the move (every file in new/ is complete and listed in the manifest).
inline constexpr const char* kCommittingPrefix = ".rastray.commit-";

class StagingFolder {
 public:
  // Sweeps the areas of dead runs in `folder` (never replacing one of `inputs`, the run's input files; not
  // when `sweep` is false, for a second area of one run), then makes and locks a fresh one. `target` names
  // the file that asked for it, for messages. A folder that is missing or cannot be written is an InputError.
  StagingFolder(const std::filesystem::path& folder, const std::filesystem::path& target,
                const std::vector<FileId>& inputs, bool sweep = true);
  ~StagingFolder();  // removes the area and everything left in it
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  const std::filesystem::path& folder() const { return folder_; }
  const std::filesystem::path& area() const { return area_; }
  int folder_fd() const { return folder_fd_; }
  int new_fd() const { return new_fd_; }
  int old_fd() const { return old_fd_; }
  // Writes the manifest of the files staged in new/ (each name with the checksum of its bytes; the size and
  // inode are read here), then renames the area to kCommittingPrefix + its token.
  void mark_committing(const std::vector<StagedFile>& files);

 private:
  void create(const std::filesystem::path& target);
  void write_manifest(const StagingManifest& m);
  void release();
  std::filesystem::path folder_, area_;
  StagingManifest manifest_;
  int folder_fd_ = -1, area_fd_ = -1, new_fd_ = -1, old_fd_ = -1;
};

// Removes the area `name` of the folder open as `folder_fd`, open itself as `area_fd`: the files in its new/
// and old/, the files at its top (the manifest, scratch files), then the folders. Only by file descriptors,
// so no symbolic link is ever followed; a folder inside it that should not be there is left, and with it
// the area.
void remove_area(int folder_fd, const std::string& name, int area_fd);

}  // namespace rastray
